"""Where straight lines meet a curve: the station lines of paper §7 against Γ1 and Γ2."""

from __future__ import annotations

import numpy as np

from .curve import Curve
from .planar import cross, units

__all__ = ["intersect_lines"]

_NEWTON_STEPS = 12


def intersect_lines(
    curve: Curve, origins: np.ndarray, directions: np.ndarray, guess: np.ndarray, tolerance: float = 1e-12
) -> tuple[np.ndarray, np.ndarray]:
    """Parameters u (n,) where the lines X + t D meet ``curve``, and a success mask (n,).

    origins, directions: (n, 2); guess: (n,) starting parameters (the closest
    curve point to X is a good one). Newton's method on g(u) = D × (C(u) − X)
    from the guess; lines it does not settle are scanned along the curve's
    sample polyline for the crossing nearest to X, then refined by bisection.
    A line that does not meet the curve at all gets ok = False.
    """
    origins = np.asarray(origins, dtype=float)
    directions = np.asarray(directions, dtype=float)
    directions = units(directions)
    scale = tolerance * max(curve.length, 1e-300)
    u = np.asarray(guess, dtype=float).clip(0.0, 1.0)
    active = np.arange(len(u))
    earlier = np.full(len(u), np.nan)  # each line's u the step before
    for _ in range(_NEWTON_STEPS):
        points, tangents = curve.point_and_tangent(u[active])
        g = cross(directions[active], points - origins[active])
        dg = cross(directions[active], tangents)
        step = np.where(np.abs(dg) > 1e-300, g / np.where(dg == 0, 1.0, dg), 0.0)
        before = u[active]
        u[active] = (before - step).clip(0.0, 1.0)
        # a u where it was one or two steps ago (held at an end, or thrown from end to end) would go round so: no root
        # Newton reaches, left to the scan below
        cycling = (u[active] == before) | (u[active] == earlier[active])
        earlier[active] = before
        active = active[(np.abs(step) > 1e-15) & ~cycling]
        if len(active) == 0:
            break
    g = cross(directions, curve.point(u) - origins)
    ok = np.abs(g) <= scale * 10
    bad = (~ok).nonzero()[0]
    if len(bad):
        grid = curve.sample_parameters()
        polyline = curve.point(grid)
        for i in bad:
            found = _scan(curve, grid, polyline, origins[i], directions[i], scale)
            if found is not None:
                u[i], ok[i] = found, True
    return u, ok


def _scan(curve: Curve, grid, polyline, origin, direction, scale) -> float | None:
    """The crossing of one line with the curve nearest to ``origin``, or None."""
    g = direction[0] * (polyline[:, 1] - origin[1]) - direction[1] * (polyline[:, 0] - origin[0])
    change = np.flatnonzero(np.sign(g[:-1]) * np.sign(g[1:]) <= 0)
    if len(change) == 0:
        return None
    along = np.abs((polyline[change] - origin) @ direction)
    k = change[np.argmin(along)]
    lo, hi = grid[k], grid[k + 1]
    g_lo = g[k]
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        p = curve.point(np.array([mid]))[0]
        g_mid = direction[0] * (p[1] - origin[1]) - direction[1] * (p[0] - origin[0])
        if abs(g_mid) <= scale or hi - lo < 1e-16:
            return mid
        if np.sign(g_mid) == np.sign(g_lo):
            lo, g_lo = mid, g_mid
        else:
            hi = mid
    return 0.5 * (lo + hi)
