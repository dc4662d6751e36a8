"""A strip with sharp bends, meshed as arms and corner blocks (see :mod:`quadlayer_cad.core.bends`).

Each arm between two cuts is meshed by the strip stages of :mod:`quadlayer_cad.core.strip`
(or, if it is too short for an axis of its own, as even columns); its cut ends are straight
columns whose nodes stay where the layers put them. At a mitred bend the two arms share their
cut; elsewhere the corner block R, F_a, O, F_b gets a structured grid (:func:`coons_grid`):
cut A's nodes and, opposite them, as many on the outer side from F_b to O, at the same fractions;
cut B's and as many from F_a to O. With k layers on both cuts the block is k × k; at one layer it
is the one quad whose opposite corners are R and O.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from .bends import Bend, arm_sides
from .chordal import MIN_SLENDERNESS, axis_of, triangulate_boundary
from .coons import coons_grid, grid_quads
from .curve import Curve
from .layers import stepped_counts
from .mesh import QuadMesh
from .options import MeshOptions
from .planar import cross, norms
from .sides import StripSides
from .sizing import SizeField, Stations
from .smoothing import smooth_interior
from .strip import SingleLayer, axis_stations, check_not_inverted, edge_tags, layered_mesh, layers_per_column, single_layer

__all__ = ["mesh_bent"]


def _arm_cuts(bends: list[Bend]) -> list[tuple[tuple[float, float], tuple[float, float]]]:
    """(start, end) cut of each arm, from Π1 ((0, 0)) to Π2 ((1, 1))."""
    starts, ends = [(0.0, 0.0)], []
    for bend in bends:
        ends.append(bend.before)
        starts.append(bend.after)
    return list(zip(starts, ends + [(1.0, 1.0)]))


def _is_short(arm: StripSides) -> bool:
    """Whether an arm is too short for a chordal axis: a long side under MIN_SLENDERNESS times an end."""
    corners = norms(arm.gamma1.ends()[0] - arm.gamma2.ends()[0])
    return min(arm.gamma1.length, arm.gamma2.length) < MIN_SLENDERNESS * float(corners.max())


def _short_arm(arm: StripSides, field: SizeField) -> tuple[SingleLayer, None, np.ndarray]:
    """Even columns of a short arm, as many as its length over the element length asked for midway."""
    middle = 0.5 * (arm.gamma1.point(np.array([0.5])) + arm.gamma2.point(np.array([0.5])))
    width = norms(arm.gamma1.point(np.array([0.5])) - arm.gamma2.point(np.array([0.5])))
    length = float(field.checked_lengths(Stations(middle, width, np.zeros(1)))[0])
    n = max(1, int(round(0.5 * (arm.gamma1.length + arm.gamma2.length) / length)))
    u = np.linspace(0.0, 1.0, n + 1)
    row1, row2 = arm.gamma1.point(u), arm.gamma2.point(u)
    return SingleLayer(u, u.copy(), row1, row2), None, 0.5 * (row1 + row2)


def _arm_columns(arm: StripSides, field: SizeField, options: MeshOptions):
    """The single-layer columns of an arm, its chordal axis (None for a short arm) and stations (n, 2)."""
    if _is_short(arm):
        return _short_arm(arm, field)
    chordal = axis_of(triangulate_boundary(arm.gamma1, arm.gamma2, options.fraction, options.settings))
    stations = axis_stations(arm, chordal, field, options)
    return single_layer(arm, chordal, stations.s, options.smooth), chordal, stations.points


def _matched_counts(counts: list[np.ndarray], bends: list[Bend]) -> None:
    """Give the two arms of each mitred bend the same count on their shared cut (the larger), in place."""
    for k, bend in enumerate(bends):
        if bend.mitred and counts[k][-1] != counts[k + 1][0]:
            top = max(counts[k][-1], counts[k + 1][0])
            counts[k][-1] = counts[k + 1][0] = top
            counts[k][:] = stepped_counts(counts[k])
            counts[k + 1][:] = stepped_counts(counts[k + 1])


class _Assembly:
    """The arms' meshes put together: global arrays, and which node stands for which (merged cuts)."""

    def __init__(self, meshes: list[QuadMesh]):
        self.offsets = np.concatenate([[0], np.cumsum([len(m.nodes) for m in meshes])])
        self.nodes = np.concatenate([m.nodes for m in meshes])
        self.node_edge = np.concatenate([m.node_edge for m in meshes])
        self.node_parameter = np.concatenate([m.node_parameter for m in meshes])
        self.node_column = np.concatenate([m.node_column for m in meshes])
        self.quads = [m.quads + o for m, o in zip(meshes, self.offsets)]
        self.element_column = [m.element_column for m in meshes]
        self.element_layer = [m.element_layer for m in meshes]
        self.alias = np.arange(len(self.nodes))
        self.sets: dict[str, list[np.ndarray]] = {}

    def add_nodes(self, points: np.ndarray, edge: np.ndarray, parameter: np.ndarray) -> np.ndarray:
        """Append nodes (n, 2) with their tags (n,), (n,); returns their indices (n,)."""
        ids = len(self.nodes) + np.arange(len(points))
        self.nodes = np.concatenate([self.nodes, points])
        self.node_edge = np.concatenate([self.node_edge, edge])
        self.node_parameter = np.concatenate([self.node_parameter, parameter])
        self.node_column = np.concatenate([self.node_column, np.full(len(points), -1)])
        self.alias = np.concatenate([self.alias, ids])
        return ids

    def add_to_set(self, name: str, ids: np.ndarray) -> None:
        self.sets.setdefault(name, []).append(np.asarray(ids, np.int64))


