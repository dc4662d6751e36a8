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

from copy import copy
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
from .quality import scaled_jacobian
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

    def copy(self) -> "_Assembly":
        """A copy to try a template on (the arrays are replaced, never changed in place, as nodes are added)."""
        twin = copy(self)
        twin.sets = {name: list(parts) for name, parts in self.sets.items()}
        return twin


def _outer_nodes(assembly: _Assembly, sides: StripSides, outer: int, u: np.ndarray) -> np.ndarray:
    """New nodes at parameters u (n,) of the outer side (1 for Γ1, 2 for Γ2), tied back and put in the
    node sets of their edges and side; returns their indices (n,)."""
    gamma: Curve = sides.gamma1 if outer == 1 else sides.gamma2
    edges = sides.gamma1_edges if outer == 1 else sides.gamma2_edges
    edge, parameter, masks = edge_tags(gamma, edges, u)
    ids = assembly.add_nodes(gamma.point(u), edge, parameter)
    for e, mask in zip(edges, masks):
        if mask.any():
            assembly.add_to_set(sides.edge_names[e], ids[mask])
    assembly.add_to_set("GAMMA1" if outer == 1 else "GAMMA2", ids)
    return ids


def _spoke(assembly: _Assembly, start: int, end: int, segments: int) -> np.ndarray:
    """Indices (segments + 1,) of the nodes evenly spaced on the straight line from node start to node
    end, the inner ones new interior nodes."""
    t = np.linspace(0.0, 1.0, segments + 1)[1:-1, None]
    points = (1 - t) * assembly.nodes[start] + t * assembly.nodes[end]
    inner = assembly.add_nodes(points, np.full(len(t), -1), np.full(len(t), np.nan))
    return np.concatenate([[start], inner, [end]])


def _patch(assembly: _Assembly, bottom: np.ndarray, right: np.ndarray, top: np.ndarray, left: np.ndarray) -> np.ndarray:
    """Quads (counter-clockwise) of the structured grid of a four-sided patch whose sides are the node
    indices bottom (n,) from c00 to c10, right (m,) from c10 to c11, top (n,) from c01 to c11, left (m,)
    from c00 to c01 (:func:`coons_grid`); its inner nodes are added."""
    nodes = assembly.nodes
    grid = coons_grid(nodes[bottom], nodes[right], nodes[top], nodes[left])
    n, m = grid.shape[:2]
    ids = np.empty((n, m), np.int64)
    ids[:, 0], ids[0], ids[-1], ids[:, -1] = bottom, left, right, top
    if n > 2 and m > 2:
        count = (n - 2) * (m - 2)
        ids[1:-1, 1:-1] = assembly.add_nodes(grid[1:-1, 1:-1].reshape(-1, 2), np.full(count, -1), np.full(count, np.nan)).reshape(n - 2, m - 2)
    quads = grid_quads(ids)
    corners = assembly.nodes[[bottom[0], bottom[-1], top[-1], top[0]]]
    return quads[:, ::-1] if cross(corners, np.roll(corners, -1, axis=0)).sum() < 0 else quads


def _even_fractions(points: np.ndarray) -> np.ndarray:
    along = np.concatenate([[0.0], norms(points[1:] - points[:-1]).cumsum()])
    return along / along[-1]


