"""The worst element round a few nodes raised as far as it goes: inner nodes move in the plane, boundary
nodes along their curves (so they stay exactly on them).

Laplacian smoothing settles a structured grid, but round a singular node (a junction's valence-3
centre, a layer transition) the best shape is not the mean of the neighbours, and moving one node
at a time stalls where several elements tie for the worst. Here the nodes move together: maximise
t subject to q_e(x) >= t for every element e touching them (q: :func:`~quadlayer_cad.core.smoothing.smoothing_quality`,
the scaled Jacobian guarded against tapering), by SLSQP (scipy), from where the nodes are, with the
constraints' derivatives in closed form (:func:`quality_gradient`: the worst corner's, by the chain rule
through the nodes each variable moves). A boundary node's variable is its distance along its curve;
during the search it moves on the curve's osculating circle there, at most three quarters of the way
to its neighbours on the boundary and short of the curve's ends, and at the end it is put on the
curve exactly. SLSQP's last point is not always its best (it may end just outside the constraints):
the best point it visited is taken; it is started again from there where it stopped at a kink of the
min while still rising, and stopped at the bound the inner nodes' valences set or once the worst
element has stopped rising (_PATIENCE). Elements may be left out of the max-min and given floors instead
(a junction held while the arm elements beside it rise), or given floors as well. The result is kept only if its worst element is
better: quality never drops.
"""

from __future__ import annotations

import numpy as np

from .curve import Curve
from .guard import free_edges
from .planar import cross, units
from .quality import edge_terms
from .smoothing import TAPER, smoothing_quality, smoothing_quality_of_terms

__all__ = ["raise_worst", "neighbourhood", "quality_gradient"]

_ITERATIONS = 60
_PATIENCE = 10  #: the search stops after this many iterations in which its worst element rose by less than _RISE
_RISE = 1e-4
_NEAR = 5e-4  #: ... or once it is this close to the bound the inner nodes' valences set (:func:`_attainable`)
_MARGIN = 0.005  #: how far above their floors the floored elements are aimed
_END = 1e-6  #: how close (as a fraction of its curve) a sliding node may come to its curve's end ...
_ROOM = 0.75  #: ... and what part of the way to its neighbours on the boundary it may move
_NEXT = np.array([1, 2, 3, 0])  #: corner i + 1
_LEFT = np.array([1.0, -1.0])  #: (y, x) * _LEFT = (y, -x)
_RIGHT = np.array([-1.0, 1.0])  #: (y, x) * _RIGHT = (-y, x)
_GOOD = 0.95  #: a neighbourhood whose worst element is this good already is left alone


def neighbourhood(quads: np.ndarray, elements: np.ndarray, rings: int = 2) -> np.ndarray:
    """Node indices (k,) of ``elements`` (e,) and of the elements up to ``rings`` layers of neighbours round them."""
    nodes = np.unique(quads[elements])
    for _ in range(rings):
        touching = np.isin(quads, nodes).any(axis=1)
        nodes = np.unique(quads[touching])
    return nodes


