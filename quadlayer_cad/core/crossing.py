"""Does a closed polygon cross itself? A check to run before ``triangle``, which may crash on such input."""

from __future__ import annotations

import numpy as np
from scipy.spatial import cKDTree

from .planar import norms

__all__ = ["first_crossing"]


def _orientation(a: np.ndarray, b: np.ndarray, c: np.ndarray) -> np.ndarray:
    return (b[:, 0] - a[:, 0]) * (c[:, 1] - a[:, 1]) - (b[:, 1] - a[:, 1]) * (c[:, 0] - a[:, 0])


def first_crossing(ring: np.ndarray) -> np.ndarray | None:
    """A point (2,) where two non-adjacent edges of the closed polygon ``ring`` (m, 2) cross, or None.

    Edges whose midpoints are within the longest edge length of each other are
    tested exactly (orientation signs); for a polygon of evenly long edges that
    is O(m) pairs.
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
    if not crossing.any():
        return None
    k = int(np.argmax(crossing))
    t = o1[k] / (o1[k] - o2[k])
    return a[j[k]] + t * (b[j[k]] - a[j[k]])
