"""Short CAD edges that force poor elements: what to tell a user whose mesh is valid but poor because of them.

Every vertex of a face is a node of its mesh (the guard sees to it), so an edge far shorter than the elements, a
sliver left where two rectangles of a union nearly line up (a corner 0.0006 off the side it was meant to sit on),
forces a tiny element, or a flat one, beside elements of full length. The mesh is right, but poor there, and the fix
is in the CAD model: line the shapes up, or take the edge out.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .curve import Curve
from .planar import norms
from .quality import scaled_jacobian

__all__ = ["POOR", "SHORT", "ShortEdge", "short_edges_at_poor_elements"]

POOR = 0.5
"""An element below this scaled Jacobian is poor."""
SHORT = 0.05
"""An edge shorter than this many times the longest side of a poor element at its end is short."""


@dataclass(frozen=True)
class ShortEdge:
    """A face edge ``length`` long from ``start`` (2,) to ``end`` (2,), beside an element whose sides reach
    ``element_length`` and whose scaled Jacobian is ``quality``."""

    length: float
    start: np.ndarray
    end: np.ndarray
    element_length: float
    quality: float


def short_edges_at_poor_elements(nodes: np.ndarray, quads: np.ndarray, curves: list[Curve],
                                 quality: np.ndarray | None = None) -> list[ShortEdge]:
    """The face edges (``curves``, in the mesh's coordinates) shorter than SHORT times the longest side of a poor
    element (below POOR) that has a node at one of their ends, shortest first; [] where no element is poor.
    ``quality`` (M,): the quads' scaled Jacobians, if already known."""
    quality = scaled_jacobian(nodes, quads) if quality is None else quality
    poor = np.flatnonzero(quality < POOR)
    if not len(poor):
        return []
    corners = nodes[quads[poor]]  # (p, 4, 2)
    longest = norms(corners - corners[:, [1, 2, 3, 0]]).max(axis=1)  # (p,)
    scale = 1e-9 * float(np.ptp(nodes, axis=0).max())
    found = []
    for curve in curves:
        ends = curve.ends()[0]  # (2, 2)
        at = (norms(corners[:, :, None, :] - ends[None, None]) <= scale).any(axis=(1, 2))  # (p,): a poor element at an end
        if at.any() and curve.length < SHORT * float(longest[at].max()):
            k = int(np.flatnonzero(at)[np.argmin(quality[poor][at])])
            found.append(ShortEdge(float(curve.length), ends[0], ends[1], float(longest[k]), float(quality[poor][k])))
    return sorted(found, key=lambda e: e.length)
