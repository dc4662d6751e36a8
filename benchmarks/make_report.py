"""Regenerate docs/benchmarks.md from one run of the benchmarks (``make bench``).

    python benchmarks/make_report.py [--out docs] [--repeat 3] [--max-elements 100000] [--models ...] [--fea-quick]

Runs compare.py (every model: Quad-Layer, gmsh transfinite, gmsh unstructured,
uniform nodes), bench_scaling.py, stage_times.py, sweep.py and fea_accuracy.py (which also rewrites
docs/fe_accuracy.md, the whole FE table), draws each model's meshes side by side
coloured by scaled Jacobian, and writes the page with the measured numbers,
saying plainly where quadlayer_cad is not ahead.
"""

from __future__ import annotations

import argparse
import platform
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent
SPREAD = 0.15
"""How much one mesher's best time on a model moved between runs on this machine (2026-12-13: the
hem's ours / gmsh ratio measured 0.86, 1.00 and 1.09 in three runs a minute apart): a lead smaller
than this is called a tie."""
sys.path.insert(0, str(HERE))
import bench_scaling  # noqa: E402
import compare  # noqa: E402
import fea_accuracy  # noqa: E402
import stage_times  # noqa: E402
import sweep as sweep_bench  # noqa: E402
from gmsh_meshes import gmsh_face_quasi_structured, gmsh_face_transfinite, gmsh_face_unstructured, gmsh_ring_transfinite  # noqa: E402

import quadlayer_cad as ql  # noqa: E402
from quadlayer_cad.cad.face import face_sides  # noqa: E402
from quadlayer_cad.core.quality import scaled_jacobian  # noqa: E402
from quadlayer_cad.io.plot import draw_quads, pyplot, save_figure  # noqa: E402


def picture(name: str, path: Path) -> Path:
    face, d = compare.load_face(name)
    ours = ql.mesh_face(face, size=d)
    if compare.is_branching(ours):  # no transfinite to compare with: gmsh's quasi-structured quads instead
        second = ("gmsh quasi-structured (alg 11)", *gmsh_face_quasi_structured(face, d)[:2])
    else:
        second = ("gmsh transfinite", *(gmsh_ring_transfinite(face, compare.ring_cuts(ours), len(ours.quads)) if compare.is_ring(ours)
                                        else gmsh_face_transfinite(face, face_sides(face), len(ours.quads)))[:2])
    meshes = [("quadlayer_cad", ours.nodes, ours.quads), second, ("gmsh quads (full-quad)", *gmsh_face_unstructured(face, d, True)[:2])]
    plt = pyplot()
    fig, axes = plt.subplots(3, 1, figsize=(10, 9), dpi=100)
    for ax, (title, nodes, quads) in zip(axes, meshes):
        sj = scaled_jacobian(nodes, quads)
        ax.set_aspect("equal")
        ax.set_axis_off()
        ax.set_title(f"{title}: {len(quads)} quads, min scaled Jacobian {sj.min():.3f}")
        draw_quads(ax, nodes, quads, sj)
    save_figure(fig, path)
    return path


def verdicts(rows: list[dict]) -> list[str]:
    lines = []
    for model in dict.fromkeys(r["model"] for r in rows):
        ours = next(r for r in rows if r["model"] == model and r["method"] == "quad-layer, 1 layer")
        for r in rows:
            if r["model"] == model and r["method"].startswith("gmsh") and r["min SJ"] >= ours["min SJ"]:
                lines.append(f"- **{model}**: {r['method']} reaches min scaled Jacobian {r['min SJ']:.3f} "
                             f"(ours {ours['min SJ']:.3f}) with {r['quads']} quads.")
            branching = not any(q["model"] == model and q["method"].startswith("gmsh transfinite") for q in rows)
            if r["model"] == model and r["method"].startswith("quad-layer") and r["vs gmsh"] and branching and r["vs gmsh"] > 1:
                lines.append(f"- **{model}**: {r['method']} takes {r['vs gmsh']:.1f}x the time of gmsh's quasi-structured quads "
                             f"({r['time ms']:.1f} ms); the goal is to be faster.")
            elif r["model"] == model and r["method"].startswith("quad-layer") and r["vs gmsh"] and r["vs gmsh"] > 2:
                lines.append(f"- **{model}**: {r['method']} takes {r['vs gmsh']:.1f}x the time of gmsh transfinite "
                             f"({r['time ms']:.1f} ms); the goal is within 2x.")
        unstructured = min(r["time ms"] for r in rows if r["model"] == model and r["method"].startswith("gmsh quads"))
        if ours["time ms"] > unstructured:
            lines.append(f"- **{model}**: speed: our single layer takes {ours['time ms']:.1f} ms, gmsh's unstructured "
                         f"quads {unstructured:.1f} ms (the goal is to be ahead of them).")
        elif ours["time ms"] > unstructured * (1 - SPREAD):
            lines.append(f"- **{model}**: speed: our single layer takes {ours['time ms']:.1f} ms, gmsh's unstructured "
                         f"quads {unstructured:.1f} ms: ahead in this run by less than the ±{SPREAD:.0%} that timings "
                         "move between runs here, so call it a tie.")
    return lines or [f"- On every model our minimum scaled Jacobian is above every gmsh mesh's, our time is within 2x "
                     f"of gmsh transfinite's, and our single layer is more than {SPREAD:.0%} faster than gmsh's unstructured quads."]


