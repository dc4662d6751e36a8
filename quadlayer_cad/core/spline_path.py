"""SplinePath: a rational piecewise polynomial with a linear arc-length map, evaluated in numpy.

This is the evaluator behind :class:`~quadlayer_cad.core.bspline.BSplineCurve`
and behind a :class:`~quadlayer_cad.core.curve.CurveChain` of them. Each knot
span of a (rational) B-spline is stored as a polynomial in the local power
basis of its homogeneous coordinates (wX, wY, w), so that

- a whole chain of edges (lines, arcs, splines of any degrees, some reversed)
  joins into one path: one call of PPoly's C kernel per derivative order,
  however many edges the side has;
- the lines and arcs of CAD edges (B-splines in Bézier form) convert with one
  small matrix product, and all the edges of a face are measured together
  (arc length, swept area ½∫(x dy − y dx) for orientation, both ends);
- a reversed edge joins a chain as its spans flipped, all in one pass.

The arc-length map s -> v interpolates a table of Gauss-Legendre arc lengths
linearly, so ``point(s)`` lies exactly on the spline and ``tangent(s) =
C'(v(s)) dv/ds`` is the exact derivative of that map.
"""

from __future__ import annotations

from math import comb, factorial

import numpy as np
from scipy.interpolate import BSpline, PPoly

from ..errors import GeometryError
from .planar import norms

try:  # PPoly's own C kernel: the same numbers as PPoly(c, x)(v, nu) without its ~4 µs of checks a call
    from scipy.interpolate._ppoly import evaluate as _evaluate
except ImportError:  # pragma: no cover - a scipy that moved it
    _evaluate = None

__all__ = ["SplinePath", "bezier_coefficients", "span_coefficients"]

_PIECES_PER_SPAN = 16  #: arc-length table pieces per knot span, for curves of few spans ...
_RATIONAL_PIECES_PER_SPAN = 64  #: ... and for rational ones (a wide arc in one span: speed varies by 3x)
_TABLE_PIECES = 8192  #: ... and about this many pieces in all for curves of many spans (at least 1 a span)
_GAUSS_X, _GAUSS_W = np.polynomial.legendre.leggauss(3)  #: exact to degree 5 on each piece


_POWER_FROM_BEZIER: dict[int, np.ndarray] = {}


def _power_from_bezier(degree: int) -> np.ndarray:
    """Matrix (k + 1, k + 1): Bézier control points -> power coefficients in t in [0, 1], highest first."""
    matrix = _POWER_FROM_BEZIER.get(degree)
    if matrix is None:
        k = degree
        matrix = np.zeros((k + 1, k + 1))
        for j in range(k + 1):  # coefficient of t^j: C(k, j) times the j-th forward difference
            for i in range(j + 1):
                matrix[k - j, i] = comb(k, j) * comb(j, i) * (-1) ** (j - i)
        _POWER_FROM_BEZIER[degree] = matrix
    return matrix


def _bezier_power(segments: np.ndarray, widths: np.ndarray) -> np.ndarray:
    """Power coefficients (k + 1, m, 3), highest power first, in powers of (v - span start), of m
    Bézier spans: control points segments (m, k + 1, 3) over parameter widths (m,)."""
    k = segments.shape[1] - 1
    power = np.matmul(_power_from_bezier(k), segments)  # (m, k + 1, 3), in t in [0, 1]
    scale = widths[:, None] ** -np.arange(k, -1, -1.0)[None, :]  # (m, k + 1)
    return (power * scale[:, :, None]).transpose(1, 0, 2)


