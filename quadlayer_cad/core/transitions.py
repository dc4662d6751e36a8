"""Layer transition templates placed by the max-min node search (issue: the 1 -> 2 template was the worst element).

A template (:mod:`quadlayer_cad.core.layers`) fits three quads and a valence-3 node into one column gap; as
first placed (its inner node at the mean of its neighbours, then Laplacian smoothing) its worst element is about
0.45 to 0.65 scaled Jacobian on a straight strip. Here the nodes round each template are placed by
:func:`~quadlayer_cad.core.node_search.raise_worst`, those on the long sides sliding along their own edge: the
template's worst element then reaches the bound its valence-3 node sets (sin 120° = 0.866), on straight strips
and in bends alike. A 1 -> 2 template is first placed where the search ends on a straight strip
(:func:`_sixty_degree_start`: every angle 60° or 120°), where that puts every element round it at the bound: on a
straight arm the search then has nothing to do (a small search is 4 to 13 SLSQP steps, about 0.6 ms each).
"""

from __future__ import annotations

import numpy as np

from .curve import CurveChain, newton_located
from .node_search import neighbourhood, raise_worst
from .smoothing import smoothing_quality

__all__ = ["raised_transitions"]


def raised_transitions(nodes: np.ndarray, quads: np.ndarray, templates: np.ndarray, node_edge: np.ndarray,
                       node_parameter: np.ndarray, sides: list[tuple], search: bool = True) -> np.ndarray | None:
    """Nodes (N, 2) with the worst element round each layer transition template raised by the max-min node search:
    the inner nodes within two rings of its three quads (``templates`` (3T,): all their indices, template t's at t,
    T + t and 2T + t) move freely, the nodes on the long sides slide along their own edge (a face vertex stays), the
    end columns' nodes stay. ``sides``: (side curve, its nodes' ids (k,), their parameters on it (k,)) for each long
    side (a strip's two, a ring's two loops). ``node_parameter`` (N,) is updated in place for the nodes that slid.
    ``search=False``: each template placed at the straight strip's optimum alone (:func:`_sixty_degree_start`), or
    None (``node_parameter`` then partly updated) where that leaves one of them short of the bound: the search would
    then have nothing to do anywhere."""
    edge_curves, curve_of = [], np.full(len(nodes), -1)  # each long side's node: the curve of its own edge ...
    on_curve = np.full(len(nodes), np.nan)  # ... and its parameter there
    for gamma, ids, u in sides:
        members = gamma.curves if isinstance(gamma, CurveChain) else [gamma]
        member, local = gamma.member(u) if isinstance(gamma, CurveChain) else (np.zeros(len(ids), np.int64), u)
        curve_of[ids], on_curve[ids] = len(edge_curves) + member, local
        edge_curves += members
    count = len(templates) // 3
    for t in range(count):
        three = templates[[t, count + t, 2 * count + t]]
        ids = neighbourhood(quads, three)
        ids = ids[(node_edge[ids] < 0) | (curve_of[ids] >= 0)]  # not the end columns' (on PI1 or PI2)
        curves = [None if node_edge[i] < 0 else edge_curves[curve_of[i]] for i in ids]
        started = _sixty_degree_start(nodes, quads, three, dict(zip(ids.tolist(), curves)), on_curve)
        if not search and started is nodes:
            return None
        s = np.where(node_edge[ids] < 0, np.nan, on_curve[ids])
        nodes, s = raise_worst(started, quads, ids, curves, parameters=s) if search else (started, s)
        on_curve[ids] = np.where(np.isnan(s), on_curve[ids], s)
        for i, curve, v in zip(ids, curves, s):
            if curve is not None:
                node_parameter[i] = float(curve.native_parameter(np.array([v]))[0])
    return nodes


_TAN30 = np.tan(np.radians(30.0))
AT_BOUND = np.sin(np.radians(120.0)) - 1e-9
"""A template placed at the straight strip's optimum is kept only where every element round it is then at the bound its
valence-3 node sets: where it is not (a bend, a step beside it), the search from it ended lower than from the template
as built (0.839 against 0.866 on a grooved strip), so the search starts from that."""
_FIXED = object()  #: a template node the search does not move (an end column's)


