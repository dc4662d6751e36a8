"""The conventional single-layer mesh of paper Fig. 2, for comparison only.

n + 1 nodes spread uniformly by arc length along each of Γ1 and Γ2, node j of
one side joined straight to node j of the other. Where the two sides have
different lengths (every bend) or the curvature changes, the columns shear;
this is what Quad-Layer improves on.
"""

from __future__ import annotations

import numpy as np

from ..errors import OptionError
from .curve import as_curve
from .layers import build_layers
from .quads import gamma1_is_left

__all__ = ["uniform_node_mesh"]


def uniform_node_mesh(gamma1, gamma2, elements: int) -> tuple[np.ndarray, np.ndarray]:
    """Nodes (2(n+1), 2) and counter-clockwise quads (n, 4) of the uniform-node method."""
    if isinstance(elements, bool) or not isinstance(elements, (int, np.integer)) or elements < 1:
        raise OptionError(f"elements must be a whole number >= 1; got {elements!r}")
    g1, g2 = as_curve(gamma1), as_curve(gamma2)
    s = np.linspace(0.0, 1.0, int(elements) + 1)
    built = build_layers(g1.point(s), g2.point(s), np.ones(len(s), np.int64), None, gamma1_is_left(g1, g2))
    return built.nodes, built.quads
