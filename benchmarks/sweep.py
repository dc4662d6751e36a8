"""A parametric study on dask: 200 tire variants on 1 worker against 2, in one run.

    python benchmarks/sweep.py [--cases 200] [--markdown FILE]

The tire model (models/tire.py) over crown x bead thickness, meshed at its SIZE and written as .inp
into a fresh result store each time. For each worker count: the start of the LocalCluster and the
workers' first import of the CAD kernel (startup), then the sweep itself on the warm cluster, and
end to end. The engine's overhead per case is the workers' busy time not spent in the cases'
own work (building the face, meshing, writing: the records' timings; the meshing alone in its own column), per case:
    overhead = (sweep wall time x workers - sum of the cases' times) / cases.
"""

from __future__ import annotations

import argparse
import json
import logging
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

import quadlayer_cad as ql  # noqa: E402

COLUMNS = ("workers", "cases", "startup s", "sweep s", "end to end s", "case work ms", "of it meshing ms", "overhead ms/case", "speed-up (sweep)",
           "speed-up (end to end)")


def _warm() -> None:  # a worker's first case pays for importing the CAD kernel: pay it before the clock starts
    import build123d  # noqa: F401

    import quadlayer_cad.cad.face  # noqa: F401


def run(workers: int, cases: list[dict], out: Path) -> dict:
    from distributed import Client, LocalCluster

    started = time.perf_counter()
    with LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=None, silence_logs=logging.ERROR) as cluster, \
            Client(cluster) as client:
        client.run(_warm)
        ready = time.perf_counter()
        result = ql.sweep(ROOT / "models" / "tire.py", cases, out, client=client, plots=False, progress=False)
        finished = time.perf_counter()
    assert result.failed == 0 and result.ran == len(cases), (result.failed, result.ran)
    work = sum(r["timings"]["total_s"] for r in result)
    meshing = sum(r["timings"]["mesh_s"] for r in result)
    wall = finished - ready
    return {"workers": workers, "cases": len(cases), "startup s": ready - started, "sweep s": wall, "end to end s": finished - started,
            "case work ms": 1000 * work / len(cases), "of it meshing ms": 1000 * meshing / len(cases),
            "overhead ms/case": 1000 * (wall * workers - work) / len(cases)}


def table(rows: list[dict], markdown: bool = False) -> str:
    def cell(value) -> str:
        return f"{value:.2f}" if isinstance(value, float) else str(value)

    lines = [[cell(r.get(c, "")) for c in COLUMNS] for r in rows]
    if markdown:
        return "\n".join(["| " + " | ".join(COLUMNS) + " |", "|" + "---|" * len(COLUMNS)] + ["| " + " | ".join(line) + " |" for line in lines])
    widths = [max(len(c), *(len(line[k]) for line in lines)) for k, c in enumerate(COLUMNS)]
    return "\n".join("  ".join(v.rjust(w) for v, w in zip(line, widths)) for line in [list(COLUMNS)] + lines)


def main(argv=None) -> list[dict]:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--cases", type=int, default=200)
    parser.add_argument("--markdown", help="also write the table as Markdown to this file")
    parser.add_argument("--json", help="also write the rows as JSON to this file")
    args = parser.parse_args(argv)
    crowns = max(args.cases // 10, 1)
    cases = ql.full_grid({"crown": [6.0 + 4.0 * k / max(crowns - 1, 1) for k in range(crowns)],
                          "bead": [10.0 + 4.0 * k / 9 for k in range(10)]})[: args.cases]
    rows = []
    for workers in (1, 2):
        out = Path(tempfile.mkdtemp(prefix=f"sweep_{workers}_"))
        try:
            rows.append(run(workers, cases, out))
        finally:
            shutil.rmtree(out, ignore_errors=True)
    for row in rows:
        row["speed-up (sweep)"] = rows[0]["sweep s"] / row["sweep s"]
        row["speed-up (end to end)"] = rows[0]["end to end s"] / row["end to end s"]
    print(table(rows))
    if args.markdown:
        Path(args.markdown).write_text(table(rows, markdown=True) + "\n")
    if args.json:
        Path(args.json).write_text(json.dumps(rows))
    return rows


def in_fresh_process(cases: int) -> list[dict]:
    """:func:`main` run in a process of its own (as ``make bench`` does: nothing an earlier benchmark left behind in
    this one, a kernel's threads or its memory, shares the two cores with the workers)."""
    with tempfile.TemporaryDirectory() as folder:
        out = Path(folder) / "rows.json"
        subprocess.run([sys.executable, __file__, "--cases", str(cases), "--json", str(out)], check=True, stdout=subprocess.DEVNULL)
        return json.loads(out.read_text())


if __name__ == "__main__":
    main()
