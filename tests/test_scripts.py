"""The runnable things users and developers read: model scripts, docs figures, benchmarks."""

import runpy
import sys

import pytest
from helpers import MODEL_NAMES, ROOT, load_model


@pytest.mark.parametrize("name", MODEL_NAMES)
def test_model_script_runs_as_a_program(tmp_path, monkeypatch, capsys, name):
    monkeypatch.chdir(tmp_path)
    runpy.run_path(str(ROOT / "models" / f"{name}.py"), run_name="__main__")
    assert (tmp_path / f"{name}_model.png").stat().st_size > 10_000
    assert "min scaled Jacobian" in capsys.readouterr().out


def test_docs_figures_are_made_by_the_code(tmp_path):
    sys.path.insert(0, str(ROOT / "docs"))
    try:
        from make_figures import main
    finally:
        sys.path.pop(0)
    paths = main(tmp_path)
    names = {p.name for p in paths}
    for stage in ("boundary_bubbles", "triangulation", "chordal_axis", "axis_bubbles", "quads"):
        assert f"stage_{stage}.png" in names
    assert all(p.stat().st_size > 10_000 for p in paths)
    text = "".join((ROOT / "docs" / page).read_text() for page in ("pipeline.md", "sizing.md", "sweeps.md", "fe_output.md"))
    for p in paths:
        assert f"img/{p.name}" in text, f"no page in docs/ shows {p.name}"
    for kind in ("uniform", "aspect", "curvature", "field", "points", "callable"):
        assert f"size_{kind}.png" in names


def _benchmark(name):
    sys.path.insert(0, str(ROOT / "benchmarks"))
    try:
        return runpy.run_path(str(ROOT / "benchmarks" / f"{name}.py"), run_name="benchmark_under_test")
    finally:
        sys.path.pop(0)


def test_scaling_benchmark_runs_small(capsys):
    rows = _benchmark("bench_scaling")["main"](["--max-elements", "1000", "--repeat", "1"])
    assert [r["target"] for r in rows] == [100, 1000]
    assert all(r["min_sj"] > r["naive_min_sj"] for r in rows)
    assert "fitted exponent" in capsys.readouterr().out
    assert all(r["gmsh_geo_seconds"] > 0 and r["gmsh_occ_min_sj"] > 0 for r in rows)


def test_the_property_search_runs_the_property_tests_body_over_seeded_strips(capsys):
    found = _benchmark("property_search")["main"](["--seeds", "1", "--count", "40"])
    assert found == []  # no strip meshed wrongly
    out = capsys.readouterr().out
    assert "seed 1: 40 strips, 0 failed" in out and "'meshed':" in out


def test_stage_times_add_up_to_less_than_the_total():
    rows = _benchmark("stage_times")["main"](["--repeat", "6", "--models", "hem", "taper"])  # (best of 6: a sub-stage timed apart, under load)
    hem, taper = rows["hem"], rows["taper"]
    stages = ("CAD face -> sides", "face boundary", "closed-form columns", "stage 1 (all)", "branch + kink checks", "chordal axis",
              "axis sizing + bubbles", "columns + smoothing", "layers + tie-back", "guard")
    assert all(hem[stage] > 0 for stage in stages)
    assert sum(hem[stage] for stage in stages) == pytest.approx(hem["total"])
    assert hem["stage-1 bubbles"] < hem["stage 1 (all)"]
    assert hem["guard"] < 0.1 * hem["total"]
    closed = ("CAD face -> sides", "face boundary", "closed-form columns", "boundary check", "layers + tie-back", "guard")
    assert all(taper[stage] > 0 for stage in closed) and "stage 1 (all)" not in taper  # (its columns in closed form: no axis)
    assert sum(taper[stage] for stage in closed) == pytest.approx(taper["total"])


def test_ab_alternates_two_copies_of_a_checkout_in_one_process(tmp_path):
    ab = _benchmark("ab")
    libraries = ab["_import_copies"]({"before": ROOT, "after": ROOT}, tmp_path)
    assert {label: lib.__name__ for label, lib in libraries.items()} == {"before": "ql_before", "after": "ql_after"}
    assert libraries["before"].mesh_face is not libraries["after"].mesh_face
    rows = ab["main"]([str(ROOT), str(ROOT), "--models", "hem", "--rounds", "3"])
    before, after, paired, same = rows["hem"]
    assert before > 0 and after > 0 and paired > 0 and same


