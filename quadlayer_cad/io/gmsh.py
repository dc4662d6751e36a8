"""The Gmsh mesh file (.msh 4.1, ASCII), written by us: named physical groups for the CAD edges and the faces.

Entities: a curve per CAD edge, holding its boundary sides as line elements (type 1; the sides of
:attr:`~quadlayer_cad.core.mesh.QuadMesh.surfaces`), and a surface per face, or per piece of a face that
branches (each arm, junction, patch), holding its quads (type 3). Physical groups, each named: every CAD edge
(dim 1), every strip side or ring wall (GAMMA1, PI1, OUTER, ...) as the edges it is made of, every face
and piece (dim 2). Quad k of the mesh is element k + 1 (as in the .inp); the line elements follow. All
nodes are written in one block (on the first surface entity).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..core.mesh import QuadMesh
from ..core.solid_mesh import SolidMesh

__all__ = ["write_gmsh41", "write_gmsh41_solid"]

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


@dataclass
class _Entity:
    """A gmsh entity (a curve, surface or volume) and its elements: blocks of (gmsh type, tags (k,), nodes (k, n)), 0-based."""

    dim: int
    blocks: list


def _write_msh(path: Path, points: np.ndarray, entities: list[_Entity], groups: list[tuple[int, str, list[int]]]) -> None:
    """Gmsh 4.1 ASCII: ``points`` (N, 3) in one node block, ``entities``, named physical ``groups`` (dim, name, entity
    numbers from 1 within that dim)."""
    group_tag = {(dim, name): k + 1 for k, (dim, name, _) in enumerate(groups)}
    entity_groups = {}
    for dim, name, tags in groups:
        for tag in tags:
            entity_groups.setdefault((dim, tag), []).append(group_tag[(dim, name)])
    lines = ["$MeshFormat", "4.1 0 8", "$EndMeshFormat", "$PhysicalNames", str(len(groups))]
    lines += [f'{dim} {group_tag[(dim, name)]} "{name}"' for dim, name, _ in groups]
    counts = [sum(e.dim == d for e in entities) for d in range(4)]
    lines += ["$EndPhysicalNames", "$Entities", " ".join(map(str, counts))]
    number = {}  # each entity's tag within its dim
    for d in range(1, 4):
        for entity in (e for e in entities if e.dim == d):
            number[id(entity)] = tag = sum(1 for e in entities if e.dim == d and id(e) in number) + 1
            used = np.unique(np.concatenate([nodes.ravel() for _, _, nodes in entity.blocks])) if entity.blocks else np.zeros(1, int)
            physical = entity_groups.get((d, tag), [])
            lines.append(" ".join(map(str, [tag, _bounds(points[used]), len(physical), *physical, 0])))
    n = len(points)
    surface = next(e for e in entities if e.dim == max(e.dim for e in entities))
    lines += ["$EndEntities", "$Nodes", f"1 {n} 1 {n}", f"{surface.dim} {number[id(surface)]} 0 {n}"]
    lines += [str(i + 1) for i in range(n)]
    lines += [" ".join(repr(float(v)) for v in p) for p in points]
    blocks = [(entity, block) for entity in entities for block in entity.blocks]
    total = sum(len(tags) for _, (_, tags, _) in blocks)
    highest = max((int(tags.max()) for _, (_, tags, _) in blocks if len(tags)), default=0)
    lines += ["$EndNodes", "$Elements", f"{len(blocks)} {total} 1 {highest}"]
    for entity, (kind, tags, nodes) in blocks:
        lines.append(f"{entity.dim} {number[id(entity)]} {kind} {len(tags)}")
        lines += [" ".join(map(str, row)) for row in np.column_stack([tags, nodes + 1]).tolist()]
    lines.append("$EndElements")
    path.write_text("\n".join(lines) + "\n")


def write_gmsh41(mesh: QuadMesh, path: Path, points: np.ndarray, nine: bool = False) -> None:
    """Write ``mesh`` with nodes ``points`` (N, 3; a second-order mesh's midside nodes after them, ``nine``: and centre
    nodes, for 9-node quads) to ``path`` as Gmsh 4.1 ASCII with named physical groups."""
    surfaces = mesh.surfaces
    _, elements, _ = mesh.element_nodes(nine)
    middle = None if mesh.midside is None else len(mesh.nodes) + mesh.midside.of_element
    curves = [(name, surfaces[name]) for name in mesh.edge_names if name in surfaces]  # curve entity k + 1
    pieces = _pieces(mesh)  # surface entity k + 1
    groups = [(1, name, [k + 1]) for k, (name, _) in enumerate(curves)]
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
    entities, tag = [], len(mesh.quads)  # quad k is element k + 1; the line elements follow
    for _, (e, s) in curves:
        ends = [mesh.quads[e, s], mesh.quads[e, (s + 1) % 4]] + ([] if middle is None else [middle[e, s]])
        entities.append(_Entity(1, [(_LINE[mesh.order], tag + 1 + np.arange(len(e)), np.column_stack(ends))]))
        tag += len(e)
    kind = 10 if nine else _QUAD[mesh.order]  # 10: gmsh's 9-node quad
    entities += [_Entity(2, [(kind, ids + 1, elements[ids])]) for _, ids in pieces]
    _write_msh(path, points, entities, groups)


_GMSH_HEX_EDGES = [(0, 1), (0, 3), (0, 4), (1, 2), (1, 5), (2, 3), (2, 6), (3, 7), (4, 5), (4, 7), (5, 6), (6, 7)]
_GMSH_PRISM_EDGES = [(0, 1), (0, 2), (0, 3), (1, 2), (1, 4), (2, 5), (3, 4), (3, 5), (4, 5)]


def _gmsh_order(ours: np.ndarray, theirs: list[tuple[int, int]], corners: int) -> np.ndarray:
    """The column order that puts our second-order element's nodes (corners, then edges as ``ours``) in gmsh's."""
    position = {tuple(sorted(map(int, edge))): corners + k for k, edge in enumerate(ours)}
    return np.array(list(range(corners)) + [position[tuple(sorted(edge))] for edge in theirs])


def _face_columns(face: tuple, table: np.ndarray, corners: int, second: bool) -> list[int]:
    """The element's node columns of one face: its corners and, second order, the midside nodes of its edges in turn
    (gmsh's order for a face: corners, then edge by edge)."""
    picked = list(face)
    if second:
        where = {tuple(sorted(map(int, e))): corners + k for k, e in enumerate(table)}
        picked += [where[tuple(sorted((face[i], face[(i + 1) % len(face)])))] for i in range(len(face))]
    return picked


def write_gmsh41_solid(mesh: SolidMesh, path: Path) -> None:
    """Write a 3D ``mesh`` to ``path`` as Gmsh 4.1 ASCII: a volume per element set (hexahedra and prisms), a surface per
    surface (its faces as quads and triangles), each a named physical group."""
    from ..core.quadratic_solid import HEX_EDGES, WEDGE_EDGES
    from ..core.solid_mesh import HEX_FACES, WEDGE_FACES

    second = mesh.order == 2
    hexes, wedges = mesh.hexes, mesh.wedges
    if second:
        hexes = hexes[:, _gmsh_order(HEX_EDGES, _GMSH_HEX_EDGES, 8)]
        wedges = wedges[:, _gmsh_order(WEDGE_EDGES, _GMSH_PRISM_EDGES, 6)] if len(wedges) else wedges
    hex_type, prism_type = (17, 18) if second else (5, 6)
    H = len(mesh.hexes)
    total = mesh.element_count
    owner = np.full(total, -1)  # each element's volume entity: its first element set
    volumes = []
    for name, ids in mesh.element_sets.items():
        mine = ids[owner[ids] < 0]
        owner[mine] = len(volumes)
        volumes.append(mine)
    if (owner < 0).any():
        volumes.append(np.flatnonzero(owner < 0))
    entities, groups = [], []
    for v, ids in enumerate(volumes):
        ids = np.sort(ids)
        h, w = ids[ids < H], ids[ids >= H] - H
        blocks = ([(hex_type, h + 1, hexes[h])] if len(h) else []) + ([(prism_type, H + w + 1, wedges[w])] if len(w) else [])
        entities.append(_Entity(3, blocks))
    for name, ids in mesh.element_sets.items():
        groups.append((3, name, sorted({int(owner[i]) + 1 for i in ids})))
    tag = total
    columns = {(solid, f): _face_columns(face, table, corners, second)  # each face's columns of its element's nodes
               for solid, faces, table, corners in ((0, HEX_FACES, HEX_EDGES, 8), (1, WEDGE_FACES, WEDGE_EDGES, 6))
               for f, face in enumerate(faces)}
    for name, (elements, faces) in mesh.surfaces.items():
        quads, triangles = [], []
        for (solid, f), picked in columns.items():
            mine = (elements >= H) == bool(solid)
            mine &= faces == f
            if mine.any():
                rows = (mesh.hexes[elements[mine]] if not solid else mesh.wedges[elements[mine] - H])[:, picked]
                (quads if len(picked) in (4, 8) else triangles).append(rows)
        blocks = []
        for kind, rows in (((16 if second else 3), quads), ((9 if second else 2), triangles)):
            if rows:
                rows = np.concatenate(rows)
                blocks.append((kind, tag + 1 + np.arange(len(rows)), rows))
                tag += len(rows)
        entities.append(_Entity(2, blocks))
        groups.append((2, name, [sum(e.dim == 2 for e in entities)]))
    _write_msh(path, mesh.nodes, entities, groups)
