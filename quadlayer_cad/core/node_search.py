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

_ITERATIONS = 25
_GOOD = 0.95  #: a neighbourhood whose worst element is this good already is left alone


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
    s = np.full(len(ids), np.nan)
    for curve in {id(c): c for c in curves if c is not None}.values():  # one search per curve
        on = np.array([c is curve for c in curves])
        s[on] = curve.locate(nodes[ids[on]])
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
    if start >= _GOOD:
        return nodes, s
    x0 = np.concatenate([nodes[inner].ravel(), np.zeros(len(slide)), [start]])
    var_node = np.concatenate([np.repeat(inner, 2), slide])
    var_direction = np.concatenate([np.tile(np.eye(2), (len(inner), 1)), tangents])
    rounds = _rounds(local, var_node, np.concatenate([np.tile([0, 1], len(inner)), np.zeros(len(slide), np.int64)]))
    step = 1e-7 * float(np.ptp(nodes[local.ravel()], axis=0).max())

    def quality(z: np.ndarray) -> np.ndarray:
        return smoothing_quality(placed(z[:-1]), local) - z[-1]

    def jacobian(z: np.ndarray) -> np.ndarray:  # (E, variables): each element sees one node of a round
        p, q = placed(z[:-1]), smoothing_quality(placed(z[:-1]), local)
        out = np.zeros((len(local), len(z)))
        out[:, -1] = -1.0
        for chosen in rounds:
            moved = p.copy()
            moved[var_node[chosen]] += step * var_direction[chosen]
            change = (smoothing_quality(moved, local) - q) / step
            var_of = np.full(len(p), -1)
            var_of[var_node[chosen]] = chosen
            touched = var_of[local].max(axis=1)
            hit = touched >= 0
            out[np.flatnonzero(hit), touched[hit]] = change[hit]
        return out

    result = minimize(lambda z: -z[-1], x0, jac=lambda z: np.concatenate([np.zeros(len(z) - 1), [-1.0]]), method="SLSQP",
                      constraints=[{"type": "ineq", "fun": quality, "jac": jacobian}], options={"maxiter": _ITERATIONS})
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


def _rounds(quads: np.ndarray, var_node: np.ndarray, component: np.ndarray) -> list[np.ndarray]:
    """Variables (indices into var_node) grouped so that no element holds two nodes of one group: the nodes
    coloured greedily (neighbours: sharing an element), one group per colour and coordinate."""
    nodes = np.unique(var_node)
    colour = {}
    around: dict[int, set] = {int(i): set() for i in nodes}
    for quad in quads:
        for a in quad:
            if int(a) in around:
                around[int(a)].update(int(b) for b in quad if b != a)
    for i in nodes:
        used = {colour[j] for j in around[int(i)] if j in colour}
        colour[int(i)] = next(c for c in range(len(used) + 1) if c not in used)
    key = np.array([colour[int(i)] for i in var_node]) * 2 + component
    return [np.flatnonzero(key == k) for k in np.unique(key)]
