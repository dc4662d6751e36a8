"""Deep reflex corners of a face given three elements, not two: a crack-like notch's tip.

Where a face's boundary turns back on itself by nearly a full turn (the V notch left where the end of one rectangle
meets the side of another at a slant: material all round but for a few degrees), a boundary node with two elements
has each of them nearly flat there: the best either can be is sin(θ / 2) scaled Jacobian, θ the material's angle at
the node (0.061 at θ = 353°). Three elements there can each be sin(θ / 3) (0.885). So the two quads (v, a, b, c) and
(v, c, d, e) at such a node v (a and e on the boundary, c inside) are replaced by five with the same outline::

    (v, a, b, n1), (v, n1, x, n2), (v, n2, d, e), (n1, b, c, x), (x, c, d, n2)

three new interior nodes n1, n2 and x, each first at the mean of its neighbours: the node search that follows places
them. c gains an element.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from .mesh import QuadMesh
from .quality import corner_angles, scaled_jacobian
from .surfaces import boundary_sides

__all__ = ["REFLEX_DEGREES", "split_reflex_corners"]

REFLEX_DEGREES = 300.0
"""A boundary node with two elements whose material angle passes this is given three (two: 0.5 at best, three: 0.98)."""


def split_reflex_corners(mesh: QuadMesh, pieces: dict[str, np.ndarray]) -> tuple[QuadMesh, dict[str, np.ndarray], np.ndarray]:
    """``mesh`` with each boundary node that has two elements and more than REFLEX_DEGREES of material round it given
    three (see the module's docstring), and ``pieces`` (name -> element indices) with the new elements in the piece of
    the first of the two. The two keep their indices (as (v, a, b, n1) and (v, n2, d, e)); the other three are
    appended; the third value is the indices (k,) of all five of each. Unchanged where there is no such node, or where the
    five would not all be counter-clockwise as placed."""
    nodes, quads = mesh.nodes, mesh.quads
    elements, sides = boundary_sides(quads)
    on_boundary = np.zeros(len(nodes), bool)
    on_boundary[quads[elements, sides]] = True
    counts = np.bincount(quads.ravel(), minlength=len(nodes))
    material = np.bincount(quads.ravel(), weights=corner_angles(nodes, quads).ravel(), minlength=len(nodes))  # (N,) degrees
    candidates = np.flatnonzero(on_boundary & (counts == 2) & (material > REFLEX_DEGREES))
    new_nodes, new_quads, replaced, owners = [], [], {}, []
    next_id = len(nodes)
    for v in candidates.tolist():  # (a handful at most: the tips of notches)
        first, second = np.flatnonzero((quads == v).any(axis=1))
        if first in replaced or second in replaced:
            continue
        order = _outline(quads[first], quads[second], v)
        if order is None:
            continue
        (i, j), (a, b, c, d, e) = order
        q1, q2 = (first, second)[i], (first, second)[j]
        n1, n2, x = next_id, next_id + 1, next_id + 2
        points = _placed(nodes[v], nodes[b], nodes[c], nodes[d])
        five = np.array([[v, a, b, n1], [v, n2, d, e], [v, n1, x, n2], [n1, b, c, x], [x, c, d, n2]])
        trial = np.concatenate([nodes, *new_nodes, points]) if new_nodes else np.concatenate([nodes, points])
        if (scaled_jacobian(trial, five) <= 0.0).any():
            continue
        next_id += 3
        new_nodes.append(points)
        replaced[q1], replaced[q2] = five[0], five[1]
        new_quads.append(five[2:])
        owners.append(q1)
    if not new_quads:
        return mesh, pieces, np.zeros(0, np.int64)
    quads = quads.copy()
    for q, quad in replaced.items():
        quads[q] = quad
    source = np.repeat(owners, 3)  # the element each appended one takes its tags from
    added = len(quads) + np.arange(len(source))
    quads = np.concatenate([quads, *new_quads])
    extra = 3 * len(new_nodes)

    def grown(values: np.ndarray | None, fill) -> np.ndarray | None:
        return None if values is None else np.concatenate([values, np.full(extra, fill, values.dtype)])

    def tagged(values: np.ndarray | None) -> np.ndarray | None:
        return None if values is None else np.concatenate([values, values[source]])

    split = replace(mesh, nodes=np.concatenate([nodes, *new_nodes]), quads=quads, node_edge=grown(mesh.node_edge, -1),
                    node_parameter=grown(mesh.node_parameter, np.nan), node_column=grown(mesh.node_column, -1),
                    element_face=tagged(mesh.element_face), element_column=tagged(mesh.element_column),
                    element_layer=tagged(mesh.element_layer))
    owner_piece = {int(q): name for name, ids in pieces.items() for q in np.intersect1d(ids, owners)}
    grown_pieces = {name: np.concatenate([ids, added[[owner_piece.get(int(o)) == name for o in source]]]) for name, ids in pieces.items()}
    return split, grown_pieces, np.concatenate([np.array(list(replaced), np.int64), added])


def _placed(v: np.ndarray, b: np.ndarray, c: np.ndarray, d: np.ndarray) -> np.ndarray:
    """Where n1, n2 and x (3, 2) start: each at the mean of its neighbours (n1's v, b, x; n2's v, d, x; x's n1, n2, c),
    solved at once: x = (2 v + b + d + 3 c) / 7."""
    x = (2.0 * v + b + d + 3.0 * c) / 7.0
    return np.array([(v + b + x) / 3.0, (v + d + x) / 3.0, x])


def _outline(one: np.ndarray, two: np.ndarray, v: int) -> tuple | None:
    """The two quads at v as ((i, j), (a, b, c, d, e)): quad i of (``one``, ``two``) is (v, a, b, c) and quad j (v, c, d, e)
    counter-clockwise from v, c the node they share besides v; None if they share other than one edge."""
    for q1, q2, first, second in ((0, 1, one, two), (1, 0, two, one)):
        r1 = np.roll(first, -int(np.flatnonzero(first == v)[0]))  # (v, a, b, c)
        r2 = np.roll(second, -int(np.flatnonzero(second == v)[0]))  # (v, c', d, e)
        if r1[3] == r2[1] and len(set(r1.tolist()) & set(r2.tolist())) == 2:
            return (q1, q2), (int(r1[1]), int(r1[2]), int(r1[3]), int(r2[2]), int(r2[3]))
    return None
