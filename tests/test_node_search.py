"""The max-min node search's derivatives (quadlayer_cad.core.node_search)."""

from __future__ import annotations

import numpy as np

from quadlayer_cad.core.node_search import quality_gradient
from quadlayer_cad.core.quality import scaled_jacobian
from quadlayer_cad.core.smoothing import smoothing_quality


def test_the_quality_gradient_is_the_finite_difference_of_the_smoothing_quality():
    rng = np.random.default_rng(7)
    square = np.array([[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]])
    tapering = np.array([[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.95, 1.0]])  # edge 2 shrinking: the taper guard binds
    quads = np.array([[0, 1, 2, 3]])
    assert smoothing_quality(tapering, quads)[0] < scaled_jacobian(tapering, quads)[0]
    for nodes in [square + 0.2 * rng.standard_normal((4, 2)) for _ in range(50)] + [tapering]:
        analytic = quality_gradient(nodes, quads)[0]
        step = 1e-7
        numeric = np.zeros((4, 2))
        for k in range(4):
            for c in range(2):
                moved = nodes.copy()
                moved[k, c] += step
                numeric[k, c] = (smoothing_quality(moved, quads)[0] - smoothing_quality(nodes, quads)[0]) / step
        assert np.abs(analytic - numeric).max() < 1e-4