def _grid_block(assembly: _Assembly, sides: StripSides, bend: Bend, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """The block R, F_a, X, F_b as one grid: cut A's fractions (a: node indices from R to F_a) repeated
    from F_b to X along the outer side, and cut B's (b: from R to F_b) from F_a to X. Its quads."""
    outer = 3 - bend.inner
    u_a, u_b, u_x = bend.before[outer - 1], bend.after[outer - 1], bend.outer
    u_right = u_a + _even_fractions(assembly.nodes[b]) * (u_x - u_a)  # F_a -> X, as many nodes as cut B
    u_top = u_b + _even_fractions(assembly.nodes[a]) * (u_x - u_b)  # F_b -> X, as many as cut A
    new = _outer_nodes(assembly, sides, outer, np.concatenate([u_right[1:], u_top[1:-1]]))  # X once; F_a, F_b are the cuts'
    right = np.concatenate([[a[-1]], new[: len(b) - 1]])
    top = np.concatenate([[b[-1]], new[len(b) - 1 :], [right[-1]]])
    return _patch(assembly, a, right, top, b)


def _three_sided_block(assembly: _Assembly, sides: StripSides, bend: Bend, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """The block R, F_a, F_b (its outer side smooth from F_a to F_b) as three patches round a node C
    inside, joined to a point of each side: p_a + p_b segments on the outer side, p_a of cut A and
    p_b of cut B at R. Its quads."""
    k_a, k_b = len(a) - 1, len(b) - 1
    p_a = (k_a + 1) // 2
    p_b = p_a - (k_a - k_b)
    if p_b < 1 or k_a - p_a < 1:
        p_b = (k_b + 1) // 2
        p_a = p_b + (k_a - k_b)
    outer = 3 - bend.inner
    ring = np.linspace(bend.before[outer - 1], bend.after[outer - 1], p_a + p_b + 1)  # F_a to F_b
    arc = np.concatenate([[a[-1]], _outer_nodes(assembly, sides, outer, ring[1:-1]), [b[-1]]])
    s_a, s_b, s_c = a[p_a], b[p_b], arc[p_b]
    middle = (assembly.nodes[s_a] + assembly.nodes[s_b] + assembly.nodes[s_c]) / 3
    centre = int(assembly.add_nodes(middle[None], np.array([-1]), np.array([np.nan]))[0])
    spoke_a, spoke_b, spoke_c = _spoke(assembly, s_a, centre, p_b), _spoke(assembly, s_b, centre, p_a), _spoke(assembly, s_c, centre, k_a - p_a)
    return np.concatenate([
        _patch(assembly, a[: p_a + 1], spoke_a, spoke_b, b[: p_b + 1]),  # at R
        _patch(assembly, a[p_a:], arc[: p_b + 1], spoke_c[::-1], spoke_a),  # at F_a
        _patch(assembly, spoke_b, spoke_c[::-1], arc[p_b:][::-1], b[p_b:]),  # at F_b
    ])


def _block(assembly: _Assembly, sides: StripSides, bend: Bend, cut_a: np.ndarray, cut_b: np.ndarray, column: int) -> None:
    """Mesh the corner block of ``bend`` between the column cut_a (ending the arm before) and cut_b
    (starting the arm after), both node indices from Γ1 to Γ2, into ``assembly``.

    A sharp outer corner O (or a round one at one layer): the grid R, F_a, O, F_b, cut A's
    fractions repeated from F_b to O and cut B's from F_a to O. A round outer corner with more
    layers: three patches round a node inside (a three-sided block R, F_a, F_b split at its
    sides), so that no element has a corner of nearly 180° on the arc.
    """
    inner = bend.inner
    a = cut_a if inner == 1 else cut_a[::-1]  # from R to F_a
    b = cut_b if inner == 1 else cut_b[::-1]  # from R to F_b
    assembly.alias[b[0]] = a[0]  # R
    b = np.concatenate([[a[0]], b[1:]])
    k_a, k_b = len(a) - 1, len(b) - 1
    if bend.outer_sharp or min(k_a, k_b) < 2:
        quads = _grid_block(assembly, sides, bend, a, b)
    else:  # a round outer corner with layers: the better of the grid and the three patches
        tries = [assembly.copy(), assembly.copy()]
        made = [_grid_block(tries[0], sides, bend, a, b), _three_sided_block(tries[1], sides, bend, a, b)]
        best = int(np.argmax([scaled_jacobian(t.nodes, q).min() for t, q in zip(tries, made)]))
        assembly.__dict__.update(tries[best].__dict__)
        quads = made[best]
    k = max(k_a, k_b)
    reach = assembly.nodes[quads].mean(axis=1) - assembly.nodes[a[0]]
    width = 0.5 * (norms(assembly.nodes[a[-1]] - assembly.nodes[a[0]]) + norms(assembly.nodes[b[-1]] - assembly.nodes[b[0]]))
    ring_of = np.minimum((k * norms(reach) / width).astype(np.int64), k - 1)  # the layers bend round R: 0 there, k - 1 outside
    assembly.quads.append(quads)
    assembly.element_column.append(np.full(len(quads), column))
    assembly.element_layer.append(ring_of if inner == 1 else k - 1 - ring_of)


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
