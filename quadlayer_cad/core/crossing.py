"""Does a closed polygon cross itself? A check to run before ``triangle``, which may crash on such input."""

from __future__ import annotations

import numpy as np
from scipy.spatial import cKDTree

from ..errors import GeometryError
from .planar import norms

__all__ = ["first_crossing", "refuse_crossing"]

_TOUCH = 1e-9


def _orientation(a: np.ndarray, b: np.ndarray, c: np.ndarray) -> np.ndarray:
    return (b[:, 0] - a[:, 0]) * (c[:, 1] - a[:, 1]) - (b[:, 1] - a[:, 1]) * (c[:, 0] - a[:, 0])


def first_crossing(ring: np.ndarray) -> np.ndarray | None:
    """A point (2,) where two non-adjacent edges of the closed polygon ``ring`` (m, 2) cross, or None.

    Edges whose midpoints are within the longest edge length of each other are
    tested exactly (orientation signs); for a polygon of evenly long edges that
    is O(m) pairs. An edge's end on another (to _TOUCH of the longest edge) is a crossing too: the
    two edges of a bow tie sampled at their middles cross at a vertex both have.
    """
    a = ring
    b = np.concatenate([ring[1:], ring[:1]])  # each edge runs a[i] -> b[i] = a[i + 1], the last back to a[0]
    length = norms(b - a)
    pairs = cKDTree(0.5 * (a + b)).query_pairs(float(length.max()) * (1 + 1e-9), output_type="ndarray")
    if len(pairs) == 0:
        return None
    i, j = pairs[:, 0], pairs[:, 1]
    m = len(ring)
    adjacent = (np.abs(i - j) == 1) | (np.abs(i - j) == m - 1)
    i, j = i[~adjacent], j[~adjacent]
    o1 = _orientation(a[i], b[i], a[j])
    o2 = _orientation(a[i], b[i], b[j])
    o3 = _orientation(a[j], b[j], a[i])
    o4 = _orientation(a[j], b[j], b[i])
    crossing = (o1 * o2 < 0) & (o3 * o4 < 0)
    if crossing.any():
        k = int(np.argmax(crossing))
        t = o1[k] / (o1[k] - o2[k])
        return a[j[k]] + t * (b[j[k]] - a[j[k]])
    touch = _TOUCH * float(length.max())  # an edge's end on another edge (a loop through one of its own vertices)
    for p, (s, e) in ((a[j], (a[i], b[i])), (b[j], (a[i], b[i])), (a[i], (a[j], b[j])), (b[i], (a[j], b[j]))):
        on = _distance_to_segment(p, s, e) <= touch
        if on.any():
            return p[int(np.argmax(on))]
    return None


def _distance_to_segment(p: np.ndarray, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Distances (n,) of points p (n, 2) from the segments a -> b (n, 2)."""
    d = b - a
    f = np.clip(np.einsum("ij,ij->i", p - a, d) / np.maximum(np.einsum("ij,ij->i", d, d), 1e-300), 0.0, 1.0)
    return norms(p - (a + f[:, None] * d))


def refuse_crossing(ring: np.ndarray) -> None:
    """GeometryError where the closed polygon ``ring`` (m, 2) crosses itself."""
    crossing = first_crossing(ring)
    if crossing is not None:
        raise GeometryError(
            f"the profile intersects itself (or its two long sides touch) near ({crossing[0]:.6g}, {crossing[1]:.6g}); "
            "expected a simple closed boundary"
        )
