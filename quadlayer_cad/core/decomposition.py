"""A branching face cut into pieces at the branch points of its chordal axis: junctions and arms (paper §8.3).

The face's wires are closed chains, the face on the left of each (:class:`~quadlayer_cad.core.wires.Wires`: a
*position* w + t is the point at normalised arc length t of wire w; a ring's walls run between two wires).
The axis graph of the wires' samples gives each branch point's junction triangle, whose three corners P0, P1,
P2 (counter-clockwise) lie on the wires; arm k leaves it across the side P_k P_{k+1} and, where both lie on
one wire, its boundary is that wire from P_k on to P_{k+1}.

A corner in a *crotch* (a re-entrant vertex, or a concave fillet: where two arms meet) has the crotch's two
ends; a corner on a straight or convex side has none (the triangulation put it there, not the shape). Each
arm is cut straight across, square to its side beyond the crotch, from the crotch's corner or its fillet's
middle (:func:`crotch_point`; the one farther out when both of its sides have a crotch) to the foot on its
other side; a foot close to the other crotch is moved onto it, so a T's stem is cut from one crotch to the
other and its junction is the sharp T's even where the crotches are filleted. An arm with no crotch on
either side is cut along the triangle's side.

Cut k runs from ``start`` (on the side its arm's loop run starts from, near P_k) to ``end`` (near P_{k+1});
the arm lies on the left of the loop from start on to end, the junction on the left of the cut from start
to end. The arms are the pieces between the junctions: walking the loop forward from a cut's start to the
next cut end, across that cut to its start, and on, until back.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import NotNarrowError
from .axis_graph import AxisGraph
from .curve import CurveChain
from .planar import cross, norms, turn_degrees, units
from .wires import Wires, distance_on

__all__ = ["Cut", "Junction", "Run", "Crossing", "Decomposition", "Patch", "decompose", "with_cuts", "loop_distance", "crotch_point"]

CROTCH_DEGREES = 5.0
"""A loop vertex that turns right (re-entrant, on a counter-clockwise loop) by more than this is a sharp crotch."""
FILLET_TURN_DEGREES = 10.0
"""An edge that turns right by more than this along its length is a concave fillet ..."""
FILLET_REACH = 2.0
"""... if it is at most this many times as long as the junction triangle's longest side (a longer concave
edge is an arm's curved side: the crotch is the triangle's corner alone)."""
WIDE_RATIO = 3.0
"""A triangle whose circumcircle is this many times as wide as the narrowest arm is part of a wide piece (a hub, a
blob): the paper's width threshold (§8.3)."""
REACH = 2.5
"""A cut longer than this many times the junction triangle's side it replaces runs out of its arm (through a
neck into the next piece): not taken."""
SNAP = 0.3
"""A cut's foot within this fraction of the cut's length from the other crotch's end is moved onto it."""


@dataclass(frozen=True)
class Cut:
    """A straight cut across an arm, from loop position ``start`` to ``end``; ``junction`` and ``arm`` say whose
    (``patch`` for a wide patch's, whose ``junction`` is -1)."""

    start: float
    end: float
    junction: int
    arm: int
    patch: int = -1


@dataclass(frozen=True)
class Patch:
    """A wide piece (a hub, a blob): where the triangulation's triangles are wider than the arms, with the branch
    points inside it. ``cuts``: where narrow arms leave it, in loop order; it lies on the left of each from start
    to end."""

    cuts: tuple[int, ...]


@dataclass(frozen=True)
class Junction:
    """A branch point: its centre (2,), its cuts (three, or four where two branch points are side by side; indices
    into the decomposition's cuts, counter-clockwise) and the crotches at its corners P0, P1, ... where arm k
    starts ((a, b) loop positions, or None)."""

    centre: np.ndarray
    cuts: tuple[int, int, int]
    crotches: tuple[tuple[float, float] | None, ...]


@dataclass(frozen=True)
class Run:
    """The loop from position ``start`` on to ``end`` (through 0 if end < start; empty if equal)."""

    start: float
    end: float


