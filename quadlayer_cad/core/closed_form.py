"""Columns in closed form, for the strips whose bubbles' outcome is known beforehand: four straight edges (a
taper, a flange: a sheet-metal arm), an annular sector (two arcs about one centre, radial ends: a bend's
section, a segment of a ring) and a ring between two concentric circles (a tube wall), at one element length.

Bubbles of one diameter settle evenly spaced along the axis (paper §6), and the axis of such a strip is
known: the segment between the ends' midpoints, or the arc of the mean radius. So the stations are evenly
spaced on it and each column is its normal (turned towards the ends near each end on a taper; radial on a
sector) met with the two sides, in closed form: no bubbles, no triangulation. The meshes are those of the
bubble pipeline to within its tolerances (a straight taper within 0.0014 of its nodes) and cost a third.
"""

from __future__ import annotations

import numpy as np

from .bubbles import BubblePacking
from .chordal import ChordalAxis, is_straight, straight_axis
from .curve import Curve, CurveChain, PolylineCurve
from .planar import cross, norms
from .quads import SingleLayer, station_directions
from .sides import StripSides
from .sizing import AXIS_TURN

__all__ = ["closed_form_columns", "straight_columns", "sector_columns", "is_sector", "concentric_ring_columns"]

_CONCENTRIC = 1e-9
"""How far apart (as a fraction of the outer radius) two centres, or a corner and its end's radial line, may be."""


def closed_form_columns(sides: StripSides, length: float, count: int | None = None) -> tuple[SingleLayer, ChordalAxis, np.ndarray] | None:
    """:func:`straight_columns` or :func:`sector_columns` where the strip is one of theirs, else None."""
    ends = (sides.end_curve(1), sides.end_curve(2))
    if not all(is_straight(c) for c in ends):
        return None
    if is_straight(sides.gamma1) and is_straight(sides.gamma2):
        return straight_columns(sides, length, count)
    if is_sector(sides):
        return sector_columns(sides, length, count)
    return None


def _count(axis_length: float, length: float, count: int | None) -> int:
    """The columns' gaps: ``count``, or as many elements ``length`` long as the axis holds (what the bubbles settle to)."""
    return count or max(1, int(round(axis_length / length)))


def straight_columns(sides: StripSides, length: float, count: int | None = None) -> tuple[SingleLayer, ChordalAxis, np.ndarray]:
    """The columns of a strip whose long sides are straight (a flange: a sheet-metal arm, a taper) at elements
    ``length`` long (or ``count`` of them): stations evenly spaced on its straight axis (what bubbles of one diameter
    settle to), each station line (the axis normal, turned towards the end near each end) meeting the two sides in
    closed form. Returns the columns, the axis and the stations (n, 2)."""
    chordal = straight_axis(sides.gamma1, sides.gamma2)
    axis = chordal.curve
    s = np.linspace(0.0, 1.0, _count(axis.length, length, count) + 1)
    x, d = axis.point(s), station_directions(axis, sides.gamma1, sides.gamma2, s)
    u = []
    for side in (sides.gamma1, sides.gamma2):
        a, b = side.ends()[0]
        t = cross(x - a, d) / cross(np.broadcast_to(b - a, d.shape), d)  # a + t (b - a) on the station line
        t[0], t[-1] = 0.0, 1.0
        u.append(t.clip(0.0, 1.0))
    return SingleLayer(u[0], u[1], sides.gamma1.point(u[0]), sides.gamma2.point(u[1])), chordal, x


def _circle(curve: Curve) -> tuple[np.ndarray, float] | None:
    """(centre (2,), radius) of a curve that is one arc of a circle, else None."""
    form = curve.native_form()
    if isinstance(curve, CurveChain) or form is None or form[0] != "circle":
        return None
    return np.asarray(form[1], dtype=float)[:2], float(form[4])


def _at_angles(arcs: tuple[Curve, ...], centre: np.ndarray, angle: np.ndarray) -> list[np.ndarray]:
    """The parameters (n,) on each of ``arcs`` (circles about ``centre``) of their points at ``angle`` (n,), located
    (an arc's parameter is its arc length only nearly, so the angles are not taken as parameters)."""
    direction = np.column_stack([np.cos(angle), np.sin(angle)])
    return [arc.locate(centre + _circle(arc)[1] * direction) for arc in arcs]


