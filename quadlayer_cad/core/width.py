"""Local width of a strip: the distance from each point of one side to the other side."""

from __future__ import annotations

import numpy as np

from ..errors import GeometryError
from .curve import Curve, project_on_polyline
from .grid import even_grid
from .planar import norms

__all__ = ["local_widths", "FIRST_SAMPLES"]

FIRST_SAMPLES = 129  #: samples a side to start with (refined where the strip is narrower than their spacing)


def local_widths(gamma1: Curve, gamma2: Curve, max_samples: int = 4_000_000) -> list[tuple[np.ndarray, np.ndarray]]:
    """For Γ1 and for Γ2: parameters (m,) on it and the distance (m,) from each to the other side.

    Both curves are sampled uniformly in arc length, the same number of samples
    each, and the sampling is refined until the samples are no farther apart than
    the narrowest width they see, so the result resolves the strip however its
    width varies along it. The distance is measured to the other curve at the
    parameter of the closest point of its sample polyline, which is enough for
    what it is used for (stage-1 bubble sizes).
    Raises GeometryError where the two curves touch.
    """
    count = FIRST_SAMPLES
    longest = max(gamma1.length, gamma2.length)
    while True:
        grid = even_grid(0.0, 1.0, count)
        samples = [gamma1.point(grid), gamma2.point(grid)]
        widths = []
        for curve, points, other, other_points in ((gamma1, samples[0], gamma2, samples[1]), (gamma2, samples[1], gamma1, samples[0])):
            nearest = project_on_polyline(other_points, grid, points, neighbours=1)
            width = norms(other.point(nearest) - points)
            if width.min() <= 1e-12 * curve.length:
                x, y = points[int(np.argmin(width))]
                raise GeometryError(f"the two long sides touch at ({x:.6g}, {y:.6g}); expected a strip of positive width")
            widths.append(width)
        narrowest = min(w.min() for w in widths)
        if longest / (count - 1) <= narrowest or count > max_samples:
            return [(grid, widths[0]), (grid, widths[1])]
        count = int(min(max(2 * count - 1, 1.25 * longest / narrowest + 1), max_samples + 1))

