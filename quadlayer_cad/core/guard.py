"""The guard: every mesh is checked against its face before the library returns or writes it.

:func:`check_mesh` raises unless all of these hold, in this order (the message
names the first place where one fails):

1. The mesh is conforming: every edge of an element is used by one element (a
   free edge) or by two, once each way round; every node belongs to an element.
2. Every free edge has both ends tied back to the face's boundary: no hole in the
   mesh, no hanging node (a hanging node leaves a free edge inside the face).
3. Every boundary node lies on the edge it is tagged with, at its tagged parameter
   (the tie-back read backwards, to :data:`ON_EDGE` of the model size), inside that
   edge's parameter range.
4. Read through the tie-back as intervals of loop coordinates (see
   :mod:`quadlayer_cad.core.boundary`), the free edges cover the boundary exactly
   once, end to end: each one runs from a boundary node to the next one along the loop.
5. Every corner of the boundary is a node.
6. The mesh's area plus the areas between each free edge and its curve is the
   face's exact area, to :data:`AREA_TOLERANCE`. Given 1–4, the free edges tile the
   loop, so the curve areas add up to what the curves enclose and the chords to the
   mesh's own outline: this compares the curves the mesh was made on with the face's
   area as ``boundary.area`` gives it. For a CAD face that is the area its exact edge
   curves enclose (they agree with OCC's BRepGProp to 1e-14 on the models; BRepGProp
   itself takes 0.4 to 6 ms a face, as long as a whole mesh, so it is a test, not a
   step of every mesh).
7. No element is inverted, and none is nearly degenerate (scaled Jacobian below
   :data:`DEGENERATE`) unless its worst corner sits on a corner of the face that sharp;
   none has tapered into a triangle (an edge under :data:`TAPERED` of the edge opposite).
8. No free edge cuts across a piece of the boundary that stands off it by more than
   :data:`BULGE` of its length and is larger than :data:`LEFT_OUT` of its element's area
   (a round cap left to one chord: the chord correction of 6 would let it through).

Every step is a few vectorised passes over the elements and the boundary nodes.
"""

from __future__ import annotations

from typing import Sequence

import numpy as np

from ..errors import InvertedElementError, MeshCheckError
from .boundary import FaceBoundary
from .planar import cross, norms
from .quality import corner_jacobians_and_areas, opposite_edge_ratio
from .tolerance import MODEL_TOLERANCE

__all__ = ["check_mesh", "free_edges", "ON_EDGE", "AREA_TOLERANCE", "DEGENERATE", "TAPERED", "LEFT_OUT", "BULGE"]

ON_EDGE = MODEL_TOLERANCE
"""A boundary node lies on its edge: within this fraction of the model size of its tagged point."""
AREA_TOLERANCE = 1e-6
"""Relative difference allowed between the chord-corrected mesh area and the face's area."""
DEGENERATE = 0.05
"""An element whose scaled Jacobian is below this is refused like an inverted one (unless the face
itself has a corner that sharp there)."""
TAPERED = 1e-3
"""An element with an edge shorter than this many times the edge opposite is a triangle in effect, refused (its corner
Jacobians may all look fine: they measure angles, not lengths)."""
LEFT_OUT = 0.25
"""A boundary element edge is a chord of its piece of the boundary; where the piece between them is larger than this
part of the element's own area, and stands off the chord by more than BULGE chord lengths, the element leaves out part of
the face (a round cap beyond one chord), refused, whatever the area with the chord correction says. (The piece's area is
taken as 2/3 chord x its standing-off at its middle: exact on a parabola, 0.85 of a half circle's.) A coarse element of
a thin bent strip leaves out as much of its own small area, on a shallow arc; the tight inner turn of a strip bent
round nearly its own thickness stands off a short chord as far, in a sliver of the element: neither is refused."""
BULGE = 0.3
"""(A half circle stands off its chord by 0.5 chord lengths at its middle; a circle's arc of 90°, 0.21; of 120°, 0.29.)"""
CRACK_DEGREES = 10.0
"""A re-entrant corner whose sides meet at less than this (the boundary turning back by more than 180° less this) is a
crack's tip: a nearly degenerate element within CRACK_REACH of its own size from it is told of the crack (shapes drawn
edge to edge at a slant leave one: a Y of rectangles each starting at one point)."""
CRACK_REACH = 3.0
_ON_VERTEX = 1e-9  #: loop-coordinate distance within which a node is at a corner
_NEXT = np.array([1, 2, 3, 0])


