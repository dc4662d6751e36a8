"""Hypothesis strategies: random narrow strips (smooth centerline, varying width)."""

from __future__ import annotations

import numpy as np
from hypothesis import strategies as st
from scipy.interpolate import BSpline

SAMPLES = 300


@st.composite
def narrow_strips(draw):
    """(Γ1 (n, 2), Γ2 (n, 2), element length, description) of a random strip.

    The centerline is a clamped cubic B-spline through random control points;
    the width varies smoothly with max/min up to 4; the width is then scaled so
    that the centerline's radius of curvature is nowhere below ``radius_ratio``
    (0.6 to 5) times the local half-width — below 1 the inner side folds over
    itself, which must give a clean error, not a bad mesh.
    """
    n_ctrl = draw(st.integers(4, 9))
    steps = draw(st.lists(st.floats(0.5, 3.0), min_size=n_ctrl - 1, max_size=n_ctrl - 1))
    ys = draw(st.lists(st.floats(-2.5, 2.5), min_size=n_ctrl, max_size=n_ctrl))
    control = np.column_stack([np.concatenate([[0.0], np.cumsum(steps)]), ys])
    knots = np.concatenate([[0.0] * 4, np.linspace(0, 1, n_ctrl - 2)[1:-1], [1.0] * 4])
    spline = BSpline(knots, control, 3)
    t = np.linspace(0.0, 1.0, SAMPLES)
    c, d1, d2 = spline(t), spline.derivative()(t), spline.derivative(2)(t)
    speed = np.linalg.norm(d1, axis=1)
    curvature = np.abs(d1[:, 0] * d2[:, 1] - d1[:, 1] * d2[:, 0]) / speed**3
    ratio = draw(st.floats(1.0, 4.0))
    phase = draw(st.floats(0.0, 2 * np.pi))
    profile = 1.0 + (ratio - 1.0) * 0.5 * (1 + np.sin(2 * np.pi * t + phase))  # 1 .. ratio
    radius_ratio = draw(st.floats(0.6, 5.0))
    half = profile * np.min(1.0 / np.maximum(curvature, 1e-9) / (radius_ratio * profile))
    half = np.minimum(half, 0.2 * np.sum(np.linalg.norm(np.diff(c, axis=0), axis=1)) / ratio)
    normal = np.column_stack([-d1[:, 1], d1[:, 0]]) / speed[:, None]
    gamma1, gamma2 = c + half[:, None] * normal, c - half[:, None] * normal
    size = draw(st.floats(0.3, 2.0)) * 2 * half.min()
    return gamma1, gamma2, size, f"{n_ctrl} control points, width ratio {ratio:.2f}, R/h >= {radius_ratio:.2f}"
