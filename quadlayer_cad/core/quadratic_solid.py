"""A solid grown from a second-order section gets second-order elements: 20-node hexahedra (C3D20) and 15-node
wedges (C3D15), a midside node on every edge.

An element edge is either a section side at one step (its midside node is the section's midside node
there: on the exact CAD edge, carried to that step) or a node's path from one step to the next (its
midside node is that node at the half step: for a revolution on the exact circle). Each midside node is
made once and shared by the elements round its edge; it is in a node set when the section's node it
comes from is. Node order: the 8 (6) corners, then the edges as Abaqus and VTK take them (:data:`HEX_EDGES`,
:data:`WEDGE_EDGES`).
"""

from __future__ import annotations

from typing import Callable

import numpy as np

from .mesh import QuadMesh
from .solid_mesh import SolidMesh

__all__ = ["HEX_EDGES", "WEDGE_EDGES", "with_midside_nodes"]

HEX_EDGES = np.array([[0, 1], [1, 2], [2, 3], [3, 0], [4, 5], [5, 6], [6, 7], [7, 4], [0, 4], [1, 5], [2, 6], [3, 7]])
"""A hexahedron's edges in the order of its midside nodes 8..19 (C3D20, VTK_QUADRATIC_HEXAHEDRON)."""
WEDGE_EDGES = np.array([[0, 1], [1, 2], [2, 0], [3, 4], [4, 5], [5, 3], [0, 3], [1, 4], [2, 5]])
"""A wedge's edges in the order of its midside nodes 6..14 (C3D15, VTK_QUADRATIC_WEDGE)."""


def with_midside_nodes(solid: SolidMesh, section: QuadMesh, source: np.ndarray, step: np.ndarray, element_step: np.ndarray,
                       place: Callable[[np.ndarray, np.ndarray], np.ndarray]) -> SolidMesh:
    """``solid``, grown from the second-order ``section``, with second-order elements. ``source`` (n,) and ``step`` (n,):
    each solid node's section node and step; ``element_step`` (H + W,): each element's step (from step j to j + 1);
    ``place(points (k, 2), steps (k,))``: section points carried to (fractional) steps, in model coordinates (k, 3)."""
    n_corners = len(section.nodes)
    midside = section.midside
    first_corner, second_corner = section.quads, section.quads[:, [1, 2, 3, 0]]  # each section side, keyed by its corners
    side_keys = (np.minimum(first_corner, second_corner) * n_corners + np.maximum(first_corner, second_corner)).ravel()
    side_keys, at_key = np.unique(side_keys, return_index=True)
    side_midside = midside.of_element.ravel()[at_key]  # the section's midside node on each keyed side
    keys = []  # per element edge: (kind, id, step x 2), kind 0: a node's path, 1: a section side
    for elements, table, first in ((solid.hexes, HEX_EDGES, 0), (solid.wedges, WEDGE_EDGES, len(solid.hexes))):
        if not len(elements):
            continue
        a, b = elements[:, table[:, 0]], elements[:, table[:, 1]]  # (e, edges)
        sa, sb = source[a], source[b]
        own_step = np.broadcast_to(element_step[first:first + len(elements)][:, None], a.shape)
        path = sa == sb
        at = np.maximum(step[a], step[b])  # a side's step: an axis node's is 0, the other's counts
        both_on_axis = (step[a] == 0) & (step[b] == 0)
        key = np.minimum(sa, sb) * n_corners + np.maximum(sa, sb)
        where = np.clip(np.searchsorted(side_keys, key), 0, len(side_keys) - 1)
        side = np.where(side_keys[where] == key, side_midside[where], -1)  # a path (sa == sb) is no side: -1, unused
        kind = np.where(path, 0, 1)
        ident = np.where(path, sa, side)
        twice = np.where(path, 2 * own_step + 1, np.where(both_on_axis, 0, 2 * at))  # the step, doubled: a path's is j + 1/2
        keys.append(np.stack([kind, ident, twice], axis=-1).reshape(-1, 3))
    stacked = np.concatenate(keys) if keys else np.zeros((0, 3), np.int64)
    unique, inverse = np.unique(stacked, axis=0, return_inverse=True)
    inverse = inverse.ravel()
    is_path = unique[:, 0] == 0
    points2d = np.where(is_path[:, None], section.nodes[np.where(is_path, unique[:, 1], 0)],
                        midside.points[np.where(is_path, 0, unique[:, 1])])
    new_nodes = place(points2d, unique[:, 2] / 2.0)
    number = len(solid.nodes) + inverse
    count = 0
    hexes, wedges = solid.hexes, solid.wedges
    if len(hexes):
        hexes = np.concatenate([hexes, number[: hexes.size // 8 * 12].reshape(-1, 12)], axis=1)
        count = len(hexes) * 12
    if len(wedges):
        wedges = np.concatenate([wedges, number[count:].reshape(-1, 9)], axis=1)
    _, _, section_sets = section.element_nodes()
    node_sets = {}
    for name, ids in solid.node_sets.items():
        member = np.zeros(n_corners + len(midside.points), bool)
        member[section_sets.get(name, np.zeros(0, np.int64))] = True
        carried = np.where(is_path, member[np.where(is_path, unique[:, 1], 0)], member[n_corners + np.where(is_path, 0, unique[:, 1])])
        node_sets[name] = np.concatenate([ids, len(solid.nodes) + np.flatnonzero(carried)])
    return SolidMesh(np.concatenate([solid.nodes, new_nodes]), hexes, wedges, node_sets=node_sets,
                     element_sets=dict(solid.element_sets), surfaces=dict(solid.surfaces))