def _xy(p: np.ndarray) -> str:
    return f"({p[0]:.6g}, {p[1]:.6g})"


def check_mesh(
    nodes: np.ndarray,
    quads: np.ndarray,
    node_edge: np.ndarray,
    node_parameter: np.ndarray,
    boundary: FaceBoundary,
    edge_names: tuple[str, ...] = (),
    holes: Sequence[FaceBoundary] = (),
) -> None:
    """Raise MeshCheckError (or InvertedElementError) unless the mesh covers ``boundary``'s face exactly.

    nodes (N, 2); quads (M, 4) counter-clockwise; node_edge (N,): each node's
    tie-back edge index (-1 inside); node_parameter (N,): its native parameter on
    that edge; edge_names[i] names edge i in messages; ``holes``: the face's inner loops
    (:meth:`FaceBoundary.from_loop` with ``hole=True``), each covered like the outer one.
    See the module docstring.
    """
    nodes, quads = np.asarray(nodes, dtype=float), np.asarray(quads, dtype=np.int64)
    node_edge, node_parameter = np.asarray(node_edge), np.asarray(node_parameter, dtype=float)
    name = (lambda e: edge_names[e] if 0 <= e < len(edge_names) else f"edge {e}")
    start, end, owner = free_edges(nodes, quads)
    tied = (node_edge[start] >= 0) & (node_edge[end] >= 0)
    if not tied.all():
        i = int(np.argmin(tied))
        raise MeshCheckError(
            f"the mesh has a hole or a hanging node near {_xy(0.5 * (nodes[start[i]] + nodes[end[i]]))}: the element "
            f"edge from {_xy(nodes[start[i]])} to {_xy(nodes[end[i]])} borders one element only but does not lie "
            "on the face's boundary"
        )
    corners, areas = corner_jacobians_and_areas(nodes, quads)
    if not holes:
        c = _loop_coordinates(nodes, start, node_edge, node_parameter, boundary, name)
        _check_coverage(nodes, start, end, c, boundary, name)
        _check_area(nodes, areas, start, end, boundary)
        _check_elements(nodes, quads, corners, start, c, boundary)
        _check_chords(nodes, start, end, c, areas[owner], boundary, name)
        return
    loops = [boundary, *holes]
    loop_of = _loop_of_edges(loops, int(node_edge.max()) + 1)[node_edge[start]]
    if (loop_of < 0).any():
        i = int(np.argmax(loop_of < 0))
        raise MeshCheckError(f"the boundary node at {_xy(nodes[start[i]])} is tied to {name(int(node_edge[start[i]]))}, which is not an edge of this face")
    allowed = np.zeros(len(nodes), bool)
    outline = 0.0
    chords = []
    for k, loop in enumerate(loops):
        mine = loop_of == k
        if not mine.any():
            raise MeshCheckError(f"the mesh leaves out the whole of the face's {'outer' if k == 0 else 'inner'} boundary "
                                 f"(near {_xy(loop.point([0.0])[0])})")
        c = _loop_coordinates(nodes, start[mine], node_edge, node_parameter, loop, name)
        _check_coverage(nodes, start[mine], end[mine], c, loop, name)
        chords.append((nodes, start[mine], end[mine], c, areas[owner[mine]], loop, name))
        allowed |= _at_sharp_corners(len(nodes), start[mine], c, loop)
        outline += loop.enclosed_area - 0.5 * float(cross(nodes[start[mine]], nodes[end[mine]]).sum())
    _check_total_area(float(areas.sum()) + outline, sum(loop.area for loop in loops))
    _check_element_quality(nodes, quads, corners, allowed, loops)
    for each in chords:
        _check_chords(*each)


def _loop_of_edges(loops: list[FaceBoundary], size: int) -> np.ndarray:
    """Which of ``loops`` each tie-back edge index (size,) is on, -1 for none."""
    out = np.full(max(size, 1), -1, np.int64)
    for k, loop in enumerate(loops):
        out[loop.edges[loop.edges < size]] = k
    return out


