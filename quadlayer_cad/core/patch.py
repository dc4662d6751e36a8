"""An all-quad mesh of a piece that is not narrow (a hub, a blob), inside boundary nodes given.

Triangle pairing (paper: Itoh et al.) matches the triangles of a triangulation two by two, and the
parity of the boundary decides whether one is left over; it then needs a repair. Splitting every
triangle into three quads (centroid to side midpoints) never leaves one: a triangulation whose
sides on the boundary are every *second* pair of the given nodes gives a quad mesh whose boundary
nodes are exactly the given ones, for any even number of them. So: the given loop of nodes
(2m, counter-clockwise) is halved into m corners and m side midpoints; the polygon of the corners is
triangulated with quality (triangle ``pq30Y``: angles of 30° or more, no point added on the
boundary) at sides about twice the element length (``_AREAS``); each triangle becomes three quads. A good
triangle gives good quads (an equilateral one three kites of min scaled Jacobian 0.866); the mesh
is smoothed afterwards with the rest.

A triangle vertex inside with k triangles round it becomes a node of k quads, which the smoothing can
bring no better than sin(360°/k): the coarsest triangulation of a disc hub a few arm widths across is
one point inside joined to every corner (k = 10: 0.588). So the triangulation is made at up to four
densities, coarsest first. The coarsest is kept where its inner vertices' valences let their quads reach
_ENOUGH, 0.6 (:func:`valence_bound`), or what the loop's own sharpest corner lets its quads reach where that is
less (:func:`corner_bound`: an arm leaving a hub at 40° bounds it at sin 40°, and more triangles would only
add elements). Otherwise each is rated by its quads' worst scaled Jacobian once smoothed, a finer one taken
only where that is clearly better (_BETTER), and the first so taken whose valences fit ends the tries: more
triangles are not always better (a hub of eight corners split round four points inside smooths to 0.51,
round one to 0.62).
"""

from __future__ import annotations

import numpy as np

from .assembly import Assembly
from .junction_corners import vertex_angles
from .planar import cross
from .quality import scaled_jacobian
from .smoothing import smooth_interior

__all__ = ["quad_patch", "split_in_three", "valence_bound", "corner_bound", "interior_angles"]

_AREAS = (2.2, 1.5, 1.0, 0.7)
"""Triangles up to these many times the area of an equilateral one of side twice the element length, tried in turn:
refinement to 30° makes most of them smaller, and the first gives about one quad per element length squared."""
_ENOUGH = 0.6
"""The valence bound the coarsest triangulation is kept at (a triangle vertex of nine quads, 0.643, is; of ten, 0.588, is not).
(At 0.75 more hubs meshed at one layer rise, 0.68-0.71 to 0.78, but finer ones fell, 0.675 to 0.644: the smoothed rating
does not foresee the search.)"""
_BETTER = 0.02
"""Where it is not, a finer one is taken only if its quads, smoothed, are this much better than the coarser ones'."""


def valence_bound(triangles: np.ndarray, boundary: int) -> float:
    """The best min scaled Jacobian the quads round the inner vertices of ``triangles`` (t, 3) split in three can be
    given (the first ``boundary`` vertices are on the loop): sin(360° / k) at a vertex with k triangles round it, at
    most sin 120° (a triangle's centre, three quads). (A boundary vertex's quads share its interior angle, which no
    density changes much.)"""
    around = np.bincount(triangles.ravel())[boundary:]
    return float(np.sin(np.radians(360.0 / np.maximum(around, 3))).min(initial=np.sin(np.radians(120.0))))


def corner_bound(angles: np.ndarray) -> float:
    """The best min scaled Jacobian the loop's own interior angles (n,) in degrees let the quads at its nodes have,
    each node taking as many quads as suits it best (one, two or three)."""
    shares = np.minimum(angles[:, None] / np.arange(1, 4)[None], 90.0)
    return float(np.sin(np.radians(shares)).max(axis=1).min())


def interior_angles(points: np.ndarray) -> np.ndarray:
    """The interior angles (n,) in degrees of the counter-clockwise polygon ``points`` (n, 2)."""
    return vertex_angles(points - np.roll(points, 1, axis=0), np.roll(points, -1, axis=0) - points)


