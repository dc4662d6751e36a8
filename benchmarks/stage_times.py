"""Where quadlayer_cad's time goes on each model: wall time per pipeline stage, best of N runs.

    python benchmarks/stage_times.py [--repeat 15] [--models hat hem]

The stages are the library's public ones, called here in the order ``mesh_face`` calls them
(``quadlayer_cad.core.strip`` lists it); the run's mesh is checked to be ``mesh_face``'s, to the
bit, so this table cannot drift from what the library does. Stage 1 is also timed in its parts
(the self-intersection check, the local widths, the bubbles on the sides, the triangulation).
"""

from __future__ import annotations

import argparse
import runpy
import time
from pathlib import Path

import numpy as np

import quadlayer_cad as ql
from quadlayer_cad.cad.face import face_sides
from quadlayer_cad.core.axis_graph import check_not_branching
from quadlayer_cad.core.bubbles import pack_bubbles
from quadlayer_cad.core.cdt import triangulate_strip
from quadlayer_cad.core.chordal import axis_of, check_simple, triangulate_boundary
from quadlayer_cad.core.closed_form import closed_form_columns
from quadlayer_cad.core.guard import check_mesh
from quadlayer_cad.core.options import MeshOptions
from quadlayer_cad.core.sides import check_ends, check_no_kinks
from quadlayer_cad.core.sizing import Uniform, as_size_field
from quadlayer_cad.core.strip import axis_stations, layered_mesh, layers_per_column, single_layer
from quadlayer_cad.core.width import local_widths

ROOT = Path(__file__).resolve().parents[1]
MODELS = ("tire", "hat", "wavy", "hem", "letter_m", "widening", "purlin", "taper", "sector")
"""The models meshed in one piece (those with sharp bends are meshed piece by piece, not by these stages); the taper's
and the sector's columns are in closed form (four straight edges, an annular sector), with no stage 1 or axis."""
COLUMNS = (
    "CAD face -> sides", "boundary check", "local width", "stage-1 bubbles", "triangulation", "stage 1 (all)",
    "branch + kink checks", "chordal axis", "axis sizing + bubbles", "columns + smoothing", "closed-form columns",
    "layers + tie-back", "face boundary", "guard", "total",
)


def _stage_1_parts(sides, options: MeshOptions, times: dict) -> None:
    """Stage 1's parts, each timed on its own (what triangulate_boundary does, in turn)."""
    g1, g2 = sides.gamma1, sides.gamma2
    started = time.perf_counter()
    check_simple(g1, g2)
    times["boundary check"] = time.perf_counter() - started
    started = time.perf_counter()
    widths = local_widths(g1, g2)
    times["local width"] = time.perf_counter() - started
    started = time.perf_counter()
    packings = [pack_bubbles(c, lambda s, g=g, w=w: options.fraction * np.interp(s, g, w), options.settings, periodic=False)
                for c, (g, w) in zip((g1, g2), widths)]
    times["stage-1 bubbles"] = time.perf_counter() - started
    started = time.perf_counter()
    triangulate_strip(packings[0].points, packings[1].points)
    times["triangulation"] = time.perf_counter() - started


def staged_mesh(face, size, options: MeshOptions = MeshOptions()) -> tuple[ql.QuadMesh, dict]:
    """The mesh of ``face`` made stage by stage, and {stage: seconds} (stage 1's parts apart)."""
    times: dict = {}
    clock = time.perf_counter()

    def lap(name: str) -> None:
        nonlocal clock
        now = time.perf_counter()
        times[name] = times.get(name, 0.0) + now - clock
        clock = now

    sides = face_sides(face)
    lap("CAD face -> sides")
    check_ends(sides)
    boundary = sides.boundary()
    lap("face boundary")
    field = as_size_field(size)
    closed = closed_form_columns(sides, field.length, options.columns) if isinstance(field, Uniform) else None
    lap("closed-form columns")
    if closed is not None:  # (as mesh_sides: four straight edges or an annular sector, no axis)
        check_simple(sides.gamma1, sides.gamma2)
        lap("boundary check")
        single, chordal, points = closed
        mesh = layered_mesh(sides, single, layers_per_column(single, options), chordal, points, options, smooth=False)
        lap("layers + tie-back")
        check_mesh(mesh.nodes, mesh.quads, mesh.node_edge, mesh.node_parameter, boundary, mesh.edge_names)
        lap("guard")
        times["total"] = sum(times.values())
        return mesh, times
    triangulation = triangulate_boundary(sides.gamma1, sides.gamma2, options.fraction, options.settings)
    lap("stage 1 (all)")
    check_not_branching(triangulation.vertices, triangulation.triangles)
    check_no_kinks(sides, boundary)
    lap("branch + kink checks")
    chordal = axis_of(triangulation)
    lap("chordal axis")
    stations = axis_stations(sides, chordal, field, options)
    lap("axis sizing + bubbles")
    single = single_layer(sides, chordal, stations.s, options.smooth)
    lap("columns + smoothing")
    mesh = layered_mesh(sides, single, layers_per_column(single, options), chordal, stations.points, options)
    lap("layers + tie-back")
    check_mesh(mesh.nodes, mesh.quads, mesh.node_edge, mesh.node_parameter, boundary, mesh.edge_names)
    lap("guard")
    times["total"] = sum(times.values())
    _stage_1_parts(sides, options, times)
    return mesh, times


def stage_times(name: str, repeat: int) -> dict:
    """{stage: seconds} of the fastest of ``repeat`` single-layer meshes of models/<name>.py, and "total"."""
    model = runpy.run_path(str(ROOT / "models" / f"{name}.py"), run_name="benchmark")
    face, d = model["face"], float(model["MIN_WIDTH"])
    mesh, _ = staged_mesh(face, d)  # warm up, and the same mesh as the library's
    reference = ql.mesh_face(face, size=d)
    if not (np.array_equal(mesh.nodes, reference.nodes) and np.array_equal(mesh.quads, reference.quads)):
        raise RuntimeError(f"the stages no longer make mesh_face's mesh of {name}: update stage_times.py")
    best = None
    for _ in range(repeat):
        _, times = staged_mesh(face, d)
        if best is None or times["total"] < best["total"]:
            best = times
    return best


def table(rows: dict[str, dict]) -> str:
    """A Markdown table: a row per model, a column per stage, milliseconds."""
    lines = ["| model | " + " | ".join(COLUMNS) + " |", "|---|" + "---|" * len(COLUMNS)]
    for name, times in rows.items():
        lines.append(f"| {name} | " + " | ".join(f"{times.get(c, 0.0) * 1e3:.2f}" for c in COLUMNS) + " |")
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
