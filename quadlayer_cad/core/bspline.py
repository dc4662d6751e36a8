"""Exact (rational) B-spline curves, evaluated with scipy, reparametrised by arc length.

This is what a CAD edge becomes (lines, arcs and splines all convert exactly to
rational B-splines), and what the smoothed chordal axis is. Evaluation is
vectorised: one scipy call for any number of parameters.

The arc-length map s -> u interpolates a table of Gauss-Legendre arc lengths
linearly (a few pieces per knot span), so ``point(s)`` lies exactly on the
spline and ``tangent(s) = C'(u(s)) du/ds`` is the exact derivative of that map
(|tangent| equals the length to about 1e-4 or better).
"""

from __future__ import annotations

import numpy as np
from scipy.interpolate import BSpline, make_interp_spline

from ..errors import GeometryError
from .curve import Curve, _as_parameters

__all__ = ["BSplineCurve"]

_PIECES_PER_SPAN = 16  #: arc-length table pieces per knot span, for curves of few spans ...
_TABLE_PIECES = 8192  #: ... and about this many pieces in all for curves of many spans (at least 1 a span)
_GAUSS = {n: np.polynomial.legendre.leggauss(n) for n in (3, 5)}


class BSplineCurve(Curve):
    """A planar (rational) B-spline, trimmed to native parameters [u0, u1].

    knots (m + degree + 1,), control_points (m, 2), weights (m,) or None.
    """

    def __init__(
        self,
        knots: np.ndarray,
        control_points: np.ndarray,
        degree: int,
        weights: np.ndarray | None = None,
        u_range: tuple[float, float] | None = None,
    ):
        control_points = np.asarray(control_points, dtype=float)
        knots = np.asarray(knots, dtype=float)
        weights = np.ones(len(control_points)) if weights is None else np.asarray(weights, dtype=float)
        if np.any(weights <= 0):
            raise GeometryError("B-spline weights must be positive")
        homogeneous = np.column_stack([control_points * weights[:, None], weights])
        self._spline = BSpline(knots, homogeneous, degree, extrapolate=False)
        self._derivative = self._spline.derivative()
        u0, u1 = u_range if u_range is not None else (knots[degree], knots[-degree - 1])
        self.u_range = (float(u0), float(u1))
        inner = knots[(knots > u0) & (knots < u1)]
        breaks = np.unique(np.concatenate([[u0], inner, [u1]]))
        self._build_arc_length_table(breaks)

    @classmethod
    def interpolate(cls, points: np.ndarray, degree: int = 3) -> "BSplineCurve":
        """An interpolating spline through ``points`` (n, 2), chord-length parametrised."""
        points = np.asarray(points, dtype=float)
        chord = np.linalg.norm(np.diff(points, axis=0), axis=1)
        keep = np.concatenate([[True], chord > 1e-12 * chord.sum()])
        points = points[keep]
        u = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(points, axis=0), axis=1))])
        degree = min(degree, len(points) - 1)
        if degree < 1:
            raise GeometryError("an interpolating spline needs two distinct points at least")
        spline = make_interp_spline(u / u[-1], points, k=degree)
        return cls(spline.t, spline.c, degree)

    def _build_arc_length_table(self, breaks: np.ndarray) -> None:
        per_span = int(np.clip(_TABLE_PIECES // max(len(breaks) - 1, 1), 1, _PIECES_PER_SPAN))
        pieces = np.linspace(0.0, 1.0, per_span + 1)
        u = np.unique((breaks[:-1, None] + np.diff(breaks)[:, None] * pieces[None, :]).ravel())
        a, b = u[:-1], u[1:]
        gauss_x, gauss_w = _GAUSS[5 if len(a) <= _TABLE_PIECES else 3]
        nodes = 0.5 * (a + b)[:, None] + 0.5 * (b - a)[:, None] * gauss_x[None, :]
        speed = np.linalg.norm(self._derivative_u(nodes.ravel()), axis=1).reshape(nodes.shape)
        piece_length = 0.5 * (b - a) * (speed @ gauss_w)
        arc = np.concatenate([[0.0], np.cumsum(piece_length)])
        self.length = float(arc[-1])
        if not self.length > 0:
            raise GeometryError("a B-spline edge has zero length")
        s_table = arc / self.length
        keep = np.concatenate([[True], np.diff(s_table) > 1e-15])
        self._s_table = s_table[keep]
        self._u_table = u[keep]
        self._slope = np.diff(self._u_table) / np.diff(self._s_table)

    def _point_u(self, u: np.ndarray) -> np.ndarray:
        h = self._spline(u)
        return h[:, :2] / h[:, 2:]

    def _derivative_u(self, u: np.ndarray) -> np.ndarray:
        h = self._spline(u)
        dh = self._derivative(u)
        c = h[:, :2] / h[:, 2:]
        return (dh[:, :2] - c * dh[:, 2:]) / h[:, 2:]

    def _clip_u(self, u: np.ndarray) -> np.ndarray:
        return np.clip(u, *self.u_range)

    def spline_parameter_to_s(self, u: np.ndarray) -> np.ndarray:
        """Arc-length parameters s (n,) of spline parameters u (n,) (by the arc-length table)."""
        return np.interp(u, self._u_table, self._s_table)

    def spline_parameter(self, s: np.ndarray) -> np.ndarray:
        """The B-spline's own parameter u (n,) at arc-length parameters s (n,)."""
        return self._clip_u(np.interp(_as_parameters(s), self._s_table, self._u_table))

    def native_parameter(self, s):
        return self.spline_parameter(s)

    def point(self, s):
        return self._point_u(self.spline_parameter(s))

    def tangent(self, s):
        s = np.clip(_as_parameters(s), 0.0, 1.0)
        k = np.clip(np.searchsorted(self._s_table, s, side="right") - 1, 0, len(self._slope) - 1)
        slope = self._slope[k]
        u = self._clip_u(self._u_table[k] + slope * (s - self._s_table[k]))
        return self._derivative_u(u) * slope[:, None]

    def curvature(self, s):
        """Exact signed curvature (n,) of the (rational) spline, from its first two derivatives."""
        u = self.spline_parameter(s)
        h, dh = self._spline(u), self._derivative(u)
        w, dw = h[:, 2:], dh[:, 2:]
        c = h[:, :2] / w
        d1 = (dh[:, :2] - c * dw) / w
        if self._spline.k < 2:
            return np.zeros(len(u))
        d2h = self._spline(u, nu=2)
        d2 = (d2h[:, :2] - 2 * d1 * dw - c * d2h[:, 2:]) / w
        speed = np.maximum(np.linalg.norm(d1, axis=1), 1e-300)
        return (d1[:, 0] * d2[:, 1] - d1[:, 1] * d2[:, 0]) / speed**3

    def sample_parameters(self):
        return self._s_table