LONG_STRIP_GOAL = (100_000, 1.5)
"""The long strip's goal: this many elements in at most this many seconds, in no more memory than gmsh."""


def scaling_verdicts(scaling: list[dict]) -> list[str]:
    """Where gmsh transfinite is faster than us on the long strip, and by how much."""
    lines = []
    for r in scaling:
        for kernel in ("geo", "occ"):
            theirs = r.get(f"gmsh_{kernel}_seconds")
            if theirs is not None and theirs < r["seconds"]:
                lines.append(f"- **long strip, {r['elements']} elements**: gmsh transfinite ({kernel} kernel) takes "
                             f"{theirs:.3f} s, we take {r['seconds']:.3f} s ({r['seconds'] / theirs:.1f}x).")
        ours_mb, theirs_mb = r.get("memory_mb"), r.get("gmsh_geo_memory_mb")
        if r["target"] == LONG_STRIP_GOAL[0] and (r["seconds"] > LONG_STRIP_GOAL[1] or (theirs_mb and ours_mb > theirs_mb)):
            lines.append(f"- **long strip, {r['elements']} elements**: the goal is at most {LONG_STRIP_GOAL[1]} s and no more "
                         f"memory than gmsh; we take {r['seconds']:.2f} s and {ours_mb:.0f} MB (gmsh geo {theirs_mb:.0f} MB).")
    return lines


def fitted_exponents(scaling: list[dict]) -> list[str]:
    """One line per mesher: the exponent of time against element count, fitted from 1e3 elements up
    (from the smallest count when fewer than two runs reach 1e3)."""
    lines = []
    for key, label in (("seconds", "quadlayer_cad"), ("gmsh_geo_seconds", "gmsh geo"), ("gmsh_occ_seconds", "gmsh occ")):
        fit = bench_scaling.fitted_exponent(scaling, key)
        if fit is not None:
            exponent, first, last = fit
            lines.append(f"- {label}: time grows as (elements)^{exponent:.2f} from {first['elements']} to "
                         f"{last['elements']} elements" + (" (goal: exponent <= 1.05)." if key == "seconds" else "."))
    return lines


