"""Smoothing with boundary nodes sliding on their curves.

Each movable boundary node has a curve and a parameter u on it. A sweep visits
the nodes colour by colour (nodes of one colour share no element, so they move
at once, vectorised). A node tries a few positions along its curve: fractions
of the gaps to its neighbours on that curve and the midpoint between them
(Laplacian smoothing in parameter space). It takes the candidate that most
raises the smallest scaled Jacobian of the elements around it, and stays put if
none raises it. Quality therefore never drops, inverted elements are pulled out
first (they have the lowest Jacobian), and every node stays exactly on its
curve because its position is always ``curve.point(u)``.

:func:`untangle` first restores the order of the nodes along each curve:
station lines that cross before reaching a tightly curved side put nodes out of
order (paper Fig. 8).
"""

from __future__ import annotations

import numpy as np

from .curve import Curve
from .planar import row_min
from .quality import corner_rows, opposite_edge_ratio_of_rows, scaled_jacobian

__all__ = ["untangle", "slide_boundary_nodes", "node_elements"]

_STEPS = np.array([-0.4, -0.2, -0.08, 0.08, 0.2, 0.4])


def untangle(u: np.ndarray) -> np.ndarray:
    """Parameters (n,) in ascending order with no two equal; ends kept.

    Sorting swaps back nodes whose station lines crossed; runs of equal values
    are spread evenly towards the next distinct value.
    """
    u = np.sort(np.asarray(u, dtype=float))
    if (u[1:] > u[:-1]).all():
        return u
    n = len(u)
    index = np.arange(n)
    start = np.concatenate([[True], np.diff(u) > 0])
    run_start = np.maximum.accumulate(np.where(start, index, 0))
    nxt = np.concatenate([np.flatnonzero(start)[1:], [n - 1]])
    run_end = nxt[np.cumsum(start) - 1]
    span = np.maximum(run_end - run_start, 1)
    value = u[run_start] + (u[run_end] - u[run_start]) * (index - run_start) / span
    value[-1] = u[-1]
    return value


def node_elements(quads: np.ndarray, n_nodes: int) -> np.ndarray:
    """Elements around each node, padded with -1: (n_nodes, max valence) int64."""
    flat = quads.ravel()
    element = np.arange(len(quads)).repeat(quads.shape[1])
    order = np.argsort(flat, kind="stable")
    flat, element = flat[order], element[order]
    counts = np.bincount(flat, minlength=n_nodes)
    width = max(int(counts.max(initial=1)), 1)
    slot = np.arange(len(flat)) - (counts.cumsum() - counts).repeat(counts)
    table = np.full((n_nodes, width), -1, dtype=np.int64)
    table[flat, slot] = element
    return table


