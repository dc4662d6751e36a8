"""Where an arm leaving a branch point is cut across: crotches and cuts (see :mod:`quadlayer_cad.core.decomposition`).

A corner of a junction triangle in a *crotch* (a re-entrant vertex, or a concave fillet: where two arms meet)
has the crotch's two ends; a corner on a straight, convex or long concave side has none (the triangulation
put it there, not the shape). An arm is cut straight across, square to its side beyond the crotch, from the
crotch's corner or its fillet's middle (:func:`crotch_point`; the one farther out when both of its sides have
a crotch) to the foot on its other side; a foot close to the other crotch is moved onto it, so a T's stem is
cut from one crotch to the other and its junction is the sharp T's even where the crotches are filleted. An
arm with no crotch on either side, or whose cut would run far past its junction, is cut along the
triangle's side.
"""

from __future__ import annotations

import numpy as np

from .curve import CurveChain
from .planar import cross, norms, turn_degrees, units
from .wires import Wires, distance_on

__all__ = ["crotch", "crotch_point", "cut_from", "Chamfer", "arm_cut", "CHAMFER_REACH", "CROTCH_DEGREES", "FILLET_TURN_DEGREES",
           "FILLET_REACH", "REACH", "SNAP", "SQUARE_PAST", "STEP", "ray_hit"]


CROTCH_DEGREES = 5.0
"""A loop vertex that turns right (re-entrant, on a counter-clockwise loop) by more than this is a sharp crotch."""
FILLET_TURN_DEGREES = 10.0
"""An edge that turns right by more than this along its length is a concave fillet ..."""
FILLET_REACH = 2.0
"""... if it is at most this many times as long as the junction triangle's longest side (a longer concave
edge is an arm's curved side: the crotch is the triangle's corner alone)."""
CHAMFER_REACH = 0.5
"""Straight edges between re-entrant vertices are a chamfered crotch if no longer in all than this many times the
junction triangle's longest side (a weld drawn as a chamfer, a fillet drawn as a polygon; a short arm's straight side
between two crotches, a neck, is longer)."""
CHAMFER_TURN_DEGREES = 170.0
"""... and, where its corners turn by this much or more in all (as two crotches do: a groove's floor, the gap between two
ribs), with straight edges beyond both its ends: between curved ones it is the gap between two beads' feet, two crotches."""
REACH = 2.5
"""A cut longer than this many times the junction triangle's side it replaces runs out of its arm (through a
neck into the next piece): not taken."""
SNAP = 0.3
"""A cut's foot within this fraction of the cut's length from the other crotch's end is moved onto it."""
SKEW_DEGREES = 25.0
"""A cut from crotch to crotch leaning this far from square across its arm is taken rather than leave the
other crotch inside a junction's side (a thick arm beside a thin one puts its two crotches out of line) ..."""
STEPPED = 0.85
STEPPED_SKEW_DEGREES = 35.0
"""... and one to a crotch at most STEPPED times as far as the square cut's foot, leaning up to this far (the angle
between the two at the cut's crotch): the arm's far side steps out past that crotch (a fin drawn as a rectangle
standing on a bar's side, its base corner poking out past the bar's side, 0.52 to 0.58 times; a Y of rectangles whose
thin arm's end leaves a crack beside the thick one's), and the step belongs to the arm's end (0.866 at 60° to 120°,
where the junction took the step: 0.51 to 0.83). (Between 0.85 and 1, thick arms beside thin ones, as many of a
random set of Y's got worse as got better.)"""
STEP = 0.5
"""An edge beyond a crotch shorter than this many times the junction triangle's side (or, beside a cut, than the
cut), ending in a convex corner, is a step (a wider arm's end standing out past the ones it meets): the arm's side
is the one past the step, and the step belongs to the arm's end."""
SQUARE_PAST = 0.6
"""An arm is cut square to its side past an edge beyond the crotch up to this many times the junction triangle's side
(ending in a convex corner, the side running on at least twice as far): a slanted groove's deep wall, 0.53 times, left
the cut square to the wall, along the groove's floor, and the wall's top corner in the arm's side (refused; 0.707)."""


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


def _side_tangent(wires: Wires, p: float, after: bool, short: float) -> np.ndarray:
    """The unit tangent (2,) of the arm's side just after (or before) the crotch end at position p: past a step (an
    edge shorter than ``short`` from p to a convex corner, beyond which the side runs on at least twice as far), the
    tangent beyond that corner. (A short flange's stub past a web is no step: beyond its corner is its short end.)"""
    chain, _, t = wires.chain(p)
    k, u = chain.member(np.array([t % 1.0]))
    k, m = int(k[0]), len(chain.curves)
    if after and u[0] >= 1.0 - 1e-9:
        k = (k + 1) % m
    elif not after and u[0] <= 1e-9:
        k = (k - 1) % m
    if chain.curves[k].length < short and chain.curves[(k + 1) % m if after else (k - 1) % m].length >= 2.0 * short:
        corner = chain.bounds[k + 1] if after else chain.bounds[k]
        turn = float(turn_degrees(_chain_tangent(chain, corner, False)[None], _chain_tangent(chain, corner, True)[None])[0])
        if turn > CROTCH_DEGREES:
            return _chain_tangent(chain, corner, after)
    return _chain_tangent(chain, t, after)