def _template_nodes(quads: np.ndarray, three: np.ndarray) -> dict[str, int]:
    """The nodes of a 1 -> 2 template by name (:mod:`~quadlayer_cad.core.layers`: A, Bp on the small column, D, M, C on
    the big one, E on Γ2 between, P inside) from its three quads ``three`` (3,): (A, Bp, E, P), (P, E, C, M),
    (A, P, M, D), each possibly mirrored."""
    q0, q1, q2 = (set(quads[e].tolist()) for e in three)
    (p,) = q0 & q1 & q2
    (a,) = (q0 & q2) - {p}
    (e,) = (q0 & q1) - {p}
    (m,) = (q1 & q2) - {p}
    (bp,) = q0 - {a, e, p}
    (c,) = q1 - {p, e, m}
    (d,) = q2 - {a, p, m}
    return {"A": a, "Bp": bp, "E": e, "P": p, "M": m, "C": c, "D": d}


def _sixty_degree_start(nodes: np.ndarray, quads: np.ndarray, three: np.ndarray, curve_of: dict, on_curve: np.ndarray) -> np.ndarray:
    """Nodes (N, 2) with a 1 -> 2 template (quads ``three`` (3,)) placed at the search's optimum on a straight strip,
    where that puts every element round it (those touching the search's nodes, the keys of ``curve_of``) at the bound
    (:data:`AT_BOUND`): every angle of its three quads 60° or 120° (sin 120° = 0.866, the bound its valence-3 node
    sets), the small column tilted 30° (its Γ1 node A toward the big column, its Γ2 node Bp away), E level with A, P
    between A and the big column's middle node M; A, Bp and E put on their curves (``curve_of``: node -> the curve it
    slides on, None inside; ``on_curve`` (N,): their parameters there, updated in place). The search then has nothing
    to do (from the template as built, 0.45 to 0.7, it took 4 to 13 steps). Left as they are where A or Bp is no side
    node (a k -> k + 1 template, k > 1) or a node would reach its curve's end."""
    n = _template_nodes(quads, three)
    sliding = [curve_of.get(n[k], _FIXED) for k in ("A", "Bp", "E")]  # (A inside for a k -> k + 1 template, k > 1: it moves freely)
    if any(c is None or c is _FIXED for c in sliding[1:]) or sliding[0] is _FIXED or curve_of.get(n["P"], _FIXED) is not None:
        return nodes
    d, c, m = nodes[n["D"]], nodes[n["C"]], nodes[n["M"]]
    across = c - d
    width = float(np.hypot(*across))
    across = across / width
    along = np.array([-across[1], across[0]])  # square to the big column ...
    gap = float(along @ (0.5 * (d + c) - 0.5 * (nodes[n["A"]] + nodes[n["Bp"]])))  # ... the columns this far apart
    along, gap = (along, gap) if gap >= 0.0 else (-along, -gap)  # (toward the big column from the small one)
    back = 0.5 * (gap - 0.5 * _TAN30 * width)  # P this far from M: A as far from the small column's place
    if back <= 0.0:
        return nodes
    p = m - back * along
    a = p - 0.5 * width * across - 0.5 * _TAN30 * width * along
    targets = {"A": a, "Bp": a + width * across - _TAN30 * width * along, "E": p + 0.5 * width * across - 0.5 * _TAN30 * width * along}
    placed, parameters = {n["P"]: p}, {}
    for key, curve in zip(("A", "Bp", "E"), sliding):
        if curve is None:
            placed[n[key]] = targets[key]
            continue
        u = float(newton_located(curve, targets[key][None], on_curve[[n[key]]])[0])  # (from where the node is: it moves a little)
        if not 1e-6 < u < 1.0 - 1e-6:
            return nodes
        placed[n[key]], parameters[n[key]] = curve.point(np.array([u]))[0], u
    near = quads[np.isin(quads, list(curve_of)).any(axis=1)]  # (all the search would raise: at the bound, it has nothing to do)
    used, local = np.unique(near, return_inverse=True)
    trial = nodes[used]
    trial[np.searchsorted(used, list(placed))] = list(placed.values())
    if smoothing_quality(trial, local.reshape(near.shape)).min() < AT_BOUND:
        return nodes
    moved = nodes.copy()
    moved[list(placed)] = list(placed.values())
    for i, u in parameters.items():
        on_curve[i] = u
    return moved