@dataclass(frozen=True)
class Crossing:
    """Cut ``cut`` walked from its end to its start (as an arm's boundary does)."""

    cut: int


@dataclass(frozen=True)
class Decomposition:
    """The loop, the cuts, the junctions and the arms (each its boundary: runs and crossings, counter-clockwise)."""

    wires: Wires
    cuts: tuple[Cut, ...]
    junctions: tuple[Junction, ...]
    arms: tuple[tuple[Run | Crossing, ...], ...]
    patches: tuple[Patch, ...] = ()

    def cut_points(self, k: int) -> np.ndarray:
        """The start and end (2, 2) of cut k."""
        cut = self.cuts[k]
        return self.wires.point(np.array([cut.start, cut.end]))


loop_distance = distance_on


def _chain_tangent(chain: CurveChain, t: float, after: bool) -> np.ndarray:
    """A closed chain's unit tangent (2,) just after (or before) its parameter t (a vertex has two)."""
    k, u = chain.member(np.array([t % 1.0]))
    k, u = int(k[0]), float(u[0])
    m = len(chain.curves)
    if after and u >= 1.0 - 1e-9:
        k, u = (k + 1) % m, 0.0
    elif not after and u <= 1e-9:
        k, u = (k - 1) % m, 1.0
    return units(chain.curves[k].tangent(np.array([u]))[0])


def _tangent(wires: Wires, p: float, after: bool) -> np.ndarray:
    """The unit tangent (2,) just after (or before) position p."""
    chain, _, t = wires.chain(p)
    return _chain_tangent(chain, t, after)


def _member_turn(curve) -> float:
    """Signed turn in degrees along one edge (> 0 turning left)."""
    tangents = curve.tangent(np.linspace(0.0, 1.0, 17))
    return float(turn_degrees(tangents[:-1], tangents[1:]).sum())


def _crotch(wires: Wires, p: float, reach: float) -> tuple[float, float] | None:
    """The crotch (a, b) about the corner at position p: a re-entrant vertex (a = b), a concave fillet of edges no
    longer than ``reach`` (their ends); None on a straight, convex or long concave side."""
    loop, w, t = wires.chain(p)
    bounds, m = loop.bounds, len(loop.curves)
    vertex = np.abs(bounds[:-1] - t % 1.0) * loop.length < 1e-9 * loop.length + 1e-12
    vertex[0] |= abs(1.0 - t % 1.0) * loop.length < 1e-9 * loop.length + 1e-12
    turns = [_member_turn(c) for c in loop.curves]

    def concave(k: int) -> bool:
        return turns[k] < -FILLET_TURN_DEGREES

    if vertex.any():
        v = int(np.argmax(vertex))
        turn = float(turn_degrees(_chain_tangent(loop, bounds[v], False)[None], _chain_tangent(loop, bounds[v], True)[None])[0])
        if turn < -CROTCH_DEGREES:
            return (wires.wrapped(w, bounds[v]),) * 2
        if turn > CROTCH_DEGREES:
            return None
        members = [k for k in ((v - 1) % m, v) if concave(k)]
    else:
        k = int(loop.member(np.array([t]))[0][0])
        members = [k] if concave(k) else []
        if not members:
            return None
    first, last = min(members, key=lambda k: (k - members[0]) % m), max(members, key=lambda k: (k - members[0]) % m)
    while concave((first - 1) % m) and (first - 1) % m != last and _smooth_at(loop, first):
        first = (first - 1) % m
    while concave((last + 1) % m) and (last + 1) % m != first and _smooth_at(loop, (last + 1) % m):
        last = (last + 1) % m
    span = [(first + i) % m for i in range((last - first) % m + 1)]
    if sum(loop.curves[k].length for k in span) > reach:  # a long concave side (a hole's wall, a bend's inside): no crotch
        return None
    return (wires.wrapped(w, float(bounds[first])), wires.wrapped(w, float(bounds[last + 1])))


