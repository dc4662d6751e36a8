"""The conventional single-layer mesh of paper Fig. 2, for comparison only.

n + 1 nodes spread uniformly by arc length along each of Γ1 and Γ2, node j of
one side joined straight to node j of the other. Where the two sides have
different lengths (every bend) or the curvature changes, the columns shear;
this is what Quad-Layer improves on.
"""

from __future__ import annotations

import numpy as np

from .checks import whole_number
from .curve import as_curve
from .layers import build_layers
from .quads import gamma1_is_left

__all__ = ["uniform_node_mesh"]


def uniform_node_mesh(gamma1, gamma2, elements: int, layers: int = 1) -> tuple[np.ndarray, np.ndarray]:
    """Nodes ((n+1)(k+1), 2) and counter-clockwise quads (n k, 4) of the uniform-node method: ``elements`` (n) columns
    between nodes spread evenly by arc length along each long side, each split evenly into ``layers`` (k) along its
    straight line across (the conventional layered mesh an FE comparison sets against ours: same columns, same
    layers)."""
    elements, layers = whole_number(elements, "elements"), whole_number(layers, "layers")
    g1, g2 = as_curve(gamma1), as_curve(gamma2)
    s = np.linspace(0.0, 1.0, elements + 1)
    built = build_layers(g1.point(s), g2.point(s), np.full(len(s), layers, np.int64), None, gamma1_is_left(g1, g2))
    return built.nodes, built.quads
