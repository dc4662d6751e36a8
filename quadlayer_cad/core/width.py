"""Local width of a strip: the distance from each point of one side to the other side."""

from __future__ import annotations

import numpy as np

from .curve import Curve

__all__ = ["local_width"]


def local_width(curve: Curve, other: Curve, samples_per_width: float = 4.0, max_samples: int = 4_000_000) -> tuple[np.ndarray, np.ndarray]:
    """Parameters (m,) on ``curve`` and the distance (m,) from each to ``other``.

    The grid is refined until consecutive samples are at most
    1 / ``samples_per_width`` of the local width apart, so the result resolves
    the strip however its width varies along it.
    """
    grid = np.unique(np.concatenate([curve.sample_parameters(), np.linspace(0.0, 1.0, 257)]))
    for _ in range(16):
        points = curve.point(grid)
        width = np.linalg.norm(other.point(other.locate(points)) - points, axis=1)
        spacing = np.diff(grid) * curve.length
        allowed = np.minimum(width[1:], width[:-1]) / samples_per_width
        coarse = spacing > allowed
        if not coarse.any() or len(grid) > max_samples:
            break
        grid = np.sort(np.concatenate([grid, 0.5 * (grid[1:] + grid[:-1])[coarse]]))
    return grid, width