def bezier_coefficients(knots, homogeneous, degree: int, breaks: np.ndarray) -> np.ndarray | None:
    """Power coefficients (k + 1, m, 3) of a B-spline in Bézier form (ends clamped, every inner
    knot of multiplicity k, trimmed at its knots): control points k i ... k i + k form span i.
    None when the spline is not of that form.

    ``breaks`` are the distinct knots in the range, so with the knot count right and the ends
    clamped at the range, every inner knot has multiplicity k (scalar checks only: this runs
    once per CAD edge).
    """
    k = degree
    m = len(breaks) - 1
    if len(knots) != 2 * (k + 1) + k * (m - 1) or len(homogeneous) != k * m + 1:
        return None
    if not (knots[0] == knots[k] == breaks[0] and knots[-1] == knots[-k - 1] == breaks[-1]):
        return None
    segments = homogeneous[np.arange(m)[:, None] * k + np.arange(k + 1)[None, :]]  # (m, k + 1, 3)
    return _bezier_power(segments, breaks[1:] - breaks[:-1])


def _is_one_bezier_span(knots, homogeneous, degree: int, v_range: tuple[float, float]) -> bool:
    """Whether a B-spline is one Bézier span on exactly v_range (a line or an arc as OCC converts it)."""
    k = degree
    return (len(knots) == 2 * k + 2 and len(homogeneous) == k + 1
            and knots[0] == knots[k] == v_range[0] < v_range[1] == knots[k + 1] == knots[-1])


def span_coefficients(knots, homogeneous, degree: int, breaks: np.ndarray) -> np.ndarray:
    """Power coefficients (k + 1, m, 3) of any B-spline: its derivatives at the span starts."""
    spline = BSpline(knots, homogeneous, degree, extrapolate=False)
    coefficients = np.empty((degree + 1, len(breaks) - 1, 3))
    for order in range(degree + 1):
        coefficients[degree - order] = spline(breaks[:-1], nu=order) / factorial(order)
    if (homogeneous[:, 2] == 1.0).all():  # a polynomial: w = 1 exactly (de Boor's sums of ones can miss by an ulp)
        coefficients[:, :, 2] = 0.0
        coefficients[-1, :, 2] = 1.0
    return coefficients


