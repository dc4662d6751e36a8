"""Parametric sweeps on dask (quadlayer_cad.parametric, ``quadlayer sweep``): the grid, the case keys, the store,
and a sweep that survives a worker killed mid-case and the whole sweep killed with SIGKILL."""

from __future__ import annotations

import hashlib
import json
import os
import signal
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import meshio
import numpy as np
import pytest

import quadlayer_cad as ql
from quadlayer_cad.errors import OptionError
from quadlayer_cad.parametric import parse_parameter
from quadlayer_cad.parametric.case import case_key, model_digest

MODEL = textwrap.dedent('''
    """A strip for the sweep tests: length x width; width 0.5 fails (as a bad design would); one case kills its worker
    the first time it runs (a machine dying under it), if KILL_MARKER names a file that is not there yet."""
    import os, signal, time
    import build123d as bd

    SIZE = 1.0

    def model(length: float = 20.0, width: float = 2.0, pause: float = 0.0):
        time.sleep(pause)
        if width == 0.5:
            raise ValueError("width 0.5 is below the sheet gauge")
        marker = os.environ.get("KILL_MARKER")
        if marker and length == 16.0 and width == 2.5 and not os.path.exists(marker):
            open(marker, "w").close()
            os.kill(os.getpid(), signal.SIGKILL)
        if os.environ.get("KILL_ALWAYS") and length == 14.0:  # a case no worker survives
            os.kill(os.getpid(), signal.SIGKILL)
        return bd.Rectangle(length, width)
''')


def test_parameters_read_as_ranges_lists_and_single_values():
    assert parse_parameter("crown=6:10:5").values == [6, 7, 8, 9, 10]
    assert parse_parameter("crown=6:10:3").values == [6, 8, 10] and isinstance(parse_parameter("crown=6:10:3").values[0], int)
    assert parse_parameter("r=0.5:1.5:3").values == [0.5, 1.0, 1.5]
    assert parse_parameter("radius=2,3.5,4").values == [2, 3.5, 4]
    assert parse_parameter("plies=3").values == [3]
    for bad in ("crown", "crown=", "crown=6:10", "crown=6:10:0", "crown=a,b", "1x=3", "crown=6:10:2.5", "r=nan"):
        with pytest.raises(OptionError):
            parse_parameter(bad)


def test_the_full_grid_and_a_latin_hypercube():
    grid = ql.full_grid({"a": [1, 2], "b": [10, 20, 30]})
    assert grid == [{"a": a, "b": b} for a in (1, 2) for b in (10, 20, 30)]
    ranges = [parse_parameter("a=0:1:2"), parse_parameter("b=10:20:2"), parse_parameter("c=1,2,3")]
    cases = ql.latin_hypercube(ranges, 30, seed=4)
    assert cases == ql.latin_hypercube(ranges, 30, seed=4) and cases != ql.latin_hypercube(ranges, 30, seed=5)
    a = np.array([c["a"] for c in cases])
    assert sorted(np.floor(a * 30).astype(int)) == list(range(30))  # one sample in each of the 30 strata
    assert all(10 <= c["b"] <= 20 for c in cases) and sorted({c["c"] for c in cases}) == [1, 2, 3]
    with pytest.raises(OptionError):
        ql.full_grid([parse_parameter("a=1"), parse_parameter("a=2")])


def test_a_case_key_changes_with_the_model_its_parameters_and_options(tmp_path):
    script = tmp_path / "m.py"
    script.write_text(MODEL)
    digest = model_digest(script)
    key = case_key(digest, {"width": 2.0}, {"size": 1.0})
    assert key == case_key(digest, {"width": 2.0}, {"size": 1.0})
    assert len({key, case_key(digest, {"width": 2.5}, {"size": 1.0}), case_key(digest, {"width": 2.0}, {"size": 0.5}),
                case_key(digest, {"width": 2.0}, {"size": 1.0, "layers": 2})}) == 4
    script.write_text(MODEL + "\n# a change\n")
    assert case_key(model_digest(script), {"width": 2.0}, {"size": 1.0}) != key


def _done(out: Path) -> dict[str, bytes]:
    return {p.parent.name: p.read_bytes() for p in (out / "cases").glob("*/record.json")}


