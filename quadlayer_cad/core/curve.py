"""Curves: the one geometric interface the core sees.

A :class:`Curve` is parametrised by normalised arc length ``s`` in ``[0, 1]``
and evaluates vectorised::

    point(s)    (n,) -> (n, 2)   position
    tangent(s)  (n,) -> (n, 2)   dC/ds, exact (|dC/ds| is about ``length``)
    curvature(s) (n,) -> (n,)    signed curvature (> 0 turning left)
    locate(p)   (n, 2) -> (n,)   parameter of the closest point
    native_parameter(s)          parameter in the source geometry (the tie-back)

Concrete curves here: :class:`PolylineCurve`, :class:`CurveChain` (curves end
to end), :class:`ReversedCurve` and :class:`TrimmedCurve` (a piece of a curve). Exact B-splines (what CAD edges become)
live in :mod:`quadlayer_cad.core.bspline`.
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from itertools import chain

import numpy as np
from scipy.spatial import cKDTree

from ..errors import GeometryError
from .planar import norms, turn_degrees
from .spline_path import SplinePath
from .tolerance import MODEL_TOLERANCE

__all__ = ["Curve", "PolylineCurve", "CurveChain", "ReversedCurve", "TrimmedCurve", "as_curve", "merged_parameters", "project_on_polyline", "newton_located"]

_LOCATE_NEWTON_STEPS = 4
SHARP_DEGREES = 30.0  #: a polyline vertex turning by this much is a kink, whatever its neighbours do
ISOLATED = 3.0  #: ... and so is one turning by over this many times as much as each neighbour
_LINE = ("line",)
_NO_KINKS = (np.zeros(0), np.zeros(0))
_NO_KINKS[0].setflags(write=False)
_NO_KINKS[1].setflags(write=False)


def _as_parameters(s) -> np.ndarray:
    return np.atleast_1d(np.asarray(s, dtype=float))


def merged_parameters(*parts: np.ndarray) -> np.ndarray:
    """Sorted union (m,) of parameter arrays (one sort; faster than np.unique on floats)."""
    merged = np.sort(np.concatenate(parts))
    return merged[np.concatenate([[True], merged[1:] > merged[:-1]])]


class Curve(ABC):
    """A planar curve parametrised by normalised arc length s in [0, 1]."""

    length: float
    path: "SplinePath | None" = None
    """The curve as one numpy-evaluated spline path, where it is (piecewise) a B-spline; else None."""

    @abstractmethod
    def point(self, s: np.ndarray) -> np.ndarray:
        """Positions at parameters ``s`` (n,) -> (n, 2)."""

    @abstractmethod
    def tangent(self, s: np.ndarray) -> np.ndarray:
        """Exact derivative dC/ds at ``s`` (n,) -> (n, 2)."""

    @abstractmethod
    def sample_parameters(self) -> np.ndarray:
        """Parameters (m,) that resolve the curve's shape (for searches)."""

    def curvature(self, s: np.ndarray) -> np.ndarray:
        """Signed curvature (n,) at ``s`` (n,); by default from differences of the exact tangent."""
        s = _as_parameters(s)
        h = 1e-6
        lo, hi = np.clip(s - h, 0.0, 1.0), np.clip(s + h, 0.0, 1.0)
        t = self.tangent(s)
        dt = (self.tangent(hi) - self.tangent(lo)) / np.maximum(hi - lo, 1e-300)[:, None]
        speed = np.maximum(np.linalg.norm(t, axis=1), 1e-300)
        return (t[:, 0] * dt[:, 1] - t[:, 1] * dt[:, 0]) / speed**3

    def point_and_tangent(self, s: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """:meth:`point` and :meth:`tangent` at ``s`` (n,): two (n, 2) arrays, in one pass where it can."""
        if self.path is not None:
            return self.path.point_and_tangent(s)
        return self.point(s), self.tangent(s)

    def ends(self) -> tuple[np.ndarray, np.ndarray]:
        """Points (2, 2) and tangents dC/ds (2, 2) at s = 0 and s = 1 (computed once: a curve does not change)."""
        cached = self.__dict__.get("_ends")
        if cached is None:
            s = np.array([0.0, 1.0])
            cached = self.__dict__["_ends"] = self.path.ends() if self.path is not None else (self.point(s), self.tangent(s))
        return cached

    def swept_area(self) -> float:
        """½∫(x dy − y dx) along the curve: a closed loop of curves encloses the sum of theirs
        (> 0 when it runs counter-clockwise). Exact on the path where there is one, else that of
        the polyline through the sample parameters and 65 even ones (exact for a polyline)."""
        if self.path is not None:
            return self.path.swept_area
        return self._polyline_swept_area()

    def _polyline_swept_area(self) -> float:
        """:meth:`swept_area` of the polyline through the sample parameters and 65 even ones."""
        p = self.point(merged_parameters(self.sample_parameters(), np.linspace(0.0, 1.0, 65)))
        return 0.5 * float(np.sum(p[:-1, 0] * p[1:, 1] - p[1:, 0] * p[:-1, 1]))

    @property
    def closed(self) -> bool:
        ends = self.ends()[0]
        return bool(np.linalg.norm(ends[1] - ends[0]) <= MODEL_TOLERANCE * max(self.length, 1e-300))

    def native_parameter(self, s: np.ndarray) -> np.ndarray:
        """Parameter of the source geometry at ``s`` (n,) -> (n,); s itself by default."""
        return _as_parameters(s)

    def native_point(self, t: np.ndarray) -> np.ndarray:
        """Points (n, 2) at native parameters t (n,): the tie-back read backwards, so that a node's
        tagged parameter can be checked against its position. s itself by default."""
        return self.point(t)

    def native_range(self) -> tuple[float, float]:
        """The native parameters at s = 0 and s = 1."""
        t = self.native_parameter(np.array([0.0, 1.0]))
        return float(t[0]), float(t[1])

    def native_form(self) -> tuple | None:
        """:meth:`native_point` in closed form, so that many curves evaluate in one pass: ("line",)
        for a straight curve whose native parameter runs linearly along it, ("circle", centre (2,),
        x axis (2,), y axis (2,), radius) for centre + radius (cos t x + sin t y), or None."""
        return None

    def kinks(self, degrees: float) -> tuple[np.ndarray, np.ndarray]:
        """Parameters (k,) of the interior points where the curve turns by ``degrees`` or more at
        once, and the signed turn there (k,) in degrees (> 0 to the left). Smooth curves have none."""
        return _NO_KINKS

    def reversed(self) -> "Curve":
        """The same curve run from its end to its start."""
        return ReversedCurve(self)

    def polyline(self) -> np.ndarray:
        """Points (m, 2) at :meth:`sample_parameters` (computed once)."""
        cached = self.__dict__.get("_polyline")
        if cached is None:
            cached = self.point(self.sample_parameters())
            self.__dict__["_polyline"] = cached
        return cached

    def _polyline_index(self) -> "PolylineIndex":
        """The closest-point search on :meth:`polyline` (made once)."""
        cached = self.__dict__.get("_index")
        if cached is None:
            cached = PolylineIndex(self.polyline(), self.sample_parameters())
            self.__dict__["_index"] = cached
        return cached

    def locate(self, points: np.ndarray, refine: bool = True) -> np.ndarray:
        """Parameter (n,) of the closest curve point to each of ``points`` (n, 2).

        A nearest-sample search on the polyline of :meth:`sample_parameters`,
        refined by Gauss-Newton steps on the exact curve unless ``refine`` is False.
        """
        points = np.atleast_2d(np.asarray(points, dtype=float))
        if not refine:
            return project_on_polyline(self.polyline(), self.sample_parameters(), points, 1)
        return newton_located(self, points, self._polyline_index().closest(points))


def newton_located(curve: Curve, points: np.ndarray, s: np.ndarray, steps: int = _LOCATE_NEWTON_STEPS) -> np.ndarray:
    """Parameters s (n,) on ``curve`` of points (n, 2) moved by up to ``steps`` Gauss-Newton steps toward their closest
    curve points (held to [0, 1]); the steps stop where one changes nothing (so would the next: the same numbers)."""
    for _ in range(steps):  # (two columns written out, clipped by minimum and maximum: this runs for a few points at a time)
        at, d = curve.point_and_tangent(s)
        off = points - at
        stepped = s + (off[:, 0] * d[:, 0] + off[:, 1] * d[:, 1]) / (d[:, 0] * d[:, 0] + d[:, 1] * d[:, 1])
        stepped = np.minimum(np.maximum(stepped, 0.0), 1.0)
        if (stepped == s).all():
            break
        s = stepped
    return s


def _evenly_split(vertices: np.ndarray, grid: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The polyline with its long segments split so that none is over twice the median length
    (so that the search radius of :class:`PolylineIndex`, which grows with the longest
    segment, stays small)."""
    length = norms(vertices[1:] - vertices[:-1])
    if len(length) == 0:
        return vertices, grid
    pieces = np.ceil(length / max(2.0 * float(np.median(length)), 1e-300)).astype(np.int64)
    if pieces.max() <= 1:
        return vertices, grid
    segment = np.repeat(np.arange(len(length)), pieces)
    t = (np.arange(len(segment)) - np.repeat(np.cumsum(pieces) - pieces, pieces)) / pieces[segment]
    split_vertices = np.concatenate([vertices[segment] + t[:, None] * (vertices[segment + 1] - vertices[segment]), vertices[-1:]])
    split_grid = np.concatenate([grid[segment] + t * (grid[segment + 1] - grid[segment]), grid[-1:]])
    return split_vertices, split_grid


def project_on_polyline(vertices: np.ndarray, grid: np.ndarray, points: np.ndarray, neighbours: int = 3) -> np.ndarray:
    """Parameter of the closest polyline point, interpolated on ``grid``.

    vertices (m, 2) at parameters grid (m,); points (n, 2) -> (n,).
    The closest point is searched on the segments next to the ``neighbours`` nearest
    vertices: fast, but where the polyline comes back close to itself the true closest
    segment can be missed; :class:`PolylineIndex` is exact.
    """
    m = len(vertices)
    k = min(neighbours, m)
    _, near = cKDTree(vertices).query(points, k=k)
    near = near.reshape(len(points), k)
    i = np.concatenate([near - 1, near], axis=1).clip(0, m - 2)  # (n, 2k): the segments starting there
    a, ab = vertices[i], vertices[i + 1] - vertices[i]  # (n, 2k, 2)
    offset = points[:, None, :] - a
    t = ((offset * ab).sum(axis=2) / np.maximum((ab * ab).sum(axis=2), 1e-300)).clip(0.0, 1.0)  # (n, 2k)
    best = norms(offset - t[..., None] * ab).argmin(axis=1)  # the first of the closest
    i, t = i[np.arange(len(points)), best], t[np.arange(len(points)), best]
    return grid[i] + t * (grid[i + 1] - grid[i])


_BRUTE_FORCE = 4096
"""Up to this many (point, segment) pairs, every segment is checked against every point (no search trees)."""


def closest_on_segments(vertices: np.ndarray, grid: np.ndarray, points: np.ndarray) -> np.ndarray:
    """Parameters (n,) of the closest points of the polyline (vertices (m, 2) at parameters grid (m,)) to a few points
    (n, 2): every segment against every point at once."""
    a, ab = vertices[:-1], np.diff(vertices, axis=0)  # (m - 1, 2)
    offset = points[:, None, :] - a[None]  # (n, m - 1, 2)
    f = np.clip(np.einsum("nmi,mi->nm", offset, ab) / np.maximum(np.einsum("mi,mi->m", ab, ab), 1e-300), 0.0, 1.0)
    k = norms(offset - f[..., None] * ab[None]).argmin(axis=1)
    rows = np.arange(len(points))
    return grid[k] + f[rows, k] * (grid[k + 1] - grid[k])


class PolylineIndex:
    """The closest-point search on a polyline, its search trees built once (a curve keeps one for its sample polyline).

    vertices (m, 2) at parameters grid (m,). For a few points on a short polyline, every segment is checked
    (:func:`closest_on_segments`). Otherwise the nearest vertex, at distance r, bounds the answer; every
    segment that could hold a closer point has its midpoint within r + (longest segment) / 2, and all of
    those are checked.
    """

    def __init__(self, vertices: np.ndarray, grid: np.ndarray):
        self.vertices, self.grid = vertices, grid
        self._trees = None

    def _built(self) -> tuple:
        if self._trees is None:
            vertices, grid = _evenly_split(self.vertices, self.grid)
            a, b = vertices[:-1], vertices[1:]
            self._trees = (grid, a, b, cKDTree(vertices), cKDTree(0.5 * (a + b)), 0.5 * float(norms(b - a).max()) * (1 + 1e-9))
        return self._trees

    def closest(self, points: np.ndarray) -> np.ndarray:
        """Parameter (n,) of the closest polyline point to each of ``points`` (n, 2)."""
        if len(points) * len(self.vertices) <= _BRUTE_FORCE:
            return closest_on_segments(self.vertices, self.grid, points)
        grid, a, b, vertex_tree, middle_tree, half = self._built()
        reach = vertex_tree.query(points, k=1)[0] + half
        candidates = middle_tree.query_ball_point(points, reach)
        counts = np.fromiter(map(len, candidates), np.int64, len(points))
        segment = np.fromiter(chain.from_iterable(candidates), np.int64, int(counts.sum()))
        owner = np.repeat(np.arange(len(points)), counts)
        ab = b[segment] - a[segment]
        offset = points[owner] - a[segment]
        t = np.clip(np.einsum("ij,ij->i", offset, ab) / np.maximum(np.einsum("ij,ij->i", ab, ab), 1e-300), 0.0, 1.0)
        distance = norms(offset - t[:, None] * ab)
        order = np.lexsort((distance, owner))
        first = order[np.concatenate([[0], np.cumsum(counts)[:-1]])]
        return grid[segment[first]] + t[first] * (grid[segment[first] + 1] - grid[segment[first]])


class PolylineCurve(Curve):
    """A polyline through ``points`` (n, 2), n >= 2, parametrised by arc length."""

    def __init__(self, points: np.ndarray):
        points = np.asarray(points, dtype=float)
        if points.ndim != 2 or points.shape[1] != 2 or len(points) < 2:
            raise GeometryError(f"a polyline needs an (n, 2) array with n >= 2; got shape {points.shape}")
        if not np.all(np.isfinite(points)):
            raise GeometryError("a polyline's points must be finite; got NaN or inf")
        seg = np.linalg.norm(np.diff(points, axis=0), axis=1)
        keep = np.concatenate([[True], seg > 1e-14 * max(seg.sum(), 1e-300)])
        points, seg = points[keep], seg[keep[1:]]
        if len(points) < 2 or seg.sum() <= 0:
            raise GeometryError("a polyline has zero length: all its points coincide")
        self.points = points
        cumulative = np.concatenate([[0.0], np.cumsum(seg)])
        self.length = float(cumulative[-1])
        self._s = cumulative / self.length

    def sample_parameters(self) -> np.ndarray:
        return self._s

    def native_form(self) -> tuple | None:
        return _LINE if len(self.points) == 2 else None

    def _segment(self, s: np.ndarray) -> np.ndarray:
        return np.clip(np.searchsorted(self._s, s, side="right") - 1, 0, len(self._s) - 2)

    def point(self, s: np.ndarray) -> np.ndarray:
        s = _as_parameters(s)
        i = self._segment(s)
        t = (s - self._s[i]) / (self._s[i + 1] - self._s[i])
        return self.points[i] + t[:, None] * (self.points[i + 1] - self.points[i])

    def tangent(self, s: np.ndarray) -> np.ndarray:
        i = self._segment(_as_parameters(s))
        return (self.points[i + 1] - self.points[i]) / (self._s[i + 1] - self._s[i])[:, None]

    def locate(self, points: np.ndarray, refine: bool = True) -> np.ndarray:
        points = np.atleast_2d(np.asarray(points, dtype=float))
        return self._polyline_index().closest(points) if refine else project_on_polyline(self.points, self._s, points, 1)

    def kinks(self, degrees: float) -> tuple[np.ndarray, np.ndarray]:
        """The vertices that turn by ``degrees`` or more and either by :data:`SHARP_DEGREES` or more or
        by over :data:`ISOLATED` times as much as each neighbouring vertex: a smooth curve drawn as a
        polyline turns about as much at every vertex, and none of those is a kink."""
        d = self.points[1:] - self.points[:-1]
        turn = turn_degrees(d[:-1], d[1:])  # (k - 2,): at each interior vertex
        size = np.abs(turn)
        around = np.maximum(np.concatenate([[0.0], size[:-1]]), np.concatenate([size[1:], [0.0]]))
        sharp = ((size >= degrees) & ((size >= SHARP_DEGREES) | (size > ISOLATED * around))).nonzero()[0]
        return self._s[1:-1][sharp], turn[sharp]

    def curvature(self, s: np.ndarray) -> np.ndarray:
        """Discrete curvature: turning angle at each vertex over the mean of its two segments, interpolated."""
        d = np.diff(self.points, axis=0)
        heading = np.unwrap(np.arctan2(d[:, 1], d[:, 0]))
        lengths = np.diff(self._s) * self.length
        at_vertices = np.concatenate([[0.0], np.diff(heading) / (0.5 * (lengths[1:] + lengths[:-1])), [0.0]])
        if len(at_vertices) > 2:
            at_vertices[0], at_vertices[-1] = at_vertices[1], at_vertices[-2]
        return np.interp(_as_parameters(s), self._s, at_vertices)


class ReversedCurve(Curve):
    """``curve`` run backwards: point(s) = curve.point(1 - s)."""

    def __init__(self, curve: Curve):
        self.curve = curve
        self.length = curve.length
        self._path: SplinePath | None = None

    @property
    def path(self) -> SplinePath | None:
        """The reversed path of ``curve`` (made when first asked for)."""
        if self._path is None and self.curve.path is not None:
            self._path = self.curve.path.reversed()
        return self._path

    def ends(self):
        points, tangents = self.curve.ends()
        return points[::-1], -tangents[::-1]

    def swept_area(self) -> float:
        return -self.curve.swept_area()

    def point_and_tangent(self, s):
        points, tangents = self.curve.point_and_tangent(1.0 - _as_parameters(s))
        return points, -tangents

    def point(self, s):
        return self.curve.point(1.0 - _as_parameters(s))

    def tangent(self, s):
        return -self.curve.tangent(1.0 - _as_parameters(s))

    def sample_parameters(self):
        return (1.0 - self.curve.sample_parameters())[::-1]

    def native_parameter(self, s):
        return self.curve.native_parameter(1.0 - _as_parameters(s))

    def native_point(self, t):
        return self.curve.native_point(t)

    def native_range(self) -> tuple[float, float]:
        return self.curve.native_range()[::-1]

    def native_form(self) -> tuple | None:
        return self.curve.native_form()

    def kinks(self, degrees: float):
        s, turn = self.curve.kinks(degrees)
        return ((1.0 - s)[::-1], -turn[::-1]) if len(s) else _NO_KINKS

    def curvature(self, s):
        return -self.curve.curvature(1.0 - _as_parameters(s))

    def locate(self, points, refine: bool = True):
        return 1.0 - self.curve.locate(points, refine)

    def reversed(self) -> Curve:
        return self.curve


class TrimmedCurve(Curve):
    """The piece of ``curve`` between its parameters ``start`` < ``end``, run from ``start``: point(s) =
    curve.point(start + s (end - start)). Its native parameters are the curve's own, so nodes on a piece
    of a CAD edge are tied back to that edge."""

    def __init__(self, curve: Curve, start: float, end: float):
        if not 0.0 <= start < end <= 1.0:
            raise GeometryError(f"a trimmed curve needs 0 <= start < end <= 1; got start={start!r}, end={end!r}")
        self.curve, self.start, self.end = curve, float(start), float(end)
        self.length = curve.length * (self.end - self.start)
        self._path: SplinePath | None = None

    @property
    def path(self) -> SplinePath | None:
        """The trimmed path of ``curve`` (made when first asked for, as a chain of trimmed curves joins their
        paths into one); the piece itself is evaluated on ``curve``."""
        if self._path is None and self.curve.path is not None:
            self._path = self.curve.path.trimmed(self.start, self.end)
        return self._path

    def point_and_tangent(self, s):
        return self.point(s), self.tangent(s)

    def ends(self):
        cached = self.__dict__.get("_ends")
        if cached is None:
            s = np.array([0.0, 1.0])
            cached = self.__dict__["_ends"] = (self.point(s), self.tangent(s))
        return cached

    def _outer(self, s) -> np.ndarray:
        return self.start + _as_parameters(s) * (self.end - self.start)

    def swept_area(self) -> float:
        cached = self.__dict__.get("_swept")
        if cached is None:
            if self.native_form() == _LINE:  # exact from the ends
                (x0, y0), (x1, y1) = self.ends()[0]
                cached = 0.5 * (x0 * y1 - x1 * y0)
            else:
                cached = self._polyline_swept_area()
            self.__dict__["_swept"] = cached
        return cached

    def point(self, s):
        return self.curve.point(self._outer(s))

    def tangent(self, s):
        return self.curve.tangent(self._outer(s)) * (self.end - self.start)

    def curvature(self, s):
        return self.curve.curvature(self._outer(s))

    def sample_parameters(self):
        inner = self.curve.sample_parameters()
        inner = inner[(inner > self.start) & (inner < self.end)]
        return merged_parameters((inner - self.start) / (self.end - self.start), np.array([0.0, 1.0]))

    def native_parameter(self, s):
        return self.curve.native_parameter(self._outer(s))

    def native_point(self, t):
        return self.curve.native_point(t)

    def native_form(self) -> tuple | None:
        return self.curve.native_form()

    def kinks(self, degrees: float):
        s, turn = self.curve.kinks(degrees)
        inside = (s > self.start) & (s < self.end)
        return ((s[inside] - self.start) / (self.end - self.start), turn[inside]) if inside.any() else _NO_KINKS

    def locate(self, points, refine: bool = True):
        return ((self.curve.locate(points, refine) - self.start) / (self.end - self.start)).clip(0.0, 1.0)


class CurveChain(Curve):
    """Several curves joined end to end, as the sides of a filleted profile are.

    The chain's arc length is the sum of its members'; :meth:`member` maps a
    chain parameter to (member index, member parameter).
    """

    def __init__(self, curves: list[Curve], gap_tolerance: float = 1e-7):
        if not curves:
            raise GeometryError("a curve chain needs at least one curve; got none")
        self.curves = list(curves)
        if not all(isinstance(c, Curve) for c in self.curves):
            bad = next(c for c in self.curves if not isinstance(c, Curve))
            raise GeometryError(f"a curve chain joins Curves; got a {type(bad).__name__}")
        lengths = np.array([c.length for c in self.curves])
        self.length = float(lengths.sum())
        self.bounds = np.concatenate([[0.0], lengths.cumsum()]) / self.length
        ends = np.array([c.ends()[0] for c in self.curves])  # (m, 2, 2): start and end of each
        gaps = norms(ends[:-1, 1] - ends[1:, 0])
        if (gaps > gap_tolerance * self.length).any():
            k = int(np.argmax(gaps > gap_tolerance * self.length))
            raise GeometryError(
                f"the chain is open between curves {k} and {k + 1}: their ends are {gaps[k]:.3g} apart; "
                "expected curves joined end to end"
            )
        # each member as (its own curve, whether reversed): a reversed member joins as its curve's path
        # flipped (no reversed path is made for it), and its tie-back reads that curve's parameter
        self._own = [(c.curve, True) if isinstance(c, ReversedCurve) else (c, False) for c in self.curves]
        self._flipped = np.array([flipped for _, flipped in self._own])  # (m,) bool
        self._path: SplinePath | None = None

    @property
    def path(self) -> SplinePath | None:
        """The members' paths joined into one (made when first asked for: a chain made only to be cut, or whose
        ends alone are read, never joins them); None where a member has none."""
        if self._path is None and all(c.path is not None for c, _ in self._own):
            self._path = SplinePath.join([c.path for c, _ in self._own], list(self._flipped))
        return self._path

    def member(self, s: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Member index (n,) int64 and member parameter (n,) for chain parameters s (n,)."""
        s = _as_parameters(s)
        k = (self.bounds.searchsorted(s, side="right") - 1).clip(0, len(self.curves) - 1)
        local = (s - self.bounds[k]) / (self.bounds[k + 1] - self.bounds[k])
        return k.astype(np.int64), local.clip(0.0, 1.0)

    def _each_member(self, s, evaluate) -> np.ndarray:
        k, local = self.member(s)
        out = None
        for j in np.unique(k):
            mask = k == j
            values = evaluate(j, local[mask])
            if out is None:
                out = np.empty((len(k),) + values.shape[1:])
            out[mask] = values
        return evaluate(0, local[:0]) if out is None else out  # no parameters: an empty array of the member's kind

    def point(self, s):
        if self.path is not None:
            return self.path.point(s)
        return self._each_member(s, lambda j, t: self.curves[j].point(t))

    def tangent(self, s):
        if self.path is not None:
            return self.path.tangent(s)
        scale = 1.0 / np.diff(self.bounds)
        return self._each_member(s, lambda j, t: self.curves[j].tangent(t) * scale[j])

    def native_parameter(self, s):
        own = self._own
        if self.path is None or not all(hasattr(c, "native_from_spline") for c, _ in own):
            return self._each_member(s, lambda j, t: self.curves[j].native_parameter(t))
        # B-spline members: their spline parameters from the joined path's, in one pass
        s = _as_parameters(s)
        k, _ = self.member(s)
        v = self.path.parameter(s)
        shift = self.path.member_shifts[k]
        u = np.where(self._flipped[k], shift - v, v - shift)
        points = self.path.point(s)
        out = np.empty(len(s))
        for j in np.bincount(k).nonzero()[0]:  # the members present, in order
            mask = k == j
            out[mask] = own[j][0].native_from_spline(u[mask], points[mask])
        return out

    def native_point(self, t):
        raise TypeError("a chain's native parameters are its members' own: ask the member (CurveChain.curves[k])")

    def swept_area(self) -> float:
        return float(sum(c.swept_area() for c in self.curves))

    def curvature(self, s):
        if self.path is not None:
            return self.path.curvature(s)
        return self._each_member(s, lambda j, t: self.curves[j].curvature(t))

    def sample_parameters(self):
        if self.path is not None:  # the joined arc-length table: the members' tables, end to end
            return self.path.s_table
        parts = [
            self.bounds[j] + c.sample_parameters() * (self.bounds[j + 1] - self.bounds[j])
            for j, c in enumerate(self.curves)
        ]
        return merged_parameters(*parts)

    def locate(self, points, refine: bool = True):
        points = np.atleast_2d(np.asarray(points, dtype=float))
        best_s = np.zeros(len(points))
        best_d = np.full(len(points), np.inf)
        for j, c in enumerate(self.curves):
            t = c.locate(points, refine)
            d = norms(c.point(t) - points)
            better = d < best_d
            best_d[better] = d[better]
            best_s[better] = (self.bounds[j] + t * (self.bounds[j + 1] - self.bounds[j]))[better]
        return best_s


def as_curve(curve) -> Curve:
    """A Curve as it is, or a PolylineCurve from an (n, 2) array-like."""
    if isinstance(curve, Curve):
        return curve
    try:
        points = np.asarray(curve, dtype=float)
    except (TypeError, ValueError):
        raise GeometryError(f"a side must be a Curve or an (n, 2) array of points; got {type(curve).__name__} {curve!r:.40}") from None
    return PolylineCurve(points)
