"""Sharp bends inside a strip's long sides, and the strip cut into straight-through arms at them.

A *bend* is a re-entrant corner R of one long side (the inner side, where the material turns by
more than 180°). The lines through R normal to the side before and after it meet the other
(outer) side at the feet F_a and F_b. Between them the outer side has one convex corner O (a
sharp bend, as a polygon or an ``Kind.INTERSECTION`` offset draws it) or none (a round outer
corner, as ``Kind.ARC`` draws it; its point M on the bisector through R stands for O)::

         arm before                  bends by φ: the corner block R, F_a, O, F_b
    ─────────────────── F_a ─── O    (its angles: φ at R, 180° − φ at O, 90° at the feet)
                        |  block|
    ─────────────────── R ───── F_b
                        |       |
                        |  arm  |    below MITRE_DEGREES the arms meet on one cut R–O instead
                                     (the bisector: every angle there is 90° ± φ/2)

The arms between the cuts are strips of their own (:class:`Arm`); the corner blocks are
meshed by :mod:`quadlayer_cad.core.pieces`. A corner of a long side that is not the inner
corner of a bend nor the outer corner of one is refused with advice.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

import numpy as np

from ..errors import NotNarrowError
from .boundary import CORNER_DEGREES, KINK_DEGREES
from .chordal import check_polylines_simple
from .curve import Curve, CurveChain, TrimmedCurve, merged_parameters
from .intersect import intersect_lines
from .planar import norms, turn_degrees, units
from .quads import gamma1_is_left
from .quality import scaled_jacobian
from .sides import StripSides

Lengths = Callable[[np.ndarray], np.ndarray]
"""The element lengths (n,) a size field asks for at points (n, 2) (see :func:`~quadlayer_cad.core.strip.lengths_at`)."""

__all__ = ["Bend", "MITRE_DEGREES", "ROUND_MITRE_DEGREES", "SLIVER_ARM", "side_corners", "side_fillets", "find_bends", "lone_corner", "arm_sides", "side_piece"]

MITRE_DEGREES = 60.0
"""A bend turning by less than this gets one cut along its bisector; one turning by more, a corner block."""
ROUND_MITRE_DEGREES = 70.0
"""The same where the outer corner is round: its block's corner M lies inside the sharp corner's, and
below this a mitre is the better (measured: at 61° the block gives 0.73, the mitre 0.86)."""
FILLET_DEGREES = 15.0
"""An edge of a long side turning towards the material by this much or more is (part of) an inner fillet."""
PARALLEL_DEGREES = 15.0
"""At each foot the outer side must run along the arm within this (else the corner is not a bend's)."""
TAPERED_DEGREES = 40.0
"""... or within this where at most one outer corner (sharp or round) faces a sharp inner one turning by MITRE_DEGREES or
more (a leg that tapers past the bend: a snap hook's barb)."""
LEAN_DEGREES = 120.0
"""The angle at R a round outer corner's block is widened to, where that is better (:func:`_leaned_feet`)."""
SLIVER_ARM = 0.05
"""Two corners of a long side must be at least this many element lengths apart: closer, no element fits between them
(corners a hair apart, as where a sampled side zig-zags at a cusp), refused."""
_TURN_SAMPLES = 257  #: samples of the outer side between a bend's feet, for the middle of its round corner
_EVEN = np.linspace(0.0, 1.0, 129)  #: where a side is sampled for first guesses, besides its own sample points
_STEP = 1e-7  #: how far before and after a corner its tangents are taken (a fraction of the side)


@dataclass(frozen=True)
class Bend:
    """A sharp bend: its inner side (1 for Γ1, 2 for Γ2) and the parameter ``reflex`` of R there, the
    turn in degrees (> 0), the cut ending the arm before and the cut starting the arm after, each as
    parameters (u1, u2) on Γ1 and Γ2 (the same cut for a mitre), and the parameter ``outer`` on the
    outer side of the block's outer corner O or M (None for a mitre), and whether the outer side has a
    corner there (O) or is smooth (M, on the bisector through R)."""

    inner: int
    reflex: float
    turn: float
    before: tuple[float, float]
    after: tuple[float, float]
    outer: float | None
    outer_sharp: bool = True
    reflex_end: float | None = None
    """Where a *soft* bend's inner fillet ends (it starts at ``reflex``); None for a sharp inner corner."""

    @property
    def mitred(self) -> bool:
        return self.outer is None

    @property
    def soft(self) -> bool:
        return self.reflex_end is not None


def side_corners(gamma: Curve) -> tuple[np.ndarray, np.ndarray]:
    """Parameters (k,) of the corners inside a long side, ascending, and its signed turn there (k,) in
    degrees (> 0 to the left going along it): vertices between its edges that turn by
    :data:`~quadlayer_cad.core.boundary.CORNER_DEGREES` or more, and sharp vertices inside its
    polyline edges (as :class:`~quadlayer_cad.core.boundary.FaceBoundary` finds them)."""
    members = gamma.curves if isinstance(gamma, CurveChain) else [gamma]
    bounds = gamma.bounds if isinstance(gamma, CurveChain) else np.array([0.0, 1.0])
    tangents = np.array([c.ends()[1] for c in members])  # (m, 2, 2)
    turn = turn_degrees(tangents[:-1, 1], tangents[1:, 0])
    at = np.abs(turn) >= CORNER_DEGREES
    s, turns = [bounds[1:-1][at]], [turn[at]]
    for k, member in enumerate(members):
        inside, kink_turn = member.kinks(KINK_DEGREES)
        s.append(bounds[k] + inside * (bounds[k + 1] - bounds[k]))
        turns.append(kink_turn)
    s, turns = np.concatenate(s), np.concatenate(turns)
    order = np.argsort(s)
    return s[order], turns[order]


def _refuse(sides: StripSides, side: int, s: float, turn: float, why: str, beside: bool = True):
    check_polylines_simple(sides.gamma1, sides.gamma2)  # (a sampled side's loop past a cusp turns sharply twice: say what it is)
    gamma = sides.gamma1 if side == 1 else sides.gamma2
    x, y = gamma.point(np.array([s]))[0]
    why += _short_edge_beside(sides, side, s) if beside else ""
    raise NotNarrowError(
        f"a long side has a sharp corner: it turns by {abs(turn):.3g}° at once at ({x:.6g}, {y:.6g}), {why}. "
        "Sharp bends are meshed where the inner corner is sharp and the outer one sharp or round about it (a polygon, "
        "or build123d's offset_2d of a polyline); round this corner on both sides (an inner radius r > 0 and an outer "
        "radius r + thickness, e.g. with fillet() on the bend's vertices, or quadlayer_cad.cad.profiles.bent_strip), or, "
        "if the side is a smooth curve drawn as a polygon, draw it as a spline"
    )


POKING = 0.25
"""A corner refused with another corner of its side closer along it than this many times the strip's width there is told
of the short edge between them (a rectangle unioned onto a body at a slant, its foot's corner poking out past the body)."""


def _short_edge_beside(sides: StripSides, side: int, s: float) -> str:
    """What to add to a refused corner's message (at parameter s of long side ``side``) where the next corner along that
    side is under POKING widths away: the short edge between them and what leaves one; else ''."""
    gamma, across = (sides.gamma1, sides.gamma2) if side == 1 else (sides.gamma2, sides.gamma1)
    at = gamma.point(np.array([s]))[0]
    others = side_corners(gamma)[0]
    others = others[np.abs(others - s) * gamma.length > 1e-9 * gamma.length]
    if not len(others):
        return ""
    nearest = float(others[np.argmin(np.abs(others - s))])
    gap, width = abs(nearest - s) * gamma.length, _nearest_sample(across, at)[1]
    if gap >= POKING * width:
        return ""
    x, y = gamma.point(np.array([nearest]))[0]
    return (f"; it is {gap:.3g} from the next corner, at ({x:.6g}, {y:.6g}), on a {width:.3g} wide strip: a short edge between two "
            "corners, as where a shape unioned onto another at a slant (a lip drawn as a rotated rectangle) pokes a corner out past "
            "its side: sink it in further or trim it flush")


def _refuse_short_fillet(gamma: Curve, s: float, s_end: float, turn: float, length: float):
    """Refused: a round bend (the inner fillet from s to s_end of ``gamma``) shorter than the element ``length`` asked for
    there, which no cut across takes either (a hem's fold at elements longer than its inner arc)."""
    arc = gamma.length * (s_end - s)
    x, y = gamma.point(np.array([0.5 * (s + s_end)]))[0]
    raise NotNarrowError(
        f"a round bend at ({x:.6g}, {y:.6g}) turns by {abs(turn):.3g}° along an inner side {arc:.3g} long, shorter than the "
        f"elements asked for there ({length:.3g}), and no cut across it fits: give a size of at most {arc:.3g} there (a "
        "number, or a size field smaller at this bend), or draw the bend with a larger inner radius"
    )


def _nearest_sample(curve: Curve, point: np.ndarray) -> tuple[float, float]:
    """The parameter of the curve's sample point nearest ``point`` (2,), and its distance (a guess, no search tree)."""
    s = merged_parameters(curve.sample_parameters(), _EVEN)
    distance = norms(curve.point(s) - point)
    k = int(distance.argmin())
    return float(s[k]), float(distance[k])


def _hit(curve: Curve, origin: np.ndarray, direction: np.ndarray, reach: float) -> float | None:
    """Parameter where the ray origin + λ direction (λ > 0) first meets ``curve``, or None."""
    guess = np.array([_nearest_sample(curve, origin + reach * direction)[0]])
    u, ok = intersect_lines(curve, origin[None], direction[None], guess)
    if not ok[0] or (curve.point(u)[0] - origin) @ direction <= 0:
        return None
    return float(u[0])


def _bend(sides: StripSides, inner: int, s: float, turn: float, inner_is_left: bool, outer_corners,
          s_end: float | None = None, lengths: Lengths | None = None, steps_too: bool = False,
          lone_corners: bool = True) -> Bend | None:
    """The bend at the re-entrant corner at parameter s of side ``inner``, or (with ``s_end``) at its inner
    fillet from s to s_end: None if that fillet is longer than the elements ``lengths(points)`` asks for
    there and faces no sharp corner (the strip's columns mesh it). ``outer_corners``: the (parameters,
    turns) of the convex corners of the other side."""
    g_in, g_out = (sides.gamma1, sides.gamma2) if inner == 1 else (sides.gamma2, sides.gamma1)
    ends = np.array([s, s if s_end is None else s_end])
    reflex = g_in.point(ends)  # (2, 2): R twice, or the fillet's ends
    e = units(g_in.tangent(np.array([max(ends[0] - _STEP, 0.0), min(ends[1] + _STEP, 1.0)])))  # (2, 2): before, after
    normal = np.column_stack([e[:, 1], -e[:, 0]]) if inner_is_left else np.column_stack([-e[:, 1], e[:, 0]])
    reach = _nearest_sample(g_out, reflex[0])[1]
    feet = [_hit(g_out, r, n, reach) for r, n in zip(reflex, normal)]
    where = "where no bend is: the side across is not parallel to it there"
    soft = s_end is not None
    u_out, turn_out = outer_corners
    if feet[0] is None or feet[1] is None or feet[0] >= feet[1] or not _runs_along(g_out, feet, e, u_out, soft, abs(turn)):
        if soft:
            return None  # a curve the columns follow
        if lone_corners and abs(turn) <= LONE_CORNER_DEGREES:
            return lone_corner(sides, inner, s, turn, steps_too)
        _refuse(sides, inner, s, turn, where)
    width = norms(g_out.point(np.array(feet)) - reflex)
    slack = 1e-6
    inside = (u_out > feet[0] - slack) & (u_out < feet[1] + slack)
    if inside.sum() > 1:
        _refuse(sides, inner, s, turn, f"with {int(inside.sum())} corners across it (expected one, or a round outer corner)")
    sharp = bool(inside.any())
    if soft and not sharp:
        middle = g_in.point(np.array([0.5 * (s + s_end)]))
        if lengths is None or g_in.length * (s_end - s) >= float(lengths(middle)[0]) or width.max() > 1.5 * width.min():
            return None  # a long fillet, or one where the strip widens (a bulge): the columns follow it
    if sharp:
        corner = float(u_out[inside][0])
    elif _tapered(g_out, feet, e):  # a round outer corner beside a tapered leg: the bisector may miss it
        corner = _half_turn(g_out, feet)
    else:
        bisector = units(normal.sum(axis=0))
        corner = _hit(g_out, reflex.mean(axis=0), bisector, float(width.mean()))
        if corner is None or not feet[0] < corner < feet[1]:
            if soft:
                _refuse_short_fillet(g_in, s, s_end, turn, float(lengths(middle)[0]))  # (middle: the fillet's, above)
            _refuse(sides, inner, s, turn, where)
    if not sharp and not soft:
        feet = _leaned_feet(g_out, reflex[0], feet, corner, abs(turn))
    if not soft and abs(turn) < (MITRE_DEGREES if sharp else ROUND_MITRE_DEGREES):
        cut = (s, corner) if inner == 1 else (corner, s)
        return Bend(inner, s, abs(turn), cut, cut, None, sharp)
    before = (ends[0], feet[0]) if inner == 1 else (feet[0], ends[0])
    after = (ends[1], feet[1]) if inner == 1 else (feet[1], ends[1])
    return Bend(inner, s, abs(turn), tuple(map(float, before)), tuple(map(float, after)), corner, sharp, s_end)


def _runs_along(g_out: Curve, feet: list[float], e: np.ndarray, u_out: np.ndarray, soft: bool, turn: float) -> bool:
    """Whether the outer side runs along the arms at the ``feet`` (its parameters there, ascending) of a bend whose inner
    side runs along ``e`` (2, 2) before and after it: within PARALLEL_DEGREES, or, where a sharp inner corner turning by
    ``turn`` degrees, MITRE_DEGREES or more, faces at most one outer corner (of ``u_out``, the outer side's convex
    corners), within TAPERED_DEGREES (a leg that tapers past the bend: a snap hook's barb; the block's angle at that foot
    is 90° and the deviation). A smaller turn facing a corner is a taper's (lone corners)."""
    if not _tapered(g_out, feet, e):
        return True
    facing = ((u_out > feet[0]) & (u_out < feet[1])).sum() <= 1
    return bool(not soft and turn >= MITRE_DEGREES and facing and (_foot_angles(g_out, feet, e) <= TAPERED_DEGREES).all())


def _foot_angles(g_out: Curve, feet: list[float], e: np.ndarray) -> np.ndarray:
    """How far (2,), in degrees, the outer side at each foot (its parameters) turns from the inner side's ``e`` (2, 2)."""
    return np.abs(turn_degrees(units(g_out.tangent(np.array(feet))), e))


def _tapered(g_out: Curve, feet: list[float], e: np.ndarray) -> bool:
    """Whether the outer side at a foot turns from the inner side by more than PARALLEL_DEGREES (a tapered leg)."""
    return bool((_foot_angles(g_out, feet, e) > PARALLEL_DEGREES).any())


def _half_turn(g_out: Curve, feet: list[float]) -> float:
    """The parameter of the outer side between the ``feet`` where its tangent has turned half the way from the one at the
    first foot to the one at the second: the middle of a round outer corner, wherever it lies between them."""
    u = np.linspace(feet[0], feet[1], _TURN_SAMPLES)
    tangents = units(g_out.tangent(u))
    turned = np.abs(np.concatenate([[0.0], np.cumsum(turn_degrees(tangents[:-1], tangents[1:]))]))
    return float(np.interp(0.5 * turned[-1], turned, u)) if turned[-1] > 0.0 else 0.5 * (feet[0] + feet[1])


LONE_CORNER_DEGREES = 90.0 + 1e-6
"""A corner facing no corner across (a lone corner) is a mitre where it turns by this much or less: 90° ± φ / 2 at its
cut, at worst 0.707 (the root of a 90° V groove); a sharper one is refused, and so is one turning by MITRE_DEGREES
or more with a side running along the side across (a step's corner, whose block takes it at 0.866)."""
LONE_SNAP = 0.3
"""A lone corner's cut ends at a corner across from it if it lands within this many widths of it (a taper on both sides)."""


def lone_corner(sides: StripSides, side: int, s: float, turn: float, steps_too: bool = False) -> Bend:
    """The cut at a *lone corner*: a corner of long side ``side`` (at parameter s, turning by ``turn`` degrees, LONE_CORNER_DEGREES
    or less either way) facing no corner turning with it across (a ramp from one thickness to another, a
    taper): a mitre along the corner's bisector to the other side (or to a corner there within LONE_SNAP widths: two
    lone corners facing each other are one cut). Its elements have 90° ± φ / 2 at both ends. A corner of MITRE_DEGREES or
    more with a side running along the side across is a step's (refused: its block is better) unless ``steps_too``."""
    g_in, g_out = (sides.gamma1, sides.gamma2) if side == 1 else (sides.gamma2, sides.gamma1)
    corner = g_in.point(np.array([s]))[0]
    e = units(g_in.tangent(np.array([max(s - _STEP, 0.0), min(s + _STEP, 1.0)])))
    u, reach = _nearest_sample(g_out, corner)
    normal = np.column_stack([e[:, 1], -e[:, 0]])
    normal = normal if (g_out.point(np.array([u]))[0] - corner) @ normal.sum(axis=0) > 0 else -normal
    foot = _hit(g_out, corner, units(normal.sum(axis=0)), reach)
    if foot is None:
        _refuse(sides, side, s, turn, "where no bend is: no line from it reaches the side across")
    along = (np.abs(turn_degrees(np.repeat(units(g_out.tangent(np.array([foot]))), 2, axis=0), e)) + 90.0) % 180.0 - 90.0
    if abs(turn) >= MITRE_DEGREES and not steps_too and (np.abs(along) < PARALLEL_DEGREES).any():  # (a step's corner)
        _refuse(sides, side, s, turn, "where no bend is: the side across is not parallel to it there")
    across = side_corners(g_out)[0]
    if len(across):
        near = int(np.argmin(norms(g_out.point(across) - g_out.point(np.array([foot]))[0])))
        if norms(g_out.point(across[near:near + 1])[0] - g_out.point(np.array([foot]))[0]) < LONE_SNAP * reach:
            foot = float(across[near])
    cut = (s, foot) if side == 1 else (foot, s)
    return Bend(side, s, abs(turn), cut, cut, None, False)


def side_fillets(gamma: Curve, sign: float) -> list[tuple[float, float, float]]:
    """The fillets of a long side that turn towards ``sign`` (the way a re-entrant corner turns): runs of
    consecutive edges, joined smoothly, each turning that way by :data:`FILLET_DEGREES` or more, as
    (start, end, turn in degrees) in its parameters."""
    members = gamma.curves if isinstance(gamma, CurveChain) else [gamma]
    bounds = gamma.bounds if isinstance(gamma, CurveChain) else np.array([0.0, 1.0])
    tangents = np.array([c.ends()[1] for c in members])  # (m, 2, 2)
    turn = turn_degrees(tangents[:, 0], tangents[:, 1])
    smooth = np.array([len(c.kinks(KINK_DEGREES)[0]) == 0 for c in members])  # a polygon edge's turns are corners
    bending = (np.sign(turn) == sign) & (np.abs(turn) >= FILLET_DEGREES) & smooth
    joined = np.abs(turn_degrees(tangents[:-1, 1], tangents[1:, 0])) < CORNER_DEGREES  # (m - 1,): smooth joints
    runs, k = [], 0
    while k < len(members):
        if not bending[k]:
            k += 1
            continue
        first = k
        while k + 1 < len(members) and bending[k + 1] and joined[k]:
            k += 1
        runs.append((float(bounds[first]), float(bounds[k + 1]), float(turn[first : k + 1].sum())))
        k += 1
    return runs


def _leaned_feet(g_out: Curve, reflex: np.ndarray, feet: list[float], corner: float, turn: float) -> list[float]:
    """The feet of a bend whose outer corner is round, moved away from the bend along the outer side where
    that makes its one-layer block R, F_a, M, F_b better: leaning each cut back by θ = (LEAN_DEGREES - φ) / 2
    widens the block's angle at R to LEAN_DEGREES and narrows the one at M (a quarter disc round R:
    0.71 -> 0.84); the arms' last elements get cos θ."""
    lean = np.radians(max(LEAN_DEGREES - turn, 0.0) / 2)
    if lean == 0.0:
        return feet
    width = norms(g_out.point(np.array(feet)) - reflex)
    shift = width * np.tan(lean) / g_out.length
    leaned = [max(feet[0] - shift[0], 0.0), min(feet[1] + shift[1], 1.0)]
    middle = g_out.point(np.array([corner]))[0]

    def quality(f: list[float], cosine: float) -> float:
        a, b = g_out.point(np.array(f))
        quad = np.array([reflex, a, middle, b])
        return min(cosine, float(scaled_jacobian(quad, np.array([[0, 1, 2, 3], [0, 3, 2, 1]])).max()))  # either way round

    return leaned if quality(leaned, float(np.cos(lean))) > quality(feet, 1.0) else feet


def find_bends(sides: StripSides, lengths: Lengths | None = None, steps_too: bool = False, lone_corners: bool = True) -> list[Bend]:
    """The sharp bends of the strip, in order from Π1 to Π2 ([] for a strip whose long sides do not
    turn at once anywhere, nor have inner fillets shorter than the element lengths ``lengths(points)``
    asks for), or NotNarrowError naming a corner that is not a bend's, or bends too close together for
    an arm between them. An inner fillet facing a sharp outer corner is a (soft) bend whatever its length. A corner
    facing none across is a lone corner (:func:`lone_corner`; a step's corner too with ``steps_too``; refused with
    ``lone_corners=False``: a stack of plies, whose interfaces' corners its cut would miss)."""
    corners = {1: side_corners(sides.gamma1), 2: side_corners(sides.gamma2)}
    if lengths is not None:
        for k in (1, 2):
            _check_corners_apart(sides, k, *corners[k], lengths)
    left = gamma1_is_left(sides.gamma1, sides.gamma2)
    reflex_sign = {1: 1.0 if left else -1.0, 2: -1.0 if left else 1.0}  # the sign a re-entrant corner turns by
    convex = {k: (s[np.sign(t) != reflex_sign[k]], t[np.sign(t) != reflex_sign[k]]) for k, (s, t) in corners.items()}
    fillets = {k: side_fillets(sides.gamma1 if k == 1 else sides.gamma2, reflex_sign[k]) for k in (1, 2)}
    if not len(corners[1][0]) and not len(corners[2][0]) and (lengths is None or not (fillets[1] or fillets[2])):
        return []
    bends = []
    for k in (1, 2):
        s, t = corners[k]
        for s_k, t_k in zip(s[np.sign(t) == reflex_sign[k]], t[np.sign(t) == reflex_sign[k]]):
            bends.append(_bend(sides, k, float(s_k), float(t_k), reflex_sign[k] > 0, convex[3 - k], steps_too=steps_too,
                               lone_corners=lone_corners))
        gamma = sides.gamma1 if k == 1 else sides.gamma2
        for start, end, turn in fillets[k]:
            facing = len(convex[3 - k][0]) > 0  # a sharp corner across may make any fillet a bend's
            if facing or (lengths is not None and gamma.length * (end - start) < float(lengths(gamma.point(np.array([0.5 * (start + end)])))[0])):
                bends.append(_bend(sides, k, start, turn, reflex_sign[k] > 0, convex[3 - k], end, lengths))
    bends = sorted((b for b in bends if b is not None), key=lambda b: b.before[0])
    for k in (1, 2):  # every convex corner must be the outer corner of a bend, or a lone corner
        for s_k, t_k in zip(*convex[k]):
            taken = np.array([b.outer if b.outer is not None else b.before[k - 1] for b in bends if b.inner != k]
                             + [b.before[k - 1] for b in bends if b.mitred])
            if not len(taken) or np.abs(taken - s_k).min() > 1e-6:
                if not lone_corners or abs(t_k) > LONE_CORNER_DEGREES:
                    _refuse(sides, k, float(s_k), float(t_k), "where the other side has no sharp re-entrant corner facing it")
                bends.append(lone_corner(sides, k, float(s_k), float(t_k), steps_too))
    bends = sorted({b.before: b for b in bends}.values(), key=lambda b: b.before[0])  # (two lone corners facing each other: one cut)
    while True:
        starts = np.array([(0.0, 0.0)] + [b.after for b in bends])  # (b + 1, 2): where each arm starts, on Γ1 and Γ2
        ends = np.array([b.before for b in bends] + [(1.0, 1.0)])
        short = (ends <= starts).any(axis=1)
        if not short.any():
            return bends
        j = int(np.argmax(short))  # the arm between bends j - 1 and j is too short: drop a short fillet's bend there
        optional = [i for i in (j - 1, j) if 0 <= i < len(bends) and bends[i].soft and not bends[i].outer_sharp]
        if not optional:
            b = bends[min(j, len(bends) - 1)]
            _refuse(sides, b.inner, b.reflex, b.turn, "too close to the next bend or end for the strip between them")
        del bends[optional[0]]


def _check_corners_apart(sides: StripSides, side: int, s: np.ndarray, turn: np.ndarray, lengths: Lengths) -> None:
    """Refuse two corners (at the ascending parameters s (k,) of long side ``side``, turning by ``turn`` (k,)) that are
    closer along it than SLIVER_ARM element lengths: no element fits between them."""
    if len(s) < 2:
        return
    gamma = sides.gamma1 if side == 1 else sides.gamma2
    gap = gamma.length * np.diff(s)
    least = lengths(gamma.point(s[1:]))
    close = gap < SLIVER_ARM * least
    if close.any():
        j = int(np.argmax(close))
        _refuse(sides, side, float(s[j + 1]), float(turn[j + 1]),
                f"{gap[j]:.3g} from a corner turning by {abs(turn[j]):.3g}°, under {SLIVER_ARM:g} of the element length "
                f"{least[j]:.3g}: leave a detail that small out, or draw it as one corner; a sampled side zig-zags like this "
                "where its offset folds at a cusp", beside=False)


def side_piece(gamma: Curve, edges: tuple[int, ...], start: float, end: float) -> tuple[Curve, tuple[int, ...]]:
    """The piece of a long side between its parameters start < end, and the edges it lies on."""
    if isinstance(gamma, CurveChain):
        members, kept = [], []
        for k, member in enumerate(gamma.curves):
            lo, hi = gamma.bounds[k], gamma.bounds[k + 1]
            a, b = (max(start, lo) - lo) / (hi - lo), (min(end, hi) - lo) / (hi - lo)
            if b - a <= 1e-12:
                continue
            members.append(member if (a <= 0.0 and b >= 1.0) else TrimmedCurve(member, max(a, 0.0), min(b, 1.0)))
            kept.append(edges[k])
        return (CurveChain(members) if len(members) > 1 else members[0]), tuple(kept)
    return (gamma if (start <= 0.0 and end >= 1.0) else TrimmedCurve(gamma, start, end)), edges


def arm_sides(sides: StripSides, start: tuple[float, float], end: tuple[float, float], cut_edges: tuple[int | None, int | None],
              edge_names: tuple[str, ...]) -> StripSides:
    """The arm of the strip between the cuts ``start`` and ``end`` ((u1, u2) each; (0, 0) is Π1 and
    (1, 1) is Π2): a strip of its own whose ends are Π1, Π2 or the straight cuts, whose edge
    indices ``cut_edges`` (None for Π1 or Π2) name in ``edge_names``."""
    g1, e1 = side_piece(sides.gamma1, sides.gamma1_edges, start[0], end[0])
    g2, e2 = side_piece(sides.gamma2, sides.gamma2_edges, start[1], end[1])
    first, last = cut_edges
    return StripSides(
        gamma1=g1, gamma2=g2, gamma1_edges=e1, gamma2_edges=e2,
        pi1_edges=sides.pi1_edges if first is None else (first,),
        pi2_edges=sides.pi2_edges if last is None else (last,),
        edge_names=edge_names, face_name=sides.face_name,
        pi1=sides.pi1 if first is None else None,
        pi2=sides.pi2 if last is None else None,
    )

