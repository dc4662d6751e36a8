"""Layer transition templates placed by the max-min node search (issue: the 1 -> 2 template was the worst element).

A template (:mod:`quadlayer_cad.core.layers`) fits three quads and a valence-3 node into one column gap; as
first placed (its inner node at the mean of its neighbours, then Laplacian smoothing) its worst element is about
0.45 to 0.65 scaled Jacobian on a straight strip. Here the nodes round each template are placed by
:func:`~quadlayer_cad.core.node_search.raise_worst`, those on the long sides sliding along their own edge: the
template's worst element then reaches the bound its valence-3 node sets (sin 120° = 0.866), on straight strips
and in bends alike. It costs a small search per template (about 10 ms each).
"""

from __future__ import annotations

import numpy as np

from .curve import CurveChain
from .node_search import neighbourhood, raise_worst

__all__ = ["raised_transitions"]


def raised_transitions(nodes: np.ndarray, quads: np.ndarray, templates: np.ndarray, node_edge: np.ndarray,
                       node_parameter: np.ndarray, sides: list[tuple]) -> np.ndarray:
    """Nodes (N, 2) with the worst element round each layer transition template raised by the max-min node search:
    the inner nodes within two rings of its three quads (``templates`` (3T,): all their indices, template t's at t,
    T + t and 2T + t) move freely, the nodes on the long sides slide along their own edge (a face vertex stays), the
    end columns' nodes stay. ``sides``: (side curve, its nodes' ids (k,), their parameters on it (k,)) for each long
    side (a strip's two, a ring's two loops). ``node_parameter`` (N,) is updated in place for the nodes that slid."""
    edge_curves, curve_of = [], np.full(len(nodes), -1)  # each long side's node: the curve of its own edge ...
    on_curve = np.full(len(nodes), np.nan)  # ... and its parameter there
    for gamma, ids, u in sides:
        members = gamma.curves if isinstance(gamma, CurveChain) else [gamma]
        member, local = gamma.member(u) if isinstance(gamma, CurveChain) else (np.zeros(len(ids), np.int64), u)
        curve_of[ids], on_curve[ids] = len(edge_curves) + member, local
        edge_curves += members
    count = len(templates) // 3
    for t in range(count):
        ids = neighbourhood(quads, templates[[t, count + t, 2 * count + t]])
        ids = ids[(node_edge[ids] < 0) | (curve_of[ids] >= 0)]  # not the end columns' (on PI1 or PI2)
        curves = [None if node_edge[i] < 0 else edge_curves[curve_of[i]] for i in ids]
        nodes, s = raise_worst(nodes, quads, ids, curves, parameters=np.where(node_edge[ids] < 0, np.nan, on_curve[ids]))
        on_curve[ids] = np.where(np.isnan(s), on_curve[ids], s)
        for i, curve, v in zip(ids, curves, s):
            if curve is not None:
                node_parameter[i] = float(curve.native_parameter(np.array([v]))[0])
    return nodes
