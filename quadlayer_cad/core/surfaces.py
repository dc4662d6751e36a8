"""Element-based surfaces: the sides of boundary elements that lie on a CAD edge or a strip side.

Side i of a quad joins its corners i and i + 1 (see :mod:`quadlayer_cad.core.mesh`): Abaqus calls it
S(i + 1). A quad's corners run counter-clockwise, so its side i points outward along (e_y, -e_x) of the
edge e = P(i+1) - P(i). A surface of a node set is every side on the mesh's boundary (used by one element)
whose two nodes are both in the set: a CAD edge's nodes give that edge's sides, corners included. Where the
mesh has no node at a smooth vertex (a fillet running on tangent into a line), one side spans it: it
belongs to the CAD edge its first node lies on (counter-clockwise), so that the CAD edges' surfaces share
the boundary out, each side to one edge. In a stack of plies, an edge between two plies is each ply's own:
its surface is that ply's element sides along it (FACE_0_EDGE_2 on ply 0, FACE_1_EDGE_0 on ply 1), the two
surfaces a tie or a contact pairs.
"""

from __future__ import annotations

import numpy as np

__all__ = ["boundary_sides", "interface_sides", "set_sides", "mesh_surfaces", "outward_normals"]

_NEXT = np.array([1, 2, 3, 0])


def _side_keys(quads: np.ndarray) -> np.ndarray:
    """A key (4 M,) per element side (element * 4 + side order), the same for the two elements sharing a side."""
    n = int(quads.max()) + 1 if len(quads) else 0
    a, b = quads.ravel(), quads[:, _NEXT].ravel()
    return np.minimum(a, b) * n + np.maximum(a, b)


def boundary_sides(quads: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The element sides (element (b,), side 0..3 (b,)) that no other element shares: the mesh's boundary."""
    _, inverse, counts = np.unique(_side_keys(quads), return_inverse=True, return_counts=True)
    once = np.flatnonzero(counts[inverse] == 1)
    return once // 4, once % 4


def set_sides(quads: np.ndarray, node_ids: np.ndarray, boundary: tuple[np.ndarray, np.ndarray] | None = None
              ) -> tuple[np.ndarray, np.ndarray]:
    """The boundary sides (element (k,), side (k,)) whose two nodes are both in ``node_ids`` (a node set), in
    element order. ``boundary``: :func:`boundary_sides` of ``quads``, if already found."""
    elements, sides = boundary_sides(quads) if boundary is None else boundary
    member = np.zeros(int(quads.max()) + 1 if len(quads) else 0, bool)
    member[np.asarray(node_ids, dtype=np.int64)] = True
    on = member[quads[elements, sides]] & member[quads[elements, _NEXT[sides]]]
    return elements[on], sides[on]


def interface_sides(quads: np.ndarray, element_face: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The element sides (element (k,), side (k,)) between elements of two different faces (each from both sides)."""
    key = _side_keys(quads)
    order = np.argsort(key, kind="stable")
    twice = np.flatnonzero(key[order][1:] == key[order][:-1])
    first, second = order[twice], order[twice + 1]
    differ = element_face[first // 4] != element_face[second // 4]
    both = np.concatenate([first[differ], second[differ]])
    return both // 4, both % 4


def mesh_surfaces(quads: np.ndarray, node_sets: dict, edge_names: tuple[str, ...], node_edge: np.ndarray,
                  element_face: np.ndarray | None = None, edge_face: np.ndarray | None = None) -> dict:
    """Each node set's surface, name -> (elements (k,), sides (k,)), sets with no side left out: the boundary's sides
    in it, and for an edge between two faces of the mesh (``edge_face[k]`` >= 0: the face edge k bounds, a ply of a
    stack) the sides of that face's elements along it. The sides across a smooth vertex (no edge set holds both
    their nodes) go to the CAD edge ``node_edge`` gives their first node (``edge_names[node_edge[i]]``)."""
    boundary = boundary_sides(quads)
    found = {name: set_sides(quads, ids, boundary) for name, ids in node_sets.items()}
    if element_face is not None and edge_face is not None and (edge_face >= 0).any():
        between = interface_sides(quads, element_face)
        for k in np.flatnonzero(edge_face >= 0):
            name = edge_names[k]
            if name in node_sets:
                mine = element_face[between[0]] == edge_face[k]
                e, s = set_sides(quads, node_sets[name], (between[0][mine], between[1][mine]))
                e, s = np.concatenate([found[name][0], e]), np.concatenate([found[name][1], s])
                order = np.argsort(e * 4 + s)
                found[name] = (e[order], s[order])
    edges = [name for name in edge_names if name in found]
    if edges:
        covered = np.zeros(len(boundary[0]), bool)
        key = boundary[0] * 4 + boundary[1]
        for name in edges:
            covered |= np.isin(key, found[name][0] * 4 + found[name][1])
        elements, sides = boundary[0][~covered], boundary[1][~covered]
        owner = node_edge[quads[elements, sides]]
        for k in np.unique(owner[owner >= 0]):
            name = edge_names[k]
            if name in node_sets:
                mine = owner == k
                e, s = np.concatenate([found[name][0], elements[mine]]), np.concatenate([found[name][1], sides[mine]])
                order = np.argsort(e * 4 + s)
                found[name] = (e[order], s[order])
    return {name: pair for name, pair in found.items() if len(pair[0])}


def outward_normals(nodes: np.ndarray, quads: np.ndarray, elements: np.ndarray, sides: np.ndarray) -> np.ndarray:
    """Unit outward normals (k, 2) of element sides (elements (k,), sides (k,)) of counter-clockwise quads."""
    e = nodes[quads[elements, _NEXT[sides]]] - nodes[quads[elements, sides]]
    normal = np.column_stack([e[:, 1], -e[:, 0]])
    return normal / np.maximum(np.linalg.norm(normal, axis=1), 1e-300)[:, None]
