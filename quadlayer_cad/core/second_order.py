"""Second-order quads: a midside node on every element side, on the exact CAD curve along the boundary.

An 8-node serendipity quad (Abaqus CPE8, ...; corners 0-3 counter-clockwise, then midside node 4 + i on
side i, from corner i to i + 1). A side inside the face is straight (a column line, a layer's chord): its
midside node is its midpoint. A side on the boundary gets the point of the face's wire between its two
corners that is as far from both (on an arc, its midpoint): on the CAD edge, exactly, even where the side
spans a smooth vertex; it is tied back to that edge and its parameter there (as the corners are).

The curved elements are checked at their 3 x 3 Gauss points: the Jacobian determinant of the serendipity
map must be positive at every one (:func:`gauss_jacobians`), else InvertedElementError.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import InvertedElementError
from .curve import Curve, CurveChain

__all__ = ["Midside", "midside_nodes", "gauss_jacobians", "check_second_order"]


@dataclass(frozen=True, eq=False)
class Midside:
    """The midside nodes of a second-order mesh: points (S, 2), each element's (M, 4) (side i's index into the
    points), and each point's edge (S,) (-1 inside) and parameter on it (S,) (NaN inside)."""

    points: np.ndarray
    of_element: np.ndarray
    edge: np.ndarray
    parameter: np.ndarray

_NEXT = np.array([1, 2, 3, 0])


def _unique_sides(quads: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Each element side's side number (M, 4) among the unique sides, the unique sides' corner nodes (S, 2), and
    whether each unique side is on the boundary (S,) (used by one element)."""
    a, b = quads, quads[:, _NEXT]
    n = int(quads.max()) + 1
    key = (np.minimum(a, b) * n + np.maximum(a, b)).ravel()
    unique, first, inverse, counts = np.unique(key, return_index=True, return_inverse=True, return_counts=True)
    ends = np.column_stack([a.ravel()[first], b.ravel()[first]])
    return inverse.reshape(quads.shape), ends, counts == 1


def midside_nodes(nodes: np.ndarray, quads: np.ndarray, loops: list[list[Curve]], loop_edges: list[list[int]]) -> Midside:
    """The midside nodes of ``quads`` (M, 4) over ``nodes`` (N, 2). ``loops``: the
    face's wires as curves running along them, in the face's plane; ``loop_edges[w][k]``: curve k of wire w's edge
    index (the mesh's numbering)."""
    side, ends, boundary = _unique_sides(quads)
    points = 0.5 * (nodes[ends[:, 0]] + nodes[ends[:, 1]])
    edge = np.full(len(ends), -1, np.int64)
    parameter = np.full(len(ends), np.nan)
    outer = np.flatnonzero(boundary)
    if len(outer):
        chains = [CurveChain(curves) for curves in loops]
        corners = nodes[ends[outer]].reshape(-1, 2)  # (2 b, 2): each boundary side's two corners
        located = [chain.locate(corners) for chain in chains]
        distance = np.array([np.linalg.norm(chain.point(s) - corners, axis=1).reshape(-1, 2).max(axis=1)
                             for chain, s in zip(chains, located)])  # (wires, b)
        wire = np.argmin(distance, axis=0)
        for w, chain in enumerate(chains):
            mine = np.flatnonzero(wire == w)
            if not len(mine):
                continue
            s = located[w].reshape(-1, 2)[mine]
            step = (s[:, 1] - s[:, 0] + 0.5) % 1.0 - 0.5  # the short way round the closed wire
            middle = _halfway(chain, (s[:, 0] + 0.5 * step) % 1.0, nodes[ends[outer[mine]]])
            points[outer[mine]] = chain.point(middle)
            member, local = chain.member(middle)
            for k in np.unique(member):
                on = member == k
                edge[outer[mine[on]]] = loop_edges[w][k]
                parameter[outer[mine[on]]] = chain.curves[k].native_parameter(local[on])
    return Midside(points, side, edge, parameter)


def _halfway(chain: CurveChain, s: np.ndarray, ends: np.ndarray, steps: int = 4) -> np.ndarray:
    """Chain parameters (b,) near ``s`` (b,) of the points as far from both corners ``ends`` (b, 2, 2): Newton's method
    on |P - A|^2 - |P - B|^2 from the middle by arc length (on an arc, its midpoint exactly)."""
    a, b = ends[:, 0], ends[:, 1]
    span = np.linalg.norm(b - a, axis=1)
    for _ in range(steps):
        point, tangent = chain.point(s), chain.tangent(s)
        g = np.einsum("ij,ij->i", point - a, point - a) - np.einsum("ij,ij->i", point - b, point - b)
        dg = 2.0 * np.einsum("ij,ij->i", b - a, tangent)
        ok = np.abs(dg) > 1e-12 * span**2
        s = np.where(ok, s - g / np.where(ok, dg, 1.0), s) % 1.0
    return s


_GAUSS = np.sqrt(0.6) * np.array([-1.0, 0.0, 1.0])
_CORNER = np.array([[-1.0, -1.0], [1.0, -1.0], [1.0, 1.0], [-1.0, 1.0]])


def _serendipity_derivatives(xi: float, eta: float) -> np.ndarray:
    """dN/dxi, dN/deta (8, 2) of the 8-node serendipity shape functions (corners, then midsides of sides 0-3)."""
    d = np.zeros((8, 2))
    for k, (a, b) in enumerate(_CORNER):  # N = (1 + a xi)(1 + b eta)(a xi + b eta - 1) / 4
        d[k, 0] = 0.25 * a * (1 + b * eta) * (2 * a * xi + b * eta)
        d[k, 1] = 0.25 * b * (1 + a * xi) * (a * xi + 2 * b * eta)
    d[4] = [-xi * (1 - eta), -0.5 * (1 - xi * xi)]  # side 0 at eta = -1: N = (1 - xi^2)(1 - eta) / 2
    d[5] = [0.5 * (1 - eta * eta), -eta * (1 + xi)]  # side 1 at xi = 1: N = (1 + xi)(1 - eta^2) / 2
    d[6] = [-xi * (1 + eta), 0.5 * (1 - xi * xi)]  # side 2 at eta = 1
    d[7] = [-0.5 * (1 - eta * eta), -eta * (1 - xi)]  # side 3 at xi = -1
    return d


def gauss_jacobians(corners: np.ndarray, middles: np.ndarray) -> np.ndarray:
    """The Jacobian determinants (M, 9) of 8-node quads at their 3 x 3 Gauss points: corner points (M, 4, 2) and
    midside points (M, 4, 2)."""
    p = np.concatenate([corners, middles], axis=1)  # (M, 8, 2)
    out = []
    for xi in _GAUSS:
        for eta in _GAUSS:
            j = np.einsum("mki,kd->mid", p, _serendipity_derivatives(xi, eta))  # (M, 2, 2)
            out.append(j[:, 0, 0] * j[:, 1, 1] - j[:, 0, 1] * j[:, 1, 0])
    return np.column_stack(out)


def check_second_order(corners: np.ndarray, middles: np.ndarray) -> np.ndarray:
    """:func:`gauss_jacobians`, or InvertedElementError naming the first element inverted at a Gauss point."""
    det = gauss_jacobians(corners, middles)
    bad = (det <= 0.0).any(axis=1)
    if bad.any():
        m = int(np.flatnonzero(bad)[0])
        x, y = corners[m].mean(axis=0)
        raise InvertedElementError(f"{int(bad.sum())} second-order element(s) fold over at a Gauss point once their midside nodes "
                                   f"are on the curved edges, the first near ({x:.6g}, {y:.6g}); use a smaller size there, or order=1")
    return det
