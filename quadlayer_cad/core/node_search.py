"""The worst element round a few nodes raised as far as it goes: inner nodes move in the plane, boundary
nodes along their curves (so they stay exactly on them).

Laplacian smoothing settles a structured grid, but round a singular node (a junction's valence-3
centre, a layer transition) the best shape is not the mean of the neighbours, and moving one node
at a time stalls where several elements tie for the worst. Here the nodes move together: maximise
t subject to q_e(x) >= t for every element e touching them (q: :func:`~quadlayer_cad.core.smoothing.smoothing_quality`,
the scaled Jacobian guarded against tapering), by SLSQP (scipy), from where the nodes are, with the
constraints' derivatives in closed form (:mod:`~quadlayer_cad.core.search_constraints`, by the chain rule through the
nodes each variable moves). q_e is the least of six smooth terms (four corners' scaled Jacobians,
two opposite-edge ratios), and min is not smooth where two tie: in a small search every term is a constraint
of its own (SLSQP then converges in about half the steps: the Y seal's junction 16 against 34), in a large one
(over _CORNERWISE elements) each element's worst term is, which is cheaper per step. A boundary node's variable is its distance along its curve;
during the search it moves on the curve's osculating circle there, at most three quarters of the way
to its neighbours on the boundary, short of the curve's ends, and never so far that the curve between it and a
neighbour turns by more than SPAN_DEGREES (an element edge across a bead's top would leave the bead out), and at the
end it is put on the curve exactly. SLSQP's last point is not always its best (it may end just outside the constraints):
the best point it visited is taken; it is started again from there where it stopped at a kink of the
min while still rising, and stopped at the bound the inner nodes' valences set (or a corner none of whose nodes moves
sets: a face's corner) or once the worst element has stopped rising (_PATIENCE); a neighbourhood already at that bound is
not searched. Elements may be left out of the max-min and given floors instead
(a junction held while the arm elements beside it rise), or given floors as well. Every element is also held at
least a tenth as wide as long (its shortest edge over its longest), or as wide as it was (SLIVER_ASPECT): the
scaled Jacobian is blind to a thin rectangle, and searches along an arm's layer steps beside a thick foot left
elements 48 to 202 times as long as wide. The result is kept only if its worst element is better: quality never drops.
"""

from __future__ import annotations

import numpy as np

from .curve import Curve
from .planar import cross, units
from .search_constraints import SearchConstraints
from .smoothing import smoothing_quality

__all__ = ["raise_worst", "raise_worst_on_edges", "neighbourhood"]

_ITERATIONS = 60
_PATIENCE = 10  #: the search stops after this many iterations in which its worst element rose by less than _RISE
_RISE = 1e-4
_NEAR = 5e-4  #: ... or once it is this close to the bound the inner nodes' valences set (:func:`_attainable`), or a fixed corner does
_AT_BOUND = 1e-9  #: a neighbourhood whose worst element is this close to that bound already is left alone
_MARGIN = 0.005  #: how far above their floors the floored elements are aimed
_END = 1e-6  #: how close (as a fraction of its curve) a sliding node may come to its curve's end ...
_ROOM = 0.75  #: ... and what part of the way to its neighbours on the boundary it may move
_NEXT = np.array([1, 2, 3, 0])  #: corner i + 1
_PREV = np.array([3, 0, 1, 2])  #: corner i - 1
_CORNERWISE = 40  #: a search round up to this many elements constrains each corner; a larger one each element's worst
_GOOD = 0.95  #: a neighbourhood whose worst element is this good already is left alone
SLIVER_ASPECT = 10.0  #: no element is left thinner than this (longest edge over shortest) by a search, or than it was
SPAN_DEGREES = 90.0  #: no sliding node leaves the curve between it and a neighbour on the boundary turning by more than this (or than it did)