def split_in_three(points: np.ndarray, vertices: np.ndarray, triangles: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Each triangle (t, 3) into three quads (centre to side middles), numbered locally: the loop's 2m nodes
    ``points`` (2m, 2) first (triangle vertex k < m is loop node 2k, the middle of loop side k loop node 2k + 1),
    then the new nodes. Returns the new nodes' points (k, 2) (the triangulation's inner vertices, the middles of its
    inner sides, the triangles' centres) and the quads (3t, 4), counter-clockwise."""
    m = len(points) // 2
    triangles = triangles.copy()
    clockwise = cross(vertices[triangles[:, 1]] - vertices[triangles[:, 0]], vertices[triangles[:, 2]] - vertices[triangles[:, 0]]) < 0
    triangles[clockwise] = triangles[clockwise][:, ::-1]
    local = np.concatenate([2 * np.arange(m), 2 * m + np.arange(len(vertices) - m)])  # triangle vertex -> local node
    sides = np.sort(np.concatenate([triangles[:, [0, 1]], triangles[:, [1, 2]], triangles[:, [2, 0]]]), axis=1)
    unique, where = np.unique(sides, axis=0, return_inverse=True)
    ring = np.sort(np.column_stack([np.arange(m), np.roll(np.arange(m), -1)]), axis=1)  # boundary side k: corners k, k + 1
    code, ring_code = unique[:, 0] * len(vertices) + unique[:, 1], ring[:, 0] * len(vertices) + ring[:, 1]
    on_boundary = np.isin(code, ring_code)
    middle = np.empty(len(unique), np.int64)
    order = np.argsort(ring_code)
    middle[on_boundary] = 2 * order[np.searchsorted(ring_code[order], code[on_boundary])] + 1
    inner = np.flatnonzero(~on_boundary)
    first = 2 * m + len(vertices) - m
    middle[inner] = first + np.arange(len(inner))
    t = len(triangles)
    centre = first + len(inner) + np.arange(t)
    mid = middle[where.reshape(3, t).T]  # (t, 3): the middles of sides 01, 12, 20
    new = np.concatenate([vertices[m:], 0.5 * (vertices[unique[inner, 0]] + vertices[unique[inner, 1]]), vertices[triangles].mean(axis=1)])
    a, b, c = (local[triangles[:, k]] for k in range(3))
    quads = np.concatenate([
        np.column_stack([a, mid[:, 0], centre, mid[:, 2]]),
        np.column_stack([b, mid[:, 1], centre, mid[:, 0]]),
        np.column_stack([c, mid[:, 2], centre, mid[:, 1]]),
    ])
    return new, quads


def quad_patch(assembly: Assembly, loop: np.ndarray, length: float) -> np.ndarray:
    """Quads (q, 4), counter-clockwise, of the region inside the closed loop of node indices ``loop`` (2m,) of the
    assembly (counter-clockwise, first node not repeated), its inner nodes added: elements about ``length`` long."""
    import triangle

    if len(loop) % 2 or len(loop) < 6:
        raise ValueError(f"a quad patch needs an even number of boundary nodes, at least 6; got {len(loop)}")
    points = assembly.nodes[loop]
    m = len(loop) // 2
    segments = np.column_stack([np.arange(m), np.roll(np.arange(m), -1)])
    target = min(_ENOUGH, corner_bound(interior_angles(points)))
    best, best_quality = None, -np.inf
    for factor in _AREAS:
        area = factor * np.sqrt(3.0) / 4.0 * (2.0 * length) ** 2
        result = triangle.triangulate({"vertices": points[0::2], "segments": segments}, f"pq30Ya{area:.12g}Q")
        vertices, triangles = np.asarray(result["vertices"]), np.asarray(result["triangles"], dtype=np.int64)
        made = split_in_three(points, vertices, triangles)
        fits = valence_bound(triangles, m) >= target - 1e-9
        if fits and best is None:  # the coarsest: its valences let its quads be as good as wanted
            best = made
            break
        quality = _smoothed_quality(points, *made)
        if quality > best_quality + _BETTER:
            best, best_quality = made, quality
            if fits:
                break
    new, quads = best
    ids = np.concatenate([loop, assembly.add_nodes(new)])
    return ids[quads]


def _smoothed_quality(points: np.ndarray, new: np.ndarray, quads: np.ndarray) -> float:
    """The worst scaled Jacobian of a patch's quads (local numbering, :func:`split_in_three`) once their inner nodes
    are smoothed."""
    nodes = np.concatenate([points, new])
    movable = np.arange(len(nodes)) >= len(points)
    return float(scaled_jacobian(smooth_interior(nodes, quads, movable), quads).min())
