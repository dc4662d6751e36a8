"""Local width of a strip: the distance from each point of one side to the other side."""

from __future__ import annotations

import numpy as np

from ..errors import GeometryError
from .curve import Curve, merged_parameters

__all__ = ["local_width"]


def _distances(curve: Curve, other: Curve, grid: np.ndarray) -> np.ndarray:
    points = curve.point(grid)
    return np.linalg.norm(other.point(other.locate(points, refine=False)) - points, axis=1)


def local_width(curve: Curve, other: Curve, samples_per_width: float = 1.0, max_samples: int = 4_000_000) -> tuple[np.ndarray, np.ndarray]:
    """Parameters (m,) on ``curve`` and the distance (m,) from each to ``other``.

    The grid is refined until consecutive samples are at most
    1 / ``samples_per_width`` of the local width apart, so the result resolves
    the strip however its width varies along it. Raises GeometryError where the
    two curves touch.
    """
    grid = merged_parameters(curve.sample_parameters(), np.linspace(0.0, 1.0, 257))
    width = _distances(curve, other, grid)
    for _ in range(16):
        if width.min() <= 1e-12 * curve.length:
            x, y = curve.point(grid[[int(np.argmin(width))]])[0]
            raise GeometryError(f"the two long sides touch at ({x:.6g}, {y:.6g}); expected a strip of positive width")
        spacing = np.diff(grid) * curve.length
        coarse = spacing > np.minimum(width[1:], width[:-1]) / samples_per_width
        if not coarse.any() or len(grid) > max_samples:
            break
        grid = np.sort(np.concatenate([grid, 0.5 * (grid[1:] + grid[:-1])[coarse]]))
        width = _distances(curve, other, grid)
    return grid, width