def test_conventional_comparison_shows_quad_layer_ahead():
    rows = _benchmark("compare_conventional")["main"]()
    by = {(r["model"], r["method"]): r for r in rows}
    for model in ("hat", "wavy"):
        assert by[(model, "quad-layer")]["min_scaled_jacobian"] > by[(model, "uniform nodes")]["min_scaled_jacobian"]


def test_a_branching_faces_stages_are_timed_within_its_total_and_leave_its_mesh_alone():
    stages = _benchmark("branching_stages")
    (row,) = stages["main"](["--repeat", "1", "--models", "y_seal"])
    assert 0 < row["node search (all)"] <= row["smoothing + junction search"] + row["transition search"] < row["total"]
    assert 0 < row["transition search"] < row["arms' strip pipelines"]  # the arms step to the two layers the Y's junction takes
    assert 0 < row["of them: chordal axes"] < row["arms' strip pipelines"] < row["total"]
    assert row["strip attempt"] + row["decomposition"] + row["arms' strip pipelines"] + row["smoothing + junction search"] < row["total"]
    import quadlayer_cad.core.node_search as node_search

    assert node_search.raise_worst.__module__ == "quadlayer_cad.core.node_search" and not hasattr(node_search.raise_worst, "__wrapped__")


def test_benchmark_report_is_generated(tmp_path):
    page = _benchmark("make_report")["main"](["--out", str(tmp_path), "--repeat", "1", "--scaling-repeat", "1", "--max-elements", "1000", "--models", "hat",
                                              "--sweep-cases", "6", "--fea-quick"])
    text = page.read_text()
    assert "| hat | quad-layer, 1 layer |" in text and "gmsh transfinite, 4 across" in text
    assert "## Where we are not ahead" in text
    assert "| gmsh geo s |" in text and "time grows as (elements)^" in text
    assert "| hat | " in text.split("## Where our time goes")[1]
    assert (tmp_path / "img" / "bench_hat.png").stat().st_size > 10_000
    study = text.split("## A parametric study on dask")[1]
    assert "| 1 | 6 |" in study and "| 2 | 6 |" in study and "as fast as on 1" in study
    fea = text.split("## FE accuracy against the conventional mesh")[1].split("## ")[0]
    assert "| quad-layer 8-node |" in fea and "**Where we lose, and what to use.**" in fea
    assert "arch squeezed" in (tmp_path / "fe_accuracy.md").read_text()


def test_speed_verdicts_tell_a_lead_from_a_tie_and_a_loss():
    report = _benchmark("make_report")
    spread = report["SPREAD"]

    def rows(ours_ms):
        return [{"model": "m", "method": "quad-layer, 1 layer", "min SJ": 0.9, "vs gmsh": 0.5, "time ms": ours_ms, "quads": 9},
                {"model": "m", "method": "gmsh quads (blossom)", "min SJ": 0.5, "vs gmsh": None, "time ms": 10.0, "quads": 9}]

    def said(ours_ms):
        return " ".join(report["verdicts"](rows(ours_ms)))

    assert "**m**" not in said(10.0 * (1 - 2 * spread))  # a clear lead
    assert "faster than gmsh's unstructured quads" in said(10.0 * (1 - 2 * spread))
    assert "call it a tie" in said(10.0 * (1 - spread / 2))
    assert "the goal is to be ahead" in said(11.0)


def test_readme_example_runs(tmp_path, monkeypatch):
    text = (ROOT / "README.md").read_text()
    block = text.split("```python\n", 1)[1].split("```", 1)[0]
    monkeypatch.chdir(tmp_path)
    namespace = {}
    exec(compile(block, "README.md", "exec"), namespace)
    assert (tmp_path / "part.inp").exists() and (tmp_path / "part.png").exists()
    assert namespace["mesh"].quality()["inverted"] == 0


