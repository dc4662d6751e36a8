"""Planar vector helpers for the hot paths: vectors (..., 2) in, numbers (...) out.

``np.linalg.norm(v, axis=1)`` on (n, 2) arrays is 3–7 times slower than
spelling the two components out; these are the spelled-out forms.
"""

from __future__ import annotations

import numpy as np

__all__ = ["norms", "units", "cross", "turn_degrees", "row_min", "row_max", "next_rows", "previous_rows"]


def norms(v: np.ndarray) -> np.ndarray:
    """Lengths (...) of vectors v (..., 2)."""
    x, y = v[..., 0], v[..., 1]
    return np.sqrt(x * x + y * y)


def units(v: np.ndarray) -> np.ndarray:
    """Unit vectors (..., 2) along v (..., 2); a zero vector stays zero."""
    return v / np.maximum(norms(v), 1e-300)[..., None]


def cross(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """z component (...) of a × b for vectors a, b (..., 2)."""
    return a[..., 0] * b[..., 1] - a[..., 1] * b[..., 0]


def turn_degrees(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Signed angle in degrees (n,) from directions a (n, 2) to b (n, 2), > 0 turning left."""
    return np.degrees(np.arctan2(cross(a, b), np.einsum("ij,ij->i", a, b)))


def row_min(a: np.ndarray) -> np.ndarray:
    """``a.min(axis=1)`` (n,) of a (n, k) with few columns (a quad's four corners), column by column: numpy's
    reduction along a short last axis is about five times slower than k - 1 elementwise minima."""
    out = a[:, 0].copy()
    for k in range(1, a.shape[1]):
        np.minimum(out, a[:, k], out=out)
    return out


def row_max(a: np.ndarray) -> np.ndarray:
    """``a.max(axis=1)`` (n,) of a (n, k) with few columns, column by column (see :func:`row_min`)."""
    out = a[:, 0].copy()
    for k in range(1, a.shape[1]):
        np.maximum(out, a[:, k], out=out)
    return out


def next_rows(a: np.ndarray) -> np.ndarray:
    """``np.roll(a, -1, axis=0)``: row i + 1 at i, the first row last (round a closed loop), without np.roll's overhead."""
    return np.concatenate([a[1:], a[:1]])


def previous_rows(a: np.ndarray) -> np.ndarray:
    """``np.roll(a, 1, axis=0)``: row i - 1 at i, the last row first."""
    return np.concatenate([a[-1:], a[:-1]])