def _smooth_at(loop: CurveChain, k: int) -> bool:
    """Whether the chain runs on smoothly into edge k from the one before it."""
    bound = loop.bounds[k]
    return abs(float(turn_degrees(_chain_tangent(loop, bound, False)[None], _chain_tangent(loop, bound, True)[None])[0])) <= CROTCH_DEGREES


def _ray_hit(wires: Wires, origin: np.ndarray, direction: np.ndarray) -> float | None:
    """Position where the ray origin + λ direction (λ > 0) first leaves the face, or None."""
    best, nearest = None, np.inf
    for polyline, _ in wires.polylines():
        a, b = polyline[:-1], polyline[1:]
        e = b - a
        denominator = cross(direction, e)
        ok = np.abs(denominator) > 1e-300
        safe = np.where(ok, denominator, 1.0)
        lam = cross(a - origin, e) / safe
        mu = cross(a - origin, direction) / safe
        scale = float(norms(e).max())
        hit = ok & (mu >= -1e-12) & (mu <= 1 + 1e-12) & (lam > 1e-6 * scale)
        if hit.any() and lam[hit].min() < nearest:
            nearest = float(lam[hit].min())
            best = origin + nearest * direction
    return None if best is None else float(wires.located(best[None])[0])


def crotch_point(crotch: tuple[float, float]) -> float:
    """The position a crotch is cut from: a sharp one's corner, a fillet's middle (which then has three
    elements, as a sharp re-entrant corner does)."""
    a, b = crotch
    w = int(np.floor(a))
    return w + ((a - w + 0.5 * loop_distance(a, b)) % 1.0)


def _cut(wires: Wires, corners: np.ndarray, t: np.ndarray, crotches, k: int) -> tuple[float, float]:
    """The cut (start, end) of arm k, which leaves the junction across P_k P_{k+1} (positions t[k], t[k+1], the
    corners in loop order)."""
    here, there = k, (k + 1) % len(t)
    turn = np.array([[0.0, 1.0], [-1.0, 0.0]])  # a direction turned a right angle to the left
    options = []

    if crotches[here] is not None:  # from the crotch on the start side, square to the arm's side beyond it
        start = crotch_point(crotches[here])
        normal = _tangent(wires, crotches[here][1], True) @ turn
        foot = _ray_hit(wires, wires.point(np.array([start]))[0], normal)
        far = t[there] if crotches[there] is None else crotches[there][1]
        if foot is not None and _on_the_way(start, foot, far):
            options.append((start, foot, there))
    if crotches[there] is not None:  # or from the crotch on the end side
        end = crotch_point(crotches[there])
        normal = _tangent(wires, crotches[there][0], False) @ turn
        foot = _ray_hit(wires, wires.point(np.array([end]))[0], normal)
        far = t[here] if crotches[here] is None else crotches[here][0]
        if foot is not None and _on_the_way(foot, end, far, backwards=True):
            options.append((foot, end, here))
    side = float(norms(corners[there] - corners[here]))
    options = [o for o in options if float(norms(np.subtract(*wires.point(np.array(o[:2]))))) <= REACH * side]
    if not options:
        return float(t[here]), float(t[there])
    centre = corners.mean(axis=0)
    reach = [float(norms(wires.point(np.array(o[:2])).mean(axis=0) - centre)) for o in options]
    start, end, other = options[int(np.argmax(reach))]
    length = float(norms(np.subtract(*wires.point(np.array([start, end])))))
    if crotches[other] is not None:  # the foot close to the other crotch: onto it
        snap = crotch_point(crotches[other])
        foot = end if other == there else start
        if float(norms(np.subtract(*wires.point(np.array([foot, snap]))))) <= SNAP * length:
            start, end = (start, snap) if other == there else (snap, end)
    return float(start), float(end)