def neighbourhood(quads: np.ndarray, elements: np.ndarray, rings: int = 2) -> np.ndarray:
    """Node indices (k,) of ``elements`` (e,) and of the elements up to ``rings`` layers of neighbours round them."""
    nodes = np.unique(quads[elements])
    for _ in range(rings):
        touching = np.isin(quads, nodes).any(axis=1)
        nodes = np.unique(quads[touching])
    return nodes


def raise_worst_on_edges(nodes: np.ndarray, quads: np.ndarray, ids: np.ndarray, node_edge: np.ndarray, parameters: np.ndarray,
                         edge_curve: dict, raised: np.ndarray | None = None, floor: np.ndarray | None = None
                         ) -> tuple[np.ndarray, np.ndarray]:
    """:func:`raise_worst` round ``ids`` (k,) of a mesh whose nodes (N, 2) are tied back to edges ``node_edge`` (N,) at
    ``parameters`` (N,) (each edge's own): the inner nodes (edge -1) move freely, each boundary node slides on
    ``edge_curve[its edge]``, and one whose edge has no curve there stays. Returns the nodes (N, 2) and the parameters
    (N,), those of the nodes moved along their edges updated."""
    ids = ids[(node_edge[ids] < 0) | np.isin(node_edge[ids], list(edge_curve))]
    curves = [None if node_edge[i] < 0 else edge_curve[int(node_edge[i])] for i in ids]
    nodes, s = raise_worst(nodes, quads, ids, curves, raised, floor)
    parameters = parameters.copy()
    for i, curve, u in zip(ids, curves, s):
        if curve is not None and not np.isnan(u):  # (NaN: not located, not moved)
            parameters[i] = float(curve.native_parameter(np.array([u]))[0])
    return nodes, parameters