def free_edges(nodes: np.ndarray, quads: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Start and end nodes (b,), (b,) of the element edges used once, as the elements run them
    (counter-clockwise), and the element (b,) each is an edge of. Raises where an edge is used three times or twice the same way round,
    or where a node belongs to no element."""
    n = len(nodes)
    used = np.bincount(quads.ravel(), minlength=n)
    if (used == 0).any():
        i = int(np.argmin(used))
        raise MeshCheckError(f"the node at {_xy(nodes[i])} belongs to no element")
    a, b = quads.ravel(), quads[:, _NEXT].ravel()
    key = np.minimum(a, b) * n + np.maximum(a, b)
    order = key.argsort(kind="stable")
    key = key[order]
    twice = key[1:] == key[:-1]
    if (twice[1:] & twice[:-1]).any():
        i = order[int(np.argmax(twice[1:] & twice[:-1]))]
        raise MeshCheckError(f"the element edge from {_xy(nodes[a[i]])} to {_xy(nodes[b[i]])} is shared by more than two elements")
    first, second = order[:-1][twice], order[1:][twice]
    if (a[first] == a[second]).any():
        i = first[int(np.argmax(a[first] == a[second]))]
        raise MeshCheckError(
            f"two elements overlap along the edge from {_xy(nodes[a[i]])} to {_xy(nodes[b[i]])} (both run it the same way)"
        )
    paired = np.zeros(len(key), bool)
    paired[:-1] |= twice
    paired[1:] |= twice
    free = order[~paired]
    return a[free], b[free], free // 4


def _loop_coordinates(nodes, ids, node_edge, node_parameter, boundary: FaceBoundary, name) -> np.ndarray:
    """Loop coordinates (b,) of the boundary nodes ``ids`` (b,), read off their tie-back; raises where
    a node is tied to an edge not on this face, lies outside its edge's range or off its edge."""
    m = len(boundary.curves)
    edge = node_edge[ids]
    k = boundary.loop_index.take(edge, mode="clip")
    foreign = boundary.edges[k] != edge
    if foreign.any():
        i = int(np.argmax(foreign))
        raise MeshCheckError(f"the boundary node at {_xy(nodes[ids[i]])} is tied to {name(int(edge[i]))}, which is not an edge of this face")
    t = node_parameter[ids]
    t0, t1 = boundary.native[k, 0], boundary.native[k, 1]
    f = (t - t0) / (t1 - t0)
    outside = ~(np.abs(f - 0.5) <= 0.5 + _ON_VERTEX)  # NaN too
    if outside.any():
        i = int(np.argmax(outside))
        raise MeshCheckError(
            f"the boundary node at {_xy(nodes[ids[i]])} has parameter {t[i]:.9g} on {name(int(edge[i]))}, outside "
            f"the edge's range [{min(t0[i], t1[i]):.9g}, {max(t0[i], t1[i]):.9g}]"
        )
    scale = float((nodes.max(axis=0) - nodes.min(axis=0)).max())
    off = norms(boundary.native_points(k, t) - nodes[ids])
    if (off > ON_EDGE * scale).any():
        i = int(np.argmax(off))
        raise MeshCheckError(
            f"the boundary node at {_xy(nodes[ids[i]])} is off its edge: {name(int(edge[i]))} at its tagged "
            f"parameter {t[i]:.9g} is {off[i]:.3g} away (allowed: {ON_EDGE:g} of the model size)"
        )
    return np.mod(k + f.clip(0.0, 1.0), m)


def _loop_distance(a: np.ndarray, b: np.ndarray, m: int) -> np.ndarray:
    """Distance between loop coordinates a and b (broadcast) round a loop of m edges."""
    d = np.abs(a - b) % m
    return np.minimum(d, m - d)


def _check_coverage(nodes, start, end, c, boundary: FaceBoundary, name) -> None:
    """Free edges (start -> end), with loop coordinates c (b,) of their starts, must run from each
    boundary node to the next one along the loop, and every corner must be a node."""
    b = len(start)
    if np.bincount(start).max() > 1:
        i = int(np.argmax(np.bincount(start)))
        raise MeshCheckError(f"the mesh's boundary touches itself at {_xy(nodes[i])}: it is not one simple loop")
    order = c.argsort(kind="stable")
    rank = np.empty(b + 1, np.int64)
    rank[order], rank[b] = np.arange(b), -1  # rank[-1] for an end that starts no free edge
    start_of = np.full(len(nodes), -1, np.int64)
    start_of[start] = np.arange(b)
    wrong = rank[start_of[end]] != (rank[:b] + 1) % b
    if wrong.any():
        i = order[int(np.argmax(wrong[order]))]  # the first, along the loop
        if start_of[end[i]] < 0:
            raise MeshCheckError(f"the mesh's boundary touches itself at {_xy(nodes[end[i]])}: it is not one simple loop")
        j = order[(rank[i] + 1) % b]  # the boundary node that comes next along the loop
        gap = c[i] + np.mod(c[j] - c[i], len(boundary.curves)) / 2
        k = int(np.mod(gap, len(boundary.curves)))
        raise MeshCheckError(
            f"the mesh leaves out part of the face near {_xy(boundary.point([gap])[0])}: no element edge covers "
            f"the boundary ({name(int(boundary.edges[k]))}) from {_xy(nodes[start[i]])} to {_xy(nodes[start[j]])}"
        )
    if len(boundary.corners):
        ordered = c[order]
        m = len(boundary.curves)
        at = ordered.searchsorted(boundary.corners).clip(0, b - 1)
        missing = (_loop_distance(ordered[at], boundary.corners, m) > _ON_VERTEX) & (
            _loop_distance(ordered[at - 1], boundary.corners, m) > _ON_VERTEX
        )
        if missing.any():
            q = int(np.argmax(missing))
            corner = boundary.corners[q]
            k = int(corner) % m
            where = (
                f"where {name(int(boundary.edges[k - 1]))} meets {name(int(boundary.edges[k]))}"
                if corner == int(corner) else f"inside {name(int(boundary.edges[k]))}"
            )
            raise MeshCheckError(
                f"the mesh cuts off the corner of the face at {_xy(boundary.corner_points[q])} ({where}, the boundary "
                f"turns by {abs(boundary.turns[q]):.3g}°): no node sits there"
            )


def _check_chords(nodes, start, end, c, areas, boundary: FaceBoundary, name) -> None:
    """No free edge (start -> end (b,), covering the boundary from loop coordinate c (b,) to the next node's, an edge of
    an element of area ``areas`` (b,)) that leaves out more than LEFT_OUT of that area between it and a piece of the
    boundary standing off it by more than BULGE of its length."""
    m = len(boundary.curves)
    start_of = np.full(len(nodes), -1, np.int64)
    start_of[start] = np.arange(len(start))
    span = np.mod(c[start_of[end]] - c, m)
    on = np.minimum(np.stack([c, np.mod(c + 0.5 * span, m)]).astype(np.int64), m - 1)  # (2, b): the curves of its start and middle
    curved = ~boundary.straight[on].all(axis=0) | (span > 1.0)
    if not curved.any():
        return
    i = np.flatnonzero(curved)
    a, b = nodes[start[i]], nodes[end[i]]
    middle = boundary.point(c[i] + 0.5 * span[i])
    stand = np.abs(cross(b - a, middle - a))  # chord x the height of middle above it
    left_out = 2.0 / 3.0 * stand
    part = np.where(stand > BULGE * ((b - a) ** 2).sum(axis=1), left_out / np.maximum(np.abs(areas[i]), 1e-300), 0.0)
    if part.max() > LEFT_OUT:
        j = int(np.argmax(part))
        k = int(np.mod(c[i[j]], m))
        raise MeshCheckError(
            f"the mesh leaves out part of the face near {_xy(middle[j])}: the element edge from {_xy(a[j])} to {_xy(b[j])} "
            f"cuts across a piece of {name(int(boundary.edges[k]))} about {part[j]:.3g} times the element's own area "
            f"(at most {LEFT_OUT:g} is allowed)"
        )


def _check_area(nodes, areas, start, end, boundary: FaceBoundary) -> None:
    """Mesh area (the sum of the element areas (M,)) + the areas between the free edges and their
    curves = the face's area."""
    outline = 0.5 * float(cross(nodes[start], nodes[end]).sum())
    _check_total_area(float(areas.sum()) + boundary.enclosed_area - outline, boundary.area)


def _check_total_area(total: float, area: float) -> None:
    if abs(total - area) > AREA_TOLERANCE * abs(area):
        raise MeshCheckError(
            f"the mesh's area with the chord areas added is {total:.9g} but the face's is {area:.9g} "
            f"(relative difference {abs(total - area) / abs(area):.3g}, allowed {AREA_TOLERANCE:g}): "
            "the mesh was not made on the face's own edges"
        )


def _at_sharp_corners(n: int, boundary_nodes: np.ndarray, c: np.ndarray, boundary: FaceBoundary) -> np.ndarray:
    """Mask (n,) of the boundary nodes (b,) (at loop coordinates c (b,)) on a corner of the face too sharp for
    an element there to reach DEGENERATE."""
    allowed = np.zeros(n, bool)
    sharp = boundary.corners[np.abs(np.sin(np.radians(boundary.turns))) < DEGENERATE]
    if len(sharp):
        at_sharp = (_loop_distance(c[:, None], sharp[None, :], len(boundary.curves)) <= _ON_VERTEX).any(axis=1)
        allowed[boundary_nodes[at_sharp]] = True
    return allowed


def _check_elements(nodes, quads, corners, boundary_nodes, c, boundary: FaceBoundary) -> None:
    """No inverted element; none below DEGENERATE unless its worst corner (of the corner Jacobians
    (M, 4)) is a face corner that sharp; none TAPERED."""
    if corners.min() >= DEGENERATE:
        _check_not_tapered(nodes, quads)
        return
    _check_element_quality(nodes, quads, corners, _at_sharp_corners(len(nodes), boundary_nodes, c, boundary), [boundary])


def _check_not_tapered(nodes, quads) -> None:
    """No element with an edge under TAPERED times the edge opposite."""
    ratio = opposite_edge_ratio(nodes, quads)
    if ratio.min() < TAPERED:
        m = int(np.argmin(ratio))
        raise InvertedElementError(
            f"{int((ratio < TAPERED).sum())} element(s) have tapered into triangles, the worst near "
            f"{_xy(nodes[quads[m]].mean(axis=0))} with an edge {ratio[m]:.3g} times as long as the edge opposite "
            f"(at least {TAPERED:g} is needed)"
        )


def _crack_beside(element: np.ndarray, loops: Sequence[FaceBoundary]) -> str:
    """What to say of the crack (:data:`CRACK_DEGREES`) nearest an element (4, 2) if one is within CRACK_REACH of its size."""
    centre = element.mean(axis=0)
    reach = CRACK_REACH * float(norms(element - np.roll(element, 1, axis=0)).max())
    tips = [(float(norms(p - centre)), p, 180.0 + turn) for loop in loops for p, turn in zip(loop.corner_points, loop.turns)
            if turn <= CRACK_DEGREES - 180.0]
    near = min((t for t in tips if t[0] <= reach), key=lambda t: t[0], default=None)
    if near is None:
        return ""
    return (f"; it is beside a crack in the face {near[2]:.2g}° wide whose tip is at {_xy(near[1])} (the shapes the face was "
            "drawn from meet edge to edge at a slant there: let them overlap, or fill the crack)")


def _check_element_quality(nodes, quads, corners, allowed: np.ndarray, loops: Sequence[FaceBoundary] = ()) -> None:
    """No inverted element; none below DEGENERATE unless its worst corner is a node ``allowed`` (N,); none TAPERED.
    ``loops``: the face's boundaries, for the crack a degenerate element is beside, if one is."""
    worst = corners.argmin(axis=1)
    sj = corners[np.arange(len(quads)), worst].clip(-1.0, 1.0)
    bad = sj < DEGENERATE
    if not bad.any():
        _check_not_tapered(nodes, quads)
        return
    inverted = sj <= 0
    if inverted.any():
        m = int(np.argmin(sj))
        raise InvertedElementError(
            f"{int(inverted.sum())} element(s) are inverted, the worst near {_xy(nodes[quads[m]].mean(axis=0))} "
            f"with scaled Jacobian {sj[m]:.3g}{_crack_beside(nodes[quads[m]], loops)}"
        )
    bad &= ~allowed[quads[np.arange(len(quads)), worst]]
    if bad.any():
        m = int(np.argmax(bad))
        raise InvertedElementError(
            f"{int(bad.sum())} element(s) are nearly degenerate, the first near {_xy(nodes[quads[m]].mean(axis=0))} "
            f"with scaled Jacobian {sj[m]:.3g} (at least {DEGENERATE:g} is needed where the face has no corner that sharp)"
            f"{_crack_beside(nodes[quads[m]], loops)}"
        )
    _check_not_tapered(nodes, quads)
