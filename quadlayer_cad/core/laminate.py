"""Laminates: one conforming mesh of a stack of narrow faces that share their long sides (paper §1).

Tire plies, a coating on a substrate: ply p's Γ2 is ply p+1's Γ1. The axis is
that of the whole stack (outer Γ1 of the first ply, outer Γ2 of the last); each
station line N1j N2j is intersected with every interface, so the columns run
straight through all plies, the element layers follow the material interfaces,
and interface nodes are shared by the plies on either side.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from ..errors import GeometryError, NotNarrowError
from .axis_graph import check_not_branching
from .bends import find_bends
from .chordal import ChordalAxis, axis_of, check_simple, triangulate_boundary
from .curve import Curve, CurveChain
from .guard import check_mesh
from .intersect import intersect_lines
from .layers import build_layers
from .mesh import QuadMesh
from .options import MeshOptions
from .planar import norms
from .quads import gamma1_is_left
from .sides import StripSides, check_ends, check_no_kinks
from .sizing import SizeField, SizeLike, as_size_field
from .strip import axis_stations, check_not_inverted, edge_tags, place_end_nodes, single_layer
from .tolerance import MODEL_TOLERANCE

__all__ = ["flipped", "stack_plies", "mesh_stack", "stacked_mesh", "own_tags", "check_ply"]


def _reversed_side(curve: Curve, edges: tuple[int, ...]) -> tuple[Curve, tuple[int, ...]]:
    if isinstance(curve, CurveChain):
        return CurveChain([c.reversed() for c in curve.curves[::-1]]), tuple(edges[::-1])
    return curve.reversed(), tuple(edges)


def flipped(sides: StripSides) -> StripSides:
    """The same strip described from its other end: Π1 and Π2 swap, and so do Γ1 and Γ2 (reversed)."""
    g1, e1 = _reversed_side(sides.gamma2, sides.gamma2_edges)
    g2, e2 = _reversed_side(sides.gamma1, sides.gamma1_edges)
    return replace(sides, gamma1=g1, gamma2=g2, gamma1_edges=e1, gamma2_edges=e2,
                   pi1_edges=sides.pi2_edges, pi2_edges=sides.pi1_edges, pi1=sides.pi2, pi2=sides.pi1)


def _end_midpoints(sides: StripSides) -> np.ndarray:
    ends = np.array([0.0, 1.0])
    return 0.5 * (sides.gamma1.point(ends) + sides.gamma2.point(ends))


def _coincide(a: Curve, b: Curve, tolerance: float) -> bool:
    s = np.linspace(0.0, 1.0, 17)
    p = a.point(s)
    return bool(np.linalg.norm(b.point(b.locate(p)) - p, axis=1).max() <= tolerance)


def stack_plies(plies: list[StripSides]) -> list[StripSides]:
    """The plies ordered from the one whose Γ1 is free to the one whose Γ2 is free, all from the same end."""
    reference = _end_midpoints(plies[0])
    oriented = []
    for ply in plies:
        ends = _end_midpoints(ply)
        straight = np.linalg.norm(ends - reference, axis=1).sum()
        crossed = np.linalg.norm(ends[::-1] - reference, axis=1).sum()
        oriented.append(ply if straight <= crossed else flipped(ply))
    scale = max(p.gamma1.length for p in oriented)
    tolerance = 1e-7 * scale
    after = {}
    for i, a in enumerate(oriented):
        for j, b in enumerate(oriented):
            if i != j and _coincide(a.gamma2, b.gamma1, tolerance):
                after[i] = j
    first = [i for i in range(len(oriented)) if i not in after.values()]
    if len(first) != 1:
        raise GeometryError(
            "the faces do not form one stack: each face must share a long side with the next "
            f"(found {len(after)} shared sides among {len(oriented)} faces)"
        )
    order = [first[0]]
    while order[-1] in after:
        order.append(after[order[-1]])
    if len(order) != len(oriented):
        raise GeometryError(f"the faces do not form one stack: only {len(order)} of {len(oriented)} are joined in a row")
    return [oriented[i] for i in order]


def mesh_stack(plies: list[StripSides], size: SizeLike, options: MeshOptions = MeshOptions()) -> QuadMesh:
    """One conforming mesh of the stacked plies (see :func:`stack_plies`), ``options.layers`` per ply,
    each ply checked against its own face. Of the options a stack uses :data:`STACK_OPTIONS`. A stack
    with sharp bends (a coated L bracket) is meshed piece by piece (:mod:`quadlayer_cad.core.bent_stack`).

    The plies' edge indices must already be global (distinct across plies, the
    shared edges under both plies' names); element set f is ply f.
    """
    field = as_size_field(size)
    plies = stack_plies(plies)
    outer = replace(plies[0], gamma2=plies[-1].gamma2, gamma2_edges=plies[-1].gamma2_edges)
    check_ends(outer)
    boundaries = [ply.boundary() for ply in plies]
    try:
        bends = find_bends(outer, lone_corners=False)  # (a lone corner's cut would miss the interfaces' corners)
    except NotNarrowError:  # say so, unless the stack branches there
        bends = None
    if bends:
        from .bent_stack import mesh_bent_stack

        check_simple(outer.gamma1, outer.gamma2)
        mesh = mesh_bent_stack(plies, outer, bends, field, options)
        for f, (ply, boundary) in enumerate(zip(plies, boundaries)):
            own = ply.gamma1_edges + ply.gamma2_edges + ply.pi1_edges + ply.pi2_edges
            check_ply(mesh, f, own_tags(mesh, f, [(ply.gamma1, ply.gamma1_edges), (ply.gamma2, ply.gamma2_edges)], own), boundary)
        return mesh
    triangulation = triangulate_boundary(outer.gamma1, outer.gamma2, options.fraction, options.settings)
    check_not_branching(triangulation.vertices, triangulation.triangles, len(triangulation.boundary1.points))
    if bends is None:
        find_bends(outer, lone_corners=False)
    for ply, boundary in zip(plies, boundaries):
        check_no_kinks(ply, boundary)
    mesh, tags = stacked_mesh(plies, outer, axis_of(triangulation), field, options)
    for f, boundary in enumerate(boundaries):
        check_ply(mesh, f, tags[f], boundary)
    return mesh


def stacked_mesh(plies: list[StripSides], outer: StripSides, chordal: ChordalAxis, field: SizeField,
                 options: MeshOptions) -> tuple[QuadMesh, list]:
    """The mesh of stacked plies (ordered) whose outer strip is ``outer``, on its axis ``chordal``, not yet
    checked against the plies' faces, and each ply's own tags of the interface nodes it shares (for
    the guard: (node ids, edges, parameters) per interface row)."""
    k = options.layers
    stations = axis_stations(outer, chordal, field, options)
    single = single_layer(outer, chordal, stations.s, options.smooth)
    u_top, u_bottom, top, bottom = single.u1, single.u2, single.row1, single.row2
    rows, params = [top], [u_top]
    for p, ply in enumerate(plies[:-1]):
        interface = ply.gamma2
        guess = interface.locate(top + (p + 1) / len(plies) * (bottom - top))
        u, ok = intersect_lines(interface, top, bottom - top, guess)
        u = np.where(ok, u, guess)
        u[0], u[-1] = 0.0, 1.0
        if np.any(np.diff(u) <= 0):
            raise GeometryError(f"the columns cross the interface between plies {p} and {p + 1} out of order")
        rows.append(interface.point(u))
        params.append(u)
    rows.append(bottom)
    params.append(u_bottom)
    n, P = len(u_top), len(plies)
    per_column = P * k
    built = build_layers(top, bottom, np.full(n, per_column), None, gamma1_is_left(outer.gamma1, outer.gamma2))
    g = built.layer
    ply_of = np.minimum(g // k, P - 1)
    t = (g - ply_of * k) / k
    stacked = np.stack(rows)  # (P + 1, n, 2)
    nodes = (1.0 - t)[:, None] * stacked[ply_of, built.column] + t[:, None] * stacked[ply_of + 1, built.column]
    mesh, tags = _tag_stack(plies, nodes, built, params, k, chordal, stations.points)
    check_not_inverted(mesh.nodes, mesh.quads, "a ply is too thin for the element length there: use a larger size")
    return mesh, tags


def own_tags(mesh: QuadMesh, f: int, sides: list[tuple[Curve, tuple[int, ...]]], own_edges) -> list:
    """Ply f's own tags of the nodes of its elements that lie on its ``sides`` ((curve, edge indices) each) but
    are tagged with another ply's edge (the interfaces): [(node ids, edges, parameters)] per side, for the
    guard (:func:`check_ply`). ``own_edges``: all of ply f's edge indices."""
    ids = np.unique(mesh.quads[mesh.element_face == f])
    mine = np.zeros(len(mesh.edge_names) + 1, bool)
    mine[list(own_edges)] = True
    foreign = ids[(mesh.node_edge[ids] >= 0) & ~mine[mesh.node_edge[ids]]]
    tags = []
    scale = max(curve.length for curve, _ in sides)
    for curve, edges in sides:
        if not len(foreign):
            break
        u = curve.locate(mesh.nodes[foreign])
        on = norms(curve.point(u) - mesh.nodes[foreign]) <= MODEL_TOLERANCE * scale
        if on.any():
            e, p, _ = edge_tags(curve, edges, u[on])
            tags.append((foreign[on], e, p))
            foreign = foreign[~on]
    return tags