def test_a_sweep_survives_a_worker_killed_mid_case_and_being_killed_itself(tmp_path):
    script = tmp_path / "strip.py"
    script.write_text(MODEL)
    out = tmp_path / "runs"
    marker = tmp_path / "worker_killed"
    environment = {**os.environ, "KILL_MARKER": str(marker)}
    command = [sys.executable, "-m", "quadlayer_cad.cli.main", "sweep", str(script), "--param", "length=12:20:3",
               "--param", "width=0.5,2,2.5,3", "--param", "pause=0.4", "--out", str(out), "--workers", "2", "--no-plots"]
    first = subprocess.Popen(command, env=environment, start_new_session=True, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    deadline = time.monotonic() + 240
    while len(_done(out)) < 4 and first.poll() is None and time.monotonic() < deadline:
        time.sleep(0.05)
    os.killpg(first.pid, signal.SIGKILL)  # the client, its scheduler and its workers, at once
    first.wait()
    before = _done(out)
    assert 4 <= len(before) < 12, f"the sweep was to be killed part way; {len(before)} of 12 cases were done"

    cases = ql.full_grid({"length": [12, 16, 20], "width": [0.5, 2, 2.5, 3], "pause": [0.4]})
    os.environ["KILL_MARKER"] = str(marker)
    try:
        result = ql.sweep(script, cases, out, workers=2, plots=False)
    finally:
        del os.environ["KILL_MARKER"]
    assert marker.exists(), "the case that kills its worker never ran"
    assert len(result) == 12 and result.skipped == len(before) and result.ran == 12 - len(before)
    after = _done(out)
    assert set(after) == {r["key"] for r in result} and len(after) == 12
    assert all(after[key] == data for key, data in before.items()), "a case finished before the kill was done again"
    failed = [r for r in result if r["error"]]
    assert len(failed) == 3 and {r["parameters"]["width"] for r in failed} == {0.5}
    assert all(r["error"]["type"] == "ModelError" and "sheet gauge" in r["error"]["message"] for r in failed)
    for record in result:
        if record["error"]:
            assert not list((out / "cases" / record["key"]).glob("mesh.*"))
            continue
        mesh_file = out / "cases" / record["key"] / record["mesh_file"]
        assert hashlib.sha256(mesh_file.read_bytes()).hexdigest() == record["mesh_sha256"]
        read = meshio.read(mesh_file)
        assert sum(len(block.data) for block in read.cells) == record["elements"] > 0
    table = (out / "cases.csv").read_text().splitlines()
    assert len(table) == 13 and table[0].startswith("length,width,pause,key")
    again = ql.sweep(script, cases, out, workers=1, plots=False)  # all done: nothing runs (no cluster is even started)
    assert again.ran == 0 and again.skipped == 12


def test_a_notebook_sweeps_with_its_own_client_and_a_function_as_the_model(tmp_path):
    from distributed import Client, LocalCluster

    def plate(width: float):
        import build123d as bd

        return bd.Rectangle(10, width)

    with LocalCluster(n_workers=1, threads_per_worker=1, processes=False, dashboard_address=None) as cluster, Client(cluster) as client:
        result = ql.sweep(plate, {"width": [1.0, 1.5]}, tmp_path, client=client, size=1.0, layers=2, file_format="vtu")
    assert [r["layers"] for r in result] == [2, 2] and all(r["mesh_file"] == "mesh.vtu" for r in result)
    assert (tmp_path / "sweep.png").is_file()
    record = json.loads(next((tmp_path / "cases").glob("*/record.json")).read_text())
    assert set(record["timings"]) == {"model_s", "mesh_s", "write_s", "total_s"} and record["options"]["layers"] == 2


def test_a_sweep_runs_on_a_cluster_given_by_its_scheduler_address(tmp_path):
    from distributed import LocalCluster

    script = tmp_path / "strip.py"
    script.write_text(MODEL)
    with LocalCluster(n_workers=1, threads_per_worker=1, processes=False, dashboard_address=None) as cluster:
        result = ql.sweep(script, {"length": [10.0, 12.0]}, tmp_path / "runs", scheduler=cluster.scheduler_address, plots=False)
    assert result.ran == 2 and result.failed == 0 and [r["elements"] for r in result] == [10, 12]


def test_sweep_errors_say_what_was_wrong(tmp_path, monkeypatch, capsys):
    import quadlayer_cad.parametric.engine as engine
    from quadlayer_cad.cli.main import main

    monkeypatch.setattr(engine, "_CONNECT_SECONDS", 0.5)
    script = tmp_path / "strip.py"
    script.write_text(MODEL)
    with pytest.raises(ql.SweepError, match="cannot reach the dask scheduler"):
        ql.sweep(script, {"length": [10.0]}, tmp_path / "runs", scheduler="tcp://127.0.0.1:9")
    assert main(["sweep", str(script), "--param", "length=10:20", "--out", str(tmp_path / "runs")]) == 1
    assert "START:STOP:COUNT" in capsys.readouterr().err
    assert main(["sweep", str(script), "--out", str(tmp_path / "runs")]) == 1
    assert "--param" in capsys.readouterr().err
    with pytest.raises(ql.SweepError, match="not a .py script"):
        ql.sweep(tmp_path / "part.step", {"length": [10.0]}, tmp_path / "runs")
    plain = tmp_path / "plain.py"
    plain.write_text("import build123d as bd\nface = bd.Rectangle(10, 1)\nSIZE = 1.0\n")
    (record,) = ql.sweep(plain, {"length": [10.0]}, tmp_path / "plain_runs", workers=1, plots=False)
    assert record["error"]["type"] == "ModelError" and "defines no model()" in record["error"]["message"]
    with pytest.raises(ql.OptionError, match="did you mean 'layers'"):
        ql.sweep(script, {"length": [10.0]}, tmp_path / "runs", layer=2)
    with pytest.raises(ql.SizeFieldError):
        ql.sweep(script, {"length": [10.0]}, tmp_path / "runs", size=-1.0)
    assert not (tmp_path / "runs").exists()  # nothing written for a sweep that never ran


def test_ranges_given_from_python_are_tuples():
    assert ql.full_grid({"t": (1.0, 2.0, 3), "n": [4]}) == [{"t": 1.0, "n": 4}, {"t": 1.5, "n": 4}, {"t": 2.0, "n": 4}]
    cases = ql.latin_hypercube({"t": (1.0, 3.0), "plies": [2, 3]}, 8, seed=1)
    assert len({round(c["t"], 9) for c in cases}) == 8 and all(1.0 <= c["t"] <= 3.0 for c in cases)
    assert {c["plies"] for c in cases} == {2, 3}


def test_a_case_whose_workers_all_die_is_reported_and_tried_again_next_run(tmp_path, monkeypatch):
    import dask
    import distributed  # noqa: F401  (its configuration, allowed-failures among it)

    script = tmp_path / "strip.py"
    script.write_text(MODEL)
    grid = {"length": [12.0, 14.0]}
    monkeypatch.setenv("KILL_ALWAYS", "1")
    with dask.config.set({"distributed.scheduler.allowed-failures": 0}):  # dask gives up after the first death
        # two workers, a case each: on one worker the other case, queued behind the dying one, would die with it
        result = ql.sweep(script, grid, tmp_path, workers=2, plots=False)
    lost = [r for r in result if r["error"]]
    assert len(result) == 2 and len(lost) == 1 and lost[0]["error"]["type"] == "KilledWorker"
    assert lost[0]["parameters"] == {"length": 14.0} and not (tmp_path / "cases" / lost[0]["key"] / "record.json").exists()
    assert "KilledWorker" in (tmp_path / "cases.csv").read_text()
    monkeypatch.delenv("KILL_ALWAYS")
    again = ql.sweep(script, grid, tmp_path, workers=1, plots=False)
    assert again.ran == 1 and again.skipped == 1 and again.failed == 0


def test_progress_is_live_on_a_terminal_and_quiet_elsewhere():
    import io

    from quadlayer_cad.parametric.progress import Progress

    quiet = io.StringIO()
    bar = Progress(4, skipped=2, stream=quiet)
    for failed in (False, True, False, False):
        bar.step(failed)
    bar.close()
    assert quiet.getvalue() == ""  # not a terminal
    assert "4/4 done (2 done before), 1 failed" in bar.line() and "/s" in bar.line()
    live = io.StringIO()
    bar = Progress(2, stream=live, live=True)
    bar.step()
    bar.step(True)
    bar.close()
    assert live.getvalue().count("\r") >= 2 and live.getvalue().rstrip().endswith("0 s left") and "2/2 done, 1 failed" in live.getvalue()
