"""Element length distributions d(x) (paper §2): the five kinds, and gradation.

A size field is asked for lengths at axis points and told what the strip is
like there (:class:`Stations`: points (n, 2), local width (n,), boundary
curvature (n,)); it answers with lengths (n,). The kinds:

=====================  ==============================================================
``Uniform(d)``          every element d long (a bare number means this)
``UniformAspect(r)``    length = r × local width: one aspect ratio as the section
                        thickens and thins (paper Fig. 11a)
``CurvatureBased(...)`` length = angle / κ, clipped to [min_length, max_length], κ the
                        larger |curvature| of Γ1 and Γ2 where the column meets them
                        (exact CAD curvature): no side turns by more than ``angle``
                        over one element (paper Fig. 12)
``FromField(...)``      lengths from values of an earlier analysis at scattered
                        points, interpolated, then mapped value -> length
``FromPoints({...})``   lengths chosen at a few points, interpolated (inverse distance)
any callable            ``f(points (n, 2)) -> lengths (n,)``
=====================  ==============================================================

:func:`graded` limits a length table along the axis so that neighbouring
elements differ by at most a ratio ``grading`` (default 1.3).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Callable, Mapping, Union

import numpy as np

from ..errors import SizeFieldError
from .checks import positive_number

__all__ = [
    "Stations",
    "SizeField",
    "Uniform",
    "UniformAspect",
    "CurvatureBased",
    "FromField",
    "FromPoints",
    "CallableSize",
    "as_size_field",
    "graded",
    "check_grading",
    "SizeLike",
    "DEFAULT_GRADING",
    "AXIS_TURN",
]

DEFAULT_GRADING = 1.3
"""Neighbouring elements differ in length by at most this ratio unless told otherwise."""
AXIS_TURN = math.radians(60.0)
"""No column of a strip is longer along its axis than the axis turns by this much (radians) in, whatever length is asked
for (unless a column count is given): where a strip bends round about its own thickness, longer columns cut across the
outside of the bend (one across a U's bottom left out most of it), and one column across a half ring is degenerate."""


@dataclass(frozen=True)
class Stations:
    """What a size field is told: axis points (n, 2), local width (n,), boundary curvature (n,) >= 0."""

    points: np.ndarray
    width: np.ndarray
    curvature: np.ndarray


def _positive(name: str, value) -> float:
    try:
        float(value)
    except (TypeError, ValueError):
        raise SizeFieldError(f"{name} must be a number; got {value!r}") from None
    return positive_number(value, f"{name} must be positive and finite; got {name}={{value!r}}", SizeFieldError)


class SizeField:
    """Base class: ``lengths(at: Stations) -> (n,)``."""

    uses_geometry: bool = True
    """Whether :meth:`lengths` reads ``at.width`` or ``at.curvature``. Fields that do not
    say False, and the pipeline then skips measuring them (they arrive as NaN)."""

    def lengths(self, at: Stations) -> np.ndarray:
        raise NotImplementedError

    def checked_lengths(self, at: Stations) -> np.ndarray:
        """:meth:`lengths`, with a :class:`SizeFieldError` naming the first bad value and where."""
        try:
            d = np.asarray(self.lengths(at), dtype=float)
        except SizeFieldError:
            raise
        except Exception as exc:  # a user's callable failed
            raise SizeFieldError(f"the size field {self!r} failed: {type(exc).__name__}: {exc}") from exc
        n = len(at.points)
        d = np.broadcast_to(d, (n,)) if d.ndim == 0 else d.reshape(-1)
        if d.shape != (n,):
            raise SizeFieldError(f"the size field returned {d.shape[0]} lengths for {n} points")
        bad = ~np.isfinite(d) | (d <= 0)
        if bad.any():
            i = int(np.argmax(bad))
            x, y = at.points[i]
            raise SizeFieldError(
                f"the element length must be positive and finite; the size field gives {float(d[i])!r} "
                f"at ({x:.6g}, {y:.6g})"
            )
        return d


class Uniform(SizeField):
    """Every element has the same length."""

    uses_geometry = False

    def __init__(self, length: float):
        self.length = _positive("size", length)

    def lengths(self, at):
        return np.full(len(at.points), self.length)

    def __repr__(self) -> str:
        return f"Uniform({self.length!r})"


class UniformAspect(SizeField):
    """Element length = ``ratio`` × local width: every element has the same aspect ratio."""

    def __init__(self, ratio: float = 1.0):
        self.ratio = _positive("ratio", ratio)

    def lengths(self, at):
        return self.ratio * at.width

    def __repr__(self) -> str:
        return f"UniformAspect({self.ratio!r})"


class CurvatureBased(SizeField):
    """Shorter elements where a lengthwise side curves: length = angle / κ in [min_length, max_length].

    κ is the larger |curvature| of Γ1 and Γ2 at the two ends of the column (the
    exact curvature of the CAD edges), so neither side turns by more than
    ``angle`` (radians; default 15°) over one element length.
    """

    def __init__(self, min_length: float, max_length: float, angle: float = math.radians(15.0)):
        self.min_length = _positive("min_length", min_length)
        self.max_length = _positive("max_length", max_length)
        self.angle = _positive("angle", angle)
        if self.max_length < self.min_length:
            raise SizeFieldError(f"max_length {max_length} is below min_length {min_length}")

    def lengths(self, at):
        with np.errstate(divide="ignore"):
            wanted = self.angle / np.abs(at.curvature)
        return np.clip(np.nan_to_num(wanted, nan=self.max_length, posinf=self.max_length), self.min_length, self.max_length)

    def __repr__(self) -> str:
        return f"CurvatureBased({self.min_length!r}, {self.max_length!r}, angle={self.angle!r})"


def _scattered(points, values, what: str) -> tuple[np.ndarray, np.ndarray]:
    points = np.asarray(points, dtype=float)
    values = np.asarray(values, dtype=float).reshape(-1)
    if points.ndim != 2 or points.shape[1] != 2 or len(points) != len(values) or len(points) == 0:
        raise SizeFieldError(f"{what} needs points (m, 2) and m values; got {points.shape} and {values.shape}")
    if not (np.all(np.isfinite(points)) and np.all(np.isfinite(values))):
        raise SizeFieldError(f"{what}: points and values must be finite")
    return points, values


class FromField(SizeField):
    """Lengths from an earlier analysis: ``values`` (m,) at scattered ``points`` (m, 2).

    Values are interpolated linearly (nearest value outside their convex hull,
    and everywhere when the points are collinear)
    and mapped to lengths by ``to_length(values) -> lengths``; by default the
    value range maps linearly onto [max_length, min_length], so the largest
    value (an error indicator, a strain) gets the shortest elements.
    """

    uses_geometry = False

    def __init__(self, points, values, to_length: Callable[[np.ndarray], np.ndarray] | None = None,
                 min_length: float | None = None, max_length: float | None = None):
        from scipy.interpolate import LinearNDInterpolator, NearestNDInterpolator

        self.points, self.values = _scattered(points, values, "FromField")
        if to_length is None:
            if min_length is None or max_length is None:
                raise SizeFieldError("FromField needs to_length, or both min_length and max_length")
            lo, hi = _positive("min_length", min_length), _positive("max_length", max_length)
            v0, v1 = float(self.values.min()), float(self.values.max())
            span = v1 - v0 if v1 > v0 else 1.0
            to_length = lambda v: hi + (lo - hi) * (v - v0) / span  # noqa: E731
        self.to_length = to_length
        self._nearest = NearestNDInterpolator(self.points, self.values)
        try:
            self._linear = LinearNDInterpolator(self.points, self.values) if len(self.points) >= 3 else None
        except Exception:  # collinear or coincident points: qhull cannot triangulate them
            self._linear = None

    def values_at(self, points: np.ndarray) -> np.ndarray:
        """Interpolated field values (n,) at points (n, 2)."""
        v = self._linear(points) if self._linear is not None else np.full(len(points), np.nan)
        missing = ~np.isfinite(v)
        v[missing] = self._nearest(points[missing])
        return v

    def lengths(self, at):
        return self.to_length(self.values_at(at.points))

    def __repr__(self) -> str:
        return f"FromField({len(self.points)} points)"


class FromPoints(SizeField):
    """Lengths chosen at a few points, ``{(x, y): length}``, interpolated by inverse distance squared."""

    uses_geometry = False

    def __init__(self, lengths: Mapping[tuple[float, float], float]):
        if not isinstance(lengths, Mapping) or not lengths:
            raise SizeFieldError(f"FromPoints needs a mapping of (x, y): length pairs, at least one; got {lengths!r:.60}")
        self.points, self.values = _scattered(list(lengths.keys()), list(lengths.values()), "FromPoints")
        bad = self.values <= 0
        if bad.any():
            x, y = self.points[int(np.argmax(bad))]
            raise SizeFieldError(f"FromPoints: the length at ({x:.6g}, {y:.6g}) must be positive; got {self.values[bad][0]}")

    def lengths(self, at):
        d2 = ((at.points[:, None, :] - self.points[None, :, :]) ** 2).sum(axis=2)
        exact = d2 <= 1e-300
        weight = 1.0 / np.where(exact, 1.0, d2)
        weight = np.where(exact.any(axis=1)[:, None], exact.astype(float), weight)
        return (weight @ self.values) / weight.sum(axis=1)

    def __repr__(self) -> str:
        return f"FromPoints({len(self.points)} points)"


class CallableSize(SizeField):
    """A user function ``f(points (n, 2)) -> lengths (n,)``."""

    uses_geometry = False

    def __init__(self, function: Callable[[np.ndarray], np.ndarray]):
        self.function = function

    def lengths(self, at):
        return self.function(at.points)

    def __repr__(self) -> str:
        return f"CallableSize({getattr(self.function, '__name__', self.function)!r})"


SizeLike = Union[float, int, SizeField, Callable[[np.ndarray], np.ndarray]]


def as_size_field(size: SizeLike) -> SizeField:
    """A :class:`SizeField` from a number, a SizeField, or a callable."""
    if isinstance(size, SizeField):
        return size
    if isinstance(size, (int, float, np.integer, np.floating)) and not isinstance(size, bool):
        return Uniform(size)
    if callable(size):
        return CallableSize(size)
    raise SizeFieldError(f"size must be a number, a SizeField or a callable; got {size!r}")


def check_grading(grading) -> float:
    """``grading`` as a float >= 1 (inf: no limit), or SizeFieldError naming the bad value."""
    try:
        value = float(grading)
    except (TypeError, ValueError):
        raise SizeFieldError(f"grading must be a number >= 1; got {grading!r}") from None
    if not value >= 1.0:
        raise SizeFieldError(
            f"grading must be a number >= 1 (the largest ratio of neighbouring element lengths); got {grading!r}"
        )
    return value


def graded(arc: np.ndarray, lengths: np.ndarray, grading: float = DEFAULT_GRADING) -> np.ndarray:
    """The largest lengths (m,) <= ``lengths`` that grow by at most (grading - 1) per unit of arc length.

    arc (m,) ascending arc-length positions, lengths (m,). With d(x) limited
    this way, an element next to one of length d is at most grading × d long.
    """
    slope = grading - 1.0
    if not math.isfinite(slope):
        return lengths
    forward = np.minimum.accumulate(lengths - slope * arc) + slope * arc
    backward = np.minimum.accumulate((lengths + slope * arc)[::-1])[::-1] - slope * arc
    return np.minimum(lengths, np.minimum(forward, backward))
