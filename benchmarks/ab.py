"""Two checkouts of quadlayer_cad side by side on the models: is a change faster?

    git worktree add /tmp/before HEAD~3
    python benchmarks/ab.py /tmp/before . [--models hat hem t_joint:welded_face] [--rounds 200] [--layers 4]

Both checkouts' packages are copied (as ``ql_before`` and ``ql_after``) and imported into one
process, and the meshes alternate: before, after, after, before, ... ``--rounds`` times on each
model. The table shows each one's best time, their ratio, the median ratio of neighbouring
pairs, and whether the two give the same meshes to the bit (1 and several layers, a width
threshold, a bias). This machine's speed drifts by ±30 % over tens of seconds; alternating mesh by mesh, the
drift hits both alike. ``--layers K`` times K layers at a K-th of the element length (square elements, the way
benchmarks/compare.py meshes a face that branches). Two identical checkouts measure within 1 % (2026-12-13: 0.993 and 0.999);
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


def _alternated(libraries: dict, face, size: float, rounds: int, layers: int = 1) -> dict[str, np.ndarray]:
    """Mesh times (rounds,) in seconds of each library at ``layers`` layers, alternating which goes first."""
    for library in libraries.values():
        library.mesh_face(face, size=size, layers=layers)  # warm up
    times = {label: np.empty(rounds) for label in libraries}
    for r in range(rounds):
        for label in (LABELS if r % 2 == 0 else LABELS[::-1]):
            started = time.perf_counter()
            libraries[label].mesh_face(face, size=size, layers=layers)
            times[label][r] = time.perf_counter() - started
    return times


_SAME_OPTIONS = ({}, {"layers": 3}, {"width_threshold": 0.7, "max_layers": 3}, {"layers": 4, "bias": 1.3})
"""The meshes compared bit for bit (width_threshold as a multiple of the model's MIN_WIDTH)."""


def identical_meshes(libraries: dict, face, size: float) -> bool:
    """Whether both libraries give the same meshes of ``face``, to the bit: nodes, quads and tie-back,
    with one layer, several, a width threshold and a bias."""
    for options in _SAME_OPTIONS:
        options = {k: v * size if k == "width_threshold" else v for k, v in options.items()}
        before, after = (lib.mesh_face(face, size=size, **options) for lib in libraries.values())
        arrays = ("nodes", "quads", "node_edge", "node_parameter")
        if not all(np.array_equal(getattr(before, a), getattr(after, a), equal_nan=a == "node_parameter") for a in arrays):
            return False
    return True


def main(argv=None) -> dict[str, tuple[float, float, float, bool]]:
    """{model: (best before s, best after s, median after/before of neighbouring pairs, meshes identical)}."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("before", type=Path)
    parser.add_argument("after", type=Path)
    parser.add_argument("--models", nargs="*", default=["tire", "hat", "wavy", "hem", "letter_m", "widening"])
    parser.add_argument("--rounds", type=int, default=200)
    parser.add_argument("--layers", type=int, default=1, help="time K layers at element length MIN_WIDTH / K")
    args = parser.parse_args(argv)
    rows = {}
    with tempfile.TemporaryDirectory() as copies:
        libraries = _import_copies({"before": args.before.resolve(), "after": args.after.resolve()}, Path(copies))
        for name in args.models:
            file, _, variable = name.partition(":")  # "file:variable": another face the model file makes
            model = runpy.run_path(str(ROOT / "models" / f"{file}.py"), run_name="benchmark")
            size, face = float(model["MIN_WIDTH"]), model[variable or "face"]
            times = _alternated(libraries, face, size / args.layers, args.rounds, args.layers)
            before, after = times["before"], times["after"]
            same = identical_meshes(libraries, face, size)
            rows[name] = (float(before.min()), float(after.min()), float(np.median(after / before)), same)
    print(f"{'model':10s} {'before ms':>10s} {'after ms':>10s} {'after/before':>13s} {'median pair':>12s} {'same meshes':>12s}")
    for name, (before, after, paired, same) in rows.items():
        print(f"{name:10s} {before * 1e3:10.2f} {after * 1e3:10.2f} {after / before:13.3f} {paired:12.3f} {'yes' if same else 'NO':>12s}")
    return rows


if __name__ == "__main__":
    main()
