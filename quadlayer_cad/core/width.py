"""Local width of a strip: the distance from each point of one side to the other side."""

from __future__ import annotations

import numpy as np

from ..errors import GeometryError
from .curve import Curve, _project_on_polyline
from .planar import norms

__all__ = ["local_width"]


def local_width(curve: Curve, other: Curve, max_samples: int = 4_000_000) -> tuple[np.ndarray, np.ndarray]:
    """Parameters (m,) on ``curve`` and the distance (m,) from each to ``other``.

    Both curves are sampled uniformly in arc length, and the sampling is refined
    until the samples are no farther apart than the narrowest width they see,
    so the result resolves the strip however its width varies along it. The
    distance is measured to the other curve's sample polyline, which is enough
    for what it is used for (stage-1 bubble sizes). Raises GeometryError where
    the two curves touch.
    """
    count = 257
    while True:
        grid = np.linspace(0.0, 1.0, count)
        points = curve.point(grid)
        other_grid = np.linspace(0.0, 1.0, max(count, 257))
        other_points = other.point(other_grid)
        nearest = _project_on_polyline(other_points, other_grid, points, neighbours=1)
        width = norms(other.point(nearest) - points)
        if width.min() <= 1e-12 * curve.length:
            x, y = points[int(np.argmin(width))]
            raise GeometryError(f"the two long sides touch at ({x:.6g}, {y:.6g}); expected a strip of positive width")
        longest = max(curve.length, other.length)
        if longest / (count - 1) <= width.min() or count > max_samples:
            return grid, width
        count = int(min(max(2 * count - 1, 1.25 * longest / width.min() + 1), max_samples + 1))
