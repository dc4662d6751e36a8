"""Round end caps: the cap cut off at its chord and meshed on its own, as a trapezoid or two quarter blocks.

A strip's end Π is a *cap* when it is smooth and leaves its corners at :data:`CAP_DEGREES` or
more to its chord (a semicircle leaves them at 90°; a straight cut at 0°). The strip's last column
is the chord, straight. With one layer the chord is one element edge (which would leave the cap out)
and the cap beyond it is a trapezoid on two points of its rim (0.924 on a half circle).
With k >= 2 layers the cap is split by the line from the chord's middle node c, normal to the chord,
to the point T where it meets the cap; each half is a corner block (:func:`~quadlayer_cad.core.corner_blocks.round_block`)
with its corner R at c::

          T
       .--+--.            quarter 1: c, A and the cap from A to T
     /    |    \\          quarter 2: c, T and the cap from T to B
    A --- c --- B   (the chord: the strip's end column, k segments)

With an odd k there is no middle node c, and the quarters are uneven; a *polar* cap is tried as well: the
strip's outer layers wrap round the middle of the chord's middle segment as rings, crossed by three (or
five) rays to the rim, and the middle layer ends in a half-disc of trapezoids. Three rays give elements
of 60° sectors (sin 60° = 0.866; a 3-layer slot's cap was 0.445 as two quarters); the better cap is kept.

Two quarters of a half circle can be no better than 0.707: each has three rim nodes spanning 90°, and the middle one's
angle is 135° wherever it sits. So a *deep* cap (:func:`cap_depth` at least :data:`DEEP_CAP`) beyond a column of two
layers is meshed at three: the strip steps to three layers just before it (a layer transition, 0.866) and the polar
cap takes it (0.866 on a half circle). A shallower cap, a flat end with fillets, keeps its two quarters, which are
the better there (:data:`DEEP_CAP`). Beyond three layers or more, where the mesh is smoothed, the candidates are rated
by their elements once smoothed (:meth:`~quadlayer_cad.core.assembly.Assembly.smoothed_worst`): as first placed, their
elements do not foresee it.
"""

from __future__ import annotations

import numpy as np

from ..errors import NotNarrowError
from .assembly import Assembly, Rim
from .bends import side_corners
from .corner_blocks import best_block, round_block
from .curve import Curve, CurveChain
from .guard import DEGENERATE
from .intersect import intersect_lines
from .planar import cross, norms, turn_degrees, units
from .quality import signed_area
from .sides import StripSides

__all__ = ["CAP_DEGREES", "DEEP_CAP", "SHALLOW_CAP", "SHALLOW_CAP_AS_PLACED", "is_cap", "cap_depth", "check_end_corners", "cap_block", "chord_cap"]

CAP_DEGREES = 30.0
"""An end that leaves its corners at this angle or more to its chord, smoothly, is a round cap."""
DEEP_CAP = 0.75
"""A cap at least this deep (:func:`cap_depth`) beyond two layers is meshed at three. Measured on a 2-wide strip
whose ends are rounded by fillets (2 layers, worst element as two quarters / at three layers): depth 0.6 0.824 /
0.735, 0.7 0.799 / 0.786, 0.8 0.771 / 0.821, 0.9 0.741 / 0.847, a half circle 0.707 / 0.866."""

SHALLOW_CAP = 0.5
"""At three layers or more, the quarters of a cap shallower than this (a flat end with fillets) are tried with their
rim nodes placed by turn as well (at two layers always). Rated on the smoothed mesh (:func:`chord_cap`), they were the
better in 60 random rectangles with filleted ends at 3 to 5 layers, and in a 2-wide strip's at depth 0.3 (3 layers,
size 0.5: 0.607 -> 0.739), never deeper than 0.45 (where trying them would only cost time)."""
SHALLOW_CAP_AS_PLACED = 0.175
"""Where the caps are rated as placed (a bead's cap in a face that branches, a biased strip's), the quarters by turn are
tried only where the cap is shallower than this: deeper, they can rate the better and be the worse once smoothed
(depth 0.4, 3 layers: 0.815 -> 0.697)."""

_POLAR_RAYS = (3, 5)  #: rim segments a polar cap may take (more leave thin trapezoids at its core)
_POLAR_STRETCH = 2.0  #: a polar cap's rim segments are at most this many layers thick long


