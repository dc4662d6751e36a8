"""An all-quad mesh of a piece that is not narrow (a hub, a blob), inside boundary nodes given.

Triangle pairing (paper: Itoh et al.) matches the triangles of a triangulation two by two, and the
parity of the boundary decides whether one is left over; it then needs a repair. Splitting every
triangle into three quads (centroid to side midpoints) never leaves one: a triangulation whose
sides on the boundary are every *second* pair of the given nodes gives a quad mesh whose boundary
nodes are exactly the given ones, for any even number of them. So: the given loop of nodes
(2m, counter-clockwise) is halved into m corners and m side midpoints; the polygon of the corners is
triangulated with quality (triangle ``pq30Y``: angles of 30° or more, no point added on the
boundary) at sides about twice the element length (``_AREA``); each triangle becomes three quads. A good
triangle gives good quads (an equilateral one three kites of min scaled Jacobian 0.866); the mesh
is smoothed afterwards with the rest.
"""

from __future__ import annotations

import numpy as np

from .assembly import Assembly
from .planar import cross

__all__ = ["quad_patch"]

_AREA = 2.2
"""Triangles up to this many times the area of an equilateral one of side twice the element length: refinement
to 30° makes most of them smaller, and this gives about one quad per element length squared."""


def quad_patch(assembly: Assembly, loop: np.ndarray, length: float) -> np.ndarray:
    """Quads (q, 4), counter-clockwise, of the region inside the closed loop of node indices ``loop`` (2m,) of the
    assembly (counter-clockwise, first node not repeated), its inner nodes added: elements about ``length`` long."""
    import triangle

    if len(loop) % 2 or len(loop) < 4:
        raise ValueError(f"a quad patch needs an even number of boundary nodes, at least 4; got {len(loop)}")
    corners, middles = loop[0::2], loop[1::2]
    m = len(corners)
    polygon = assembly.nodes[corners]
    segments = np.column_stack([np.arange(m), np.roll(np.arange(m), -1)])
    area = _AREA * np.sqrt(3.0) / 4.0 * (2.0 * length) ** 2
    result = triangle.triangulate({"vertices": polygon, "segments": segments}, f"pq30Ya{area:.12g}Q")
    vertices, triangles = np.asarray(result["vertices"]), np.asarray(result["triangles"], dtype=np.int64)
    ids = np.concatenate([corners, assembly.add_nodes(vertices[m:])]) if len(vertices) > m else corners.copy()
    clockwise = cross(vertices[triangles[:, 1]] - vertices[triangles[:, 0]], vertices[triangles[:, 2]] - vertices[triangles[:, 0]]) < 0
    triangles[clockwise] = triangles[clockwise][:, ::-1]
    sides = np.sort(np.concatenate([triangles[:, [0, 1]], triangles[:, [1, 2]], triangles[:, [2, 0]]]), axis=1)
    unique, where = np.unique(sides, axis=0, return_inverse=True)
    ring = np.sort(np.column_stack([np.arange(m), np.roll(np.arange(m), -1)]), axis=1)  # boundary side k: corners k, k + 1
    code, ring_code = unique[:, 0] * len(vertices) + unique[:, 1], ring[:, 0] * len(vertices) + ring[:, 1]
    on_boundary = np.isin(code, ring_code)
    middle = np.empty(len(unique), np.int64)
    order = np.argsort(ring_code)
    middle[on_boundary] = middles[order[np.searchsorted(ring_code[order], code[on_boundary])]]
    inner = np.flatnonzero(~on_boundary)
    if len(inner):
        middle[inner] = assembly.add_nodes(0.5 * (assembly.nodes[ids[unique[inner, 0]]] + assembly.nodes[ids[unique[inner, 1]]]))
    t = len(triangles)
    mid = middle[where.reshape(3, t).T]  # (t, 3): the middles of sides 01, 12, 20
    centre = assembly.add_nodes(assembly.nodes[ids[triangles]].mean(axis=1))
    a, b, c = (ids[triangles[:, k]] for k in range(3))
    return np.concatenate([
        np.column_stack([a, mid[:, 0], centre, mid[:, 2]]),
        np.column_stack([b, mid[:, 1], centre, mid[:, 0]]),
        np.column_stack([c, mid[:, 2], centre, mid[:, 1]]),
    ])