class SplinePath:
    """Piecewise rational curve C(v) = (X, Y) / W over breaks, with its arc-length table.

    breaks (m + 1,) ascending; coefficients (k + 1, m, 3): the polynomial of
    (wX, wY, w) on span i in powers of (v - breaks[i]), highest power first;
    s_table (p,) from 0 to 1 and v_table (p,) from breaks[0] to breaks[-1]: the
    arc-length map; length: the arc length; swept_area: ½∫(x dy − y dx) along
    the path (a closed loop of paths encloses the sum of theirs, > 0 counter-clockwise);
    polynomial: w = 1 exactly on every span (all weights 1), so evaluation skips the division by w.
    """

    def __init__(self, breaks: np.ndarray, coefficients: np.ndarray, s_table: np.ndarray, v_table: np.ndarray,
                 length: float, swept_area: float, polynomial: bool = False):
        self.breaks = np.ascontiguousarray(breaks, dtype=float)
        self.coefficients = np.ascontiguousarray(coefficients, dtype=float)  # else PPoly copies it every call
        self._evaluator: PPoly | None = None  # the evaluator of (wX, wY, w), made when first asked for
        self._evaluated: np.ndarray | None = None  # the coefficients evaluated: (X, Y) alone where w = 1
        self.s_table = s_table
        self.v_table = v_table
        self.length = length
        self.swept_area = swept_area
        self.polynomial = polynomial
        self._ends: tuple[np.ndarray, np.ndarray] | None = None
        self._slope: np.ndarray | None = None  # dv/ds on each table piece, made when first asked for
        self.member_shifts: np.ndarray | None = None
        """For a join of several paths, (m,): path j's own parameter at v is v - shift[j], or
        shift[j] - v where it was flipped; None otherwise."""

    @property
    def degree(self) -> int:
        return self.coefficients.shape[0] - 1

    @classmethod
    def from_bspline(cls, knots: np.ndarray, homogeneous: np.ndarray, degree: int, v_range: tuple[float, float]) -> "SplinePath":
        """The path of the B-spline (knots, homogeneous control points (n, 3), degree) on v_range."""
        return cls.from_bsplines([(knots, homogeneous, degree, v_range)])[0]

    @classmethod
    def from_bsplines(cls, splines: list[tuple]) -> list["SplinePath"]:
        """Paths of several B-splines (knots, homogeneous (n, 3), degree, v_range), converted and
        measured together (the edges of a face): one-span Bézier edges of a degree in one matrix
        product, one arc-length integration for all, all their ends at once."""
        weights = np.concatenate([spline[1][:, 2] for spline in splines])
        if (weights <= 0).any():
            raise GeometryError("B-spline weights must be positive")
        starts = np.array([0] + [len(spline[1]) for spline in splines[:-1]]).cumsum()
        lowest = np.minimum.reduceat(weights, starts)
        rational = np.maximum.reduceat(weights, starts) > lowest
        polynomial = ~rational & (lowest == 1.0)  # w = 1 exactly: Bézier and span conversions keep it so
        linear = (np.array([spline[2] for spline in splines]) == 1) & ~rational
        pieces = _all_spans(splines)
        stacked = _stacked([c for _, c in pieces])  # (k + 1, all spans, 3)
        if not np.isfinite(stacked).all():
            raise GeometryError("a B-spline edge could not be evaluated on its parameter range")
        spans = np.array([len(b) - 1 for b, _ in pieces])
        widths = np.concatenate([b[1:] - b[:-1] for b, _ in pieces])
        tables, end_slopes = _arc_length_tables(pieces, stacked, widths, spans, linear, rational, bool(polynomial.all()))
        paths = [cls(breaks, coefficients, *table, polynomial=bool(p)) for (breaks, coefficients), table, p in zip(pieces, tables, polynomial)]
        last = spans.cumsum() - 1
        points, tangents = _ends(stacked, widths, last - spans + 1, last, end_slopes)
        for p, point, tangent in zip(paths, points, tangents):
            p._ends = (point, tangent)
        return paths

    def _homogeneous(self, v: np.ndarray, order: int, lowest: int = 0) -> np.ndarray:
        """(wX, wY, w) at v (n,) and its derivatives from the ``lowest`` up to the ``order``-th: (order + 1 - lowest, n, 3);
        (X, Y) alone, (order + 1 - lowest, n, 2), for a polynomial path (w = 1: not evaluated)."""
        v = np.ascontiguousarray(v, dtype=float)
        if self._evaluated is None:
            self._evaluated = np.ascontiguousarray(self.coefficients[..., :2]) if self.polynomial else self.coefficients
        coefficients = self._evaluated
        if _evaluate is None:  # the public route, for a scipy without PPoly's kernel at the usual place
            if self._evaluator is None:
                self._evaluator = PPoly(coefficients, self.breaks)
            return np.stack([self._evaluator(v, nu=j) for j in range(lowest, order + 1)])
        out = np.empty((order + 1 - lowest, len(v), coefficients.shape[2]))
        for j in range(lowest, order + 1):
            _evaluate(coefficients, self.breaks, v, j, True, out[j - lowest])
        return out

    def ends(self) -> tuple[np.ndarray, np.ndarray]:
        """Points (2, 2) and tangents dC/ds (2, 2) at s = 0 and s = 1, from the end spans'
        coefficients alone (no evaluator is made); computed once."""
        if self._ends is None:
            spans = len(self.breaks) - 1
            s, v = self.s_table, self.v_table
            slopes = np.array([[(v[1] - v[0]) / (s[1] - s[0]), (v[-1] - v[-2]) / (s[-1] - s[-2])]])
            points, tangents = _ends(self.coefficients, self.breaks[1:] - self.breaks[:-1], np.array([0]), np.array([spans - 1]), slopes)
            self._ends = (points[0], tangents[0])
        return self._ends

    def derivatives_at(self, v: np.ndarray, order: int) -> list[np.ndarray]:
        """C(v) and its derivatives dC/dv, d²C/dv² up to ``order`` (≤ 2): a list of (n, 2) arrays."""
        h = self._homogeneous(v, order)
        if self.polynomial:  # w = 1, w' = w'' = 0: the rational quotient rule below gives these, bit for bit
            return list(h)
        w = h[0][:, 2:]
        c = h[0][:, :2] / w
        out = [c]
        if order >= 1:
            d1 = (h[1][:, :2] - c * h[1][:, 2:]) / w
            out.append(d1)
        if order >= 2:
            out.append((h[2][:, :2] - 2 * d1 * h[1][:, 2:] - c * h[2][:, 2:]) / w)
        return out

    def _locate(self, s) -> tuple[np.ndarray, np.ndarray]:
        """Own parameter v (n,) and dv/ds (n,) at arc-length parameters s (n,)."""
        s = np.asarray(s, dtype=float).reshape(-1)
        if self._slope is None:
            self._slope = (self.v_table[1:] - self.v_table[:-1]) / (self.s_table[1:] - self.s_table[:-1])
        slope = self._slope[self.s_table[1:-1].searchsorted(s, side="right")]  # the table piece, 0 .. p - 2
        return np.interp(s, self.s_table, self.v_table), slope

    def parameter(self, s) -> np.ndarray:
        """The path's own parameter v (n,) at arc-length parameters s (n,) (s is held to [0, 1])."""
        return np.interp(np.asarray(s, dtype=float).reshape(-1), self.s_table, self.v_table)

    def arc_parameter(self, v: np.ndarray) -> np.ndarray:
        """Arc-length parameters s (n,) of own parameters v (n,)."""
        return np.interp(v, self.v_table, self.s_table)

    def point(self, s) -> np.ndarray:
        """Positions (n, 2) at s (n,)."""
        return self.derivatives_at(self.parameter(s), 0)[0]

    def tangent(self, s) -> np.ndarray:
        """dC/ds (n, 2) at s (n,)."""
        v, slope = self._locate(s)
        if self.polynomial:  # dC/dv alone
            return self._homogeneous(v, 1, lowest=1)[0] * slope[:, None]
        return self.derivatives_at(v, 1)[1] * slope[:, None]

    def point_and_tangent(self, s) -> tuple[np.ndarray, np.ndarray]:
        """Positions (n, 2) and dC/ds (n, 2) at s (n,), in one pass."""
        v, slope = self._locate(s)
        c, d1 = self.derivatives_at(v, 1)
        return c, d1 * slope[:, None]

    def curvature(self, s) -> np.ndarray:
        """Signed curvature (n,) at s (n,), from the exact first and second derivatives."""
        v, _ = self._locate(s)
        if self.degree < 2:
            return np.zeros(len(v))
        _, d1, d2 = self.derivatives_at(v, 2)
        speed = np.maximum(norms(d1), 1e-300)
        return (d1[:, 0] * d2[:, 1] - d1[:, 1] * d2[:, 0]) / speed**3

    def trimmed(self, start: float, end: float) -> "SplinePath":
        """The piece between arc-length parameters ``start`` < ``end``, run from ``start``, as a path of its own:
        the spans it crosses (the first re-expanded about where it starts), and the arc-length table cut at
        its ends, so that its point(s) is this path's point(start + s (end - start))."""
        v0, v1 = self.parameter(np.array([start, end]))
        last = len(self.breaks) - 2
        first_span = min(max(int(self.breaks.searchsorted(v0, side="right")) - 1, 0), last)
        last_span = min(max(int(self.breaks.searchsorted(v1, side="left")) - 1, first_span), last)
        coefficients = self.coefficients[:, first_span:last_span + 1].copy()
        shift = v0 - self.breaks[first_span]
        if shift != 0.0:  # the first span in powers of (v - v0)
            taylor = _taylor_at_right_ends(coefficients[:, :1], np.array([shift]))
            coefficients[:, 0] = np.stack([taylor[j][0] for j in range(self.degree, -1, -1)])
        breaks = np.concatenate([[v0], self.breaks[first_span + 1:last_span + 1], [v1]])
        inside = (self.s_table > start) & (self.s_table < end)
        s = (np.concatenate([[start], self.s_table[inside], [end]]) - start) / (end - start)
        s[-1] = 1.0
        v = np.concatenate([[v0], self.v_table[inside], [v1]])
        piece = SplinePath(breaks, coefficients, s, v, self.length * (end - start), 0.0, self.polynomial)
        piece.swept_area = piece._table_swept_area()
        return piece

    def _table_swept_area(self) -> float:
        """½∫(x dy − y dx) along the path, by three Gauss-Legendre points on each piece of its arc-length table."""
        v = self.v_table
        middle, half = 0.5 * (v[1:] + v[:-1]), 0.5 * (v[1:] - v[:-1])
        at = (middle[:, None] + half[:, None] * _GAUSS_X[None]).ravel()
        c, d = self.derivatives_at(at, 1)
        integrand = (c[:, 0] * d[:, 1] - c[:, 1] * d[:, 0]).reshape(-1, len(_GAUSS_X))
        return float(0.5 * np.sum(half * (integrand @ _GAUSS_W)))

    def reversed(self) -> "SplinePath":
        """The same curve run backwards, in the parameter v' = -v."""
        return SplinePath.join([self], [True])

    @staticmethod
    def join(paths: list["SplinePath"], flipped: list[bool] | None = None) -> "SplinePath":
        """Paths end to end as one, arc length shared out by their lengths; v runs on without gaps.
        ``flipped[j]``: path j runs backwards in the join (all flipped spans turned in one go)."""
        flipped = [False] * len(paths) if flipped is None else list(flipped)
        pieces = [(p.breaks, p.coefficients) for p in paths]
        tables = [(p.s_table, p.v_table) for p in paths]
        turned = [j for j, f in enumerate(flipped) if f]
        if turned:
            widths = np.concatenate([paths[j].breaks[1:] - paths[j].breaks[:-1] for j in turned])
            backwards = _backwards_spans(_stacked([paths[j].coefficients for j in turned]), widths)
            first = np.array([0] + [len(paths[j].breaks) - 1 for j in turned]).cumsum()
            for n, j in enumerate(turned):
                pieces[j] = (-paths[j].breaks[::-1], backwards[:, first[n]:first[n + 1]][:, ::-1])
                tables[j] = (1.0 - paths[j].s_table[::-1], -paths[j].v_table[::-1])
        if len(paths) == 1:
            (breaks, coefficients), (s, v) = pieces[0], tables[0]
            return SplinePath(breaks, coefficients, s, v, paths[0].length, -paths[0].swept_area if flipped[0] else paths[0].swept_area,
                              paths[0].polynomial)
        lengths = np.array([p.length for p in paths])
        bounds = np.concatenate([[0.0], lengths.cumsum()]) / lengths.sum()
        breaks, coefficients, shifts = _end_to_end(pieces)
        sizes = [len(s) for s, _ in tables]
        owner = np.arange(len(paths)).repeat(sizes)
        s = bounds[owner] + np.concatenate([s for s, _ in tables]) * (bounds[1:] - bounds[:-1])[owner]
        v = np.concatenate([v for _, v in tables]) + shifts[owner]
        keep = np.concatenate([[True], s[1:] > s[:-1]])
        keep[np.array(sizes).cumsum()[:-1]] = False  # a junction is already the last entry of the path before
        s, v = s[keep], v[keep]
        s[-1] = 1.0
        area = sum(-p.swept_area if f else p.swept_area for p, f in zip(paths, flipped))
        joined = SplinePath(breaks, coefficients, s, v, float(lengths.sum()), float(area), all(p.polynomial for p in paths))
        joined.member_shifts = shifts
        return joined