def _neighbour_gaps(node_curve: np.ndarray, u: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Parameter gaps (N,) to the previous and next node on the same curve (0 at the ends)."""
    order = np.lexsort((u, node_curve))
    same = node_curve[order][1:] == node_curve[order][:-1]
    ordered = u[order]
    gap = np.where(same, ordered[1:] - ordered[:-1], 0.0)
    back = np.empty_like(u)
    ahead = np.empty_like(u)
    back[order] = np.concatenate([[0.0], gap])
    ahead[order] = np.concatenate([gap, [0.0]])
    return back, ahead


TAPER = 0.1
"""Below this ratio of opposite edge lengths a quad counts as collapsing: the scaled Jacobian alone
is blind to an edge shrinking to nothing (the corner angles stay right), so smoothing would
happily fold a quad into a triangle on a tight inner bend."""


def smoothing_quality(nodes: np.ndarray, quads: np.ndarray) -> np.ndarray:
    """What smoothing maximises (M,): the scaled Jacobian, lowered for quads tapering into triangles
    (min(SJ, opposite-edge ratio / TAPER)); thin but even quads are not penalised."""
    length, corners = corner_rows(np.asarray(nodes, dtype=float), quads)  # (4, M) each
    return np.minimum(np.clip(corners.min(axis=0), -1.0, 1.0), opposite_edge_ratio_of_rows(length) / TAPER)


def _local_quality(nodes, quads, around, ids, positions) -> np.ndarray:
    """Smallest smoothing quality of the elements around nodes ``ids`` placed at ``positions``."""
    elements = around[ids]
    valid = elements >= 0
    quad = quads[np.where(valid, elements, 0)]  # (k, v, 4)
    corner = nodes[quad]
    moved = quad == ids[:, None, None]
    corner = np.where(moved[..., None], positions[:, None, None, :], corner)
    k, v = elements.shape
    flat = corner.reshape(k * v * 4, 2)
    sj = smoothing_quality(flat, np.arange(k * v * 4).reshape(k * v, 4)).reshape(k, v)
    return row_min(np.where(valid, sj, np.inf))


def slide_boundary_nodes(
    nodes: np.ndarray,
    quads: np.ndarray,
    curves: list[Curve],
    node_curve: np.ndarray,
    node_parameter: np.ndarray,
    movable: np.ndarray,
    colours: np.ndarray,
    sweeps: int = 30,
    target: float = 0.75,
) -> tuple[np.ndarray, np.ndarray]:
    """Improve the mesh by sliding boundary nodes along their curves.

    nodes (N, 2), quads (M, 4), node_curve (N,) index into ``curves``,
    node_parameter (N,), movable (N,) bool, colours (N,) int: nodes of one colour
    must share no element. Nodes whose surrounding elements all reach ``target``
    are left alone. Returns the new nodes (N, 2), parameters (N,) and each element's
    :func:`smoothing_quality` there (M,) (at most its scaled Jacobian: all > 0, none is inverted).
    """
    nodes = np.array(nodes, dtype=float)
    u = np.array(node_parameter, dtype=float)
    around = node_elements(quads, len(nodes))
    element_sj = np.concatenate([smoothing_quality(nodes, quads), [np.inf]])  # index -1: no element
    for _ in range(sweeps):
        moved_any = False
        back, ahead = _neighbour_gaps(node_curve, u)  # once a sweep: only step sizes, every move is checked
        for colour in np.bincount(colours[movable]).nonzero()[0]:  # the colours present, ascending
            ids = (movable & (colours == colour)).nonzero()[0]
            current = row_min(element_sj[around[ids]])
            ids, current = ids[current < target], current[current < target]
            if len(ids) == 0:
                continue
            candidates = np.concatenate(
                [
                    u[ids, None] + np.where(_STEPS < 0, back[ids, None], ahead[ids, None]) * _STEPS[None, :],
                    (u[ids] + 0.5 * (ahead[ids] - back[ids]))[:, None],
                ],
                axis=1,
            )
            best_u, best_q = u[ids].copy(), current.copy()
            for c in range(candidates.shape[1]):
                trial_u = candidates[:, c].clip(0.0, 1.0)
                trial_x = _positions(curves, node_curve[ids], trial_u)
                q = _local_quality(nodes, quads, around, ids, trial_x)
                better = q > best_q + 1e-12
                best_u[better], best_q[better] = trial_u[better], q[better]
            changed = best_u != u[ids]
            if changed.any():
                moved_any = True
                ids, best_u = ids[changed], best_u[changed]
                u[ids] = best_u
                nodes[ids] = _positions(curves, node_curve[ids], best_u)
                touched = np.unique(around[ids][around[ids] >= 0])
                element_sj[touched] = smoothing_quality(nodes, quads[touched])
        if not moved_any:
            break
    return nodes, u, element_sj[:-1]


def _positions(curves: list[Curve], node_curve: np.ndarray, u: np.ndarray) -> np.ndarray:
    out = np.empty((len(u), 2))
    for k in np.bincount(node_curve).nonzero()[0]:  # the curves present
        mask = node_curve == k
        out[mask] = curves[k].point(u[mask])
    return out


def smooth_interior(nodes: np.ndarray, quads: np.ndarray, movable: np.ndarray, sweeps: int = 8) -> np.ndarray:
    """Laplacian smoothing of the ``movable`` (interior) nodes, guarded: quality never drops.

    nodes (N, 2), quads (M, 4), movable (N,) bool. Each sweep moves every movable
    node to the mean of its edge neighbours, then puts back each node around
    which the smallest scaled Jacobian fell; a sweep that still lowers the
    mesh's smallest scaled Jacobian is undone. Returns the new nodes (N, 2).
    The mean is taken quad by quad (each corner's two neighbours in its quad): an interior node's edges are each
    in two quads, so every neighbour counts twice and the mean is its neighbours' mean.
    """
    nodes = np.array(nodes, dtype=float)
    ids = np.flatnonzero(movable)
    if len(ids) == 0:
        return nodes
    n = len(nodes)
    corner = quads.ravel()
    neighbours = np.concatenate([quads[:, [1, 2, 3, 0]].ravel(), quads[:, [3, 0, 1, 2]].ravel()])
    corners_twice = np.concatenate([corner, corner])
    count = np.bincount(corners_twice, minlength=n)[ids].astype(float)
    around = node_elements(quads, n)
    sj = np.concatenate([scaled_jacobian(nodes, quads), [np.inf]])
    for _ in range(sweeps):
        before_node = row_min(sj[around[ids]])
        trial = nodes.copy()
        for axis in (0, 1):
            trial[ids, axis] = np.bincount(corners_twice, weights=nodes[neighbours, axis], minlength=n)[ids] / count
        trial_sj = np.concatenate([scaled_jacobian(trial, quads), [np.inf]])
        worse = row_min(trial_sj[around[ids]]) < before_node - 1e-12
        if worse.any():  # put back, and rate again the elements round them
            trial[ids[worse]] = nodes[ids[worse]]
            touched = np.unique(around[ids[worse]])
            touched = touched[touched >= 0]
            trial_sj[touched] = scaled_jacobian(trial, quads[touched])
        if trial_sj.min() < sj.min() - 1e-12 or (np.abs(trial[ids] - nodes[ids]) <= 1e-15).all():
            break
        nodes, sj = trial, trial_sj
    return nodes
