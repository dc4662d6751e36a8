"""Two checkouts of quadlayer_cad side by side on the models: is a change faster?

    git worktree add /tmp/before HEAD~3
    python benchmarks/ab.py /tmp/before . [--models hat hem] [--rounds 200]

Both checkouts' packages are copied (as ``ql_before`` and ``ql_after``) and imported into one
process, and the meshes alternate: before, after, after, before, ... ``--rounds`` times on each
model. The table shows each one's best time, their ratio, and the median ratio of neighbouring
pairs. This machine's speed drifts by ±30 % over tens of seconds; alternating mesh by mesh, the
drift hits both alike. Two identical checkouts measure within 1 % (2026-12-13: 0.993 and 0.999);
separate processes, alternated run by run, drifted apart by up to 8 %.
"""

from __future__ import annotations

import argparse
import importlib
import runpy
import shutil
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
LABELS = ("before", "after")


def _import_copies(checkouts: dict[str, Path], into: Path) -> dict:
    """Each checkout's package imported under its own name ql_<label> (the package imports
    itself only relatively, so a copy under another name is the same code)."""
    for label, checkout in checkouts.items():
        for name in [n for n in sys.modules if n == f"ql_{label}" or n.startswith(f"ql_{label}.")]:
            del sys.modules[name]  # an earlier copy under this name
        shutil.copytree(checkout / "quadlayer_cad", into / f"ql_{label}", ignore=shutil.ignore_patterns("__pycache__"))
    sys.path.insert(0, str(into))
    try:
        return {label: importlib.import_module(f"ql_{label}") for label in checkouts}
    finally:
        sys.path.remove(str(into))


def _alternated(libraries: dict, face, size: float, rounds: int) -> dict[str, np.ndarray]:
    """Single-layer mesh times (rounds,) in seconds of each library, alternating which goes first."""
    for library in libraries.values():
        library.mesh_face(face, size=size)  # warm up
    times = {label: np.empty(rounds) for label in libraries}
    for r in range(rounds):
        for label in (LABELS if r % 2 == 0 else LABELS[::-1]):
            started = time.perf_counter()
            libraries[label].mesh_face(face, size=size)
            times[label][r] = time.perf_counter() - started
    return times


def main(argv=None) -> dict[str, tuple[float, float, float]]:
    """{model: (best before s, best after s, median after/before of neighbouring pairs)}."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("before", type=Path)
    parser.add_argument("after", type=Path)
    parser.add_argument("--models", nargs="*", default=["tire", "hat", "wavy", "hem", "letter_m", "widening"])
    parser.add_argument("--rounds", type=int, default=200)
    args = parser.parse_args(argv)
    rows = {}
    with tempfile.TemporaryDirectory() as copies:
        libraries = _import_copies({"before": args.before.resolve(), "after": args.after.resolve()}, Path(copies))
        for name in args.models:
            model = runpy.run_path(str(ROOT / "models" / f"{name}.py"), run_name="benchmark")
            times = _alternated(libraries, model["face"], float(model["MIN_WIDTH"]), args.rounds)
            before, after = times["before"], times["after"]
            rows[name] = (float(before.min()), float(after.min()), float(np.median(after / before)))
    print(f"{'model':10s} {'before ms':>10s} {'after ms':>10s} {'after/before':>13s} {'median pair':>12s}")
    for name, (before, after, paired) in rows.items():
        print(f"{name:10s} {before * 1e3:10.2f} {after * 1e3:10.2f} {after / before:13.3f} {paired:12.3f}")
    return rows


if __name__ == "__main__":
    main()