def _on_the_way(a: float, b: float, far: float, backwards: bool = False) -> bool:
    """Whether a foot lies within its arm, along one wire: from the crotch a on to the foot b no further than to
    ``far`` (backwards: the foot a no further back from the crotch b than ``far``); a foot on another wire (across
    a ring's wall) is taken."""
    if backwards:  # the foot is a, the crotch b: from far on to b, a must come no earlier than far
        d_far, d_foot = loop_distance(far, b), loop_distance(a, b)
    else:
        d_far, d_foot = loop_distance(a, far), loop_distance(a, b)
    if np.isinf(d_foot):
        return True
    return d_foot <= d_far + 1e-12


def decompose(wires: Wires, graph: AxisGraph, vertices: np.ndarray | None = None, triangles: np.ndarray | None = None,
              width: float = np.inf) -> Decomposition:
    """The cuts at ``graph``'s branch points across the face bounded by the counter-clockwise ``loop``, and the
    arms between them. With the triangulation the graph was read from (vertices (n, 2), triangles (t, 3)) and the
    narrowest arm's ``width``, triangles whose circumradius passes WIDE_RATIO / 2 times the width make wide patches,
    cut off where narrow arms leave them; their branch points are not junctions. NotNarrowError where the cuts
    cross or a walk finds no arm (branch points too close)."""
    cuts, patches = [], []
    wide = np.zeros(0, bool) if triangles is None else _circumradii(vertices[triangles]) > 0.5 * WIDE_RATIO * width
    for mouths in _wide_regions(triangles, wide) if wide.any() else []:
        if not mouths:  # the whole face is wide: not narrow anywhere
            continue
        first = len(cuts)
        for a, b in mouths:
            corners = vertices[[a, b]]
            t = wires.located(corners)
            reach = FILLET_REACH * float(norms(corners[1] - corners[0]))
            crotches = tuple(_crotch(wires, float(x), reach) for x in t)
            cuts.append(Cut(*_cut(wires, corners, t, crotches, 0), -1, len(cuts) - first, len(patches)))
        patches.append(Patch(tuple(sorted(range(first, len(cuts)), key=lambda k: cuts[k].start))))
    narrow = [j for j, corners in enumerate(graph.junction_corners) if _circumradii(corners[None])[0] <= 0.5 * WIDE_RATIO * width]
    groups = [[narrow[k] for k in group] for group in _touching(graph.junction_corners[narrow])]
    while True:  # junctions that cut an arm in the same place are one (a cross whose crotches are filleted)
        made = [_junction_cuts(wires, np.concatenate([graph.junction_corners[j] for j in group])) for group in groups]
        pair = next(((a, b) for a in range(len(groups)) for b in range(a + 1, len(groups)) if _share_a_cut(made[a][0], made[b][0])), None)
        if pair is None:
            break
        groups[pair[0]] = groups[pair[0]] + groups.pop(pair[1])
    junctions = []
    for group, (kept, crotches) in zip(groups, made):
        if len(kept) < 3:
            continue
        first = len(cuts)
        cuts += [Cut(start, end, len(junctions), i) for i, (start, end) in enumerate(kept)]
        centre = graph.branch_points[list(group)].mean(axis=0)
        junctions.append(Junction(centre, tuple(range(first, first + len(kept))), crotches))
    _check_cuts(wires, cuts)
    return Decomposition(wires, tuple(cuts), tuple(junctions), _arms(cuts), tuple(patches))