def _end_curve(sides: StripSides, end: int) -> tuple[Curve, tuple[int, ...]]:
    members, edges = sides.end_members(end)
    return (CurveChain(members) if len(members) > 1 else members[0]), edges


def is_cap(sides: StripSides, end: int) -> bool:
    """Whether Π1 (end 1) or Π2 (end 2) is a round cap (see :data:`CAP_DEGREES`)."""
    if (sides.pi1 if end == 1 else sides.pi2) is None:
        return False
    curve, _ = _end_curve(sides, end)
    if len(side_corners(curve)[0]):
        return False  # a chamfered end: corners inside it
    points, tangent = curve.ends()
    chord = np.tile(points[1] - points[0], (2, 1))
    return bool((np.abs(turn_degrees(chord, tangent)) >= CAP_DEGREES).all())


def cap_depth(sides: StripSides, end: int) -> float:
    """How deep the cap Π1 (end 1) or Π2 (end 2) is: the farthest it reaches from its chord over half the chord's
    length (1 for a half circle; twice the fillets' radius over the width for a flat end with fillets)."""
    return _depth(_end_curve(sides, end)[0])


def _depth(curve: Curve) -> float:
    """:func:`cap_depth` of a cap's curve."""
    (a, b), _ = curve.ends()
    chord = b - a
    half = 0.5 * float(np.hypot(*chord))
    reach = np.abs(cross(chord, curve.point(_TURN_SAMPLES) - a)) / (2.0 * half)
    return float(reach.max()) / half


def check_end_corners(sides: StripSides) -> None:
    """NotNarrowError where an end that is no round cap runs on from a long side without a corner: its chord (the edge
    of the element there at one layer; the end itself, if straight) so nearly in line with the side that the element
    would have an angle over what DEGENERATE allows (a triangle in effect)."""
    flattest = 180.0 - np.degrees(np.arcsin(DEGENERATE))
    for end in (1, 2):
        if is_cap(sides, end):
            continue
        k = end - 1
        a, b = sides.end_curve(end).ends()[0]
        for name, gamma, corner, chord in (("Γ1", sides.gamma1, a, b - a), ("Γ2", sides.gamma2, b, a - b)):
            tangent = gamma.ends()[1][k]
            into_side = tangent if end == 1 else -tangent
            angle = abs(float(turn_degrees(into_side[None], chord[None])[0]))
            if angle > flattest:
                raise NotNarrowError(
                    f"the end Π{end} runs on from {name} at ({corner[0]:.6g}, {corner[1]:.6g}) without a corner: they meet "
                    f"at {angle:.4g}°, so the element there would be a triangle in effect (at most {flattest:.4g}° is "
                    "meshed); expected ends that meet the long sides at a corner, or round caps (an end leaving both its "
                    f"corners at {CAP_DEGREES:g}° or more to its chord)"
                )


def cap_block(assembly: Assembly, sides: StripSides, end: int, column: np.ndarray, gap: int, smoothed: bool = False) -> None:
    """Mesh the cap of Π1 (end 1) or Π2 (end 2) beyond the straight column (k + 1,) of node indices from
    its Γ1 corner A to its Γ2 corner B into ``assembly`` (:func:`chord_cap`); its quads lie in the column gap
    ``gap``. ``smoothed``: the assembly's interior is smoothed once whole, and a cap beyond three layers or more is
    rated so (at two, its rating alone picks the same: 208 meshes of models and user shapes)."""
    curve, edges = _end_curve(sides, end)
    rim = Rim(curve, edges, sides.edge_names, "PI1" if end == 1 else "PI2")
    k = len(column) - 1
    assembly.add_to_set(sides.edge_names[edges[0]], column[:1])
    assembly.add_to_set(sides.edge_names[edges[-1]], column[-1:])
    assembly.add_to_set(rim.side_set, column[[0, -1]])
    quads = chord_cap(assembly, rim, column, len(sides.edge_names) if smoothed and k > 2 else None)
    a, b = assembly.nodes[column[[0, -1]]]
    along = (assembly.nodes[quads].mean(axis=1) - a) @ (b - a) / ((b - a) @ (b - a))
    assembly.add_quads(quads, gap, np.clip((k * along).astype(np.int64), 0, k - 1))  # the layer across the strip it faces


