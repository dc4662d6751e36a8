"""Even grids: np.linspace's numbers for float ends, without its generality.

``np.linspace`` costs 5–10 µs a call on this code's small arrays, most of it in
dtype and broadcasting handling; a mesh asks for about twenty grids.
"""

from __future__ import annotations

import numpy as np

__all__ = ["even_grid"]


def even_grid(start: float, stop: float, num: int) -> np.ndarray:
    """``num`` evenly spaced floats (num,) from ``start`` to ``stop`` inclusive: the same numbers
    as ``np.linspace(start, stop, num)`` (the same steps, in the same order)."""
    step = (stop - start) / (num - 1) if num > 1 else 0.0
    if step == 0.0:  # one point, equal ends or a denormal step: numpy's own special cases
        return np.linspace(start, stop, num)
    grid = np.arange(num, dtype=float)
    grid *= step
    grid += start
    grid[-1] = stop
    return grid