def _taylor_at_right_ends(coefficients: np.ndarray, widths: np.ndarray) -> list[np.ndarray]:
    """Taylor coefficients of (wX, wY, w) about the right end of each span, from that span's own
    polynomial (its left limit there): coefficients (k + 1, m, 3), span widths (m,) -> a list of
    k + 1 arrays (m, 3), the j-th derivative over j! for j = 0 .. k."""
    degree = coefficients.shape[0] - 1
    h = widths[:, None]
    values = [coefficients[0]] + list(np.zeros((degree,) + coefficients.shape[1:]))
    for row in coefficients[1:]:  # Horner with all derivatives (the j-th comes out divided by j!)
        for j in range(degree, 0, -1):
            values[j] = values[j] * h + values[j - 1]
        values[0] = values[0] * h + row
    return values


def _backwards_spans(coefficients: np.ndarray, widths: np.ndarray) -> np.ndarray:
    """Coefficients (k + 1, m, 3) of each span run backwards in v' = -v, in powers of (v' - its new
    start, -right end), spans in their original order."""
    taylor = _taylor_at_right_ends(coefficients, widths)  # powers of (v - right end) = -(v' - new start)
    degree = coefficients.shape[0] - 1
    return np.stack([taylor[j] * (-1.0) ** j for j in range(degree, -1, -1)])