def with_cuts(decomposition: Decomposition, given: tuple) -> Decomposition:
    """The decomposition with the cuts a user gave (((x0, y0), (x1, y1)) pairs of boundary points), each in place of
    the automatic cut nearest it; OptionError for a point off the boundary."""
    from ..errors import OptionError

    if not given:
        return decomposition
    wires, cuts = decomposition.wires, list(decomposition.cuts)
    tolerance = 1e-6 * float(np.ptp(wires.chains[0].polyline(), axis=0).max())
    for pair in given:
        points = np.array(pair, dtype=float)
        t = wires.located(points)
        off = norms(wires.point(t) - points)
        if (off > tolerance).any():
            x, y = points[int(np.argmax(off))]
            raise OptionError(f"the cut's point ({x:.6g}, {y:.6g}) is {off.max():.3g} off the face's boundary; a cut joins two "
                              "points on it, across an arm")
        ends = np.array([decomposition.cut_points(k) for k in range(len(cuts))])  # (c, 2, 2)
        straight = norms(ends[:, 0] - points[0]) + norms(ends[:, 1] - points[1])
        crossed = norms(ends[:, 0] - points[1]) + norms(ends[:, 1] - points[0])
        k = int(np.argmin(np.minimum(straight, crossed)))
        start, end = (t[0], t[1]) if straight[k] <= crossed[k] else (t[1], t[0])
        cuts[k] = Cut(float(start), float(end), cuts[k].junction, cuts[k].arm, cuts[k].patch)
    _check_cuts(wires, cuts)
    return Decomposition(wires, tuple(cuts), decomposition.junctions, _arms(cuts), decomposition.patches)


def _circumradii(corners: np.ndarray) -> np.ndarray:
    """Circumradii (t,) of triangles with corners (t, 3, 2)."""
    a, b, c = (norms(corners[:, (k + 1) % 3] - corners[:, (k + 2) % 3]) for k in range(3))
    twice_area = np.abs(cross(corners[:, 1] - corners[:, 0], corners[:, 2] - corners[:, 0]))
    return a * b * c / np.maximum(2.0 * twice_area, 1e-300)


def _wide_regions(triangles: np.ndarray, wide: np.ndarray) -> list[list[tuple[int, int]]]:
    """The wide triangles joined into regions; for each, its mouths: the sides (a, b) (vertex indices, as the wide
    triangle runs, so the arm beyond is the loop from a on to b) it shares with a narrow triangle."""
    from .axis_graph import triangle_neighbours

    neighbours = triangle_neighbours(triangles)
    region = np.full(len(triangles), -1)
    regions = []
    for seed in np.flatnonzero(wide):
        if region[seed] >= 0:
            continue
        stack, mouths = [int(seed)], []
        region[seed] = len(regions)
        while stack:
            here = stack.pop()
            for j in range(3):
                there = int(neighbours[here, j])
                if there < 0:
                    continue
                if wide[there]:
                    if region[there] < 0:
                        region[there] = len(regions)
                        stack.append(there)
                else:
                    mouths.append((int(triangles[here, j]), int(triangles[here, (j + 1) % 3])))
        regions.append(mouths)
    return regions


def _junction_cuts(wires: Wires, corners: np.ndarray) -> tuple[list[tuple[float, float]], tuple]:
    """The cuts (start, end) of the arms of the junction whose triangles have ``corners`` (k, 2) (repeats allowed),
    fans along a side left out, and the crotch where each kept arm starts."""
    corners = np.unique(corners.round(12), axis=0)
    t = wires.located(corners)
    centre = corners.mean(axis=0)
    order = np.argsort(np.arctan2(corners[:, 1] - centre[1], corners[:, 0] - centre[0]))  # counter-clockwise round it
    order = np.roll(order, -int(np.argmin(t[order])))  # from the first along the wires (as the outer wire runs)
    corners, t = corners[order], t[order]
    reach = FILLET_REACH * float(norms(corners - np.roll(corners, -1, axis=0)).max())
    crotches = tuple(_crotch(wires, float(x), reach) for x in t)
    made = [_cut(wires, corners, t, crotches, k) for k in range(len(t))]
    n = len(t)
    same = [crotches[k] is not None and crotches[k] == crotches[(k + 1) % n] for k in range(n)]  # two corners in one crotch
    kept = [k for k, (start, end) in enumerate(made) if not same[k] and not _along_boundary(wires, start, end)]  # nor a fan along a side
    return [made[k] for k in kept], tuple(crotches[k] for k in kept)


def _share_a_cut(a: list[tuple[float, float]], b: list[tuple[float, float]]) -> bool:
    """Whether two junctions' cuts (loop positions) have one in common, either way round."""
    close = lambda x, y: min(abs(x - y), 1.0 - abs(x - y)) < 1e-9  # noqa: E731
    return any((close(p, r) and close(q, u)) or (close(p, u) and close(q, r)) for p, q in a for r, u in b)