def main(argv=None) -> Path:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default=str(ROOT / "docs"))
    parser.add_argument("--repeat", type=int, default=15, help="best of this many rounds on each model")
    parser.add_argument("--scaling-repeat", type=int, default=3, help="best of this many runs on the long strip")
    parser.add_argument("--max-elements", type=int, default=1_000_000, help="the long strip's largest count (1e6 is run once)")
    parser.add_argument("--models", nargs="*", default=list(compare.MODELS))
    parser.add_argument("--sweep-cases", type=int, default=200, help="tire variants in the parametric study")
    parser.add_argument("--fea-quick", action="store_true", help="the FE accuracy benchmark on one shape at 2 layers (a test)")
    args = parser.parse_args(argv)
    out = Path(args.out)
    (out / "img").mkdir(parents=True, exist_ok=True)
    rows = compare.main(["--repeat", str(args.repeat), "--models", *args.models])
    scaling = bench_scaling.main(["--repeat", str(args.scaling_repeat), "--max-elements", str(args.max_elements), "--memory"])
    stages = stage_times.main(["--repeat", str(args.repeat * 2), "--models", *[m for m in args.models if m in stage_times.MODELS]])
    sweeps = sweep_bench.in_fresh_process(args.sweep_cases)
    fea = fea_accuracy.main(["--held-out", "--markdown", str(out / "fe_accuracy.md")] + (["--quick"] if args.fea_quick else []))
    held = [r for r in fea if r["shape"] in fea_accuracy.HELD_OUT]
    fea = [r for r in fea if r["shape"] in fea_accuracy.SHAPES]
    pictures = [picture(name, out / "img" / f"bench_{name.replace(':', '_')}.png") for name in args.models]
    scale_lines = ["| elements | ours s | ours min SJ | ours peak MB | uniform nodes s "
                   "| gmsh geo s | gmsh geo min SJ | gmsh geo peak MB | gmsh occ s | gmsh occ min SJ | gmsh occ peak MB |",
                   "|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in scaling:
        cells = [str(r["elements"]), f"{r['seconds']:.3f}", f"{r['min_sj']:.3f}", f"{r['memory_mb']:.0f}", f"{r['naive_seconds']:.4f}"]
        for kernel in ("geo", "occ"):
            if f"gmsh_{kernel}_seconds" in r:
                cells += [f"{r[f'gmsh_{kernel}_seconds']:.3f}", f"{r[f'gmsh_{kernel}_min_sj']:.3f}",
                          f"{r.get(f'gmsh_{kernel}_memory_mb', float('nan')):.0f}"]
            else:
                cells += ["not run", "", ""]
        scale_lines.append("| " + " | ".join(cells) + " |")
    scale_lines += ["", "Peak memory is the growth of the peak resident size of a fresh process while it meshes "
                    "(VmHWM, after its imports). gmsh gets each side as a spline through one point every 5 elements: "
                    "*geo* is gmsh's built-in kernel (a Catmull-Rom spline), *occ* its OpenCASCADE kernel (a B-spline, "
                    "what a CAD import gives it). The OCC route runs only up to 1e4 elements: on the 1e5 strip "
                    "(20,000 points a side) it ran for over 7 minutes before we stopped it.",
                    "", *fitted_exponents(scaling)]
    text = [
        "# Benchmarks",
        "",
        "Made by `make bench` (`benchmarks/make_report.py`) in one run on this machine "
        f"({platform.machine()}, Python {platform.python_version()}); every number below is what that run measured. "
        "All meshes are rated by the same function (`quadlayer_cad.core.quality`, Verdict definitions). "
        "gmsh gets each face through `export_brep` and `occ.importShapes`, inside its timing; times are the best of "
        f"{args.repeat} rounds in one process, each round running every mesher of a model once in turn so that the "
        f"machine's drift slows them alike ({args.scaling_repeat} runs on the long strip, one at 1e6 elements); *vs gmsh* divides our time by "
        "gmsh transfinite's with as many elements across.",
        "",
        "## Quality and speed on the models (element length = the model's minimum width)",
        "",
        compare.table(rows, markdown=True),
        "",
        "## Where we are not ahead",
        "",
        *verdicts(rows),
        *scaling_verdicts(scaling),
        "",
        "## FE accuracy against the conventional mesh (`benchmarks/fea_accuracy.py`)",
        "",
        "Four bent strips under large deformation (felupe, plane-strain Neo-Hooke), each meshed by us and by the "
        "conventional method with the same columns and layers (2, 3, 4 layers; two element lengths: 24 cases), "
        "against a converged 8-node reference. The whole table and the case-by-case verdicts are on "
        "docs/fe_accuracy.md.",
        "",
        fea_accuracy.summary_table(fea),
        "",
        *fea_accuracy.summaries(fea),
        "",
        "**Where we lose, and what to use.** " + fea_accuracy.VERDICT,
        "",
        f"On {len(fea_accuracy.HELD_OUT)} shapes the default was not chosen on (an L, a Z, a C, an S-step, a wide omega; "
        "docs/fe_accuracy.md):",
        "",
        *fea_accuracy.summaries(held),
        "",
        fea_accuracy.HELD_OUT_VERDICT,
        "",
        "## Where our time goes (`benchmarks/stage_times.py`)",
        "",
        "Wall time in ms of each stage of our single-layer mesh (the fastest of "
        f"{args.repeat * 2} runs). \"stage 1 (all)\" is the bubbles on the sides and their triangulation, timed "
        "again in its four parts in the columns before it; the total is the sum of the other stages. \"face boundary\" "
        "and \"guard\" are the check of every mesh against its face. The taper's and the sector's columns are in closed "
        "form (four straight edges, an annular sector: \"closed-form columns\"), with no stage 1 and no axis; there the "
        "boundary check is a stage of its own, in the total.",
        "",
        stage_times.table(stages),
        "",
        "## Scaling on a long curvy strip (`benchmarks/bench_scaling.py`)",
        "",
        *scale_lines,
        "",
        "## A parametric study on dask (`benchmarks/sweep.py`)",
        "",
        f"{sweeps[0]['cases']} variants of `models/tire.py` (crown x bead thickness), each built, meshed and written as .inp "
        "into a fresh result store, on a LocalCluster of 1 worker and of 2 (`ql.sweep`). *startup*: the cluster's start "
        "and each worker's first import of the CAD kernel; *sweep*: the cases on the warm cluster; *case work*: the "
        "mean of the cases' own times (face, mesh, file; their records' timings), *of it meshing* the mesh alone; "
        "*overhead*: the workers' time not spent in the cases' own work, per case.",
        "",
        sweep_bench.table(sweeps, markdown=True),
        "",
        f"- On 2 workers the sweep runs {sweeps[1]['speed-up (sweep)']:.2f}x as fast as on 1 (goal: at least 1.7x), "
        f"{sweeps[1]['speed-up (end to end)']:.2f}x end to end with the cluster's start; the engine costs "
        f"{sweeps[1]['overhead ms/case']:.1f} ms a case against {sweeps[1]['case work ms']:.1f} ms of the case's own work "
        f"({sweeps[1]['of it meshing ms']:.1f} ms of it meshing).",
        "",
        "## Pictures (coloured by scaled Jacobian)",
        "",
        *[f"![{p.stem}](img/{p.name})" for p in pictures],
        "",
    ]
    page = out / "benchmarks.md"
    page.write_text("\n".join(text))
    return page


if __name__ == "__main__":
    print(main())