def _ends(coefficients: np.ndarray, widths: np.ndarray, first: np.ndarray, last: np.ndarray,
          slopes: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Points (p, 2, 2) and tangents dC/ds (p, 2, 2) at both ends of p paths, path j being spans
    first[j] .. last[j] of coefficients (k + 1, s, 3) with widths (s,); slopes (p, 2): dv/ds of
    each at s = 0 and s = 1. From the end spans alone."""
    end = _taylor_at_right_ends(coefficients[:, last], widths[last])
    homogeneous = np.concatenate([coefficients[-1, first, None], end[0][:, None]], axis=1)  # (p, 2, 3): at the start, at the end
    derivative = np.concatenate([coefficients[-2, first, None], end[1][:, None]], axis=1)  # degree >= 1
    w = homogeneous[:, :, 2:]
    points = homogeneous[:, :, :2] / w
    tangents = (derivative[:, :, :2] - points * derivative[:, :, 2:]) / w * slopes[:, :, None]
    return points, tangents


def _stacked(coefficients: list[np.ndarray]) -> np.ndarray:
    """Span coefficients (k_j + 1, m_j, 3) of several paths side by side, (k + 1, Σ m_j, 3), the lower
    degrees padded with leading zeros (a polynomial of degree k_j is one of degree k)."""
    degree = max(c.shape[0] for c in coefficients) - 1
    if all(c.shape[0] == degree + 1 for c in coefficients):
        return np.concatenate(coefficients, axis=1)
    return np.concatenate([np.concatenate([np.zeros((degree + 1 - c.shape[0],) + c.shape[1:]), c]) for c in coefficients], axis=1)


def _all_spans(splines: list[tuple]) -> list[tuple[np.ndarray, np.ndarray]]:
    """Breaks (m + 1,) and power coefficients (k + 1, m, 3) of each B-spline (knots, homogeneous
    (n, 3), degree, v_range): the one-span Bézier ones of each degree in one matrix product."""
    out: list = [None] * len(splines)
    one_span: dict[int, list[int]] = {}
    for j, spline in enumerate(splines):
        if _is_one_bezier_span(*spline):
            one_span.setdefault(spline[2], []).append(j)
        else:
            out[j] = _spans(*spline)
    for indices in one_span.values():
        segments = np.stack([splines[j][1] for j in indices])  # (e, k + 1, 3)
        ranges = np.array([splines[j][3] for j in indices], dtype=float)  # (e, 2)
        coefficients = _bezier_power(segments, ranges[:, 1] - ranges[:, 0])  # (k + 1, e, 3)
        for n, j in enumerate(indices):
            out[j] = (ranges[n], coefficients[:, n:n + 1])
    return out


def _spans(knots: np.ndarray, homogeneous: np.ndarray, degree: int, v_range: tuple[float, float]) -> tuple[np.ndarray, np.ndarray]:
    """Breaks (m + 1,) and power coefficients (k + 1, m, 3) of a B-spline on v_range."""
    v0, v1 = v_range
    inner = knots[(knots > v0) & (knots < v1)]
    breaks = np.concatenate([[v0], inner, [v1]])
    if len(breaks) > 2:
        breaks = breaks[np.concatenate([[True], breaks[1:] > breaks[:-1]])]
    coefficients = bezier_coefficients(knots, homogeneous, degree, breaks)
    if coefficients is None:
        coefficients = span_coefficients(knots, homogeneous, degree, breaks)
    return breaks, coefficients


def _end_to_end(pieces: list[tuple[np.ndarray, np.ndarray]]) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Several (breaks, coefficients) as one piecewise polynomial whose parameter runs on from one
    to the next: its breaks, its coefficients (padded to the highest degree) and the shift (p,)
    added to each one's own parameter."""
    starts = np.array([b[0] for b, _ in pieces])
    widths = np.array([b[-1] for b, _ in pieces]) - starts
    shifts = np.concatenate([[0.0], widths.cumsum()[:-1]]) - starts
    breaks = np.concatenate([[0.0]] + [b[1:] + shift for (b, _), shift in zip(pieces, shifts)])
    return breaks, _stacked([c for _, c in pieces]), shifts


def _arc_length_tables(pieces: list[tuple[np.ndarray, np.ndarray]], coefficients: np.ndarray, widths: np.ndarray,
                       spans: np.ndarray, linear: np.ndarray, rational: np.ndarray,
                       polynomial: bool = False) -> tuple[list[tuple], np.ndarray]:
    """(s_table, v_table, length, swept_area) of each of several (breaks, coefficients), integrated
    in one go, and the slopes dv/ds (c, 2) of each table's first and last piece; coefficients
    (k + 1, s, 3) and widths (s,) of all their spans side by side (:func:`_stacked`), spans (c,):
    how many each has.

    A polyline (``linear``) gets the exact table at its breaks; any other curve a few
    Gauss-Legendre pieces per span: 16 a span (64 for a ``rational`` one), fewer for a
    curve of over 512 spans (about 8192 pieces for it then, at least one a span).
    """
    most = np.where(rational, _RATIONAL_PIECES_PER_SPAN, _PIECES_PER_SPAN)
    per_span = np.where(linear, 1, np.minimum(np.maximum(_TABLE_PIECES // np.maximum(spans, 1), 1), most))
    count = per_span.repeat(spans)  # pieces in each span, all spans end to end (s,)
    span = np.arange(len(count)).repeat(count)
    fraction = (np.arange(len(span)) - (count.cumsum() - count).repeat(count)) / count[span]
    own_starts = np.concatenate([own[:-1] for own, _ in pieces])  # span starts in each curve's own parameter
    first = np.concatenate([[0], (per_span * spans).cumsum()])  # first piece of each curve; (c + 1,)
    a_own = own_starts[span] + fraction * widths[span]  # piece starts, own parameter (exact at span starts)
    piece_length, piece_area = _piece_integrals(coefficients, widths, count, polynomial)
    arc = np.concatenate([[0.0], piece_length.cumsum()])
    swept = np.concatenate([[0.0], piece_area.cumsum()])
    lengths = arc[first[1:]] - arc[first[:-1]]
    if not (lengths > 0).all():
        raise GeometryError("a B-spline edge has zero length")
    # each curve's table: its piece starts, then its end (the next curve's first piece starts there too)
    curves = len(pieces)
    pieces_of = first[1:] - first[:-1]
    owner = np.arange(curves).repeat(pieces_of + 1)  # (P + c,)
    ends = first[1:] + np.arange(curves)  # where each curve's end entry goes
    starts = np.arange(first[-1]) + np.arange(curves).repeat(pieces_of)  # ... and each piece's start
    v, along = np.empty(len(owner)), np.empty(len(owner))
    v[starts], v[ends] = a_own, [own[-1] for own, _ in pieces]
    along[starts], along[ends] = arc[:-1], arc[first[1:]]
    s = (along - arc[first[:-1]][owner]) / lengths[owner]
    keep = np.concatenate([[True], (s[1:] - s[:-1] > 1e-15) | (owner[1:] != owner[:-1])])
    bounds = np.concatenate([[0], np.bincount(owner[keep], minlength=curves).cumsum()])
    s, v = s[keep], v[keep]
    areas = swept[first[1:]] - swept[first[:-1]]
    outer = np.column_stack([bounds[:-1], bounds[1:] - 2])  # (c, 2): first and last piece of each table
    slopes = (v[outer + 1] - v[outer]) / (s[outer + 1] - s[outer])
    return [(s[bounds[j]:bounds[j + 1]], v[bounds[j]:bounds[j + 1]], float(lengths[j]), float(areas[j])) for j in range(curves)], slopes


def _distinct(values: np.ndarray) -> np.ndarray:
    """The distinct values of an integer array (n,), ascending (most often there is one)."""
    lo, hi = values.min(), values.max()
    return np.array([lo]) if lo == hi else np.unique(values)


def _piece_integrals(coefficients: np.ndarray, widths: np.ndarray, count: np.ndarray,
                     polynomial: bool = False) -> tuple[np.ndarray, np.ndarray]:
    """Arc length (P,) and swept area ½∫(x dy − y dx) (P,) of every piece, when span i (of
    coefficients (k + 1, s, 3), widths (s,)) is cut into count[i] equal pieces, in span order.

    Three Gauss-Legendre points a piece. They sit at the same fractions of every span with the
    same count, so (wX, wY, w) and its derivative there are one matrix product per count.
    """
    k = coefficients.shape[0] - 1
    powers = np.arange(k, -1, -1.0)  # of row j, in powers of the fraction of the span
    first = np.concatenate([[0], count.cumsum()])
    length, area = np.empty(first[-1]), np.empty(first[-1])
    for q in _distinct(count):
        spans = (count == q).nonzero()[0]
        h = widths[spans]
        fraction = ((np.arange(q)[:, None] + 0.5 * (1.0 + _GAUSS_X)[None, :]) / q).ravel()  # (3q,), inside (0, 1)
        value_basis = fraction[:, None] ** powers  # (3q, k + 1)
        slope_basis = powers * fraction[:, None] ** np.maximum(powers - 1.0, 0.0)
        scaled = (coefficients[:, spans] * (h[:, None] ** powers).T[:, :, None]).reshape(k + 1, -1)
        values = (value_basis @ scaled).reshape(3 * q, len(spans), 3)
        slopes = (slope_basis @ scaled).reshape(3 * q, len(spans), 3) / h[:, None]
        if polynomial:  # w = 1: the quotients below would give these, bit for bit
            x, y, dx, dy = values[:, :, 0], values[:, :, 1], slopes[:, :, 0], slopes[:, :, 1]
        else:
            w = values[:, :, 2]
            x, y = values[:, :, 0] / w, values[:, :, 1] / w
            dx, dy = (slopes[:, :, 0] - x * slopes[:, :, 2]) / w, (slopes[:, :, 1] - y * slopes[:, :, 2]) / w
        half = 0.5 * h / q  # (g,): half a piece
        at = first[spans] + np.arange(q)[:, None]  # (q, g): where the pieces go
        length[at] = half * np.einsum("pns,n->ps", np.sqrt(dx * dx + dy * dy).reshape(q, 3, -1), _GAUSS_W)
        area[at] = 0.5 * half * np.einsum("pns,n->ps", (x * dy - y * dx).reshape(q, 3, -1), _GAUSS_W)
    return length, area
