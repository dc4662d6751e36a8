"""The worst element round a few nodes raised as far as it goes: inner nodes move in the plane, boundary
nodes along their curves (so they stay exactly on them).

Laplacian smoothing settles a structured grid, but round a singular node (a junction's valence-3
centre, a layer transition) the best shape is not the mean of the neighbours, and moving one node
at a time stalls where several elements tie for the worst. Here the nodes move together: maximise
t subject to q_e(x) >= t for every element e touching them (q: :func:`~quadlayer_cad.core.smoothing.smoothing_quality`,
the scaled Jacobian guarded against tapering), by SLSQP (scipy), from where the nodes are, with the
constraints' derivatives in closed form (:func:`quality_gradient`: the worst corner's, by the chain rule
through the nodes each variable moves). The result is kept only if its worst element is better:
quality never drops.
"""

from __future__ import annotations

import numpy as np

from .curve import Curve
from .planar import cross, norms, units
from .smoothing import TAPER, smoothing_quality

__all__ = ["raise_worst", "neighbourhood", "quality_gradient"]

_ITERATIONS = 60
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
    variables = np.zeros((len(nodes), 2, len(x0)))  # how each node moves with each variable (dP / dz)
    variables[inner, :, np.arange(0, n, 2)] = [1.0, 0.0]
    variables[inner, :, np.arange(1, n, 2)] = [0.0, 1.0]
    variables[slide, :, n + np.arange(len(slide))] = tangents
    moves = variables[local]  # (E, 4, 2, variables)

    def quality(z: np.ndarray) -> np.ndarray:
        return smoothing_quality(placed(z[:-1]), local) - z[-1]

    def jacobian(z: np.ndarray) -> np.ndarray:  # (E, variables): the chain rule through each element's corners
        out = np.einsum("ekc,ekcv->ev", quality_gradient(placed(z[:-1]), local), moves)
        out[:, -1] = -1.0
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


def quality_gradient(nodes: np.ndarray, quads: np.ndarray) -> np.ndarray:
    """The gradient (M, 4, 2) of :func:`~quadlayer_cad.core.smoothing.smoothing_quality` of each quad with respect
    to its four corner nodes: of its worst corner's scaled Jacobian (e_(i-1) x e_i) / (|e_(i-1)| |e_i|), or, where
    the quad tapers, of its opposite-edge ratio / TAPER."""
    p = nodes[quads]
    e = p[:, [1, 2, 3, 0]] - p  # edge i from corner i to i + 1
    length = np.maximum(norms(e), 1e-300)
    before = e[:, [3, 0, 1, 2]]
    lb = length[:, [3, 0, 1, 2]]
    jac = cross(before, e) / (lb * length)
    rows = np.arange(len(quads))
    c = np.argmin(jac, axis=1)  # the worst corner
    a, b, la, lb_, f = before[rows, c], e[rows, c], lb[rows, c], length[rows, c], jac[rows, c]
    da = np.stack([b[:, 1], -b[:, 0]], axis=1) / (la * lb_)[:, None] - (f / la**2)[:, None] * a  # d f / d a
    db = np.stack([-a[:, 1], a[:, 0]], axis=1) / (la * lb_)[:, None] - (f / lb_**2)[:, None] * b
    out = np.zeros((len(quads), 4, 2))
    out[rows, (c - 1) % 4] -= da  # a = P_c - P_(c-1), b = P_(c+1) - P_c
    out[rows, c] += da - db
    out[rows, (c + 1) % 4] += db
    near, far = length[:, :2], length[:, 2:]
    ratio = np.minimum(near, far) / np.maximum(near, far)  # (M, 2): edges 0 and 2, 1 and 3
    pair = np.argmin(ratio, axis=1)
    taper = ratio[rows, pair] / TAPER < np.minimum(f, 1.0)
    for m in np.flatnonzero(taper):  # a quad folding into a triangle: its edge ratio is what binds (rare)
        i, j = pair[m], pair[m] + 2
        small, big = (i, j) if length[m, i] <= length[m, j] else (j, i)
        grad = np.zeros((4, 2))
        for edge, sign in ((small, 1.0 / length[m, big]), (big, -length[m, small] / length[m, big] ** 2)):
            unit = e[m, edge] / length[m, edge]
            grad[(edge + 1) % 4] += sign * unit
            grad[edge] -= sign * unit
        out[m] = grad / TAPER
    return out
