"""A face's boundary as the mesh guard sees it: one closed loop of edges, and the corners it must keep.

Each edge is a :class:`Curve` running along the loop, counter-clockwise, with its
index in the mesh's tie-back (``QuadMesh.node_edge``) and its own (native)
parameter at its two loop ends. A point of the boundary has a *loop coordinate*
k + f: on edge k, at the fraction f in [0, 1] of the way from the edge's
loop-start parameter to its loop-end parameter. Coordinates run from 0 to m
(m edges) and m is 0 again.

A *corner* is a point where the boundary turns at once: a vertex where two edges
meet at an angle (of :data:`CORNER_DEGREES` or more: fillets that meet their
neighbours tangentially make none), or a sharp vertex inside a polyline edge (one
that turns by :data:`KINK_DEGREES` or more and stands out from its neighbours, see
:meth:`~quadlayer_cad.core.curve.PolylineCurve.kinks`: a polyline is most often a
sampled curve, and its vertices are not the face's).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .curve import Curve
from .planar import turn_degrees

__all__ = ["FaceBoundary", "CORNER_DEGREES", "KINK_DEGREES"]

CORNER_DEGREES = 0.5
"""Two edges that meet at a vertex turning by this much or more make a corner, which a mesh must keep
as a node (tangent joints turn by rounding errors only: 1e-7° and less)."""
KINK_DEGREES = 5.0
"""A vertex inside a polyline edge that turns by this much or more, and more than its neighbours, is a
corner; a polyline whose every vertex turns a little is a sampled curve (a chord may cross those)."""


@dataclass(frozen=True)
class FaceBoundary:
    """The closed loop of edges a mesh must cover, counter-clockwise.

    curves: the m edges, each running along the loop; edges (m,) int64: each one's
    index in the mesh's tie-back; native (m, 2): each one's native parameter at
    its loop start and loop end; area: the face's exact area (a hole's: < 0); corners (c,):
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
    def from_loop(cls, curves: list[Curve], edges, area: float | None = None, hole: bool = False) -> "FaceBoundary":
        """The boundary of the loop ``curves`` (in order, each running along the loop, either way
        round) whose tie-back indices are ``edges`` (m,). ``area``: the face's exact area, from the
        CAD kernel; by default the area the curves enclose (exact for polylines). A ``hole``'s loop
        runs clockwise (the face on its left, as the mesh's free edges run) and its area is < 0: the
        face's area is the outer loop's plus its holes'."""
        curves, edges = list(curves), np.asarray(edges, dtype=np.int64)
        enclosed = float(sum(c.swept_area() for c in curves))
        if (enclosed < 0) != hole:
            curves, edges, enclosed = [c.reversed() for c in curves[::-1]], edges[::-1].copy(), -enclosed
        m = len(curves)
        native = np.array([c.native_range() for c in curves], dtype=float).reshape(m, 2)
        ends = [c.ends() for c in curves]
        points = np.array([p for p, _ in ends])  # (m, 2, 2): at each curve's start and end
        tangents = np.array([t for _, t in ends])
        into, out = tangents[np.arange(-1, m - 1), 1], tangents[:, 0]  # at vertex k: the end of curve k - 1, the start of k
        vertex_turn = turn_degrees(into, out)
        corner = (np.abs(vertex_turn) >= CORNER_DEGREES).nonzero()[0]
        coordinates, turns = corner.astype(float), vertex_turn[corner]
        corner_points = points[corner, 0]
        inside = [(k, curve, *curve.kinks(KINK_DEGREES)) for k, curve in enumerate(curves)]
        inside = [(k, curve, s, turn) for k, curve, s, turn in inside if len(s)]
        if inside:
            coordinates = np.concatenate([coordinates] + [
                k + (curve.native_parameter(s) - native[k, 0]) / (native[k, 1] - native[k, 0]) for k, curve, s, _ in inside
            ])
            turns = np.concatenate([turns] + [turn for *_, turn in inside])
            corner_points = np.concatenate([corner_points] + [curve.point(s) for _, curve, s, _ in inside])
            order = np.argsort(coordinates, kind="stable")
            coordinates, turns, corner_points = coordinates[order], turns[order], corner_points[order]
        boundary = cls(tuple(curves), edges, native, enclosed if area is None else float(area), coordinates, turns, corner_points,
                       _forms(curves, points, native))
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
        """The area the curves themselves enclose, ½∮(x dy − y dx) (> 0; < 0 for a hole)."""
        cached = self.__dict__.get("_enclosed")
        if cached is None:
            cached = self.__dict__["_enclosed"] = float(sum(c.swept_area() for c in self.curves))
        return cached

    @property
    def straight(self) -> np.ndarray:
        """Which of the curves (m,) are straight lines (by their native form)."""
        closed, _, _, c, d = self.forms
        return closed & ~(np.abs(c).any(axis=1) | np.abs(d).any(axis=1))

    def point(self, coordinates: np.ndarray) -> np.ndarray:
        """Points (n, 2) of the boundary at loop coordinates (n,)."""
        c = np.mod(np.atleast_1d(np.asarray(coordinates, dtype=float)), len(self.curves))
        k = np.minimum(c.astype(np.int64), len(self.curves) - 1)
        t0, t1 = self.native[k, 0], self.native[k, 1]
        return self.native_points(k, t0 + (c - k) * (t1 - t0))

    def native_points(self, k: np.ndarray, t: np.ndarray) -> np.ndarray:
        """Points (n, 2) of curves k (n,) at their native parameters t (n,): lines and circle arcs in
        one pass, as a + t b + cos(t) c + sin(t) d, any other curve by its own
        :meth:`~quadlayer_cad.core.curve.Curve.native_point`."""
        closed, a, b, c, d = self.forms
        out = a[k] + t[:, None] * b[k] + np.cos(t)[:, None] * c[k] + np.sin(t)[:, None] * d[k]
        other = ~closed[k]
        if other.any():
            for j in np.bincount(k[other]).nonzero()[0]:
                mine = other & (k == j)
                out[mine] = self.curves[j].native_point(t[mine])
        return out


def _forms(curves: list[Curve], points: np.ndarray, native: np.ndarray) -> tuple:
    """The curves' :meth:`~quadlayer_cad.core.curve.Curve.native_form` as arrays: closed (m,) bool,
    whether the curve has one, and a, b, c, d (m, 2) so that its point at native parameter t is
    a + t b + cos(t) c + sin(t) d: for a line, from its end points (m, 2, 2) and native range
    (m, 2), a = p0 - t0 b and b its slope; for a circle, a its centre and c, d its radius times
    its axes."""
    forms = [curve.native_form() for curve in curves]
    kind = [f[0] if f is not None else "" for f in forms]
    line = np.array([k == "line" for k in kind])
    slope = (points[:, 1] - points[:, 0]) / (native[:, 1] - native[:, 0])[:, None]
    a = np.where(line[:, None], points[:, 0] - native[:, :1] * slope, 0.0)
    b = np.where(line[:, None], slope, 0.0)
    c, d = np.zeros_like(a), np.zeros_like(a)
    circles = [j for j, k in enumerate(kind) if k == "circle"]
    if circles:
        centre, x_axis, y_axis, radius = (np.array([forms[j][i] for j in circles], dtype=float) for i in (1, 2, 3, 4))
        a[circles], c[circles], d[circles] = centre, radius[:, None] * x_axis, radius[:, None] * y_axis
    return line | np.array([k == "circle" for k in kind]), a, b, c, d
