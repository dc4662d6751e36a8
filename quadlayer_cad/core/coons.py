"""Transfinite (Coons) interpolation: a structured grid of a four-sided block from its boundary nodes.

The block's sides meet at corners c00, c10, c11, c01::

    c01 ---- top ----- c11
     |                  |
    left              right         node (i, j): i along bottom and top, j along left and right
     |                  |
    c00 --- bottom --- c10

Opposite sides have the same number of nodes; each node of the grid blends the four
sides at the fractions of the way along them, so straight sides give straight grid lines
and the boundary nodes are reproduced exactly.
"""

from __future__ import annotations

import numpy as np

from .planar import norms

__all__ = ["coons_grid", "grid_quads"]


def _fractions(points: np.ndarray) -> np.ndarray:
    """Fractions (n,) of the way along the polyline through points (n, 2), 0 to 1."""
    along = np.concatenate([[0.0], norms(points[1:] - points[:-1]).cumsum()])
    return along / along[-1]


def coons_grid(bottom: np.ndarray, right: np.ndarray, top: np.ndarray, left: np.ndarray) -> np.ndarray:
    """Grid nodes (n, m, 2) of the block whose sides are bottom (n, 2) from c00 to c10, top (n, 2) from
    c01 to c11, left (m, 2) from c00 to c01 and right (m, 2) from c10 to c11."""
    xi = 0.5 * (_fractions(bottom) + _fractions(top))[:, None, None]  # (n, 1, 1)
    eta = 0.5 * (_fractions(left) + _fractions(right))[None, :, None]  # (1, m, 1)
    c00, c10, c01, c11 = bottom[0], bottom[-1], top[0], top[-1]
    grid = ((1 - eta) * bottom[:, None] + eta * top[:, None] + (1 - xi) * left[None] + xi * right[None]
            - ((1 - xi) * (1 - eta) * c00 + xi * (1 - eta) * c10 + (1 - xi) * eta * c01 + xi * eta * c11))
    grid[:, 0], grid[:, -1], grid[0], grid[-1] = bottom, top, left, right
    return grid


def grid_quads(ids: np.ndarray) -> np.ndarray:
    """Quads (( n - 1) (m - 1), 4) of a grid whose node (i, j) has index ids[i, j] (n, m): cell (i, j)
    is (i, j), (i + 1, j), (i + 1, j + 1), (i, j + 1), counter-clockwise where i runs to the right of j."""
    a, b, c, d = ids[:-1, :-1], ids[1:, :-1], ids[1:, 1:], ids[:-1, 1:]
    return np.stack([a, b, c, d], axis=-1).reshape(-1, 4)