def test_the_models_readme_lists_every_model_with_its_parameters():
    import inspect
    import re

    text = (ROOT / "models" / "README.md").read_text()
    for path in sorted((ROOT / "models").glob("*.py")):
        row = next((line for line in text.splitlines() if line.startswith(f"| `{path.name}` |")), None)
        assert row is not None, f"models/README.md does not list {path.name}"
        listed = re.findall(r"`(\w+)=", row.split("|")[3])
        model = runpy.run_path(str(path), run_name="readme_check")["model"]
        assert listed == list(inspect.signature(model).parameters), f"{path.name}: the README's parameters are not model()'s"


def test_the_docs_load_case_runs_and_balances(tmp_path, capsys):
    import numpy as np

    example = runpy.run_path(str(ROOT / "docs" / "examples" / "tire_inflation.py"), run_name="docs_example")
    result = example["main"](str(tmp_path / "inflation.png"))
    assert (tmp_path / "inflation.png").stat().st_size > 10_000
    np.testing.assert_allclose(result["reaction"], -result["load"], atol=1e-9 * np.abs(result["load"]).max())  # in equilibrium
    tire = load_model("tire")  # the pressure's resultant is p times the chord between the inner surface's ends
    mesh = example["ql"].mesh_face(tire["face"], size=tire["SIZE"] / 2, layers=4)
    inner = mesh.nodes[mesh.node_sets["INNER"]]
    ends = [inner[np.isin(mesh.node_sets["INNER"], mesh.node_sets[end])][0] for end in ("PI1", "PI2")]
    assert np.linalg.norm(result["load"]) == pytest.approx(example["PRESSURE"] * np.linalg.norm(ends[1] - ends[0]), rel=1e-9)
    assert 0 < np.abs(result["u"]).max() < 0.2 * 200  # it moves, and by less than a fifth of the section's width
    assert "reactions at the beads" in capsys.readouterr().out


def test_fea_accuracy_benchmark_runs_small():
    benchmark = _benchmark("fea_accuracy")
    rows = benchmark["main"](["--quick", "--held-out"])
    held = [r for r in rows if r["shape"] in benchmark["HELD_OUT"]]  # a held-out shape: the default and the conventional mesh only
    assert {r["mesh"].split(",")[0] for r in held} == {"reference (8-node", "quad-layer", "conventional"}
    rows = [r for r in rows if r["shape"] in benchmark["SHAPES"]]
    by = {r["mesh"].split(",")[0]: r for r in rows}
    assert set(by) == {"reference (8-node", "quad-layer", "quad-layer even", "quad-layer biased", "quad-layer bend-dense", "quad-layer 8-node",
                       "conventional"}
    assert all(r["converged"] and r["det"] > 0 for r in rows)
    assert abs(by["quad-layer"]["force err %"]) < abs(by["conventional"]["force err %"])  # the conventional mesh is stiffer
    assert abs(by["quad-layer 8-node"]["force err %"]) < 0.2 * abs(by["quad-layer"]["force err %"])  # 8 nodes: far less locking
    assert by["reference (8-node"]["ref change %"] < 2.0  # converged: force, energy, RMS and nodal peak within 2 % of 4x / 6 layers
    assert by["reference (8-node"]["ref change (element peak) %"] > 3.0  # the largest element mean is not a value it converges to


def test_the_random_branching_faces_survey_meshes_every_uneven_cross():
    """Seed 1 drew three refused crosses and seed 3 worst elements of 0.17 (2026-12-18, before plans were tried in turn
    and a cross with a corner in its crotch run chose its corners)."""
    survey = _benchmark("random_branches")
    for seed, least in ((1, 0.2), (3, 0.6)):
        results = survey["survey"](["cross"], 4, seed)
        cells = [c for _, row in results["cross"] for c in row]
        assert len(cells) == 12 and all(isinstance(c, float) for c in cells) and min(cells) > least
    assert "| cross | 12 | 0 |" in survey["summary"](results)


def test_drawn_sheet_profiles_with_every_corner_filleted_all_mesh():
    """A hat whose every corner is filleted at one radius (each bend's outer side a small fillet between straight
    runs) was refused by the guard in layers (2026-12-24, before the soft bend's outer nodes were spread by turn)."""
    rows = _benchmark("drawn_profiles")["main"](["--quick"])
    cells = [c for *_, row in rows for c in row]
    assert len(cells) == 12 and all(isinstance(c, float) for c in cells) and min(cells) > 0.7
