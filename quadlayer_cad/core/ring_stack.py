"""A stack of rings (a coated tube, a tube of several plies): plies that share their closed interfaces.

Ply p's inner wire is ply p + 1's outer wire. The columns are those of the whole stack's ring (the
first ply's outer wire, the last one's inner wire, :func:`~quadlayer_cad.core.ring.ring_columns`);
each column line is intersected with every interface, so the columns run straight through all
plies, ``layers`` per ply, the layers follow the interfaces and the interface nodes are shared.
Each ply is an element set and is checked against its own face.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from ..errors import GeometryError
from .intersect import intersect_lines
from .laminate import check_ply, own_tags
from .layers import build_layers
from .mesh import QuadMesh
from .options import MeshOptions
from .planar import norms
from .ring import RingSides, closed_columns, closing_column_dropped, outer_is_left, ring_columns
from .sizing import SizeLike
from .smoothing import smooth_interior
from .strip import check_not_inverted, edge_tags

__all__ = ["stack_rings", "mesh_ring_stack"]


def _coincide(a, b, tolerance: float) -> bool:
    p = a.point(np.linspace(0.0, 1.0, 17))
    return bool(norms(b.point(b.locate(p)) - p).max() <= tolerance)


def stack_rings(plies: list[RingSides]) -> list[RingSides]:
    """The rings ordered from the outermost (whose outer wire is free) inwards, each one's inner wire the next
    one's outer wire; GeometryError where they do not form one stack."""
    order = sorted(range(len(plies)), key=lambda k: -abs(plies[k].outer.swept_area()))
    ordered = [plies[k] for k in order]
    tolerance = 1e-7 * max(p.outer.length for p in plies)
    for a, b in zip(ordered[:-1], ordered[1:]):
        if not _coincide(a.inner, b.outer, tolerance):
            raise GeometryError("the faces do not form one stack of rings: each one's hole must be the next one's outer wire")
    return ordered


def mesh_ring_stack(plies: list[RingSides], size: SizeLike, options: MeshOptions = MeshOptions()) -> QuadMesh:
    """One conforming mesh of stacked rings (see :func:`stack_rings`), ``options.layers`` per ply, each ply
    checked against its own face; element set f is ply f (from the outermost in)."""
    plies = stack_rings(plies)
    P, k = len(plies), options.layers
    whole = replace(plies[0], inner=plies[-1].inner, inner_edges=plies[-1].inner_edges)
    u1, u2, stations, axis = ring_columns(whole, size, options)
    top, bottom = whole.outer.point(u1), whole.inner.point(u2)
    rows, params = [top], [u1]
    for p, ply in enumerate(plies[:-1]):
        guess = ply.inner.locate(top + (p + 1) / P * (bottom - top))
        u, ok = intersect_lines(ply.inner, top, bottom - top, guess)
        if not ok.all():
            raise GeometryError(f"a column of the stack misses the interface between plies {p} and {p + 1}")
        rows.append(ply.inner.point(u))
        params.append(u)
    rows.append(bottom)
    params.append(u2)
    n = len(u1)
    closed = closed_columns(n)
    built = build_layers(top[closed], bottom[closed], np.full(n + 1, P * k), None, outer_is_left(stations, top[0]))
    ply_of = np.minimum(built.layer // k, P - 1)
    t = (built.layer - ply_of * k) / k
    stacked = np.stack(rows)[:, closed]  # (P + 1, n + 1, 2)
    nodes = (1 - t)[:, None] * stacked[ply_of, built.column] + t[:, None] * stacked[ply_of + 1, built.column]
    keep, index = closing_column_dropped(built.column, n)
    nodes, quads, column, layer = nodes[keep], index[built.quads], built.column[keep], built.layer[keep]
    names = plies[0].edge_names
    node_edge, node_parameter = np.full(len(nodes), -1, np.int64), np.full(len(nodes), np.nan)
    sets: dict[str, np.ndarray] = {}
    for r in range(P + 1):  # the rows: the outer wire, the interfaces (tied to the ply outside), the inner wire
        ids = np.flatnonzero(layer == r * k)
        loop, edges = (plies[r].outer, plies[r].outer_edges) if r < P else (plies[-1].inner, plies[-1].inner_edges)
        if 0 < r < P:
            loop, edges = plies[r - 1].inner, plies[r - 1].inner_edges
        e, p, masks = edge_tags(loop, edges, params[r][column[ids]])
        node_edge[ids], node_parameter[ids] = e, p
        for edge, mask in zip(edges, masks):
            sets[names[edge]] = ids[mask]
        if 0 < r < P:  # the same nodes under the inner ply's own names
            own = plies[r]
            _, _, masks = edge_tags(own.outer, own.outer_edges, own.outer.locate(nodes[ids]))
            for edge, mask in zip(own.outer_edges, masks):
                sets[names[edge]] = ids[mask]
    sets["OUTER"], sets["INNER"] = np.flatnonzero(layer == 0), np.flatnonzero(layer == P * k)
    if k * P > 1:
        nodes = smooth_interior(nodes, quads, node_edge < 0)
    check_not_inverted(nodes, quads, "a ply is too thin for the element length there: use a larger size")
    mesh = QuadMesh(
        nodes=nodes, quads=quads, node_edge=node_edge, node_parameter=node_parameter,
        element_face=np.minimum(built.element_layer // k, P - 1), edge_names=names,
        face_names=tuple(p.face_name for p in plies), node_sets=sets, axis=axis.polyline(), stations=stations,
        layers=P * k, node_column=column, element_column=built.element_column, element_layer=built.element_layer,
    )
    for f, ply in enumerate(plies):
        loops = [(ply.outer, ply.outer_edges), (ply.inner, ply.inner_edges)]
        boundary, hole = ply.boundaries()
        check_ply(mesh, f, own_tags(mesh, f, loops, ply.outer_edges + ply.inner_edges), boundary, holes=[hole])
    return mesh