def crotch(wires: Wires, p: float, reach: float) -> tuple[float, float] | None:
    """The crotch (a, b) about the corner at position p, or the nearest one within ``reach`` / FILLET_REACH of it
    along its wire (the triangulation's corner may sit just beside it, on an arm's side): a re-entrant vertex
    (a = b), a concave fillet of edges no longer than ``reach`` (their ends); None on a straight, convex or long
    concave side with no crotch near."""
    found = _crotch_at(wires, p, reach)
    if found is not None:
        return found
    chain, w, t = wires.chain(p)
    near = reach / FILLET_REACH / chain.length  # as a fraction of the wire
    vertices = chain.bounds[:-1]
    apart = np.minimum((vertices - t) % 1.0, (t - vertices) % 1.0)
    for k in np.argsort(apart):
        if apart[k] > near:
            break
        found = _crotch_at(wires, wires.wrapped(w, float(vertices[k])), reach)
        if found is not None:
            return found
    return None


def _crotch_at(wires: Wires, p: float, reach: float) -> tuple[float, float] | None:
    """:func:`crotch` at p itself."""
    loop, w, t = wires.chain(p)
    bounds, m = loop.bounds, len(loop.curves)
    vertex = np.abs(bounds[:-1] - t % 1.0) * loop.length < 1e-9 * loop.length + 1e-12
    vertex[0] |= abs(1.0 - t % 1.0) * loop.length < 1e-9 * loop.length + 1e-12
    turns = wires.edge_turns(w)

    def concave(k: int) -> bool:
        return turns[k] < -FILLET_TURN_DEGREES

    if vertex.any():
        v = int(np.argmax(vertex))
        turn = float(wires.vertex_turns(w)[v])
        if turn < -CROTCH_DEGREES:
            return _chamfer(wires, w, v, v, reach) or (wires.wrapped(w, bounds[v]),) * 2
        if turn > CROTCH_DEGREES:
            return None
        members = [k for k in ((v - 1) % m, v) if concave(k)]
    else:
        k = int(loop.member(np.array([t]))[0][0])
        members = [k] if concave(k) else []
        if not members:
            return _chamfer(wires, w, k, k + 1, reach)
    if not members:  # a smooth vertex or an edge that does not turn in: no crotch
        return None
    first, last = min(members, key=lambda k: (k - members[0]) % m), max(members, key=lambda k: (k - members[0]) % m)
    smooth_at = lambda k: abs(wires.vertex_turns(w)[k % m]) <= CROTCH_DEGREES  # noqa: E731  (runs on smoothly into edge k)
    while concave((first - 1) % m) and (first - 1) % m != last and smooth_at(first):
        first = (first - 1) % m
    while concave((last + 1) % m) and (last + 1) % m != first and smooth_at(last + 1):
        last = (last + 1) % m
    span = [(first + i) % m for i in range((last - first) % m + 1)]
    if len(span) == m or sum(loop.curves[k].length for k in span) > reach:  # a whole hole, a long concave side: no crotch
        return None
    return (wires.wrapped(w, float(bounds[first])), wires.wrapped(w, float(bounds[last + 1])))


class Chamfer(tuple):
    """A crotch (a, b) cut off by straight edges: each arm is cut from its own end of it (the end on the arm's side),
    so that the chamfer is the junction's, whole: a piece of it in an arm would be a corner in the arm's side."""


def cut_from(crotch: tuple[float, float], after: bool) -> float:
    """Where the cut of the arm whose side runs on ``after`` the crotch (or comes before it) starts: a chamfer's end on
    that side, a sharp crotch's corner, a fillet's middle (:func:`crotch_point`)."""
    if isinstance(crotch, Chamfer):
        return crotch[1] if after else crotch[0]
    return crotch_point(crotch)


def _chamfer(wires: Wires, w: int, first: int, after: int, reach: float) -> Chamfer | None:
    """A crotch cut off by straight edges (a chamfer, a weld drawn as a chamfer, a fillet drawn as a polygon): the run
    of straight edges through wire w's vertices ``first`` .. ``after`` (one vertex, or the two ends of the edge a
    corner lies on) whose every vertex turns right by more than CROTCH_DEGREES, no longer in all than CHAMFER_REACH
    times the junction's size (``reach`` / FILLET_REACH): its ends (a, b); None if there is no such edge."""
    loop = wires.chains[w]
    m, turns, corners = len(loop.curves), wires.edge_turns(w), wires.vertex_turns(w)
    most = CHAMFER_REACH * reach / FILLET_REACH
    straight = lambda k: abs(turns[k % m]) <= CROTCH_DEGREES  # noqa: E731
    re_entrant = lambda v: corners[v % m] < -CROTCH_DEGREES  # noqa: E731
    length = lambda k: loop.curves[k % m].length  # noqa: E731
    if not all(straight(k) for k in range(first, after)) or not all(re_entrant(v) for v in range(first, after + 1)):
        return None
    start, end = first, after  # the run's first vertex and its last
    total = sum(length(k) for k in range(start, end))
    while straight(end) and re_entrant(end + 1) and total + length(end) <= most and end - start < m - 2:
        total, end = total + length(end), end + 1
    while straight(start - 1) and re_entrant(start - 1) and total + length(start - 1) <= most and end - start < m - 2:
        total, start = total + length(start - 1), start - 1
    if end == start or total > most:
        return None  # (longer, it is a short arm's side between two crotches: a neck)
    if -sum(corners[v % m] for v in range(start, end + 1)) >= CHAMFER_TURN_DEGREES and not (straight(start - 1) and straight(end)):
        return None  # (turning as two crotches do, between curved sides: the gap between two beads' feet)
    return Chamfer((wires.wrapped(w, float(loop.bounds[start % m])), wires.wrapped(w, float(loop.bounds[end % m]))))


