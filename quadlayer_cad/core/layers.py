"""Uniform multi-layer meshes: every column N1j N2j split into k layers (paper §7, mesh A of §9).

Nodes are numbered column by column: node j (k + 1) + l is layer line l of
column j, l = 0 on Γ1 ... l = k on Γ2 (for k = 1 this is 2j = N1j, 2j+1 = N2j)::

    Γ1  N1j ---------- N1j+1        quad (j, l), Γ1 left of the axis:
         |    (j, 0)     |            (a, a + 1, a + k + 2, a + k + 1),
        ... ---------- ...            a = j (k + 1) + l
         |   (j, k-1)    |          Γ1 right: the same four, mirrored
    Γ2  N2j ---------- N2j+1
"""

from __future__ import annotations

import numpy as np

from ..errors import OptionError

__all__ = ["check_layers", "column_nodes", "layered_quads"]


def check_layers(layers) -> int:
    """``layers`` as an int >= 1, or OptionError naming the bad value."""
    if isinstance(layers, bool) or not isinstance(layers, (int, np.integer)) or layers < 1:
        raise OptionError(f"layers must be a whole number >= 1; got {layers!r}")
    return int(layers)


def column_nodes(row1: np.ndarray, row2: np.ndarray, layers: int) -> np.ndarray:
    """Nodes (n (k + 1), 2): each column from row1[j] (Γ1) to row2[j] (Γ2) split evenly into k layers."""
    t = np.linspace(0.0, 1.0, layers + 1)[None, :, None]
    return ((1.0 - t) * row1[:, None, :] + t * row2[:, None, :]).reshape(-1, 2)


def layered_quads(columns: int, layers: int, gamma1_left: bool) -> np.ndarray:
    """Quads ((columns - 1) k, 4) int64, counter-clockwise, for the column-by-column numbering."""
    j, l = np.meshgrid(np.arange(columns - 1, dtype=np.int64), np.arange(layers, dtype=np.int64), indexing="ij")
    a = (j * (layers + 1) + l).ravel()
    b, c, d = a + 1, a + layers + 2, a + layers + 1
    if gamma1_left:
        return np.column_stack([a, b, c, d])
    return np.column_stack([a, d, c, b])