def raise_worst(nodes: np.ndarray, quads: np.ndarray, ids: np.ndarray, curves: list[Curve | None],
                raised: np.ndarray | None = None, floor: np.ndarray | None = None,
                parameters: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
    """Nodes (N, 2) moved to raise the worst element round ``ids`` (k,), and the curve parameters (k,) of those on a
    curve (NaN inside): ``curves[i]`` is the curve node ids[i] slides on (None: it moves freely; a node at a
    curve's end stays). ``raised`` (M,) bool: the elements whose worst is raised (all by default); ``floor``
    (M,): a quality each element is held at or above (NaN: none; an element already below it is held at its
    own): a junction already searched while the arm elements beside it rise, good arm elements beside a
    junction while it rises. ``parameters`` (k,): the nodes' parameters on their curves where the caller knows them
    (the nodes are at those points; NaN inside), else each is located on its curve (and where nothing needs to move,
    not even that: its parameter is returned NaN, the node unmoved)."""
    from scipy.optimize import minimize

    nodes = np.array(nodes, dtype=float)
    s = np.full(len(ids), np.nan) if parameters is None else np.array(parameters, dtype=float)
    touching = np.isin(quads, ids).any(axis=1)  # the elements round all of ids: those round the moving ones among them
    near = touching & raised if raised is not None else touching
    bound = _attainable(quads[touching], ids[np.array([c is None for c in curves], bool)])  # (every element of an inner node touches it)
    if not near.any() or smoothing_quality(nodes, quads[near]).min() >= min(_GOOD, bound - _AT_BOUND):
        return nodes, s  # (good already, or at the bound its inner nodes' valences set: so is every part of it)
    for curve, on in _by_curve(curves) if parameters is None else ():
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

    start = smoothing_quality(nodes, local[raised]).min()
    if start >= _GOOD:
        return nodes, s
    x0 = np.concatenate([nodes[inner].ravel(), np.zeros(len(slide)), [start]])
    position = np.full(len(nodes), -1)  # each moving node's place among the inner or the sliding ones
    position[inner], position[slide] = np.arange(len(inner)), np.arange(len(slide))
    column = np.where(np.isin(local, inner), 2 * position[local], -1)  # each corner's first variable: x of an inner node ...
    column = np.where(np.isin(local, slide) & (column < 0), n + position[local], column)  # ... or a sliding node's distance
    best = {"x": x0, "worst": start, "rose": start, "since": 0}
    moves = column >= 0
    moves = moves | moves[:, _PREV] | moves[:, _NEXT]  # (E, 4): the corners with a moving node (a corner's terms: its own and its two neighbours)
    aim = np.full(len(local), -np.inf)
    aim[floored] = floor + _MARGIN  # aimed a little inside the floor: SLSQP ends near it
    element, term, aimed, held = _constrained_terms(moves, raised, aim)
    constraints = SearchConstraints(nodes, local, column, n, tangents, bends, element, term, aimed, held, SLIVER_ASPECT)
    cap = constraints.start[3].T[raised][~moves[raised]]
    cap = float(np.clip(cap, -1.0, 1.0).min()) if len(cap) else None  # a corner none of whose nodes moves bounds the worst

    def quality(z: np.ndarray) -> np.ndarray:  # each constrained term - t for the raised elements, - floor for the floored ones
        q = constraints.quality(z)
        worst = float(q[raised].min())
        if worst > best["worst"] and (q[floored] >= floor).all():  # SLSQP's last point need not be its best
            best.update(x=z.copy(), worst=worst)
        return constraints.values(z)

    bound = bound if cap is None else min(bound, cap)  # no element can pass it

    def stalled(_) -> None:  # stop at the bound (or the cap), or once the worst element has not risen by _RISE for _PATIENCE iterations
        best["since"] += 1
        if best["worst"] > best["rose"] + _RISE:
            best.update(rose=best["worst"], since=0)
        if best["since"] >= _PATIENCE or best["worst"] >= bound - _NEAR:
            raise StopIteration

    lengths = np.array([c.length for c in slide_curves])
    back, ahead = _room(nodes, local, slide, tangents, curvatures)
    ends = np.minimum((s[sliding] - _END) * lengths, back), np.minimum((1.0 - _END - s[sliding]) * lengths, ahead)
    bounds = [(None, None)] * n + list(zip(-ends[0], ends[1])) + [(None, cap)]
    spent = 0
    while spent < _ITERATIONS:  # SLSQP may stop at a kink of the min short of the best: again from the best, while it rises
        before = best["worst"]
        z0 = best["x"].copy()
        z0[-1] = before
        result = minimize(lambda z: -z[-1], z0, jac=lambda z: np.concatenate([np.zeros(len(z) - 1), [-1.0]]), method="SLSQP",
                          bounds=bounds, constraints=[{"type": "ineq", "fun": quality, "jac": constraints.jacobian}],
                          options={"maxiter": _ITERATIONS - spent}, callback=stalled)
        spent += max(int(result.nit), 1)
        if not result.success or best["worst"] <= before + _RISE:
            break
        best["since"] = 0
    x = best["x"]
    moved = nodes.copy()
    moved[inner] = x[:n].reshape(-1, 2)  # (the sliding nodes: onto their curves, below)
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


def _constrained_terms(moves: np.ndarray, raised: np.ndarray, aim: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, int]:
    """Which terms of :func:`~quadlayer_cad.core.search_constraints.term_rows` the search constrains.

    In a small search (up to _CORNERWISE elements) every term that moves (``moves`` (E, 4): a corner whose own
    node or a neighbour moves; an opposite-edge ratio always: left out where it is far from binding, the search
    does worse) is a constraint of its own: each is smooth, and
    the search sees where the worst corner of an element changes. In a larger one (a hub with several layers)
    each element has one, on its worst term (-1: chosen where it is evaluated), which is cheaper per step.
    Rows of the ``raised`` (E,) elements (held to the worst) come first, then those of the floored ones (held to
    ``aim`` (E,); -inf: none). Returns the rows' elements (R,), terms (R,) and aims (R,), and how many are the raised
    elements'."""
    held = [raised, aim > -np.inf]
    if len(moves) <= _CORNERWISE:
        terms = np.concatenate([moves, np.ones((len(moves), 2), bool)], axis=1)
        pairs = [np.nonzero(terms & h[:, None]) for h in held]
    else:
        pairs = [(np.flatnonzero(h), np.full(int(h.sum()), -1)) for h in held]
    (e_r, t_r), (e_f, t_f) = pairs
    return np.concatenate([e_r, e_f]), np.concatenate([t_r, t_f]), np.concatenate([np.zeros(len(e_r)), aim[e_f]]), len(e_r)


def _by_curve(curves: list[Curve | None]):
    """Each curve in ``curves`` (k,) once, with where it stands in them (k,) bool: one evaluation per curve."""
    for curve in {id(c): c for c in curves if c is not None}.values():
        yield curve, np.array([c is curve for c in curves])


def _room(nodes: np.ndarray, local: np.ndarray, slide: np.ndarray, tangents: np.ndarray,
          curvatures: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """How far (k,), (k,) each sliding node ``slide`` (k,) may move back and ahead along its tangent (k, 2): _ROOM of
    the way to its neighbours along the boundary (the nodes it shares a boundary edge with): a node never squeezes
    an element flat against a node it cannot pass (a sliver in a sharp crotch); and, where its curve bends
    (``curvatures`` (k,)), no further from a neighbour than what is left of SPAN_DEGREES for the curve between them to
    turn by (half of it where the neighbour slides too; none where it turns by more already): an element edge that
    spans a bead's arc would leave the bead out. ``local`` (E, 4):
    the elements round the moving nodes (both elements on an edge of a sliding node are among them, so an edge used
    once there is a boundary edge of the whole mesh)."""
    a, b = local.ravel(), local[:, _NEXT].ravel()
    key = np.minimum(a, b) * len(nodes) + np.maximum(a, b)
    _, first, count = np.unique(key, return_index=True, return_counts=True)
    once = first[count == 1]
    node, neighbour = np.concatenate([a[once], b[once]]), np.concatenate([b[once], a[once]])
    position = np.full(len(nodes), -1)
    position[slide] = np.arange(len(slide))
    k = position[node]
    node, neighbour, k = node[k >= 0], neighbour[k >= 0], k[k >= 0]
    chord = nodes[neighbour] - nodes[node]
    along = np.einsum("ij,ij->i", chord, tangents[k])
    spanned = 2.0 * np.arctan2(np.abs(cross(tangents[k], chord)), np.abs(along))  # the arc's turn to the neighbour (a circle's: twice the chord's)
    bend = np.abs(curvatures[k])
    share = np.where(position[neighbour] >= 0, 0.5, 1.0)  # (half where the neighbour slides too: it may move away as well)
    away = np.where(bend > 0.0, share * np.maximum(np.radians(SPAN_DEGREES) - spanned, 0.0) / np.maximum(bend, 1e-300), np.inf)
    back, ahead = np.full(len(slide), np.inf), np.full(len(slide), np.inf)
    np.minimum.at(back, k[along < 0], -_ROOM * along[along < 0])
    np.minimum.at(ahead, k[along > 0], _ROOM * along[along > 0])
    np.minimum.at(ahead, k[along < 0], away[along < 0])  # (moving ahead is moving away from the neighbour behind)
    np.minimum.at(back, k[along > 0], away[along > 0])
    return back, ahead


def _attainable(quads: np.ndarray, inner: np.ndarray) -> float:
    """An upper bound on the worst scaled Jacobian round inner nodes ``inner`` (k,): the angles at a node of v quads
    sum to 360°, so one is at least 360° / v and one at most that, and that quad's scaled Jacobian is at most
    sin(360° / v) (0.866 round a valence-3 node, 0.951 round a valence-5 one)."""
    nodes, counts = np.unique(quads, return_counts=True)  # (``quads``: at least every element of the inner nodes)
    if not len(inner) or not len(nodes):
        return 1.0
    valence = counts[np.searchsorted(nodes, inner).clip(0, len(nodes) - 1)]
    valence = valence[valence >= 3]
    return float(np.sin(2.0 * np.pi / valence).min(initial=1.0))
