"""The Gmsh mesh file (.msh 4.1, ASCII), written by us: named physical groups for the CAD edges and the faces.

Entities: a curve per CAD edge, holding its boundary sides as line elements (type 1; the sides of
:attr:`~quadlayer_cad.core.mesh.QuadMesh.surfaces`), and a surface per face, or per piece of a face that
branches (each arm, junction, patch), holding its quads (type 3). Physical groups, each named: every CAD edge
(dim 1), every strip side or ring wall (GAMMA1, PI1, OUTER, ...) as the edges it is made of, every face
and piece (dim 2). Quad k of the mesh is element k + 1 (as in the .inp); the line elements follow. All
nodes are written in one block (on the first surface entity).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ..core.mesh import QuadMesh

__all__ = ["write_gmsh41"]

_LINE, _QUAD = {1: 1, 2: 8}, {1: 3, 2: 16}  #: gmsh's element types by order: 2- and 3-node lines, 4- and 8-node quads


def _pieces(mesh: QuadMesh) -> list[tuple[str, np.ndarray]]:
    """The surface entities: each piece of a face that branches, else each face (name, element ids)."""
    faces = [(name, np.flatnonzero(mesh.element_face == f)) for f, name in enumerate(mesh.face_names)]
    if not mesh.piece_sets:
        return faces
    pieces = list(mesh.piece_sets.items())
    covered = np.zeros(len(mesh.quads), bool)
    for _, ids in pieces:
        covered[ids] = True
    return pieces + [(name, ids[~covered[ids]]) for name, ids in faces if (~covered[ids]).any()]


def _bounds(points: np.ndarray) -> str:
    low, high = points.min(axis=0), points.max(axis=0)
    return " ".join(repr(float(v)) for v in (*low, *high))


def write_gmsh41(mesh: QuadMesh, path: Path, points: np.ndarray) -> None:
    """Write ``mesh`` with nodes ``points`` (N, 3; a second-order mesh's midside nodes after them) to ``path`` as Gmsh
    4.1 ASCII with named physical groups."""
    surfaces = mesh.surfaces
    _, elements, _ = mesh.element_nodes()
    middle = None if mesh.midside is None else len(mesh.nodes) + mesh.midside.of_element
    curves = [(name, surfaces[name]) for name in mesh.edge_names if name in surfaces]  # curve entity k + 1
    pieces = _pieces(mesh)  # surface entity k + 1
    groups = []  # (dim, name, entity tags)
    groups += [(1, name, [k + 1]) for k, (name, _) in enumerate(curves)]
    edge_keys = [set((e * 4 + s).tolist()) for _, (e, s) in curves]
    for name, (e, s) in surfaces.items():  # a side or wall: the CAD edges it is made of, if it is a union of them
        if name in mesh.edge_names:
            continue
        keys = set((e * 4 + s).tolist())
        inside = [k + 1 for k, edge in enumerate(edge_keys) if edge and edge <= keys]
        if inside and set().union(*(edge_keys[k - 1] for k in inside)) == keys:
            groups.append((1, name, inside))
    for f, name in enumerate(mesh.face_names):  # a face: the entities of its elements (itself, or its pieces)
        groups.append((2, name, [k + 1 for k, (_, ids) in enumerate(pieces) if len(ids) and (mesh.element_face[ids] == f).all()]))
    groups += [(2, name, [k + 1]) for k, (name, _) in enumerate(pieces) if name in mesh.piece_sets]
    group_tag = {(dim, name): k + 1 for k, (dim, name, _) in enumerate(groups)}
    entity_groups = {}
    for dim, name, tags in groups:
        for tag in tags:
            entity_groups.setdefault((dim, tag), []).append(group_tag[(dim, name)])

    lines = ["$MeshFormat", "4.1 0 8", "$EndMeshFormat", "$PhysicalNames", str(len(groups))]
    lines += [f'{dim} {group_tag[(dim, name)]} "{name}"' for dim, name, _ in groups]
    lines += ["$EndPhysicalNames", "$Entities", f"0 {len(curves)} {len(pieces)} 0"]
    for k, (_, (e, s)) in enumerate(curves):
        ends = mesh.quads[e, s], mesh.quads[e, (s + 1) % 4]
        tags = entity_groups.get((1, k + 1), [])
        lines.append(f"{k + 1} {_bounds(points[np.concatenate(ends)])} {len(tags)} {' '.join(map(str, tags))} 0".replace("  ", " "))
    for k, (_, ids) in enumerate(pieces):
        tags = entity_groups.get((2, k + 1), [])
        corner = points[np.unique(mesh.quads[ids])] if len(ids) else points[:1]
        lines.append(f"{k + 1} {_bounds(corner)} {len(tags)} {' '.join(map(str, tags))} 0".replace("  ", " "))
    n = len(points)
    lines += ["$EndEntities", "$Nodes", f"1 {n} 1 {n}", f"2 1 0 {n}"]
    lines += [str(i + 1) for i in range(n)]
    lines += [" ".join(repr(float(v)) for v in p) for p in points]
    line_count = sum(len(e) for _, (e, _) in curves)
    total = len(mesh.quads) + line_count
    lines += ["$EndNodes", "$Elements", f"{len(curves) + len(pieces)} {total} 1 {total}"]
    tag = len(mesh.quads)
    for k, (_, (e, s)) in enumerate(curves):
        lines.append(f"1 {k + 1} {_LINE[mesh.order]} {len(e)}")
        ends = [mesh.quads[e, s], mesh.quads[e, (s + 1) % 4]] + ([] if middle is None else [middle[e, s]])
        for row in (np.column_stack(ends) + 1).tolist():
            tag += 1
            lines.append(" ".join(map(str, [tag, *row])))
    for k, (_, ids) in enumerate(pieces):
        lines.append(f"2 {k + 1} {_QUAD[mesh.order]} {len(ids)}")
        lines += [" ".join(map(str, [m + 1, *row])) for m, row in zip(ids.tolist(), (elements[ids] + 1).tolist())]
    lines.append("$EndElements")
    path.write_text("\n".join(lines) + "\n")
