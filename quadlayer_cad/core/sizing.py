"""Element length distributions d(x) (paper §2).

A size field maps points on the chordal axis (n, 2), and the local width of the
domain there (n,), to requested element lengths (n,). A bare number means
:class:`Uniform`; any callable ``f(points) -> lengths`` is accepted too.
"""

from __future__ import annotations

from typing import Callable, Union

import numpy as np

from ..errors import SizeFieldError

__all__ = ["SizeField", "Uniform", "CallableSize", "as_size_field", "SizeLike"]


class SizeField:
    """Base class: ``lengths(points, width)`` with points (n, 2), width (n,) -> (n,)."""

    def lengths(self, points: np.ndarray, width: np.ndarray) -> np.ndarray:
        raise NotImplementedError

    def checked_lengths(self, points: np.ndarray, width: np.ndarray) -> np.ndarray:
        """:meth:`lengths`, with a :class:`SizeFieldError` naming the first bad value."""
        try:
            d = np.asarray(self.lengths(points, width), dtype=float)
        except SizeFieldError:
            raise
        except Exception as exc:  # a user's callable failed
            raise SizeFieldError(f"the size field {self!r} failed: {exc}") from exc
        d = np.broadcast_to(d, (len(points),)) if d.ndim == 0 else d.reshape(-1)
        if d.shape != (len(points),):
            raise SizeFieldError(f"the size field returned {d.shape[0]} lengths for {len(points)} points")
        bad = ~np.isfinite(d) | (d <= 0)
        if bad.any():
            i = int(np.argmax(bad))
            x, y = points[i]
            raise SizeFieldError(
                f"the element length must be positive and finite; the size field gives {float(d[i])!r} "
                f"at ({x:.6g}, {y:.6g})"
            )
        return d


class Uniform(SizeField):
    """Every element has the same length."""

    def __init__(self, length: float):
        length = float(length)
        if not np.isfinite(length) or length <= 0:
            raise SizeFieldError(f"the element length must be positive and finite; got size={length!r}")
        self.length = length

    def lengths(self, points, width):
        return np.full(len(points), self.length)

    def __repr__(self) -> str:
        return f"Uniform({self.length!r})"


class CallableSize(SizeField):
    """A user function ``f(points (n, 2)) -> lengths (n,)``."""

    def __init__(self, function: Callable[[np.ndarray], np.ndarray]):
        self.function = function

    def lengths(self, points, width):
        return self.function(points)

    def __repr__(self) -> str:
        return f"CallableSize({getattr(self.function, '__name__', self.function)!r})"


SizeLike = Union[float, int, SizeField, Callable[[np.ndarray], np.ndarray]]


def as_size_field(size: SizeLike) -> SizeField:
    """A :class:`SizeField` from a number, a SizeField, or a callable."""
    if isinstance(size, SizeField):
        return size
    if isinstance(size, (int, float, np.integer, np.floating)) and not isinstance(size, bool):
        return Uniform(float(size))
    if callable(size):
        return CallableSize(size)
    raise SizeFieldError(f"size must be a number, a SizeField or a callable; got {size!r}")
