"""Where the time goes on a face that branches: the inclusive wall time of each stage of ``mesh_face``, best of N runs.

    python benchmarks/branching_stages.py [--repeat 10] [--models y_seal t_joint] [--layers 4]

A branching face is meshed by many small calls (the strip attempt that finds it branches, the decomposition, each
arm's strip pipeline, the junction plans and templates, the node search), so its stages are not called here one by one
as benchmarks/stage_times.py does for a strip: each stage's function is wrapped with a timer while ``mesh_face`` runs
as it is. A stage's time includes the stages it calls (the arms' pipelines include their chordal axes), so the rows
do not add up; *total* is ``mesh_face`` itself. The mesh is checked to be the unwrapped ``mesh_face``'s, to the bit.
"""

from __future__ import annotations

import argparse
import functools
import importlib
import runpy
import time
from contextlib import contextmanager
from pathlib import Path

import numpy as np

import quadlayer_cad as ql

ROOT = Path(__file__).resolve().parents[1]
MODELS = ("y_seal", "t_joint", "stiffened_panel", "hook", "weatherstrip")
"""(The node search runs round the junctions and round each layer transition, the arms' steps to the layers a junction
needs among them: *node search (all)* is both.)"""
STAGES = {
    "strip attempt": ("core.strip", "mesh_sides"),
    "decomposition": ("core.branching", "face_decomposition"),
    "arms' strip pipelines": ("core.pieces", "mesh_pieces"),
    "of them: chordal axes": ("core.chordal", "arm_axis"),
    "of them: columns": ("core.strip", "single_layer"),
    "of them: layers": ("core.strip", "layered_mesh"),
    "arm sides": ("core.branching", "_narrow_arm"),
    "junction plans": ("core.junction_mesh", "junction_plan"),
    "junction templates": ("core.junction_mesh", "mesh_junction"),
    "smoothing + junction search": ("core.branching", "_smoothed"),
    "transition search": ("core.transitions", "raised_transitions"),
    "node search (all)": ("core.node_search", "raise_worst"),
    "guard": ("core.branching", "check_mesh"),
}
"""Stage name: (module under quadlayer_cad, function), the function wrapped where the modules that call it look it up."""


@contextmanager
def timed_stages(spent: dict):
    """Every function of :data:`STAGES` wrapped, in its module and in every quadlayer_cad module that imported it, to add
    its wall time to ``spent[stage]``; unwrapped again on leaving."""
    import sys

    patched = []
    for stage, (module_name, name) in STAGES.items():
        module = importlib.import_module(f"quadlayer_cad.{module_name}")
        original = getattr(module, name)

        def timed(*args, _original=original, _stage=stage, **kwargs):
            started = time.perf_counter()
            try:
                return _original(*args, **kwargs)
            finally:
                spent[_stage] = spent.get(_stage, 0.0) + time.perf_counter() - started

        functools.update_wrapper(timed, original)
        for loaded in [m for n, m in list(sys.modules.items()) if n.startswith("quadlayer_cad") and m is not None]:
            if getattr(loaded, name, None) is original:
                setattr(loaded, name, timed)
                patched.append((loaded, name, original))
    try:
        yield spent
    finally:
        for loaded, name, original in patched:
            setattr(loaded, name, original)


def stage_times(name: str, repeat: int, layers: int = 1) -> dict:
    """The best time in ms (over ``repeat`` runs) of each stage on model ``name`` (as benchmarks/compare.py names them) at ``layers`` layers and element length
    its MIN_WIDTH / ``layers`` (square elements, as benchmarks/compare.py meshes a branching face)."""
    file, _, variable = name.partition(":")  # "file:variable": another face the model file makes
    model = runpy.run_path(str(ROOT / "models" / f"{file}.py"), run_name="benchmark")
    face, size = model[variable or "face"], float(model["MIN_WIDTH"]) / layers
    plain = ql.mesh_face(face, size, layers=layers)
    best: dict[str, float] = {}
    for _ in range(repeat):
        spent: dict[str, float] = {}
        with timed_stages(spent):
            started = time.perf_counter()
            mesh = ql.mesh_face(face, size, layers=layers)
            spent["total"] = time.perf_counter() - started
        if not (np.array_equal(mesh.nodes, plain.nodes) and np.array_equal(mesh.quads, plain.quads)):
            raise AssertionError(f"{name}: the timed run's mesh is not mesh_face's")
        for stage, seconds in spent.items():
            best[stage] = min(best.get(stage, np.inf), seconds)
    return {"model": name, **{stage: 1e3 * best.get(stage, 0.0) for stage in (*STAGES, "total")}}


def table(rows: list[dict]) -> str:
    columns = ("model", *STAGES, "total")
    cells = [[r["model"], *(f"{r[c]:.1f}" for c in columns[1:])] for r in rows]
    return "\n".join(["| " + " | ".join(columns) + " |", "|" + "---|" * len(columns)] + ["| " + " | ".join(c) + " |" for c in cells])


def main(argv=None) -> list[dict]:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=10)
    parser.add_argument("--models", nargs="*", default=list(MODELS))
    parser.add_argument("--layers", type=int, default=1)
    args = parser.parse_args(argv)
    rows = [stage_times(name, args.repeat, args.layers) for name in args.models]
    print(table(rows))
    return rows


if __name__ == "__main__":
    main()
