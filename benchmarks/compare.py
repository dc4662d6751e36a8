"""quadlayer_cad against gmsh and the conventional method, on every model, in one run.

    python benchmarks/compare.py [--repeat 3] [--markdown FILE]

For each model at element length = its minimum width: Quad-Layer with 1 and 4
layers; gmsh transfinite + recombine with 1 and 4 across (both long sides
divided into the same number of elements by length); gmsh unstructured quads
(Mesh.Algorithm 8, blossom recombination, and the full-quad variant); gmsh's
quasi-structured quads (Mesh.Algorithm 11); and the
uniform-node mesh of paper Fig. 2. gmsh gets each face the way users give it
one: export_brep, then occ.importShapes (inside the timing). Every mesh is
rated by the same function (quadlayer_cad.core.quality). Time: best of
``--repeat`` rounds in this process, each round running every mesher once in
turn (so that the machine's drift slows them alike); "vs gmsh" divides by gmsh transfinite with the
same number of elements across. A face that branches (a T, a Y) has no two long sides for transfinite or
the uniform-node mesh: there "vs gmsh" divides by gmsh's quasi-structured quads, and the 4-layer row
is at a quarter of the element length (4 layers of square elements).
"""

from __future__ import annotations

import argparse
import runpy
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(Path(__file__).resolve().parent))
from gmsh_meshes import gmsh_face_quasi_structured, gmsh_face_transfinite, gmsh_face_unstructured, gmsh_ring_transfinite  # noqa: E402
from strips import best_times  # noqa: E402

import quadlayer_cad as ql  # noqa: E402
from quadlayer_cad.cad.face import face_sides  # noqa: E402
from quadlayer_cad.core.quality import quality_summary  # noqa: E402

MODELS = ("tire", "hat", "wavy", "hem", "letter_m", "widening", "bracket", "bracket:z_face", "bracket:drawn_face", "purlin", "tube",
          "tube:eccentric", "seal_bulb", "t_joint", "t_joint:welded_face", "stiffened_panel", "y_seal", "hook",
          "weatherstrip", "spiral_wheel", "taper", "sector")
"""Models by file name in models/; "file:variable" takes another face the file makes (its ``face`` by default)."""


def load_face(name: str):
    """The face a model name stands for (see :data:`MODELS`) and its element length (the model's MIN_WIDTH)."""
    file, _, variable = name.partition(":")
    model = runpy.run_path(str(ROOT / "models" / f"{file}.py"), run_name="benchmark")
    return model[variable or "face"], float(model["MIN_WIDTH"])
COLUMNS = ("model", "method", "quads", "tris", "min SJ", "mean SJ", "<0.5", "max AR", "max skew", "time ms", "vs gmsh")


def ring_cuts(mesh: ql.QuadMesh) -> np.ndarray:
    """Four cuts (4, 2, 2) across a ring, from its outer wire to its inner one: our single-layer mesh's
    columns a quarter of the way round apart (where a gmsh user would split it into four patches)."""
    columns = int(mesh.node_column.max()) + 1
    outer = np.zeros(len(mesh.nodes), bool)
    outer[mesh.node_sets["OUTER"]] = True
    cuts = []
    for j in (np.arange(4) * columns) // 4:
        ids = np.flatnonzero(mesh.node_column == j)
        cuts.append([mesh.nodes[ids[outer[ids]][0]], mesh.nodes[ids[~outer[ids]][0]]])
    return np.array(cuts)


def is_ring(mesh: ql.QuadMesh) -> bool:
    """Whether the mesh is of a ring (no ends: a strip's mesh has its PI1 and PI2; both have OUTER, INNER)."""
    return "OUTER" in mesh.node_sets and "PI1" not in mesh.node_sets


def is_branching(mesh: ql.QuadMesh) -> bool:
    """Whether the mesh is of a face that branches (it has junction or patch pieces)."""
    return any("_JUNCTION_" in set_name or "_PATCH_" in set_name for set_name in mesh.element_sets)


