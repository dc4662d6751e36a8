"""A stack of plies with sharp bends (a coated L bracket), meshed piece by piece.

The outer strip of the stack (Γ1 of the first ply, Γ2 of the last) has its bends found as for
one strip (:func:`~quadlayer_cad.core.bends.find_bends`). Each cut line crosses every interface;
between two cuts each ply's piece is an arm, and the arms of all plies are meshed together as a
stack of their own (:func:`~quadlayer_cad.core.laminate.stacked_mesh`: the columns straight through
all plies). A mitred bend's cut runs through the interfaces' own corners. A corner block is one
grid (:func:`~quadlayer_cad.core.corner_blocks.grid_block_ids`) through all plies: its grid lines
bend round R at every layer, and those at the interfaces are put on them, each interface's corner
on the grid's diagonal node; every cell belongs to the ply of its layer. Round outer corners are
not meshed in a stack yet.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from ..errors import NotNarrowError
from .assembly import Assembly, Rim
from .bends import Bend, side_corners, side_piece
from .chordal import arm_axis
from .corner_blocks import grid_block_ids
from .intersect import intersect_lines
from .laminate import stacked_mesh
from .mesh import QuadMesh
from .options import MeshOptions
from .sides import StripSides
from .sizing import SizeField
from .strip import edge_tags

__all__ = ["mesh_bent_stack"]


def _crossing(curve, a: np.ndarray, b: np.ndarray) -> float:
    """Parameter where the segment from a (2,) to b (2,) crosses ``curve`` (an interface)."""
    guess = curve.locate((0.5 * (a + b))[None])
    u, _ = intersect_lines(curve, a[None], (b - a)[None], guess)
    return float(u[0])


def _cut_parameters(plies: list[StripSides], outer: StripSides, cut: tuple[float, float]) -> list[tuple[float, float]]:
    """Where a cut of the outer strip ((u1, u2); (0, 0) and (1, 1) are its ends) crosses each ply's two
    long sides: (u on its Γ1, u on its Γ2) per ply."""
    if cut in ((0.0, 0.0), (1.0, 1.0)):
        return [cut] * len(plies)
    a = outer.gamma1.point(np.array([cut[0]]))[0]
    b = outer.gamma2.point(np.array([cut[1]]))[0]
    last = len(plies) - 1
    return [(cut[0] if p == 0 else _crossing(ply.gamma1, a, b), cut[1] if p == last else _crossing(ply.gamma2, a, b))
            for p, ply in enumerate(plies)]


def _arm_plies(plies: list[StripSides], start: list, end: list, cut_ids: tuple, names: tuple) -> list[StripSides]:
    """The pieces of every ply between two cuts (each as :func:`_cut_parameters` gives it), as plies of
    their own whose cut ends are edges cut_ids[0] + p and cut_ids[1] + p (None: the ply's own end)."""
    arms = []
    for p, ply in enumerate(plies):
        g1, e1 = side_piece(ply.gamma1, ply.gamma1_edges, start[p][0], end[p][0])
        g2, e2 = side_piece(ply.gamma2, ply.gamma2_edges, start[p][1], end[p][1])
        first, last = cut_ids
        arms.append(StripSides(
            gamma1=g1, gamma2=g2, gamma1_edges=e1, gamma2_edges=e2,
            pi1_edges=ply.pi1_edges if first is None else (first + p,), pi2_edges=ply.pi2_edges if last is None else (last + p,),
            edge_names=names, face_name=ply.face_name,
            pi1=ply.pi1 if first is None else None, pi2=ply.pi2 if last is None else None,
        ))
    return arms


def _arm_mesh(arms: list[StripSides], field: SizeField, options: MeshOptions) -> QuadMesh:
    """The stack of one arm of every ply, on the axis of the arm of the whole stack."""
    outer = replace(arms[0], gamma2=arms[-1].gamma2, gamma2_edges=arms[-1].gamma2_edges, pi1_edges=(), pi2_edges=())
    return stacked_mesh(arms, outer, arm_axis(outer.gamma1, outer.gamma2, options.fraction, options.settings), field, options)[0]


def _interfaces_on_grid(assembly: Assembly, plies: list[StripSides], bend: Bend, ids: np.ndarray, k: int,
                        cuts: tuple[list, list]) -> None:
    """Put the block's grid lines at the interfaces onto them (each interface's corner on the diagonal node)
    and tie them back. ids (n, n): the grid's node indices, (i, j) i along cut A and j along cut B from R."""
    P = len(plies)
    for p in range(P - 1):
        level = (p + 1) * k if bend.inner == 1 else (P - 1 - p) * k  # the interface's layer line, counted from R
        path = np.concatenate([ids[level, 1 : level + 1], ids[:level, level][::-1][:-1]])  # from cut A round to cut B, inside
        curve, edges = plies[p].gamma2, plies[p].gamma2_edges
        lo, hi = sorted((cuts[0][p][1], cuts[1][p][1]))
        corners, _ = side_corners(curve)
        corners = corners[(corners > lo) & (corners < hi)]
        u = curve.locate(assembly.nodes[path])
        if len(corners):
            u[level - 1] = corners[np.argmin(np.abs(corners - u[level - 1]))]
        assembly.nodes = assembly.nodes.copy()
        assembly.nodes[path] = curve.point(u)
        e, t, masks = edge_tags(curve, edges, u)
        assembly.node_edge = assembly.node_edge.copy()
        assembly.node_parameter = assembly.node_parameter.copy()
        assembly.node_edge[path], assembly.node_parameter[path] = e, t
        for edge, mask in zip(edges, masks):
            if mask.any():
                assembly.add_to_set(plies[p].edge_names[edge], path[mask])
        neighbour = plies[p + 1]
        _, _, masks2 = edge_tags(neighbour.gamma1, neighbour.gamma1_edges, neighbour.gamma1.locate(assembly.nodes[path]))
        for edge, mask in zip(neighbour.gamma1_edges, masks2):
            if mask.any():
                assembly.add_to_set(neighbour.edge_names[edge], path[mask])


def mesh_bent_stack(plies: list[StripSides], outer: StripSides, bends: list[Bend], field: SizeField,
                    options: MeshOptions = MeshOptions()) -> QuadMesh:
    """The mesh of stacked plies (ordered, see :func:`~quadlayer_cad.core.laminate.stack_plies`) whose outer
    strip ``outer`` has the sharp ``bends``; not yet checked against the plies' faces."""
    unmeshed = next((b for b in bends if b.soft or (not b.mitred and not b.outer_sharp)), None)
    if unmeshed is not None:
        gamma = outer.gamma1 if unmeshed.inner == 1 else outer.gamma2
        x, y = gamma.point(np.array([unmeshed.reflex]))[0]
        what = "an inner fillet inside a sharp outer corner" if unmeshed.soft else "a round outer corner at a sharp inner one"
        raise NotNarrowError(
            f"a stack of plies with {what} (at ({x:.6g}, {y:.6g})) is not meshed yet; "
            "draw the bend sharp on both sides, or round it on both sides"
        )
    P, k = len(plies), options.layers
    real = len(outer.edge_names)
    names = outer.edge_names + tuple(f"CUT_{c}_{p}" for c in range(2 * len(bends)) for p in range(P))
    starts = [(0.0, 0.0)] + [b.after for b in bends]
    ends = [b.before for b in bends] + [(1.0, 1.0)]
    crossings = {cut: _cut_parameters(plies, outer, cut) for cut in starts + ends}
    meshes = []
    for a, (start, end) in enumerate(zip(starts, ends)):
        first = None if a == 0 else real + (2 * a - 1) * P
        last = None if a == len(bends) else real + 2 * a * P
        if a > 0 and bends[a - 1].mitred:
            first = real + (2 * a - 2) * P  # the mitre's one cut: the arm before's end
        meshes.append(_arm_mesh(_arm_plies(plies, crossings[start], crossings[end], (first, last), names), field, options))
    assembly = Assembly(meshes)
    shift = assembly.first_column
    for a, bend in enumerate(bends):
        cut_a = meshes[a].node_sets["PI2"] + assembly.offsets[a]
        cut_b = meshes[a + 1].node_sets["PI1"] + assembly.offsets[a + 1]
        if bend.mitred:
            assembly.alias[cut_b] = cut_a
            continue
        inner, side = bend.inner, 3 - bend.inner
        cut_a, cut_b = (cut_a, cut_b) if inner == 1 else (cut_a[::-1], cut_b[::-1])  # from R
        assembly.alias[cut_b[0]] = cut_a[0]
        cut_b = np.concatenate([cut_a[:1], cut_b[1:]])
        gamma, edges = (outer.gamma1, outer.gamma1_edges) if side == 1 else (outer.gamma2, outer.gamma2_edges)
        rim = Rim(gamma, edges, outer.edge_names, f"GAMMA{side}")
        quads, ids = grid_block_ids(assembly, rim, cut_a, cut_b, bend.before[side - 1], bend.after[side - 1], bend.outer)
        _interfaces_on_grid(assembly, plies, bend, ids, k, (crossings[bend.before], crossings[bend.after]))
        i, j = np.meshgrid(np.arange(ids.shape[0] - 1), np.arange(ids.shape[1] - 1), indexing="ij")
        from_r = (np.maximum(i, j) // k).ravel()  # the ply of each cell, counted from R
        ply = from_r if inner == 1 else P - 1 - from_r
        layer = np.maximum(i, j).ravel()
        assembly.add_quads(quads, int(shift[a + 1] - 1), layer if inner == 1 else P * k - 1 - layer, ply)
    return assembly.mesh(meshes, outer.edge_names, tuple(p.face_name for p in plies), True,
                         "a ply is too thin for the element length at a bend: use a larger size")
