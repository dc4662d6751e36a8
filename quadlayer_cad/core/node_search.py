"""A pattern search that raises the worst element around a few nodes: inner nodes move in the plane,
boundary nodes along their curves (so they stay exactly on them).

Laplacian smoothing settles a structured grid, but round a singular node (a junction's valence-3
centre, a layer transition) the best shape is not the mean of the neighbours. Here each node in
turn tries steps in eight directions (or two along its curve) of a size that halves when nothing
helps, and takes the one that most raises the smallest :func:`~quadlayer_cad.core.smoothing.smoothing_quality`
of its elements. The worst element never gets worse: a node only moves to a better place.
"""

from __future__ import annotations

import numpy as np

from .curve import Curve
from .planar import norms
from .smoothing import _local_quality, node_elements

__all__ = ["raise_worst", "neighbourhood"]

_DIRECTIONS = np.array([[np.cos(a), np.sin(a)] for a in np.linspace(0.0, 2 * np.pi, 8, endpoint=False)])
_SHRINK = 0.5
_ROUNDS = 6  #: step sizes tried, each half the one before (from a fifth of the node's shortest edge)


def neighbourhood(quads: np.ndarray, elements: np.ndarray, rings: int = 2) -> np.ndarray:
    """Node indices (k,) of ``elements`` (e,) and of the elements up to ``rings`` layers of neighbours round them."""
    nodes = np.unique(quads[elements])
    for _ in range(rings):
        touching = np.isin(quads, nodes).any(axis=1)
        nodes = np.unique(quads[touching])
    return nodes


def raise_worst(nodes: np.ndarray, quads: np.ndarray, ids: np.ndarray, curves: list[Curve | None],
                sweeps: int = 12) -> tuple[np.ndarray, np.ndarray]:
    """Nodes (N, 2) moved to raise the worst element round each of ``ids`` (k,), and the curve parameters (k,)
    of those on a curve (NaN inside): ``curves[i]`` is the curve node ids[i] slides on (None: it moves freely;
    a node at a curve's end stays)."""
    nodes = np.array(nodes, dtype=float)
    around = node_elements(quads, len(nodes))
    s = np.array([np.nan if c is None else float(c.locate(nodes[i][None])[0]) for i, c in zip(ids, curves)])
    edge = norms(nodes[quads] - nodes[quads[:, [1, 2, 3, 0]]]).min(axis=1)  # (M,) each element's shortest edge
    step = np.array([0.2 * edge[around[i][around[i] >= 0]].min() for i in ids])
    for _ in range(sweeps):
        moved = False
        for k, (i, curve) in enumerate(zip(ids, curves)):
            if curve is not None and not 1e-12 < s[k] < 1.0 - 1e-12:
                continue
            here = _local_quality(nodes, quads, around, np.array([i]), nodes[i][None])[0]
            size = step[k]
            for _ in range(_ROUNDS):
                if curve is None:
                    trial = nodes[i] + size * _DIRECTIONS
                    trial_s = None
                else:
                    trial_s = np.clip(s[k] + size / curve.length * np.array([-1.0, 1.0]), 0.0, 1.0)
                    trial = curve.point(trial_s)
                q = _local_quality(nodes, quads, around, np.full(len(trial), i), trial)
                best = int(np.argmax(q))
                if q[best] > here + 1e-9:
                    nodes[i], here, moved = trial[best], q[best], True
                    if trial_s is not None:
                        s[k] = trial_s[best]
                    break
                size *= _SHRINK
        if not moved:
            break
    return nodes, s
