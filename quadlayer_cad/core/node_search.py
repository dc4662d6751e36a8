"""The worst element round a few nodes raised as far as it goes: inner nodes move in the plane, boundary
nodes along their curves (so they stay exactly on them).

Laplacian smoothing settles a structured grid, but round a singular node (a junction's valence-3
centre, a layer transition) the best shape is not the mean of the neighbours, and moving one node
at a time stalls where several elements tie for the worst. Here the nodes move together: maximise
t subject to q_e(x) >= t for every element e touching them (q: :func:`~quadlayer_cad.core.smoothing.smoothing_quality`,
the scaled Jacobian guarded against tapering), by SLSQP (scipy), from where the nodes are. The result
is kept only if its worst element is better: quality never drops.
"""

from __future__ import annotations

import numpy as np

from .curve import Curve
from .planar import units
from .smoothing import smoothing_quality

__all__ = ["raise_worst", "neighbourhood"]

_ITERATIONS = 60


def neighbourhood(quads: np.ndarray, elements: np.ndarray, rings: int = 2) -> np.ndarray:
    """Node indices (k,) of ``elements`` (e,) and of the elements up to ``rings`` layers of neighbours round them."""
    nodes = np.unique(quads[elements])
    for _ in range(rings):
        touching = np.isin(quads, nodes).any(axis=1)
        nodes = np.unique(quads[touching])
    return nodes


def raise_worst(nodes: np.ndarray, quads: np.ndarray, ids: np.ndarray, curves: list[Curve | None]) -> tuple[np.ndarray, np.ndarray]:
    """Nodes (N, 2) moved to raise the worst element round ``ids`` (k,), and the curve parameters (k,) of those on a
    curve (NaN inside): ``curves[i]`` is the curve node ids[i] slides on (None: it moves freely; a node at a
    curve's end stays)."""
    from scipy.optimize import minimize

    nodes = np.array(nodes, dtype=float)
    s = np.array([np.nan if c is None else float(c.locate(nodes[i][None])[0]) for i, c in zip(ids, curves)])
    free = np.array([c is None for c in curves], bool)
    sliding = np.array([c is not None and 1e-9 < u < 1.0 - 1e-9 for c, u in zip(curves, s)], bool)
    elements = np.flatnonzero(np.isin(quads, ids[free | sliding]).any(axis=1))
    if not len(elements):
        return nodes, s
    local = quads[elements]
    inner, slide = ids[free], ids[sliding]
    slide_curves = [c for c, on in zip(curves, sliding) if on]
    tangents = np.array([units(c.tangent(np.array([u]))[0]) for c, u in zip(slide_curves, s[sliding])]).reshape(-1, 2)
    n = 2 * len(inner)

    def placed(x: np.ndarray) -> np.ndarray:  # boundary nodes along their tangents: numpy only, for the search
        p = nodes.copy()
        p[inner] = x[:n].reshape(-1, 2)
        p[slide] = nodes[slide] + x[n:, None] * tangents
        return p

    start = smoothing_quality(nodes, local).min()
    x0 = np.concatenate([nodes[inner].ravel(), np.zeros(len(slide)), [start]])
    result = minimize(lambda z: -z[-1], x0, method="SLSQP",
                      constraints=[{"type": "ineq", "fun": lambda z: smoothing_quality(placed(z[:-1]), local) - z[-1]}],
                      options={"maxiter": _ITERATIONS})
    moved = placed(result.x[:-1])
    along = s[sliding] + result.x[n:-1] / np.array([c.length for c in slide_curves])
    if ((along <= 0.0) | (along >= 1.0)).any():
        return nodes, s
    for i, curve, u in zip(slide, slide_curves, along):  # onto the curves, exactly
        moved[i] = curve.point(np.array([u]))[0]
    if smoothing_quality(moved, local).min() <= start + 1e-9:
        return nodes, s
    s[sliding] = along
    return moved, s