def _block(assembly: _Assembly, sides: StripSides, bend: Bend, cut_a: np.ndarray, cut_b: np.ndarray, column: int) -> None:
    """Mesh the corner block of ``bend`` between the column cut_a (ending the arm before) and cut_b
    (starting the arm after), both node indices from Γ1 to Γ2, into ``assembly``."""
    inner, outer = bend.inner, 3 - bend.inner
    a = cut_a if inner == 1 else cut_a[::-1]  # from R to F_a
    b = cut_b if inner == 1 else cut_b[::-1]  # from R to F_b
    assembly.alias[b[0]] = a[0]  # R
    nodes = assembly.nodes
    bottom, left = nodes[a], nodes[b]
    gamma: Curve = sides.gamma1 if outer == 1 else sides.gamma2
    edges = sides.gamma1_edges if outer == 1 else sides.gamma2_edges
    u_a, u_b, u_x = bend.before[outer - 1], bend.after[outer - 1], bend.outer

    def fractions(points: np.ndarray) -> np.ndarray:
        along = np.concatenate([[0.0], norms(points[1:] - points[:-1]).cumsum()])
        return along / along[-1]

    u_right = u_a + fractions(left) * (u_x - u_a)  # F_a -> X, as many nodes as cut B
    u_top = u_b + fractions(bottom) * (u_x - u_b)  # F_b -> X, as many as cut A
    u_new = np.concatenate([u_right[1:], u_top[1:-1]])  # X once, F_a and F_b are the cuts' own
    edge, parameter, masks = edge_tags(gamma, edges, u_new)
    outer_ids = assembly.add_nodes(gamma.point(u_new), edge, parameter)
    for e, mask in zip(edges, masks):
        if mask.any():
            assembly.add_to_set(sides.edge_names[e], outer_ids[mask])
    assembly.add_to_set("GAMMA1" if outer == 1 else "GAMMA2", outer_ids)
    right_ids = np.concatenate([[a[-1]], outer_ids[: len(u_right) - 1]])
    top_ids = np.concatenate([[b[-1]], outer_ids[len(u_right) - 1 :], [right_ids[-1]]])
    grid = coons_grid(bottom, assembly.nodes[right_ids], assembly.nodes[top_ids], left)
    n, m = grid.shape[:2]
    ids = np.empty((n, m), np.int64)
    ids[:, 0], ids[0], ids[-1], ids[:, -1] = a, b, right_ids, top_ids
    if n > 2 and m > 2:
        inner_ids = assembly.add_nodes(grid[1:-1, 1:-1].reshape(-1, 2), np.full((n - 2) * (m - 2), -1), np.full((n - 2) * (m - 2), np.nan))
        ids[1:-1, 1:-1] = inner_ids.reshape(n - 2, m - 2)
    quads = grid_quads(ids)
    corners = assembly.nodes[[a[0], a[-1], right_ids[-1], b[-1]]]  # R, F_a, X, F_b
    if cross(corners, np.roll(corners, -1, axis=0)).sum() < 0:
        quads = quads[:, ::-1]
    i, j = np.meshgrid(np.arange(n - 1), np.arange(m - 1), indexing="ij")
    ring = np.maximum(i, j).ravel()  # the layers bend round R: 0 there, up to k - 1 at O
    layers = max(n, m) - 2
    assembly.quads.append(quads)
    assembly.element_column.append(np.full(len(quads), column))
    assembly.element_layer.append(ring if inner == 1 else layers - ring)


