"""A strip's sides: Γ1, Π2, Γ2, Π1 (:class:`StripSides`), and how a closed loop of edges splits into them.

The ends Π1 and Π2 are one edge each, or a run of up to three consecutive edges; the
chains of edges between them are the long sides. Without a hint they are found by
:func:`find_ends`: the ends must turn the strip round (the two with their corners turn
by 360° together), and of the pairs that do, the one that makes the strip most slender
is taken, measured so that a pair whose chains run out along a flange and back (two
inner-bend arcs, two webs between sharp bends) is never taken.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from ..errors import GeometryError, NotNarrowError, OptionError, TaperedError
from .boundary import CORNER_DEGREES, FaceBoundary
from .chordal import MIN_SLENDERNESS
from .curve import Curve, CurveChain, PolylineCurve, as_curve
from .planar import norms, turn_degrees
from .tolerance import MODEL_TOLERANCE

_BATCH = 16  #: candidate pairs of ends whose chains are measured at once
STUB_SLENDERNESS = 0.1
"""An arm beyond a cut (one end known) whose other end turns it round may be as short as this many times its ends (a
bar's stub past a stem near its end, the strip past a bead near its end: one column), where no end makes it
MIN_SLENDERNESS times as long."""
_LONGEST_END = 3  #: edges an end may be made of
_ROUND_DEGREES = 15.0  #: two ends with their corners that turn by 360° within this turn the strip round ...
_ROUGHLY_ROUND_DEGREES = 60.0  #: ... and within this, roughly (sides whose end directions differ)
_SMOOTH_DEGREES = 2.0
_CAP_DEGREES = 90.0
"""An edge joined to both its neighbours smoothly (to _SMOOTH_DEGREES) and turning toward the face by this much or more is a
round cap: where no two ends turn the strip round to _ROUND_DEGREES (a tapered leg whose tip is filleted: a snap hook's
barb), a pair of ends with a cap is taken before one without (the edge from the fillet on, running at the beam's end, made
a more slender pair by the measure of :func:`_most_slender`)."""
_FLAT_CORNER_DEGREES = 2.9
"""An end whose corner turns by less than this runs on from its side (the guard's DEGENERATE, sin 2.9°: the element there
a triangle in effect): no pair of ends with such a corner is taken for being slender alone."""
TIP_DEGREES = 120.0
"""A vertex where the loop turns by this much or more toward the face (its sides meeting at 60° or less) between two
edges each over twice as long as the loop's shortest (any two, in a loop of fewer than four: a blade of two splines)
is a tip: the face tapers to a point there, and no end lies there for a strip to end on."""

__all__ = ["StripSides", "check_ends", "check_no_kinks", "find_ends", "sides_from_loop", "loop_is_counter_clockwise"]


@dataclass(frozen=True)
class StripSides:
    """Γ1 and Γ2 (both from Π1 to Π2) and the boundary edges they are made of.

    gamma1_edges[k] is the edge index of member k of Γ1 (a CurveChain), or of Γ1
    itself; likewise gamma2_edges. pi1_edges, pi2_edges: edge indices of the ends
    (one edge, or several in loop order), pi1, pi2 their curves (a CurveChain for
    several; None: the straight segment between the corners).
    edge_names[i] names edge i.
    """

    gamma1: Curve
    gamma2: Curve
    gamma1_edges: tuple[int, ...]
    gamma2_edges: tuple[int, ...]
    pi1_edges: tuple[int, ...]
    pi2_edges: tuple[int, ...]
    edge_names: tuple[str, ...]
    face_name: str = "FACE"
    pi1: Curve | None = None
    pi2: Curve | None = None

    @classmethod
    def from_curves(cls, gamma1, gamma2, face_name: str = "FACE") -> "StripSides":
        """Sides with edges named GAMMA1_k, GAMMA2_k (one per chain member), PI1, PI2."""
        g1, g2 = as_curve(gamma1), as_curve(gamma2)
        m1 = len(g1.curves) if isinstance(g1, CurveChain) else 1
        m2 = len(g2.curves) if isinstance(g2, CurveChain) else 1
        names = tuple(f"GAMMA1_{k}" for k in range(m1)) + tuple(f"GAMMA2_{k}" for k in range(m2)) + ("PI1", "PI2")
        return cls(g1, g2, tuple(range(m1)), tuple(range(m1, m1 + m2)), (m1 + m2,), (m1 + m2 + 1,), names, face_name)

    def members(self, side: int) -> list[Curve]:
        """The edge curves of Γ1 (side 1) or Γ2 (side 2), in order from Π1 to Π2."""
        gamma = self.gamma1 if side == 1 else self.gamma2
        return list(gamma.curves) if isinstance(gamma, CurveChain) else [gamma]

    def end_edges(self, end: int) -> tuple[int, ...]:
        """The edge indices of Π1 (end 1) or Π2 (end 2)."""
        return self.pi1_edges if end == 1 else self.pi2_edges

    def end_members(self, end: int) -> tuple[list[Curve], tuple[int, ...]]:
        """Π1 (end 1) or Π2 (end 2) from its Γ1 corner to its Γ2 corner: its edge curves and their indices."""
        k = 0 if end == 1 else 1
        a, b = self.gamma1.ends()[0][k], self.gamma2.ends()[0][k]
        curve, edges = (self.pi1, self.pi1_edges) if end == 1 else (self.pi2, self.pi2_edges)
        if curve is None:
            return [PolylineCurve(np.array([a, b]))], edges
        members = list(curve.curves) if isinstance(curve, CurveChain) else [curve]
        start = curve.ends()[0][0]
        if norms(start - a) <= norms(start - b):
            return members, edges
        return [c.reversed() for c in members[::-1]], edges[::-1]

    def is_cut(self, edges: tuple[int, ...]) -> np.ndarray:
        """Which of ``edges`` (k,) are cuts made by the mesher (named CUT_...: across a branching face's arm, at a
        bend), not edges of the face: (k,) bool."""
        return np.array([self.edge_names[e].startswith("CUT_") for e in edges], bool)

    def end_curve(self, end: int) -> Curve:
        """Π1 (end 1) or Π2 (end 2) as one curve from its Γ1 corner to its Γ2 corner."""
        members, _ = self.end_members(end)
        return CurveChain(members) if len(members) > 1 else members[0]

    def boundary(self) -> FaceBoundary:
        """The face's boundary for the guard: Γ1, Π2, Γ2 backwards, Π1, with the edge indices."""
        pi1, pi1_edges = self.end_members(1)
        pi2, pi2_edges = self.end_members(2)
        curves = self.members(1) + pi2 + [c.reversed() for c in self.members(2)[::-1]] + [c.reversed() for c in pi1[::-1]]
        edges = list(self.gamma1_edges) + list(pi2_edges) + list(self.gamma2_edges[::-1]) + list(pi1_edges[::-1])
        return FaceBoundary.from_loop(curves, edges)


def check_ends(sides: StripSides) -> None:
    """Raise GeometryError if Π1 or Π2 has zero length (Γ1 and Γ2 meet there)."""
    p1, p2 = sides.gamma1.ends()[0], sides.gamma2.ends()[0]
    scale = max(sides.gamma1.length, sides.gamma2.length)
    for k, name in enumerate(("Π1", "Π2")):
        if norms(p1[k] - p2[k]) <= MODEL_TOLERANCE * scale:
            raise GeometryError(
                f"the end {name} has zero length: Γ1 and Γ2 meet at ({p1[k][0]:.6g}, {p1[k][1]:.6g}); "
                "expected two long sides joined by two short ends"
            )


def check_no_kinks(sides: StripSides, boundary: FaceBoundary) -> None:
    """Raise NotNarrowError where a long side turns sharply: a corner of ``boundary`` (the face's,
    see :meth:`StripSides.boundary`) between two edges of Γ1, or of Γ2, or inside one."""
    m = len(boundary.curves)
    if not len(boundary.corners):
        return
    at = boundary.corners.astype(np.int64) % m
    before = boundary.edges[np.where(boundary.corners == np.floor(boundary.corners), at - 1, at)]
    after = boundary.edges[at]
    side = np.zeros(int(boundary.edges.max()) + 1, np.int64)  # 1 on Γ1, 2 on Γ2, 0 on an end
    side[list(sides.gamma1_edges)], side[list(sides.gamma2_edges)] = 1, 2
    kink = (side[before] == side[after]) & (side[after] > 0)
    if not kink.any():
        return
    q = int(np.argmax(kink))
    x, y = boundary.corner_points[q]
    names = sides.edge_names
    where = f"where {names[before[q]]} meets {names[after[q]]}" if before[q] != after[q] else f"inside {names[after[q]]}"
    more = f" (and {int(kink.sum()) - 1} more)" if kink.sum() > 1 else ""
    raise NotNarrowError(
        f"a long side has a sharp corner: it turns by {abs(boundary.turns[q]):.3g}° at once at ({x:.6g}, {y:.6g}), "
        f"{where}{more}; sharp bends inside a long side are not meshed yet. Round each bend on both sides (an inner radius r > 0 "
        "and an outer radius r + thickness), e.g. with build123d's fillet() on the bend vertices, or make the "
        "profile with quadlayer_cad.cad.profiles.bent_strip(points, bend_radius, thickness). If the side is a "
        "smooth curve drawn as a polygon, draw it as a spline instead"
    )


def _loop_points(chords: np.ndarray, cumulative: np.ndarray, position: np.ndarray) -> np.ndarray:
    """Points (n, 2) at arc-length positions (n,) along the loop (taken round it), each on its
    curve's chord ``chords`` (m, 2, 2) at its fraction of the curve's length; the curves'
    cumulative lengths are (m + 1,). Within a sagitta of the curve: enough to tell a strip's
    width from a part's length, and no curve is evaluated."""
    position = np.mod(position, cumulative[-1])
    k = cumulative[1:-1].searchsorted(position, side="right")  # the curve each position is on
    step = (chords[:, 1] - chords[:, 0]) / (cumulative[1:] - cumulative[:-1])[:, None]  # (m, 2): chord per unit length
    return chords[k, 0] + (position - cumulative[k])[:, None] * step[k]


def loop_is_counter_clockwise(curves: list[Curve]) -> bool:
    """Whether the closed loop of curves (in order) runs counter-clockwise (encloses a positive area)."""
    return sum(c.swept_area() for c in curves) > 0


def _turns(curves: list[Curve]) -> tuple[np.ndarray, np.ndarray]:
    """Signed turns in degrees (> 0 left) at the start vertex of each curve of the loop (m,), and
    along each curve (m,), from its start tangent to its chord and on to its end tangent (exact for
    an arc of any angle, right for any edge that does not wind away from its chord)."""
    ends = [c.ends() for c in curves]
    points, tangents = np.array([p for p, _ in ends]), np.array([t for _, t in ends])  # (m, 2, 2) each
    into, out = tangents[np.arange(-1, len(curves) - 1), 1], tangents[:, 0]
    chord = points[:, 1] - points[:, 0]
    return turn_degrees(into, out), turn_degrees(tangents[:, 0], chord) + turn_degrees(chord, tangents[:, 1])


def _run_sums(cumulative: np.ndarray, start: np.ndarray, count: np.ndarray) -> np.ndarray:
    """Sums (p,) over the runs of ``count`` (p,) loop positions from ``start`` (p,), round the loop, of the
    values whose :func:`_round_cumulative` is ``cumulative``."""
    return cumulative[start + count] - cumulative[start]


def _round_cumulative(values: np.ndarray) -> np.ndarray:
    """Cumulative sums (2m + 1,) of values (m,) taken twice round the loop, starting at 0."""
    return np.concatenate([[0.0], np.tile(values, 2).cumsum()])


@lru_cache(maxsize=64)
def _end_pairs(m: int, longest: int) -> tuple[np.ndarray, ...]:
    """Every pair of ends (s1, c1), (s2, c2), s1 < s2, of 1 to ``longest`` edges each, with at least one
    edge between them either way: c1, c2, s1, s2 (p,) each (made once for each loop size)."""
    c1, c2, s1, gap = (g.ravel() for g in np.meshgrid(*(np.arange(1, longest + 1),) * 2, np.arange(m), np.arange(1, m), indexing="ij"))
    keep = m - c1 - c2 - gap >= 1
    c1, c2, s1, gap = c1[keep], c2[keep], s1[keep], gap[keep]
    s2 = (s1 + c1 + gap) % m
    keep = s1 < s2
    pairs = c1[keep], c2[keep], s1[keep], s2[keep]
    for a in pairs:
        a.setflags(write=False)
    return pairs


def find_ends(curves: list[Curve], fixed: int | None = None) -> tuple[tuple[int, int], tuple[int, int]]:
    """The two ends of a closed loop of curves, each as (first loop position, number of edges); with
    ``fixed``, one of them is that loop position's edge alone (an arm's cut) and only the other is found.

    An end is one edge or, where no pair of single edges turns the strip round, a run of up to
    three (a cut split into collinear pieces, a chamfered end, a cap of two quarter arcs).
    Preferred are pairs that turn the strip round (the two ends with their corners turn by 360°
    together, to 15°, as the sides turn opposite ways: a single piece of a split or chamfered end
    does not), then pairs that do so roughly (to 60°), and of those the most slender pair:
    shortest side over its width, the longer end or, if larger, how far apart the sides are a
    quarter, half and three quarters along (so that a pair whose sides run out along a flange and
    back is never taken).
    """
    m = len(curves)
    if m < 4:
        tip = _tip_advice(curves, fixed)
        raise (TaperedError if tip else NotNarrowError)(
            f"{'the outer boundary' if fixed is None else 'its boundary'} has {m} edge(s); a narrow strip needs at least 4: "
            "two long sides and two short ends" + tip
        )
    length = np.array([c.length for c in curves])
    at_vertex, along = _turns(curves)
    sums = [_round_cumulative(v) for v in (length, along, at_vertex)]
    orientation = 1.0 if loop_is_counter_clockwise(curves) else -1.0
    reflex = _round_cumulative((orientation * at_vertex <= -CORNER_DEGREES).astype(float))  # (a run turning back into the face is no end)
    cap = ((np.abs(at_vertex) < _SMOOTH_DEGREES) & (np.abs(np.roll(at_vertex, -1)) < _SMOOTH_DEGREES)
           & (orientation * along >= _CAP_DEGREES))  # (m,): a round cap, where a tapered strip ends in a fillet
    for longest in (1, _LONGEST_END):
        pairs = _end_pairs(m, longest)
        if fixed is not None:
            c1, c2, s1, s2 = pairs
            kept = ((s1 == fixed) & (c1 == 1)) | ((s2 == fixed) & (c2 == 1))
            pairs = tuple(a[kept] for a in pairs)
        scored = _scored(pairs, sums, length.sum(), orientation, m, fixed)
        c1, c2, s1, s2 = pairs
        whole = (_run_sums(reflex, s1, c1 + 1) == 0) & (_run_sums(reflex, s2, c2 + 1) == 0)  # (at its corners or inside)
        corners = np.abs(at_vertex[np.stack([s1, (s1 + c1) % m, s2, (s2 + c2) % m])]).min(axis=0)
        # (last, any slender pair, but not one whose ends run on from its sides: a slot shorter than wide, its sides as ends)
        roughly = whole & scored[3] & (scored[4] <= _ROUGHLY_ROUND_DEGREES)
        capped = roughly & (((c1 == 1) & cap[s1]) | ((c2 == 1) & cap[s2]))
        capped &= scored[4] <= scored[4][capped].min(initial=np.inf) + _ROUND_DEGREES  # (the cap, not a bend's outer fillet)
        tiers = [whole & scored[3] & (scored[4] <= _ROUND_DEGREES), capped, roughly, whole & scored[3] & (corners > _FLAT_CORNER_DEGREES)]
        if tiers[0].any() or longest == _LONGEST_END:
            break
    c1, c2, s1, s2 = pairs
    bound, chain1, chain2, _, off = scored
    wanted = next((tier for tier in tiers if tier.any()), None)
    if wanted is None and fixed is not None:  # a stub beyond a cut: its other end as round as above, if less slender
        stub = bound >= STUB_SLENDERNESS
        wanted = next((tier for tier in (stub & (off <= _ROUND_DEGREES), stub & (off <= _ROUGHLY_ROUND_DEGREES)) if tier.any()), None)
    if wanted is None and not len(bound):
        raise NotNarrowError(f"the piece's boundary has {m} edges; too few for a strip with edge {fixed} as one end")
    if wanted is None:
        turning = (off <= _ROUGHLY_ROUND_DEGREES) | (corners > _FLAT_CORNER_DEGREES)  # (the best pair that could be ends)
        turning &= whole if (turning & whole).any() else True
        k = int(np.where(turning, bound, -np.inf).argmax() if turning.any() else bound.argmax())
        # the sides far apart too (a face that branches, or bulges) is told later (its ratio rounded down: 1.9999 is not 2)
        tip = _tip_advice(curves, fixed)
        ends = f"with the best choice of ends (edges {_edges_of(s1[k], c1[k], m)} and {_edges_of(s2[k], c2[k], m)})"
        if bound[k] >= MIN_SLENDERNESS and fixed is None:  # (slender enough: its ends are what is wrong)
            why = ([f"with their corners they turn the boundary {off[k]:.0f}° off the 360° a strip's two ends turn it by (square "
                    "corners or round caps)"] if off[k] > _ROUGHLY_ROUND_DEGREES else []) + (
                [] if whole[k] else ["they run through a corner turning back into the face"])
            raise (TaperedError if tip else NotNarrowError)(
                f"the face is not a narrow strip: {ends} its long sides are {np.floor(1e3 * bound[k]) / 1e3:.4g} times as long as "
                f"its ends, but those are no strip's ends: {' and '.join(why or ['they meet its sides with no corner'])}; a strip "
                "that widens at an end (a bulb) or whose side runs back on itself is no one strip" + tip)
        raise (TaperedError if tip else NotNarrowError)(
            f"the face is not a narrow strip: {ends} its long sides are only {np.floor(1e3 * bound[k]) / 1e3:.4g} times as long as its ends; "
            f"expected at least {MIN_SLENDERNESS:g}" + ("" if fixed is None else f" ({STUB_SLENDERNESS:g} beyond a cut, its other end turning it round)")
            + tip
        )
    candidates = wanted.nonzero()[0]
    chords = np.array([c.ends()[0] for c in curves])  # (m, 2, 2)
    cumulative = sums[0][: m + 1]
    first = _most_slender(candidates[np.argsort(-bound[candidates], kind="stable")], bound, chain1, chain2,
                          cumulative[(s1 + c1) % m], cumulative[(s2 + c2) % m], chords, cumulative)
    return (int(s1[first]), int(c1[first])), (int(s2[first]), int(c2[first]))


def _tip_advice(curves: list[Curve], fixed: int | None = None) -> str:
    """What to tell a user whose face tapers to a point (a wedge, a knife-edge lip): where its sharpest tip is (a
    vertex turning by :data:`TIP_DEGREES` or more toward the face between two long edges) and how to give it an end;
    '' where it has none. ``fixed``: the loop position of an arm's cut, whose two ends are no tips of the face."""
    m = len(curves)
    length = np.array([c.length for c in curves])
    turn = _turns(curves)[0] * (1.0 if loop_is_counter_clockwise(curves) else -1.0)  # (m,): > 0 where convex, at curve k's start
    long_edge = (length > 2.0 * length.min()) | (m < 4)  # (with under four edges, none is short enough to be an end)
    tips = np.flatnonzero((turn >= TIP_DEGREES) & long_edge & long_edge[np.arange(-1, m - 1)])
    tips = tips if fixed is None else tips[(tips != fixed) & (tips != (fixed + 1) % m)]
    if not len(tips):
        return ""
    k = int(tips[np.argmax(turn[tips])])
    x, y = curves[k].ends()[0][0]
    others = [f"({p[0]:.6g}, {p[1]:.6g})" for p in (curves[int(j)].ends()[0][0] for j in tips if j != k)]
    more = f" (and at {', '.join(others)})" if others else ""
    return (f"; it tapers to a point at ({x:.6g}, {y:.6g}), where its sides meet at {180.0 - float(turn[k]):.3g}°{more}, and a strip "
            f"needs a short end {'at each' if others else 'there'}: cut the tip off with a short edge or round it with a fillet (a pointed end of two short "
            "edges meets at a node between two layers: it meshes at layers=2 or more)")


def _scored(pairs, sums, perimeter: float, orientation: float, m: int, fixed: int | None = None) -> tuple[np.ndarray, ...]:
    """For pairs of ends (c1, c2, s1, s2): the slenderness bound from the end lengths, the two sides'
    lengths, whether it is slender enough, and how far from 360° the two ends with their corners turn
    (with a ``fixed`` end, an arm's cut, how far from 180° the other end does: a cut from a fillet's middle
    meets the sides at less than a right angle, its corners' turn no measure of the arm's)."""
    c1, c2, s1, s2 = pairs
    lengths, along, at_vertex = sums
    end1, end2 = _run_sums(lengths, s1, c1), _run_sums(lengths, s2, c2)
    chain1 = _run_sums(lengths, (s1 + c1) % m, (s2 - s1 - c1) % m)
    chain2 = perimeter - end1 - end2 - chain1
    bound = np.minimum(chain1, chain2) / np.maximum(end1, end2)
    turn1 = _run_sums(along, s1, c1) + _run_sums(at_vertex, s1, c1 + 1)
    turn2 = _run_sums(along, s2, c2) + _run_sums(at_vertex, s2, c2 + 1)
    if fixed is None:
        off = np.abs(orientation * (turn1 + turn2) - 360.0)
    else:
        off = np.abs(orientation * np.where((s1 == fixed) & (c1 == 1), turn2, turn1) - 180.0)
    return bound, chain1, chain2, bound >= MIN_SLENDERNESS, off


def _edges_of(start: int, count: int, m: int) -> str:
    """Loop positions of a run, for messages: '3' or '3-5'."""
    return f"{start}" if count == 1 else f"{start}-{(start + count - 1) % m}"


def _most_slender(order, bound, chain1, chain2, start1, start2, chords, cumulative) -> int:
    """The pair (of ``order``, by falling ``bound``) most slender once the sides' distance counts: the
    end lengths alone bound it from above, so the sides are measured a batch at a time, until no
    other pair could do better. start1, start2 (p,): where each pair's sides start along the loop."""
    f = np.array([0.25, 0.5, 0.75])
    first, best = int(order[0]), -np.inf
    for at in range(0, len(order), _BATCH):
        batch = order[at : at + _BATCH]
        if bound[batch[0]] <= best:
            break
        p1 = _loop_points(chords, cumulative, (start1[batch][:, None] + f * chain1[batch, None]).ravel())
        p2 = _loop_points(chords, cumulative, (start2[batch][:, None] + (1.0 - f) * chain2[batch, None]).ravel())
        across = norms(p1 - p2).reshape(len(batch), 3).max(axis=1)
        slenderness = np.minimum(bound[batch], np.minimum(chain1[batch], chain2[batch]) / across)
        k = int(slenderness.argmax())
        if slenderness[k] > best:
            first, best = int(batch[k]), float(slenderness[k])
    return first


def sides_from_loop(
    curves: list[Curve],
    edge_ids: list[int],
    edge_names: tuple[str, ...],
    ends: tuple | None = None,
    face_name: str = "FACE",
) -> StripSides:
    """StripSides of a closed loop of curves (in loop order, each running along the loop).

    ``edge_ids[k]`` is the edge index of curve k; ``ends`` are Π1 and Π2, each a loop position or
    a sequence of consecutive ones (an end of several edges); found by :func:`find_ends` when None.
    Γ1 is chosen so that it lies to the left of the axis, so quads (N1j, N2j, N2j+1, N1j+1) are
    counter-clockwise.
    """
    m = len(curves)
    (a, na), (b, nb) = find_ends(curves) if ends is None else _given_ends(ends, m)
    if not loop_is_counter_clockwise(curves):
        curves = [c.reversed() for c in curves[::-1]]
        edge_ids = list(edge_ids)[::-1]
        (a, na), (b, nb) = sorted([((m - a - na) % m, na), ((m - b - nb) % m, nb)])
    run1 = [(a + i) % m for i in range(na)]
    run2 = [(b + i) % m for i in range(nb)]
    chain1 = [k % m for k in range(a + na, a + na + (b - a - na) % m)]  # runs Π1 -> Π2, right of the axis: Γ2
    chain2 = [k % m for k in range(b + nb, b + nb + (a - b - nb) % m)]  # runs Π2 -> Π1; reversed it is Γ1
    gamma2 = [curves[k] for k in chain1]
    gamma1 = [curves[k].reversed() for k in chain2[::-1]]

    def joined(members: list[Curve]) -> Curve:
        return CurveChain(members) if len(members) > 1 else members[0]

    return StripSides(
        gamma1=joined(gamma1),
        gamma2=joined(gamma2),
        gamma1_edges=tuple(edge_ids[k] for k in chain2[::-1]),
        gamma2_edges=tuple(edge_ids[k] for k in chain1),
        pi1_edges=tuple(edge_ids[k] for k in run1),
        pi2_edges=tuple(edge_ids[k] for k in run2),
        edge_names=edge_names,
        face_name=face_name,
        pi1=joined([curves[k] for k in run1]),
        pi2=joined([curves[k] for k in run2]),
    )


def _given_ends(ends, m: int) -> tuple[tuple[int, int], tuple[int, int]]:
    """The ends a user gave (each a loop position or consecutive ones) as runs (start, count), ordered,
    or OptionError: they must be two, each of consecutive edges, with an edge between them either way."""
    if len(ends) != 2:
        raise OptionError(f"ends must name two ends; got {len(ends)}")
    runs = []
    for end in ends:
        positions = {int(p) % m for p in (end if isinstance(end, (list, tuple)) else [end])}
        starts = [p for p in positions if (p - 1) % m not in positions]  # one, if the edges are consecutive
        if len(starts) != 1:
            raise OptionError(f"an end must be one edge or consecutive edges of the outer wire; got loop positions {sorted(positions)}")
        runs.append((starts[0], len(positions)))
    (a, na), (b, nb) = sorted(runs)
    if (b - a - na) % m < 1 or (a - b - nb) % m < 1 or b < a + na:
        raise OptionError(
            f"the ends must be two edges that do not touch each other (or two runs of consecutive edges); got loop positions "
            f"{_edges_of(a, na, m)} and {_edges_of(b, nb, m)}"
        )
    return (a, na), (b, nb)