def check_ply(mesh: QuadMesh, f: int, tags: list, boundary, holes=()) -> None:
    """The guard on ply f's elements against its own face (``boundary``, and ``holes`` for a ring): the
    interface nodes tagged with the ply's own edges (``tags``: (node ids, edges, parameters) per interface)."""
    edge, parameter = mesh.node_edge.copy(), mesh.node_parameter.copy()
    for ids, e, p in tags:
        edge[ids], parameter[ids] = e, p
    quads = mesh.quads[mesh.element_face == f]
    used, local = np.unique(quads, return_inverse=True)
    check_mesh(mesh.nodes[used], local.reshape(quads.shape), edge[used], parameter[used], boundary, mesh.edge_names, holes=holes)


def _tag_stack(plies, nodes, built, params, k, chordal, stations) -> QuadMesh:
    P = len(plies)
    n = len(params[0])
    node_edge = np.full(len(nodes), -1, np.int64)
    node_parameter = np.full(len(nodes), np.nan)
    node_sets: dict[str, np.ndarray] = {}
    names = plies[0].edge_names
    tags: list[list] = [[] for _ in plies]  # per ply: its own tags of the interface rows it shares
    for r in range(P + 1):  # rows: Γ1 of ply 0, the interfaces, Γ2 of the last ply
        ids = np.flatnonzero(built.layer == r * k)
        sides = ([(r - 1, plies[r - 1].gamma2, plies[r - 1].gamma2_edges)] if r > 0 else []) + (
            [(r, plies[r].gamma1, plies[r].gamma1_edges)] if r < P else []
        )
        for ply, curve, edges in sides:
            u = curve.locate(nodes[ids]) if len(sides) > 1 and curve is not sides[0][1] else params[r]
            e, p, masks = edge_tags(curve, edges, u)
            if node_edge[ids[0]] < 0:
                node_edge[ids], node_parameter[ids] = e, p
            elif 0 < r < P:
                tags[ply].append((ids, e, p))
            for edge, mask in zip(edges, masks):
                node_sets[names[edge]] = ids[mask]
    node_sets["GAMMA1"] = np.flatnonzero(built.layer == 0)
    node_sets["GAMMA2"] = np.flatnonzero(built.layer == P * k)
    for p, ply in enumerate(plies):
        for end, column in ((1, 0), (2, n - 1)):
            ids = np.flatnonzero((built.column == column) & (built.layer >= p * k) & (built.layer <= (p + 1) * k))
            for edge, members in place_end_nodes(ply, end, ids, nodes, node_edge, node_parameter).items():
                node_sets[names[edge]] = members
    node_sets["PI1"] = np.flatnonzero(built.column == 0)
    node_sets["PI2"] = np.flatnonzero(built.column == n - 1)
    element_face = (np.arange(len(built.quads)) % (P * k)) // k
    return QuadMesh(
        nodes=nodes,
        quads=built.quads,
        node_edge=node_edge,
        node_parameter=node_parameter,
        element_face=element_face,
        edge_names=names,
        face_names=tuple(ply.face_name for ply in plies),
        node_sets=node_sets,
        axis=chordal.curve.polyline(),
        stations=stations,
        boundary_bubbles=np.concatenate([chordal.boundary1.points, chordal.boundary2.points]),
        layers=P * k,
        node_column=built.column,
        element_column=built.element_column,
        element_layer=built.element_layer,
    ), tags