def _touching(corners: np.ndarray) -> list[list[int]]:
    """Junction triangles (corners (b, 3, 2)) grouped where they share a side: two side by side are one junction
    of four arms (a cross), or of three and a fan along a side (a T whose crotches are filleted)."""
    group = list(range(len(corners)))

    def root(i: int) -> int:
        while group[i] != i:
            i = group[i]
        return i

    for a in range(len(corners)):
        for b in range(a + 1, len(corners)):
            shared = (norms(corners[a][:, None, :] - corners[b][None, :, :]) < 1e-9 * (1.0 + float(np.abs(corners).max()))).sum()
            if shared >= 2:
                group[root(b)] = root(a)
    groups: dict[int, list[int]] = {}
    for i in range(len(corners)):
        groups.setdefault(root(i), []).append(i)
    return list(groups.values())


STUB = 2.5
"""A cut whose arm's boundary (the loop from its start on to its end) is at most this many times as long as the
cut is no arm's: a fan into a corner, or a cut along a side."""


def _along_boundary(wires: Wires, start: float, end: float) -> bool:
    """Whether the wire between start and end (either way) is at most STUB times as long as the straight cut
    between them: a cut along a side or round a corner, not across an arm."""
    chord = float(norms(np.subtract(*wires.point(np.array([start, end])))))
    chain, _, _ = wires.chain(start)
    return min(loop_distance(start, end), loop_distance(end, start)) * chain.length <= STUB * chord + 1e-12 * wires.length


def _check_cuts(wires: Wires, cuts: list[Cut]) -> None:
    """NotNarrowError where two cuts cross (their branch points are closer than the arms are wide)."""
    ends = np.array([wires.point(np.array([c.start, c.end])) for c in cuts]).reshape(len(cuts), 2, 2)
    scale = 1e-9 * wires.length
    for i in range(len(cuts)):
        for j in range(i + 1, len(cuts)):
            (a, b), (c, d) = ends[i], ends[j]
            if min(norms(np.array([a - c, a - d, b - c, b - d]))) < scale:
                continue  # they share an end (a sharp crotch)
            sides_ab = cross(b - a, c - a) * cross(b - a, d - a)
            sides_cd = cross(d - c, a - c) * cross(d - c, b - c)
            if sides_ab < 0 and sides_cd < 0:
                x, y = a
                raise NotNarrowError(
                    f"the face branches twice within one arm's width near ({x:.6g}, {y:.6g}) (where four arms cross, "
                    "or two branches leave one place); the cuts at the two branch points cross. Faces whose branch points "
                    "are at least an arm's width apart are meshed"
                )


def _next_end(start: float, end: float) -> float:
    """How far on from a cut's start another cut's end lies, for the walk: along its wire, past 0 (an end at the
    start itself is the farthest); inf on another wire."""
    d = loop_distance(start, end)
    return d if d > 1e-12 else 1.0 + d


def _arms(cuts: list[Cut]) -> tuple[tuple[Run | Crossing, ...], ...]:
    """Each arm's boundary: from a cut's start forward along the loop to the next cut end, across that cut to its
    start, and on until back at the first start."""
    ends = sorted(range(len(cuts)), key=lambda k: cuts[k].end)
    done, arms = set(), []
    for first in range(len(cuts)):
        if first in done:
            continue
        boundary, k = [], first
        for _ in range(len(cuts) + 1):
            done.add(k)
            nxt = min(ends, key=lambda e: _next_end(cuts[k].start, cuts[e].end))
            boundary += [Run(cuts[k].start, cuts[nxt].end), Crossing(nxt)]
            k = nxt
            if k == first:
                break
            if k in done:
                raise NotNarrowError("the cuts at the face's branch points do not split it into arms; expected branch points "
                                     "at least an arm's width apart")
        arms.append(tuple(boundary))
    return tuple(arms)
