"""A face's wires as one space of positions: wire w's point at normalised arc length t is position w + t.

The outer wire runs counter-clockwise and the holes clockwise, so the face lies on the left of every
wire and a direction turned a right angle to the left of the tangent points into the face. A
position's wire is its whole part; its t is kept in [0, 1).
"""

from __future__ import annotations

import numpy as np

from .curve import CurveChain, closest_on_segments, newton_located
from .planar import norms, previous_rows, turn_degrees, units

__all__ = ["Wires", "distance_on"]


def distance_on(a: float, b: float) -> float:
    """How far (as a fraction of the wire) position b lies on from a along their wire, forward: in [0, 1); inf when
    they are on different wires."""
    if int(np.floor(a)) != int(np.floor(b)):
        return np.inf
    return (b - a) % 1.0


class Wires:
    """The chains (closed CurveChains, the face on the left of each; the outer one first)."""

    def __init__(self, chains: list[CurveChain]):
        self.chains = list(chains)
        self.length = self.chains[0].length  #: the outer wire's length: the scale of tolerances
        self._turns: dict[int, np.ndarray] = {}
        self._vertex_turns: dict[int, np.ndarray] = {}
        self._end_tangents: dict[int, np.ndarray] = {}

    def edge_turns(self, w: int) -> np.ndarray:
        """Signed turn in degrees (m,) along each of wire w's m edges (> 0 turning left), worked out once per wire."""
        if w not in self._turns:
            samples = np.linspace(0.0, 1.0, 17)
            tangents = [curve.tangent(samples) for curve in self.chains[w].curves]
            self._turns[w] = np.array([turn_degrees(t[:-1], t[1:]).sum() for t in tangents])
        return self._turns[w]

    def end_tangents(self, w: int) -> np.ndarray:
        """Unit tangents (m, 2, 2) of wire w's m edges at their start and end, worked out once per wire."""
        if w not in self._end_tangents:
            self._end_tangents[w] = np.array([units(curve.tangent(np.array([0.0, 1.0]))) for curve in self.chains[w].curves])
        return self._end_tangents[w]

    def vertex_turns(self, w: int) -> np.ndarray:
        """Signed turn in degrees (m,) at each of wire w's m vertices (vertex k: where edge k - 1 runs into edge k; > 0
        turning left), from the edges' unit tangents at their ends (:meth:`end_tangents`), worked out once per wire."""
        if w not in self._vertex_turns:
            ends = self.end_tangents(w)
            self._vertex_turns[w] = turn_degrees(previous_rows(ends[:, 1]), ends[:, 0])
        return self._vertex_turns[w]

    def split(self, p: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Wire index (n,) and parameter t (n,) of positions p (n,)."""
        p = np.asarray(p, dtype=float)
        w = np.clip(np.floor(p), 0, len(self.chains) - 1).astype(np.int64)
        return w, np.clip(p - w, 0.0, 1.0)

    def wrapped(self, w: int, t: float) -> float:
        """The position of parameter t (any real) of wire w, t taken modulo 1."""
        return w + (t % 1.0)

    def chain(self, p: float) -> tuple[CurveChain, int, float]:
        """The chain of position p, its index and the parameter there."""
        w, t = self.split(np.array([p]))
        return self.chains[int(w[0])], int(w[0]), float(t[0])

    def _each(self, p: np.ndarray, evaluate) -> np.ndarray:
        w, t = self.split(p)
        out = np.empty((len(t), 2))
        for k in np.unique(w):
            mask = w == k
            out[mask] = evaluate(self.chains[k], t[mask])
        return out

    def point(self, p: np.ndarray) -> np.ndarray:
        """Points (n, 2) at positions p (n,)."""
        return self._each(p, lambda chain, t: chain.point(t))

    def tangent(self, p: np.ndarray) -> np.ndarray:
        """Tangents (n, 2) d point / d t at positions p (n,)."""
        return self._each(p, lambda chain, t: chain.tangent(t))

    def polylines(self) -> list[tuple[np.ndarray, np.ndarray]]:
        """Each wire's sample polyline (m, 2) and the positions of its vertices (m,)."""
        return [(chain.polyline(), w + chain.sample_parameters()) for w, chain in enumerate(self.chains)]

    def located(self, points: np.ndarray) -> np.ndarray:
        """Positions (n,) of points (n, 2) on the wires: the closest point of the nearest wire's polyline, refined by
        Newton steps on it."""
        points = np.atleast_2d(np.asarray(points, dtype=float))
        best, distance = np.zeros(len(points)), np.full(len(points), np.inf)
        for w, chain in enumerate(self.chains):
            t = newton_located(chain, points, closest_on_segments(chain.polyline(), chain.sample_parameters(), points))
            gap = norms(chain.point(t) - points)
            closer = gap < distance
            best[closer], distance[closer] = w + (t[closer] % 1.0), gap[closer]
        return best