def chord_cap(assembly: Assembly, rim: Rim, column: np.ndarray, real_edges: int | None = None) -> np.ndarray:
    """Quads of the round piece between the straight ``column`` (k + 1,) of node indices (its chord) and the
    rim from the column's first node (parameter 0) to its last (1): two quarter blocks (k >= 2; at k = 2, or where the
    cap is shallower than :data:`SHALLOW_CAP` (:data:`SHALLOW_CAP_AS_PLACED` without ``real_edges``), also with their
    rim nodes placed by turn, :func:`_quarter_cap`) or a
    trapezoid (k = 1, :func:`_trapezoid_cap`), and for an odd k the polar caps as well
    (:func:`_polar_cap`; three or five rim segments, where they are at most :data:`_POLAR_STRETCH` segments of the chord
    long), whichever has the best worst element: of its own, or, with ``real_edges`` (the face's edge count), of the
    elements round it once the assembly is smoothed (:func:`~quadlayer_cad.core.corner_blocks.best_block`). A strip's
    round end beyond its last column, a round bead beyond the chord across its foot."""
    k = len(column) - 1
    makers = [lambda made: (_quarter_cap if k > 1 else _trapezoid_cap)(made, rim, column)]
    shallow = SHALLOW_CAP if real_edges is not None else SHALLOW_CAP_AS_PLACED
    if k == 2 or (k > 2 and _depth(rim.curve) < shallow):  # (each quarter's rim node in a fillet's middle, not the flat's)
        makers.append(lambda made: _quarter_cap(made, rim, column, by_turn=True))
    if k % 2:
        thickness = float(norms(np.subtract(*assembly.nodes[column[[0, -1]]]))) / k
        makers += [lambda made, n=n: _polar_cap(made, rim, column, n) for n in _POLAR_RAYS
                   if rim.curve.length / n <= _POLAR_STRETCH * thickness]
    return best_block(assembly, makers, real_edges)


def _quarter_cap(assembly: Assembly, rim: Rim, column: np.ndarray, by_turn: bool = False) -> np.ndarray | None:
    """Quads of a cap as two quarter blocks either side of the line from the column's middle node normal to it; each
    quarter's outer corner on the rim halfway along it, or (``by_turn``) where the rim has turned half of what it turns
    in that quarter (:func:`_turned_at`): on a flat end with small fillets that is the fillet's middle, not the flat's,
    and the quarters are not slivers (0.21 -> 0.91 on a 2-wide strip with fillets of 0.1 at two layers). None with
    ``by_turn`` where that is where the corners are anyway (a rim turning evenly: an arc), within :data:`_SAME_CORNER`."""
    curve = rim.curve
    k = len(column) - 1
    half = k // 2
    middle, a, b = assembly.nodes[column[[half, 0, -1]]]
    normal = units(np.array([a[1] - b[1], b[0] - a[0]]))
    outward = curve.point(np.array([0.5]))[0] - middle
    normal = normal if normal @ outward >= 0 else -normal
    guess = curve.locate((middle + norms(outward) * normal)[None])
    u_t, ok = intersect_lines(curve, middle[None], normal[None], guess)
    u_t = u_t if ok[0] else np.array([0.5])
    corners = (0.5 * u_t[0], 0.5 * (u_t[0] + 1.0))
    if by_turn:
        turned = _turned_at(curve, _HALF, np.array([0.0, u_t[0]]), np.array([u_t[0], 1.0]))[:, 0]
        if np.abs(turned - corners).max() <= _SAME_CORNER:
            return None
        corners = tuple(turned.tolist())
    top = assembly.rim_nodes(rim, u_t)[0]
    rise = assembly.spoke(column[half], top, max(half, k - half))
    u_t = float(u_t[0])
    return np.concatenate([
        round_block(assembly, rim, column[half::-1], rise, 0.0, u_t, corners[0]),
        round_block(assembly, rim, rise, column[half:], u_t, 1.0, corners[1]),
    ])


_SAME_CORNER = 1e-3
"""Quarters by turn whose corners are within this (a fraction of the rim) of the quarters' halfway ones are not made."""

