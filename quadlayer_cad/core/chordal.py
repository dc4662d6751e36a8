"""The discrete chordal axis of a narrow strip (paper §6).

1. Bubbles are packed on Γ1 and Γ2 with diameters a fraction (1/10 to 1/3) of
   the *local* width, so a strip that swells and thins is resolved everywhere.
2. The boundary nodes are triangulated by constrained Delaunay (``triangle``,
   PSLG, no Steiner points; a Steiner point means the boundary crosses itself).
3. The chords are the triangle edges joining a Γ1 node to a Γ2 node. Sorted
   along the strip, their midpoints form the chordal axis; Π1 and Π2 are chords
   too, so the axis runs from the midpoint of Π1 to the midpoint of Π2 (the
   paper's variation of Prasad's algorithm, Fig. 6).
4. The midpoints are smoothed and interpolated by a cubic spline.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import NotNarrowError, OptionError
from .axis_graph import check_not_branching
from .bspline import BSplineCurve
from .bubbles import BubblePacking, BubbleSettings, pack_bubbles
from .cdt import triangulate_strip
from .crossing import refuse_crossing
from .curve import Curve, CurveChain, PolylineCurve
from .grid import even_grid
from .planar import norms
from .width import local_widths

__all__ = ["ChordalAxis", "BoundaryTriangulation", "check_simple", "check_polylines_simple", "triangulate_boundary", "axis_of", "chordal_axis", "straight_axis",
           "is_straight", "arm_axis", "MIN_SLENDERNESS"]

MIN_SLENDERNESS = 2.0
"""A strip is narrow when its axis is at least this many times its largest width."""

_SMOOTHING_SWEEPS = 8
_AXIS_STRIDE = 4  #: the axis spline goes through every fourth smoothed chord midpoint (about w / 1.5 apart)


@dataclass(frozen=True)
class ChordalAxis:
    """The axis and what it was made from.

    curve: the smoothed axis, from the midpoint of Π1 to that of Π2.
    boundary1, boundary2: stage-1 bubble packings on Γ1 and Γ2.
    vertices (n1 + n2, 2), triangles (t, 3): the constrained Delaunay triangulation.
    chords (c, 2): vertex index pairs (Γ1 node, Γ2 node), ordered along the strip.
    midpoints (c, 2): the raw discrete chordal axis.
    chord_s (c,): axis parameter of each chord's (smoothed) midpoint; with the
    Γ1 and Γ2 parameters of the chord's ends it maps axis stations to good first
    guesses on the sides.
    """

    curve: Curve
    boundary1: BubblePacking
    boundary2: BubblePacking
    vertices: np.ndarray
    triangles: np.ndarray
    chords: np.ndarray
    midpoints: np.ndarray
    chord_s: np.ndarray

    def side_guess(self, s: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """First guesses (n,), (n,) of the Γ1 and Γ2 parameters facing axis parameters s (n,)."""
        n1 = len(self.boundary1.s)
        u1 = self.boundary1.s[self.chords[:, 0]]
        u2 = self.boundary2.s[self.chords[:, 1] - n1]
        return np.interp(s, self.chord_s, u1), np.interp(s, self.chord_s, u2)


def check_simple(gamma1: Curve, gamma2: Curve, most: int = 20_000) -> None:
    """Raise GeometryError if the boundary Γ1, Π2, Γ2 reversed, Π1 crosses itself.

    Both sides are sampled evenly in arc length, an eighth of the shorter end
    apart (finer than the stage-1 bubbles), or, on a long strip, ``most`` points a side
    where that is fine enough: where the samples' chords stray from the sides by over a
    sixteenth of the end (they would cross where the sides do not), finer, down to the
    eighth. The ends are cut to the same spacing, so the crossing test is O(n). Polyline sides are tested on their own
    vertices as well (:func:`check_polylines_simple`).
    """
    check_polylines_simple(gamma1, gamma2)
    shortest_end = float(norms(gamma1.ends()[0] - gamma2.ends()[0]).min())
    finest = shortest_end / 8
    spacing = max((gamma1.length + gamma2.length) / (2 * most), finest)
    while True:
        sides = [curve.point(even_grid(0.0, 1.0, int(max(curve.length / spacing, 16)))) for curve in (gamma1, gamma2)]
        stray = max(_chord_sagitta(p) for p in sides)
        if stray <= shortest_end / 16 or spacing <= finest:
            break
        spacing = max(finest, 0.9 * spacing * np.sqrt(shortest_end / 16 / stray))  # a sagitta goes as the spacing squared
    p1, p2 = sides
    ends = []
    for a, b in ((p1[-1], p2[-1]), (p2[0], p1[0])):
        pieces = int(min(max(float(norms(b - a)) / spacing, 1), most))
        ends.append(a + even_grid(0.0, 1.0, pieces + 1)[1:-1, None] * (b - a))
    refuse_crossing(np.concatenate([p1, ends[0], p2[::-1], ends[1]]))


def check_polylines_simple(gamma1: Curve, gamma2: Curve) -> None:
    """:func:`check_simple` exactly, on the vertices, where both sides are polylines (a loop finer than the samples
    that test takes, as a sampled offset makes past a cusp, is found too); nothing otherwise."""
    if isinstance(gamma1, PolylineCurve) and isinstance(gamma2, PolylineCurve):
        refuse_crossing(np.concatenate([gamma1.points, gamma2.points[::-1]]))


def _chord_sagitta(points: np.ndarray) -> float:
    """How far (about) the chords of the evenly spaced samples (m, 2) of a curve may stray from it: a chord h long
    across a turn of θ stands off the curve by about h θ / 8 (κ h² / 8 on a circle)."""
    d = np.diff(points, axis=0)
    if len(d) < 2:
        return 0.0
    turn = np.abs(np.diff(np.unwrap(np.arctan2(d[:, 1], d[:, 0]))))
    return float((turn * norms(d[1:])).max()) / 8


def _ordered_chords(edges: np.ndarray, n1: int) -> np.ndarray:
    """Edges (c, 2) joining Γ1 vertex i < n1 to Γ2 vertex j >= n1, sorted by (i, j)."""
    edges = np.sort(edges, axis=1)
    edges = edges[(edges[:, 0] < n1) & (edges[:, 1] >= n1)]
    stride = int(edges.max(initial=0)) + 1
    key = np.sort(edges[:, 0] * stride + edges[:, 1])
    return np.column_stack([key // stride, key % stride])


def _smooth(points: np.ndarray, sweeps: int) -> np.ndarray:
    """Laplacian smoothing (1/4, 1/2, 1/4) with both ends fixed; points (n, 2)."""
    p = points.copy()
    for _ in range(sweeps):
        p[1:-1] = 0.25 * p[:-2] + 0.5 * p[1:-1] + 0.25 * p[2:]
    return p


@dataclass(frozen=True)
class BoundaryTriangulation:
    """Stage 1 (paper §6, steps 1–2): bubbles on Γ1 and Γ2 and their constrained Delaunay triangulation.

    boundary1, boundary2: the packings; vertices (n1 + n2, 2) = their points; triangles (t, 3); edges (e, 2).
    """

    boundary1: BubblePacking
    boundary2: BubblePacking
    vertices: np.ndarray
    triangles: np.ndarray
    edges: np.ndarray


def triangulate_boundary(
    gamma1: Curve,
    gamma2: Curve,
    fraction: float = 1 / 3,
    settings: BubbleSettings = BubbleSettings(),
) -> BoundaryTriangulation:
    """Bubbles on Γ1 and Γ2 with diameters ``fraction`` (1/10 to 1/3) of the local width, triangulated.

    Raises :class:`GeometryError` when the boundary crosses itself.
    """
    if not 0.1 - 1e-12 <= fraction <= 1 / 3 + 1e-12:
        raise OptionError(f"fraction must be between 1/10 and 1/3 of the local width; got {fraction}")
    check_simple(gamma1, gamma2)
    packings = []
    for curve, (grid, width) in zip((gamma1, gamma2), local_widths(gamma1, gamma2)):
        packings.append(pack_bubbles(curve, lambda s, g=grid, w=width: fraction * np.interp(s, g, w), settings, periodic=False))
    b1, b2 = packings
    vertices, triangles, edges = triangulate_strip(b1.points, b2.points)
    return BoundaryTriangulation(b1, b2, vertices, triangles, edges)


def axis_of(triangulation: BoundaryTriangulation) -> ChordalAxis:
    """The smoothed discrete chordal axis (paper §6, step 3) of a strip's boundary triangulation.

    Raises :class:`NotNarrowError` when the strip is not narrow.
    """
    b1, b2 = triangulation.boundary1, triangulation.boundary2
    vertices, triangles = triangulation.vertices, triangulation.triangles
    chords = _ordered_chords(triangulation.edges, len(b1.points))
    if (chords[1:, 1] < chords[:-1, 1]).any():
        raise NotNarrowError("the chordal axis of the strip branches; expected one axis from Π1 to Π2")
    midpoints = 0.5 * (vertices[chords[:, 0]] + vertices[chords[:, 1]])
    smooth = _smooth(midpoints, _SMOOTHING_SWEEPS)
    keep = np.arange(0, len(smooth), _AXIS_STRIDE)
    if keep[-1] != len(smooth) - 1:
        keep = np.concatenate([keep, [len(smooth) - 1]])
    axis = BSplineCurve.interpolate(smooth[keep])
    chord_u = np.concatenate([[0.0], norms(smooth[1:] - smooth[:-1]).cumsum()])
    chord_s = np.maximum.accumulate(axis.spline_parameter_to_s(chord_u / chord_u[-1]))
    chord_length = norms(vertices[chords[:, 0]] - vertices[chords[:, 1]])
    typical_width = float(np.median(chord_length))
    if axis.length < MIN_SLENDERNESS * typical_width:
        raise NotNarrowError(
            f"the domain is not a narrow strip: its axis is {axis.length:.4g} long and the strip is typically "
            f"{typical_width:.4g} wide; expected an axis at least {MIN_SLENDERNESS:g} times the width"
        )
    return ChordalAxis(axis, b1, b2, vertices, triangles, chords, midpoints, chord_s)


def is_straight(curve: Curve) -> bool:
    """Whether ``curve`` is one straight segment (a line edge, or a piece of one)."""
    return curve.native_form() == ("line",) and not isinstance(curve, CurveChain)


def straight_axis(gamma1: Curve, gamma2: Curve) -> ChordalAxis:
    """The chordal axis of a strip whose sides are straight segments (an arm of a sheet-metal
    profile): with only its four corners as boundary nodes the triangulation is two triangles and
    the chords are the two ends, so the axis is the segment from the midpoint of Π1 to that of Π2."""
    (a1, b1), (a2, b2) = gamma1.ends()[0], gamma2.ends()[0]
    ends = np.array([0.0, 1.0])

    def corners(points: np.ndarray) -> BubblePacking:
        return BubblePacking(ends.copy(), points, np.full(2, norms(points[1] - points[0])), 0, True)

    vertices = np.array([a1, b1, a2, b2])
    midpoints = 0.5 * np.array([a1 + a2, b1 + b2])
    return ChordalAxis(PolylineCurve(midpoints), corners(np.array([a1, b1])), corners(np.array([a2, b2])), vertices,
                       np.array([[0, 2, 1], [1, 2, 3]]), np.array([[0, 2], [1, 3]]), midpoints, ends.copy())


def arm_axis(gamma1: Curve, gamma2: Curve, fraction: float = 1 / 3, settings: BubbleSettings = BubbleSettings()) -> ChordalAxis:
    """The chordal axis of an arm cut out of a face whose branch check is done: :func:`straight_axis` where
    both sides are straight (no triangulation needed), else :func:`triangulate_boundary` and :func:`axis_of`."""
    if is_straight(gamma1) and is_straight(gamma2):
        return straight_axis(gamma1, gamma2)
    return axis_of(triangulate_boundary(gamma1, gamma2, fraction, settings))


def chordal_axis(
    gamma1: Curve,
    gamma2: Curve,
    fraction: float = 1 / 3,
    settings: BubbleSettings = BubbleSettings(),
) -> ChordalAxis:
    """The smoothed discrete chordal axis of the strip between ``gamma1`` and ``gamma2``: the stages
    :func:`triangulate_boundary`, :func:`~quadlayer_cad.core.axis_graph.check_not_branching` and
    :func:`axis_of` in turn.

    ``fraction`` (1/10 to 1/3) sets the stage-1 bubble diameter relative to the
    local width. Raises :class:`NotNarrowError` when the strip branches or is not narrow, and
    :class:`GeometryError` when its boundary crosses itself.
    """
    triangulation = triangulate_boundary(gamma1, gamma2, fraction, settings)
    check_not_branching(triangulation.vertices, triangulation.triangles, len(triangulation.boundary1.points))
    return axis_of(triangulation)