def ray_hit(wires: Wires, origin: np.ndarray, direction: np.ndarray) -> float | None:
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
    """The position a crotch is cut from, where a junction's corner sits: a sharp one's corner, a fillet's middle
    (which then has three elements, as a sharp re-entrant corner does), a chamfer's first end (the middle of a
    straight edge is no corner; each arm is cut from its own end of it, :func:`cut_from`)."""
    a, b = crotch
    if isinstance(crotch, Chamfer):
        return a
    w = int(np.floor(a))
    return w + ((a - w + 0.5 * distance_on(a, b)) % 1.0)


def arm_cut(wires: Wires, corners: np.ndarray, t: np.ndarray, crotches, k: int) -> tuple[float, float]:
    """The cut (start, end) of arm k, which leaves the junction across P_k P_{k+1} (positions t[k], t[k+1], the
    corners in loop order)."""
    here, there = k, (k + 1) % len(t)
    turn = np.array([[0.0, 1.0], [-1.0, 0.0]])  # a direction turned a right angle to the left
    side = float(norms(corners[there] - corners[here]))
    options = []

    if crotches[here] is not None:  # from the crotch on the start side, square to the arm's side beyond it
        start = cut_from(crotches[here], after=True)
        normal = _side_tangent(wires, crotches[here][1], True, SQUARE_PAST * side) @ turn
        foot = ray_hit(wires, wires.point(np.array([start]))[0], normal)
        far = t[there] if crotches[there] is None else crotches[there][1]
        if foot is not None and _on_the_way(start, foot, far):
            options.append((start, foot, there))
    if crotches[there] is not None:  # or from the crotch on the end side
        end = cut_from(crotches[there], after=False)
        normal = _side_tangent(wires, crotches[there][0], False, SQUARE_PAST * side) @ turn
        foot = ray_hit(wires, wires.point(np.array([end]))[0], normal)
        far = t[here] if crotches[here] is None else crotches[here][0]
        if foot is not None and _on_the_way(foot, end, far, backwards=True):
            options.append((foot, end, here))
    options = [o for o in options if float(norms(np.subtract(*wires.point(np.array(o[:2]))))) <= REACH * side]
    if not options:
        return float(t[here]), float(t[there])
    centre = corners.mean(axis=0)
    reach = [float(norms(wires.point(np.array(o[:2])).mean(axis=0) - centre)) for o in options]
    start, end, other = options[int(np.argmax(reach))]
    length = float(norms(np.subtract(*wires.point(np.array([start, end])))))
    if crotches[other] is not None:  # the foot near the other crotch: onto it, if the cut leans no more than SKEW
        snap = cut_from(crotches[other], after=other == here)
        foot = end if other == there else start
        fixed, at_foot, at_snap = wires.point(np.array([start if other == there else end, foot, snap]))
        miss = float(norms(at_foot - at_snap))
        lean = abs(float(turn_degrees((at_foot - fixed)[None], (at_snap - fixed)[None])[0]))
        stepped = float(norms(at_snap - fixed)) <= STEPPED * length and lean <= STEPPED_SKEW_DEGREES
        if miss <= SNAP * length or miss <= np.tan(np.radians(SKEW_DEGREES)) * length or stepped:
            start, end = (start, snap) if other == there else (snap, end)
    return float(start), float(end)


def _on_the_way(a: float, b: float, far: float, backwards: bool = False) -> bool:
    """Whether a foot lies within its arm, along one wire: from the crotch a on to the foot b no further than to
    ``far`` (backwards: the foot a no further back from the crotch b than ``far``); a foot on another wire (across
    a ring's wall) is taken, and one on the crotch's own wire is not where ``far`` is on another (the ray passed the
    arm's other side by: across a crossing whose crotch beside a hole stands out along the arm)."""
    if backwards:  # the foot is a, the crotch b: from far on to b, a must come no earlier than far
        d_far, d_foot = distance_on(far, b), distance_on(a, b)
    else:
        d_far, d_foot = distance_on(a, far), distance_on(a, b)
    if np.isinf(d_foot):
        return True
    return d_foot <= d_far + 1e-12 and not np.isinf(d_far)
