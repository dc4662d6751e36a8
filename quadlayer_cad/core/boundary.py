"""A face's boundary as the mesh guard sees it: one closed loop of edges, and the corners it must keep.

Each edge is a :class:`Curve` running along the loop, counter-clockwise, with its
index in the mesh's tie-back (``QuadMesh.node_edge``) and its own (native)
parameter at its two loop ends. A point of the boundary has a *loop coordinate*
k + f: on edge k, at the fraction f in [0, 1] of the way from the edge's
loop-start parameter to its loop-end parameter. Coordinates run from 0 to m
(m edges) and m is 0 again.

A *corner* is a point where the boundary turns by :data:`KINK_DEGREES` or more
at once: a vertex where two edges meet at an angle, or a sharp vertex inside a
polyline edge. Fillets that meet their neighbours tangentially make no corner.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .curve import Curve
from .planar import cross

__all__ = ["FaceBoundary", "KINK_DEGREES"]

KINK_DEGREES = 5.0
"""A boundary that turns by this much or more at one point has a corner there, which a mesh must
keep as a node. Less is taken as a smooth curve drawn as a polyline (a chord may cross it)."""


@dataclass(frozen=True)
class FaceBoundary:
    """The closed loop of edges a mesh must cover, counter-clockwise.

    curves: the m edges, each running along the loop; edges (m,) int64: each one's
    index in the mesh's tie-back; native (m, 2): each one's native parameter at
    its loop start and loop end; area: the face's exact area; corners (c,):
    ascending loop coordinates of the corners; turns (c,): the turn there in
    degrees (> 0 where the face is convex, < 0 at a re-entrant corner);
    corner_points (c, 2): where they are.
    """

    curves: tuple[Curve, ...]
    edges: np.ndarray
    native: np.ndarray
    area: float
    corners: np.ndarray
    turns: np.ndarray
    corner_points: np.ndarray
    forms: tuple = ()
    """The curves' native forms as arrays, for :meth:`native_points` (see :func:`_forms`)."""

    @classmethod
    def from_loop(cls, curves: list[Curve], edges, area: float | None = None) -> "FaceBoundary":
        """The boundary of the loop ``curves`` (in order, each running along the loop, either way
        round) whose tie-back indices are ``edges`` (m,). ``area``: the face's exact area, from the
        CAD kernel; by default the area the curves enclose (exact for polylines)."""
        curves, edges = list(curves), np.asarray(edges, dtype=np.int64)
        enclosed = float(sum(c.swept_area() for c in curves))
        if enclosed < 0:
            curves, edges, enclosed = [c.reversed() for c in curves[::-1]], edges[::-1].copy(), -enclosed
        m = len(curves)
        native = np.array([c.native_range() for c in curves], dtype=float).reshape(m, 2)
        tangents = np.array([c.ends()[1] for c in curves])  # (m, 2, 2): at each curve's start and end
        into, out = tangents[np.arange(-1, m - 1), 1], tangents[:, 0]  # at vertex k: the end of curve k - 1, the start of k
        vertex_turn = np.degrees(np.arctan2(cross(into, out), np.einsum("ij,ij->i", into, out)))
        corner = (np.abs(vertex_turn) >= KINK_DEGREES).nonzero()[0]
        coordinates, turns = corner.astype(float), vertex_turn[corner]
        points = np.array([curves[k].ends()[0][0] for k in corner]).reshape(len(corner), 2)
        inside = [(k, curve, *curve.kinks(KINK_DEGREES)) for k, curve in enumerate(curves)]
        inside = [(k, curve, s, turn) for k, curve, s, turn in inside if len(s)]
        if inside:
            coordinates = np.concatenate([coordinates] + [
                k + (curve.native_parameter(s) - native[k, 0]) / (native[k, 1] - native[k, 0]) for k, curve, s, _ in inside
            ])
            turns = np.concatenate([turns] + [turn for *_, turn in inside])
            points = np.concatenate([points] + [curve.point(s) for _, curve, s, _ in inside])
            order = np.argsort(coordinates, kind="stable")
            coordinates, turns, points = coordinates[order], turns[order], points[order]
        boundary = cls(tuple(curves), edges, native, enclosed if area is None else float(area), coordinates, turns, points,
                       _forms(curves))
        boundary.__dict__["_enclosed"] = enclosed
        return boundary

    @property
    def loop_index(self) -> np.ndarray:
        """Loop position (max edge index + 1,) of each tie-back edge index, -1 for one not on this loop."""
        cached = self.__dict__.get("_loop_index")
        if cached is None:
            cached = np.full(int(self.edges.max()) + 1, -1, np.int64)
            cached[self.edges] = np.arange(len(self.edges))
            self.__dict__["_loop_index"] = cached
        return cached

    @property
    def enclosed_area(self) -> float:
        """The area the curves themselves enclose, ½∮(x dy − y dx) (> 0)."""
        cached = self.__dict__.get("_enclosed")
        if cached is None:
            cached = self.__dict__["_enclosed"] = float(sum(c.swept_area() for c in self.curves))
        return cached

    def point(self, coordinates: np.ndarray) -> np.ndarray:
        """Points (n, 2) of the boundary at loop coordinates (n,)."""
        c = np.mod(np.atleast_1d(np.asarray(coordinates, dtype=float)), len(self.curves))
        k = np.minimum(c.astype(np.int64), len(self.curves) - 1)
        t0, t1 = self.native[k, 0], self.native[k, 1]
        return self.native_points(k, t0 + (c - k) * (t1 - t0))

    def native_points(self, k: np.ndarray, t: np.ndarray) -> np.ndarray:
        """Points (n, 2) of curves k (n,) at their native parameters t (n,): the lines and the circle
        arcs all in one pass each, any other curve by its own :meth:`~quadlayer_cad.core.curve.Curve.native_point`."""
        kind, (t0, p0, slope), (centre, x_axis, y_axis, radius) = self.forms
        kind = kind[k]
        line, circle = kind == 1, kind == 2
        out = np.empty((len(k), 2))
        if line.any():
            j = k[line]
            out[line] = p0[j] + (t[line] - t0[j])[:, None] * slope[j]
        if circle.any():
            j, a = k[circle], t[circle]
            out[circle] = centre[j] + radius[j, None] * (np.cos(a)[:, None] * x_axis[j] + np.sin(a)[:, None] * y_axis[j])
        other = kind == 0
        if other.any():
            for j in np.bincount(k[other]).nonzero()[0]:
                mine = other & (k == j)
                out[mine] = self.curves[j].native_point(t[mine])
        return out


def _forms(curves: list[Curve]) -> tuple:
    """The curves' :meth:`~quadlayer_cad.core.curve.Curve.native_form` as arrays: kind (m,) (1 line,
    2 circle, 0 neither); t0 (m,), p0 (m, 2), dp/dt (m, 2) of the lines; centre (m, 2), x and y
    axes (m, 2), radius (m,) of the circles (zeros where the curve is not of that kind)."""
    m = len(curves)
    kind, t0, p0, slope = np.zeros(m, np.int64), np.zeros(m), np.zeros((m, 2)), np.zeros((m, 2))
    centre, x_axis, y_axis, radius = np.zeros((m, 2)), np.zeros((m, 2)), np.zeros((m, 2)), np.zeros(m)
    for j, curve in enumerate(curves):
        form = curve.native_form()
        if form is None:
            continue
        if form[0] == "line":
            kind[j], t0[j], p0[j], slope[j] = 1, form[1], form[2], form[3]
        elif form[0] == "circle":
            kind[j], centre[j], x_axis[j], y_axis[j], radius[j] = 2, form[1], form[2], form[3], form[4]
    return kind, (t0, p0, slope), (centre, x_axis, y_axis, radius)