def raise_worst(nodes: np.ndarray, quads: np.ndarray, ids: np.ndarray, curves: list[Curve | None],
                raised: np.ndarray | None = None, floor: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
    """Nodes (N, 2) moved to raise the worst element round ``ids`` (k,), and the curve parameters (k,) of those on a
    curve (NaN inside): ``curves[i]`` is the curve node ids[i] slides on (None: it moves freely; a node at a
    curve's end stays). ``raised`` (M,) bool: the elements whose worst is raised (all by default); ``floor``
    (M,): a quality each element is held at or above (NaN: none; an element already below it is held at its
    own): a junction already searched while the arm elements beside it rise, good arm elements beside a
    junction while it rises."""
    from scipy.optimize import minimize

    nodes = np.array(nodes, dtype=float)
    s = np.full(len(ids), np.nan)
    for curve, on in _by_curve(curves):
        s[on] = curve.locate(nodes[ids[on]])
    free = np.array([c is None for c in curves], bool)
    sliding = np.array([c is not None and 1e-9 < u < 1.0 - 1e-9 for c, u in zip(curves, s)], bool)
    elements = np.flatnonzero(np.isin(quads, ids[free | sliding]).any(axis=1))
    raised = np.ones(len(elements), bool) if raised is None else raised[elements]
    if not raised.any():
        return nodes, s
    local = quads[elements]
    floored = np.zeros(len(elements), bool) if floor is None else ~np.isnan(floor[elements])
    floor = np.minimum(floor[elements[floored]], smoothing_quality(nodes, local[floored])) if floored.any() else np.zeros(0)
    inner, slide = ids[free], ids[sliding]
    slide_curves = [c for c, on in zip(curves, sliding) if on]
    tangents, curvatures = np.zeros((len(slide), 2)), np.zeros(len(slide))
    for curve, on in _by_curve(slide_curves):
        tangents[on], curvatures[on] = units(curve.tangent(s[sliding][on])), curve.curvature(s[sliding][on])
    bends = curvatures[:, None] * tangents @ np.array([[0.0, 1.0], [-1.0, 0.0]])  # (k, 2): κ times the left normal
    n = 2 * len(inner)

    def placed(x: np.ndarray) -> np.ndarray:  # boundary nodes along their osculating circles: numpy only, for the search
        p = nodes.copy()
        p[inner] = x[:n].reshape(-1, 2)
        along = x[n:, None]
        p[slide] = nodes[slide] + along * tangents + 0.5 * along**2 * bends
        return p

    start = smoothing_quality(nodes, local[raised]).min()
    if start >= _GOOD:
        return nodes, s
    x0 = np.concatenate([nodes[inner].ravel(), np.zeros(len(slide)), [start]])
    position = np.full(len(nodes), -1)  # each moving node's place among the inner or the sliding ones
    position[inner], position[slide] = np.arange(len(inner)), np.arange(len(slide))
    is_inner = np.isin(local, inner)
    inner_e, inner_k = np.nonzero(is_inner)  # the corners (element, corner) that are inner nodes ...
    inner_column = 2 * position[local[inner_e, inner_k]]  # ... and their x variable (y: the next)
    slide_e, slide_k = np.nonzero(np.isin(local, slide) & ~is_inner)  # the corners that slide ...
    slide_at = position[local[slide_e, slide_k]]  # ... and which sliding node each is
    best = {"x": x0, "worst": start, "rose": start, "since": 0}

    last = {}  # the terms at the last point asked for: SLSQP asks for the constraints' gradient where it asked for them

    def terms(z: np.ndarray) -> tuple:
        if last.get("z") is None or not np.array_equal(last["z"], z):
            last.update(z=z.copy(), terms=edge_terms(placed(z[:-1]), local))
        return last["terms"]

    def quality(z: np.ndarray) -> np.ndarray:  # q_e - t for the raised elements, then q_e - floor for the floored ones
        q = smoothing_quality_of_terms(*terms(z)[1:])
        worst = float(q[raised].min())
        if worst > best["worst"] and (q[floored] >= floor).all():  # SLSQP's last point need not be its best
            best.update(x=z.copy(), worst=worst)
        return np.concatenate([q[raised] - z[-1], q[floored] - (floor + _MARGIN)])  # aimed a little inside the floor: SLSQP ends near it

    def jacobian(z: np.ndarray) -> np.ndarray:  # (constraints, variables): the chain rule through each element's corners
        gradient = quality_gradient_of_terms(*terms(z))  # (E, 4, 2)
        out = np.zeros((len(local), len(z)))  # a node is one corner of an element at most: no (element, variable) twice
        out[inner_e, inner_column] = gradient[inner_e, inner_k, 0]
        out[inner_e, inner_column + 1] = gradient[inner_e, inner_k, 1]
        direction = tangents[slide_at] + z[n + slide_at, None] * bends[slide_at]  # d P / d (distance along), on the circle
        out[slide_e, n + slide_at] = np.einsum("ij,ij->i", gradient[slide_e, slide_k], direction)
        rows = np.concatenate([out[raised], out[floored]])
        rows[:raised.sum(), -1] = -1.0
        return rows

    bound = _attainable(quads, inner)

    def stalled(_) -> None:  # stop at the bound, or once the worst element has not risen by _RISE for _PATIENCE iterations
        best["since"] += 1
        if best["worst"] > best["rose"] + _RISE:
            best.update(rose=best["worst"], since=0)
        if best["since"] >= _PATIENCE or best["worst"] >= bound - _NEAR:
            raise StopIteration

    lengths = np.array([c.length for c in slide_curves])
    back, ahead = _room(nodes, quads, slide, tangents)
    ends = np.minimum((s[sliding] - _END) * lengths, back), np.minimum((1.0 - _END - s[sliding]) * lengths, ahead)
    bounds = [(None, None)] * n + list(zip(-ends[0], ends[1])) + [(None, None)]
    spent = 0
    while spent < _ITERATIONS:  # SLSQP may stop at a kink of the min short of the best: again from the best, while it rises
        before = best["worst"]
        z0 = best["x"].copy()
        z0[-1] = before
        result = minimize(lambda z: -z[-1], z0, jac=lambda z: np.concatenate([np.zeros(len(z) - 1), [-1.0]]), method="SLSQP",
                          bounds=bounds, constraints=[{"type": "ineq", "fun": quality, "jac": jacobian}],
                          options={"maxiter": _ITERATIONS - spent}, callback=stalled)
        spent += max(int(result.nit), 1)
        if not result.success or best["worst"] <= before + _RISE:
            break
        best["since"] = 0
    x = best["x"]
    moved = placed(x[:-1])
    along = s[sliding] + x[n:-1] / lengths
    if ((along <= 0.0) | (along >= 1.0)).any():
        return nodes, s
    for curve, on in _by_curve(slide_curves):  # onto the curves, exactly
        moved[slide[on]] = curve.point(along[on])
    q = smoothing_quality(moved, local)
    if q[raised].min() <= start + 1e-9 or (q[floored] < floor).any():
        return nodes, s
    s[sliding] = along
    return moved, s


def _by_curve(curves: list[Curve | None]):
    """Each curve in ``curves`` (k,) once, with where it stands in them (k,) bool: one evaluation per curve."""
    for curve in {id(c): c for c in curves if c is not None}.values():
        yield curve, np.array([c is curve for c in curves])


def _room(nodes: np.ndarray, quads: np.ndarray, slide: np.ndarray, tangents: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """How far (k,), (k,) each sliding node ``slide`` (k,) may move back and ahead along its tangent (k, 2): _ROOM of
    the way to its neighbours along the boundary (the nodes it shares a boundary edge with): a node never squeezes
    an element flat against a node it cannot pass (a sliver in a sharp crotch)."""
    boundary = np.column_stack(free_edges(nodes, quads))  # (b, 2)
    back, ahead = np.full(len(slide), np.inf), np.full(len(slide), np.inf)
    for k, i in enumerate(slide):
        neighbours = boundary[(boundary == i).any(axis=1)].ravel()
        along = (nodes[neighbours[neighbours != i]] - nodes[i]) @ tangents[k]
        if (along < 0).any():
            back[k] = _ROOM * -along[along < 0].max()
        if (along > 0).any():
            ahead[k] = _ROOM * along[along > 0].min()
    return back, ahead


def _attainable(quads: np.ndarray, inner: np.ndarray) -> float:
    """An upper bound on the worst scaled Jacobian round inner nodes ``inner`` (k,): the angles at a node of v quads
    sum to 360°, so one is at least 360° / v and one at most that, and that quad's scaled Jacobian is at most
    sin(360° / v) (0.866 round a valence-3 node, 0.951 round a valence-5 one)."""
    valence = np.bincount(quads.ravel(), minlength=int(quads.max()) + 1)[inner]
    valence = valence[valence >= 3]
    return float(np.sin(2.0 * np.pi / valence).min(initial=1.0))


def quality_gradient(nodes: np.ndarray, quads: np.ndarray) -> np.ndarray:
    """The gradient (M, 4, 2) of :func:`~quadlayer_cad.core.smoothing.smoothing_quality` of each quad with respect
    to its four corner nodes: of its worst corner's scaled Jacobian (e_(i-1) x e_i) / (|e_(i-1)| |e_i|), or, where
    the quad tapers, of its opposite-edge ratio / TAPER."""
    return quality_gradient_of_terms(*edge_terms(nodes, quads))


def quality_gradient_of_terms(e: np.ndarray, length: np.ndarray, corners: np.ndarray) -> np.ndarray:
    """:func:`quality_gradient` (M, 4, 2) from the quads' edges (M, 4, 2), their lengths (M, 4) and their scaled
    corner Jacobians (M, 4) (:func:`~quadlayer_cad.core.quality.edge_terms`)."""
    length = np.maximum(length, 1e-300)
    rows = np.arange(len(e))
    c = np.argmin(corners, axis=1)  # the worst corner, between edges a = e_(c-1) and b = e_c
    before = (c - 1) % 4
    a, b, la, lb = e[rows, before], e[rows, c], length[rows, before], length[rows, c]
    f = cross(a, b) / (la * lb)
    da = (b[:, ::-1] * _LEFT) / (la * lb)[:, None] - (f / la**2)[:, None] * a  # d f / d a
    db = (a[:, ::-1] * _RIGHT) / (la * lb)[:, None] - (f / lb**2)[:, None] * b
    out = np.zeros((len(e), 4, 2))
    out[rows, before] -= da  # a = P_c - P_(c-1), b = P_(c+1) - P_c
    out[rows, c] += da - db
    out[rows, (c + 1) % 4] += db
    near, far = length[:, :2], length[:, 2:]
    ratio = np.minimum(near, far) / np.maximum(near, far)  # (M, 2): edges 0 and 2, 1 and 3
    pair = np.argmin(ratio, axis=1)
    for m in np.flatnonzero(ratio[rows, pair] / TAPER < np.minimum(f, 1.0)):  # a quad folding into a triangle: its edge ratio binds (rare)
        i, j = pair[m], pair[m] + 2
        small, big = (i, j) if length[m, i] <= length[m, j] else (j, i)
        grad = np.zeros((4, 2))
        for edge, sign in ((small, 1.0 / length[m, big]), (big, -length[m, small] / length[m, big] ** 2)):
            unit = e[m, edge] / length[m, edge]
            grad[(edge + 1) % 4] += sign * unit
            grad[edge] -= sign * unit
        out[m] = grad / TAPER
    return out