def mesh_bent(sides: StripSides, bends: list[Bend], field: SizeField, options: MeshOptions = MeshOptions()) -> QuadMesh:
    """The mesh of a strip with sharp ``bends`` (from :func:`~quadlayer_cad.core.bends.find_bends`):
    its arms by the strip stages, its corners by blocks or shared mitre cuts. Not yet checked
    against the face (the caller runs the guard)."""
    real = len(sides.edge_names)
    names = sides.edge_names + tuple(f"CUT_{k}" for k in range(2 * len(bends)))
    arms = []
    for k, (start, end) in enumerate(_arm_cuts(bends)):
        first = None if k == 0 else real + 2 * k - 1
        last = None if k == len(bends) else real + 2 * k
        arms.append(arm_sides(sides, start, end, (first, last), names))
    for k, bend in enumerate(bends):  # a mitre's two arms end on one cut: one name for it
        if bend.mitred:
            arms[k + 1] = replace(arms[k + 1], pi1_edges=arms[k].pi2_edges)
    columns = [_arm_columns(arm, field, options) for arm in arms]
    counts = [layers_per_column(single, options) for single, _, _ in columns]
    _matched_counts(counts, bends)
    meshes = [layered_mesh(arm, single, c, chordal, stations, options)
              for arm, (single, chordal, stations), c in zip(arms, columns, counts)]
    assembly = _Assembly(meshes)
    shift = np.concatenate([[0], np.cumsum([m.node_column.max() + 1 for m in meshes])])
    for k, mesh in enumerate(meshes):
        o = assembly.offsets[k]
        assembly.node_column[o : o + len(mesh.nodes)] = np.where(mesh.node_column >= 0, mesh.node_column + shift[k], -1)
        assembly.element_column[k] = mesh.element_column + shift[k]
        for name, ids in mesh.node_sets.items():
            if not name.startswith("CUT_") and not (name == "PI1" and k > 0) and not (name == "PI2" and k < len(bends)):
                assembly.add_to_set(name, ids + o)
    for k, bend in enumerate(bends):
        cut_a = meshes[k].node_sets["PI2"] + assembly.offsets[k]
        cut_b = meshes[k + 1].node_sets["PI1"] + assembly.offsets[k + 1]
        if bend.mitred:
            assembly.alias[cut_b] = cut_a
        else:
            _block(assembly, sides, bend, cut_a, cut_b, int(shift[k + 1] - 1))
    return _assembled(assembly, sides, meshes, real, options)


def _assembled(assembly: _Assembly, sides: StripSides, meshes: list[QuadMesh], real: int, options: MeshOptions) -> QuadMesh:
    """The QuadMesh of the assembly: merged nodes dropped, the cut tags cleared, interior smoothed."""
    alias = assembly.alias
    keep = alias == np.arange(len(alias))
    index = np.cumsum(keep) - 1
    new = index[alias]
    nodes = assembly.nodes[keep]
    node_edge = assembly.node_edge[keep]
    node_parameter = assembly.node_parameter[keep]
    cut = node_edge >= real
    node_edge[cut], node_parameter[cut] = -1, np.nan
    quads = new[np.concatenate(assembly.quads)]
    layers = max(m.layers for m in meshes)
    if layers > 1:
        if options.bias == 1.0:
            nodes = smooth_interior(nodes, quads, node_edge < 0)
        check_not_inverted(nodes, quads, "the layers do not fit round a bend there: use fewer layers or a larger size")
    transitions = [m.transition_elements + o for m, o in zip(meshes, np.concatenate([[0], np.cumsum([len(m.quads) for m in meshes])]))]
    return QuadMesh(
        nodes=nodes,
        quads=quads,
        node_edge=node_edge,
        node_parameter=node_parameter,
        element_face=np.zeros(len(quads), np.int64),
        edge_names=sides.edge_names,
        face_names=(sides.face_name,),
        node_sets={name: np.unique(new[np.concatenate(parts)]) for name, parts in assembly.sets.items()},
        axis=np.concatenate([m.axis for m in meshes if m.axis is not None]) if any(m.axis is not None for m in meshes) else None,
        stations=np.concatenate([m.stations for m in meshes]),
        boundary_bubbles=np.concatenate([m.boundary_bubbles for m in meshes if m.boundary_bubbles is not None])
        if any(m.boundary_bubbles is not None for m in meshes) else None,
        layers=layers,
        transition_elements=np.concatenate(transitions),
        node_column=assembly.node_column[keep],
        element_column=np.concatenate(assembly.element_column),
        element_layer=np.concatenate(assembly.element_layer),
    )
