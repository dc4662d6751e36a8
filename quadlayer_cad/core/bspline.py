"""Exact (rational) B-spline curves, reparametrised by arc length.

This is what a CAD edge becomes (lines, arcs and splines all convert exactly to
rational B-splines), and what the smoothed chordal axis is. Evaluation is
vectorised numpy on the spline's :class:`~quadlayer_cad.core.spline_path.SplinePath`
(its spans in power form with a linear arc-length table), so ``point(s)`` lies
exactly on the spline and ``tangent(s) = C'(u(s)) du/ds`` is the exact
derivative of that map. The map is piecewise linear, so |tangent| is the length only
to first order in the table's spacing: to about 1e-4 on polynomial spans, to about 1 % at the
ends of a 135° arc in one rational span, where the speed of the rational parametrisation
varies most (0.5 % on the models' fillets as OCC converts them).
"""

from __future__ import annotations

import numpy as np
from scipy.interpolate import make_interp_spline

from ..errors import GeometryError
from .curve import Curve
from .planar import norms
from .spline_path import SplinePath

__all__ = ["BSplineCurve"]


class BSplineCurve(Curve):
    """A planar (rational) B-spline, trimmed to native parameters [u0, u1].

    knots (m + degree + 1,), control_points (m, 2), weights (m,) or None;
    ``path``: its SplinePath when already made (by :meth:`SplinePath.from_bsplines`).
    """

    def __init__(
        self,
        knots: np.ndarray,
        control_points: np.ndarray,
        degree: int,
        weights: np.ndarray | None = None,
        u_range: tuple[float, float] | None = None,
        path: SplinePath | None = None,
    ):
        u0, u1 = u_range if u_range is not None else (knots[degree], knots[-degree - 1])
        self.u_range = (float(u0), float(u1))
        if path is None:
            control_points = np.asarray(control_points, dtype=float)
            weights = np.ones(len(control_points)) if weights is None else np.asarray(weights, dtype=float)
            homogeneous = np.column_stack([control_points * weights[:, None], weights])
            path = SplinePath.from_bspline(np.asarray(knots, dtype=float), homogeneous, degree, self.u_range)
        self.path = path
        self.length = path.length

    @classmethod
    def interpolate(cls, points: np.ndarray, degree: int = 3) -> "BSplineCurve":
        """An interpolating spline through ``points`` (n, 2), chord-length parametrised."""
        points = np.asarray(points, dtype=float)
        chord = norms(points[1:] - points[:-1])
        keep = np.concatenate([[True], chord > 1e-12 * chord.sum()])
        points = points[keep]
        u = np.concatenate([[0.0], norms(points[1:] - points[:-1]).cumsum()])
        degree = min(degree, len(points) - 1)
        if degree < 1:
            raise GeometryError("an interpolating spline needs two distinct points at least")
        spline = make_interp_spline(u / u[-1], points, k=degree)
        return cls(spline.t, spline.c, degree)

    def _point_u(self, u: np.ndarray) -> np.ndarray:
        return self.path.derivatives_at(np.asarray(u, dtype=float), 0)[0]

    def spline_parameter_to_s(self, u: np.ndarray) -> np.ndarray:
        """Arc-length parameters s (n,) of spline parameters u (n,) (by the arc-length table)."""
        return self.path.arc_parameter(u)

    def spline_parameter(self, s: np.ndarray) -> np.ndarray:
        """The B-spline's own parameter u (n,) at arc-length parameters s (n,)."""
        return self.path.parameter(s)

    def native_parameter(self, s):
        return self.native_from_spline(self.spline_parameter(s))

    def native_from_spline(self, u: np.ndarray, points: np.ndarray | None = None) -> np.ndarray:
        """The native parameter (n,) at B-spline parameters u (n,): u itself (``points``, the curve
        there, are for subclasses whose native parameter is another one, as a CAD edge's may be)."""
        return u

    def native_range(self) -> tuple[float, float]:
        return self.u_range

    def native_form(self) -> tuple | None:
        """("line", ...) for a straight one-span polynomial spline of degree 1 (its own parameter is linear)."""
        path = self.path
        return ("line",) if path.degree == 1 and path.polynomial and len(path.breaks) == 2 else None

    def native_point(self, t):
        """Points (n, 2) at native parameters t (n,): here the B-spline's own parameter."""
        return self._point_u(np.atleast_1d(np.asarray(t, dtype=float)))

    def point(self, s):
        return self.path.point(s)

    def tangent(self, s):
        return self.path.tangent(s)

    def curvature(self, s):
        """Exact signed curvature (n,) of the (rational) spline, from its first two derivatives."""
        return self.path.curvature(s)

    def sample_parameters(self):
        return self.path.s_table