_TRAPEZOID = np.array([0.25, 0.75])
"""Where a one-layer cap's trapezoid meets its rim: where the rim has turned by these parts of its whole turn. On a half
circle its sides span 45° and its top 90°, as no element edge on a curve spans more
(:data:`~quadlayer_cad.core.node_search.SPAN_DEGREES`), and its angles are 67.5° and 112.5° (0.924; three even parts
give 60° and 0.866); a flat end with two fillets the same."""
_TURN_SAMPLES = np.linspace(0.0, 1.0, 257)
_HALF = np.array([0.5])


def _turned_at(curve: Curve, fractions: np.ndarray, starts: np.ndarray = np.zeros(1), ends: np.ndarray = np.ones(1)) -> np.ndarray:
    """Parameters (s, f) on ``curve`` where, from ``starts[i]`` on to ``ends[i]`` (s,), it has turned by ``fractions``
    (f,) of what it turns between them (by its tangent at _TURN_SAMPLES, sampled once for all); those fractions of the
    way by parameter where it does not turn there."""
    tangent = curve.tangent(_TURN_SAMPLES)
    turned = np.maximum.accumulate(np.abs(np.unwrap(np.arctan2(tangent[:, 1], tangent[:, 0])) - np.arctan2(tangent[0, 1], tangent[0, 0])))
    lo, hi = np.interp(starts, _TURN_SAMPLES, turned)[:, None], np.interp(ends, _TURN_SAMPLES, turned)[:, None]
    by_parameter = starts[:, None] + fractions * (ends - starts)[:, None]
    return np.where(hi > lo, np.interp(lo + fractions * (hi - lo), turned, _TURN_SAMPLES), by_parameter)


def _trapezoid_cap(assembly: Assembly, rim: Rim, column: np.ndarray) -> np.ndarray:
    """The quad (1, 4) of a cap beyond a column of one segment: its two ends and two points of the rim."""
    at = _turned_at(rim.curve, _TRAPEZOID)[0]
    tips = assembly.rim_nodes(rim, at)
    quad = np.array([[column[0], tips[0], tips[1], column[1]]])
    return quad[:, ::-1] if signed_area(assembly.nodes, quad)[0] < 0 else quad


def _polar_cap(assembly: Assembly, rim: Rim, column: np.ndarray, n: int) -> np.ndarray:
    """Quads of a cap beyond a column of an odd number k of segments: the strip's outer layers wrapped round the
    middle of the chord's middle segment as rings (each ray from there to the rim crosses them at the fractions
    the column's nodes have, blended from A's half to B's), the middle layer ending in a half-disc of trapezoids,
    rung by rung across it (n odd: the rim's segments, one a ray; a half-disc of n segments and its chord takes
    (n - 1) / 2 trapezoids)."""
    k = len(column) - 1
    lo, hi = k // 2, k // 2 + 1
    points = assembly.nodes[column]
    centre = 0.5 * (points[lo] + points[hi])
    to_a = norms(points[lo::-1] - centre) / norms(points[0] - centre)  # (m + 1,): from the middle segment's end to 1
    to_b = norms(points[hi:] - centre) / norms(points[-1] - centre)
    u = np.linspace(0.0, 1.0, n + 1)
    rays = np.empty((n + 1, len(to_a)), np.int64)  # ray j: its ring nodes from the innermost to the rim
    rays[0], rays[-1] = column[lo::-1], column[hi:]
    tips = assembly.rim_nodes(rim, u[1:-1])
    rim_points = assembly.nodes[tips]
    fractions = (1.0 - u[1:-1, None]) * to_a[None, :-1] + u[1:-1, None] * to_b[None, :-1]  # (n - 1, m)
    inner = centre + fractions[..., None] * (rim_points - centre)[:, None, :]
    rays[1:-1, :-1] = assembly.add_nodes(inner.reshape(-1, 2)).reshape(n - 1, -1)
    rays[1:-1, -1] = tips
    rings = [np.column_stack([rays[:-1, i], rays[1:, i], rays[1:, i + 1], rays[:-1, i + 1]]) for i in range(len(to_a) - 1)]
    core = rays[:, 0]  # the innermost ring, from the middle segment's A end round to its B end
    half = n // 2
    rungs = [np.array([core[j], core[j + 1], core[n - j - 1], core[n - j]]) for j in range(half)]
    quads = np.concatenate(rings + [np.array(rungs).reshape(-1, 4)])
    return np.where((signed_area(assembly.nodes, quads) < 0)[:, None], quads[:, ::-1], quads)