def rows_for(name: str, repeat: int) -> list[dict]:
    face, d = load_face(name)
    single = ql.mesh_face(face, size=d)
    n = len(single.quads)
    ring = is_ring(single)
    branching = is_branching(single)
    if branching:  # no two long sides: gmsh's transfinite would need the face cut by hand into patches
        transfinite = {across: (None, across) for across in (1, 4)}
    elif ring:
        cuts = ring_cuts(single)
        transfinite = {across: (lambda a=across: gmsh_ring_transfinite(face, cuts, n, a), across) for across in (1, 4)}
    else:
        sides = face_sides(face)
        transfinite = {across: (lambda a=across: gmsh_face_transfinite(face, sides, n, a), across) for across in (1, 4)}
    methods = {  # label: (mesher, elements across, or None when not applicable)
        "quad-layer, 1 layer": (lambda: ql.mesh_face(face, size=d), 1),
        "quad-layer, 4 layers": (lambda: ql.mesh_face(face, size=d, layers=4), 4),
        f"gmsh transfinite{' (4 patches)' if ring else ''}, 1 across": transfinite[1],
        f"gmsh transfinite{' (4 patches)' if ring else ''}, 4 across": transfinite[4],
    } if not branching else {
        "quad-layer, 1 layer": (lambda: ql.mesh_face(face, size=d), 1),
        "quad-layer, 4 layers": (lambda: ql.mesh_face(face, size=d / 4, layers=4), 4),
    }
    methods |= {
        "gmsh quads (blossom)": (lambda: gmsh_face_unstructured(face, d, False), None),
        "gmsh quads (full-quad)": (lambda: gmsh_face_unstructured(face, d, True), None),
        "gmsh quasi-structured (alg 11)": (lambda: gmsh_face_quasi_structured(face, d), None),
    }
    if not ring and not branching:  # the uniform-node mesh of paper Fig. 2 needs two long sides
        methods["uniform nodes (Fig. 2)"] = (lambda: ql.uniform_node_mesh(sides.gamma1, sides.gamma2, n), None)
    timed = best_times({label: mesher for label, (mesher, _) in methods.items()}, repeat)
    runs = []
    for label, (_, across) in methods.items():
        seconds, result = timed[label]
        if isinstance(result, ql.QuadMesh):
            nodes, quads, tris = result.nodes, result.quads, 0
        elif len(result) == 3:  # gmsh: nodes, quads, triangles left over
            nodes, quads, tris = result
        else:  # the uniform-node mesh
            (nodes, quads), tris = result, 0
        runs.append((label, nodes, quads, tris, seconds, across))
    reference = {r[5]: r[4] for r in runs if r[0].startswith("gmsh transfinite")}
    if branching:  # against gmsh's quasi-structured quads, the one gmsh mesher that aims at structure there
        reference = {across: next(r[4] for r in runs if r[0].startswith("gmsh quasi")) for across in (1, 4)}
    rows = []
    for method, nodes, quads, tris, seconds, across in runs:
        q = quality_summary(nodes, quads)
        ratio = seconds / reference[across] if method.startswith("quad-layer") else None
        rows.append({"model": name, "method": method, "quads": q["elements"], "tris": tris,
                     "min SJ": q["min_scaled_jacobian"], "mean SJ": q["mean_scaled_jacobian"], "<0.5": q["below_0.5"],
                     "max AR": q["max_aspect_ratio"], "max skew": q["max_skew"], "time ms": 1000 * seconds, "vs gmsh": ratio})
    return rows


def _cell(value) -> str:
    if value is None:
        return ""
    if isinstance(value, float):
        return f"{value:.3f}" if abs(value) < 100 else f"{value:.0f}"
    return str(value)


def table(rows: list[dict], markdown: bool = False) -> str:
    cells = [[_cell(r[c]) for c in COLUMNS] for r in rows]
    if markdown:
        lines = ["| " + " | ".join(COLUMNS) + " |", "|" + "---|" * len(COLUMNS)]
        return "\n".join(lines + ["| " + " | ".join(row) + " |" for row in cells])
    widths = [max(len(c), *(len(row[i]) for row in cells)) for i, c in enumerate(COLUMNS)]
    fmt = "  ".join(f"{{:<{w}}}" if i < 2 else f"{{:>{w}}}" for i, w in enumerate(widths))
    return "\n".join([fmt.format(*COLUMNS)] + [fmt.format(*row) for row in cells])


def main(argv=None) -> list[dict]:
    parser = argparse.ArgumentParser(description="quadlayer_cad against gmsh and the conventional method")
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--models", nargs="*", default=list(MODELS))
    parser.add_argument("--markdown", help="also write the table as Markdown to this file")
    args = parser.parse_args(argv)
    rows = []
    for name in args.models:
        rows += rows_for(name, args.repeat)
        print(table([r for r in rows if r["model"] == name]), "\n", flush=True)
    if args.markdown:
        Path(args.markdown).write_text(table(rows, markdown=True) + "\n")
    return rows


if __name__ == "__main__":
    main()
