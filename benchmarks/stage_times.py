"""Where quadlayer_cad's time goes on each model: wall time per pipeline stage, best of N runs.

    python benchmarks/stage_times.py [--repeat 15] [--models hat hem]

The stages are the functions ``mesh_face`` calls in turn; each is timed by
wrapping it for the duration of the measurement (nothing in the library changes).
"""

from __future__ import annotations

import argparse
import runpy
import time
from contextlib import contextmanager
from pathlib import Path

import quadlayer_cad as ql
import quadlayer_cad.cad.face as face_module
import quadlayer_cad.core.chordal as chordal_module
import quadlayer_cad.core.strip as strip_module

ROOT = Path(__file__).resolve().parents[1]
MODELS = ("tire", "hat", "wavy", "hem", "letter_m", "widening")
STAGES = (
    ("CAD face -> sides", face_module, "face_sides"),
    ("boundary check", chordal_module, "_check_simple"),
    ("local width", chordal_module, "local_widths"),
    ("stage-1 bubbles", chordal_module, "pack_bubbles"),
    ("triangulation", chordal_module, "triangulate_strip"),
    ("stage 1 (all)", strip_module, "triangulate_boundary"),
    ("branch + kink checks", strip_module, "check_not_branching"),
    ("branch + kink checks", strip_module, "check_no_kinks"),
    ("chordal axis", strip_module, "axis_of"),
    ("axis sizing + bubbles", strip_module, "_axis_stations"),
    ("columns + smoothing", strip_module, "_single_layer"),
    ("layers + tie-back", strip_module, "_layered_mesh"),
    ("face boundary", strip_module, "StripSides.boundary"),
    ("guard", strip_module, "check_mesh"),
)


@contextmanager
def _timed(totals: dict):
    """Wrap every stage function so that its wall time adds up in ``totals``."""
    originals = []
    for label, module, name in STAGES:
        owner, _, attribute = name.rpartition(".")
        holder = getattr(module, owner) if owner else module
        function = getattr(holder, attribute)
        originals.append((holder, attribute, function))

        def timed(*args, _function=function, _label=label, **kwargs):
            started = time.perf_counter()
            try:
                return _function(*args, **kwargs)
            finally:
                totals[_label] = totals.get(_label, 0.0) + time.perf_counter() - started

        setattr(holder, attribute, timed)
    try:
        yield
    finally:
        for holder, attribute, function in reversed(originals):
            setattr(holder, attribute, function)


def stage_times(name: str, repeat: int) -> dict:
    """{stage: seconds} of the fastest of ``repeat`` single-layer meshes of models/<name>.py, and "total"."""
    model = runpy.run_path(str(ROOT / "models" / f"{name}.py"), run_name="benchmark")
    face, d = model["face"], float(model["MIN_WIDTH"])
    ql.mesh_face(face, size=d)  # warm up
    best = None
    for _ in range(repeat):
        totals: dict = {}
        with _timed(totals):
            started = time.perf_counter()
            ql.mesh_face(face, size=d)
            totals["total"] = time.perf_counter() - started
        if best is None or totals["total"] < best["total"]:
            best = totals
    return best


def table(rows: dict[str, dict]) -> str:
    """A Markdown table: a row per model, a column per stage, milliseconds."""
    columns = list(dict.fromkeys(label for label, _, _ in STAGES)) + ["total"]
    lines = ["| model | " + " | ".join(columns) + " |", "|---|" + "---|" * len(columns)]
    for name, times in rows.items():
        lines.append(f"| {name} | " + " | ".join(f"{times.get(c, 0.0) * 1e3:.1f}" for c in columns) + " |")
    return "\n".join(lines)


def main(argv=None) -> dict[str, dict]:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=15)
    parser.add_argument("--models", nargs="*", default=list(MODELS))
    args = parser.parse_args(argv)
    rows = {name: stage_times(name, args.repeat) for name in args.models}
    print(table(rows))
    return rows


if __name__ == "__main__":
    main()