def is_sector(sides: StripSides) -> bool:
    """Whether Γ1 and Γ2 are arcs of circles about one centre, of different radii, whose ends lie on common radial
    lines (Π1 and Π2 straight and radial): an annular sector."""
    circles = [_circle(c) for c in (sides.gamma1, sides.gamma2)]
    if any(c is None for c in circles):
        return False
    (c1, r1), (c2, r2) = circles
    scale = max(r1, r2)
    if norms(c1 - c2) > _CONCENTRIC * scale or abs(r1 - r2) <= _CONCENTRIC * scale:
        return False
    (a1, b1), (a2, b2) = sides.gamma1.ends()[0] - c1, sides.gamma2.ends()[0] - c1
    return all(abs(float(cross(p, q))) <= _CONCENTRIC * scale**2 and float(p @ q) > 0 for p, q in ((a1, a2), (b1, b2)))


def sector_columns(sides: StripSides, length: float, count: int | None = None) -> tuple[SingleLayer, ChordalAxis, np.ndarray]:
    """The columns of an annular sector (:func:`is_sector`) at elements ``length`` long (or ``count`` of them; none turning
    by more than :data:`~quadlayer_cad.core.sizing.AXIS_TURN`): the
    axis is the arc of the mean radius, the stations evenly spaced on it and the columns radial, so both sides are
    divided alike, in equal arcs (the points at even angles, located on the arcs). Returns the columns, the axis
    (the arc as a polyline through the stations, the columns its chords) and the stations (n, 2)."""
    g1, g2 = sides.gamma1, sides.gamma2
    centre, radius = _circle(g1)
    start = g1.ends()[0][0] - centre
    sweep = g1.length / radius * np.sign(cross(start, g1.ends()[1][0]))  # signed: counter-clockwise > 0
    gaps = _count(0.5 * (g1.length + g2.length), length, count)
    if count is None:  # (at most AXIS_TURN a column)
        gaps = max(gaps, int(np.ceil(abs(sweep) / AXIS_TURN - 1e-9)))
    fraction = np.linspace(0.0, 1.0, gaps + 1)
    angle = np.arctan2(start[1], start[0]) + sweep * fraction
    u = _at_angles((g1, g2), centre, angle)
    for at in u:
        at[0], at[-1] = 0.0, 1.0
    row1, row2 = g1.point(u[0]), g2.point(u[1])
    stations = 0.5 * (row1 + row2)
    n = len(fraction)
    spacing = norms(row1[1] - row1[0]), norms(row2[1] - row2[0])
    zipper = np.arange(n - 1)
    triangles = np.concatenate([np.column_stack([zipper, n + zipper, zipper + 1]), np.column_stack([zipper + 1, n + zipper, n + zipper + 1])])
    chordal = ChordalAxis(PolylineCurve(stations), BubblePacking(u[0], row1, np.full(n, spacing[0]), 0, True),
                          BubblePacking(u[1], row2, np.full(n, spacing[1]), 0, True), np.concatenate([row1, row2]),
                          triangles, np.column_stack([np.arange(n), n + np.arange(n)]), stations, fraction)
    return SingleLayer(u[0], u[1], row1, row2), chordal, stations


def concentric_ring_columns(outer: Curve, inner: Curve, length: float, most: int) -> tuple | None:
    """The columns of the ring between two whole circles about one centre (a tube wall) at elements ``length`` long:
    radial, at even angles from the outer loop's start (the points located on each circle), or None for any other
    ring (or one of over ``most`` columns: the general path says why). Returns u1 (n,) on the outer loop, u2 (n,) on
    the inner one, the stations (n, 2) and the axis (the closed polyline through them), as ring_columns does."""
    circles = [_circle(c) for c in (outer, inner)]
    if any(c is None for c in circles):
        return None
    (centre, r1), (c2, r2) = circles
    whole = all(norms(c.ends()[0][0] - c.ends()[0][1]) <= _CONCENTRIC * r1 for c in (outer, inner))
    if not whole or norms(centre - c2) > _CONCENTRIC * r1:
        return None
    n = max(int(np.ceil(2 * np.pi / AXIS_TURN - 1e-9)), int(round(0.5 * (outer.length + inner.length) / length)))
    if n > most:
        return None
    start = outer.ends()[0][0] - centre
    u1, u2 = _at_angles((outer, inner), centre, np.arctan2(start[1], start[0]) + 2 * np.pi * np.arange(n) / n)  # (both counter-clockwise)
    u1[0] = 0.0
    stations = 0.5 * (outer.point(u1) + inner.point(u2))
    return u1, u2, stations, PolylineCurve(np.concatenate([stations, stations[:1]]))
