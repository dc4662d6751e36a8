"""A strip meshed piece by piece: arms, the corner blocks of sharp bends, round end caps with layers.

Each arm between two cuts (see :mod:`quadlayer_cad.core.bends`) is meshed by the strip stages of
:mod:`quadlayer_cad.core.strip` (or, too short for an axis of its own, as even columns); its cut
ends are straight columns whose nodes stay where the layers put them. At a mitred bend the two
arms share their cut; elsewhere the corner block between them is a template of
:mod:`quadlayer_cad.core.corner_blocks`: one structured grid R, F_a, O, F_b at a sharp outer
corner (k × k with k layers; one quad whose opposite corners are R and O at one layer), the
better of that and three patches at a round one. A round end cap with layers is cut off at its
chord and meshed by :mod:`quadlayer_cad.core.caps`. The pieces are put together by an
:class:`~quadlayer_cad.core.assembly.Assembly`; the caller runs the guard on the result.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from .assembly import Assembly, Rim
from .bends import Bend, arm_sides
from .caps import DEEP_CAP, cap_block, cap_depth, is_cap
from .chordal import MIN_SLENDERNESS, arm_axis, is_straight
from .closed_form import straight_columns
from .corner_blocks import fillet_corner_block, grid_block, round_block, spread_on_rim
from .layers import Toward, stepped_counts
from .mesh import QuadMesh
from .node_search import neighbourhood, raise_worst_on_edges
from .options import MeshOptions
from .planar import norms
from .quads import SingleLayer
from .quality import scaled_jacobian
from .sides import StripSides
from .sizing import SizeField, Stations, Uniform
from .strip import axis_stations, layered_mesh, layers_per_column, single_layer

__all__ = ["mesh_pieces", "needs_pieces", "FILLET_STEP_DEGREES"]

FILLET_STEP_DEGREES = 30.0
"""A soft bend's block has an element along its fillet for every this much the fillet turns, at least:
its elements' angles are then within 90° ± 15° (min scaled Jacobian cos 15° = 0.97 round a circular fillet)."""


def needs_pieces(sides: StripSides, bends: list[Bend], options: MeshOptions) -> bool:
    """Whether the strip is meshed piece by piece: it has sharp bends, or a round end cap (cut off at its chord, the
    strip's end column, and meshed on its own: with one layer the column is one element edge, and the cap its chord
    would leave out is a trapezoid or two)."""
    return bool(bends) or is_cap(sides, 1) or is_cap(sides, 2)


def _arm_cuts(bends: list[Bend]) -> list[tuple[tuple[float, float], tuple[float, float]]]:
    """(start, end) cut of each arm, from Π1 ((0, 0)) to Π2 ((1, 1))."""
    starts, ends = [(0.0, 0.0)] + [b.after for b in bends], [b.before for b in bends] + [(1.0, 1.0)]
    return list(zip(starts, ends))


def _is_short(arm: StripSides) -> bool:
    """Whether an arm is too short for a chordal axis: a long side under MIN_SLENDERNESS times an end."""
    corners = norms(arm.gamma1.ends()[0] - arm.gamma2.ends()[0])
    return min(arm.gamma1.length, arm.gamma2.length) < MIN_SLENDERNESS * float(corners.max())


def _short_arm(arm: StripSides, field: SizeField) -> tuple[SingleLayer, None, np.ndarray]:
    """Even columns of a short arm, as many as its length over the element length asked for midway."""
    ends = np.array([0.5])
    p1, p2 = arm.gamma1.point(ends), arm.gamma2.point(ends)
    length = float(field.checked_lengths(Stations(0.5 * (p1 + p2), norms(p1 - p2), np.zeros(1)))[0])
    n = max(1, int(round(0.5 * (arm.gamma1.length + arm.gamma2.length) / length)))
    u = np.linspace(0.0, 1.0, n + 1)
    row1, row2 = arm.gamma1.point(u), arm.gamma2.point(u)
    return SingleLayer(u, u.copy(), row1, row2), None, 0.5 * (row1 + row2)


def _arm_columns(arm: StripSides, field: SizeField, options: MeshOptions, follow_sides: bool):
    """The single-layer columns of an arm, its chordal axis (None for a short arm) and stations (n, 2); ``follow_sides``
    as :func:`~quadlayer_cad.core.strip.axis_stations` takes it."""
    if _is_short(arm):
        return _short_arm(arm, field)
    straight = is_straight(arm.gamma1) and is_straight(arm.gamma2)
    if straight and isinstance(field, Uniform):
        return straight_columns(arm, field.length, options.columns)
    chordal = arm_axis(arm.gamma1, arm.gamma2, options.fraction, options.settings)
    stations = axis_stations(arm, chordal, field, options, follow_sides)
    return single_layer(arm, chordal, stations.s, options.smooth), chordal, stations.points


def _stepped_to_three(counts: np.ndarray, end: int) -> None:
    """The counts (n,) of an arm whose end column (``end``: 0 or -1) of two layers ends at a deep cap, raised in place to
    three there (the cap then meshes at 0.866, not 0.707: :mod:`~quadlayer_cad.core.caps`), stepping up to it; left as
    they are where the step would change the count at the arm's other end (a short arm: a cut or a bend's count there)."""
    raised = counts.copy()
    raised[end] = 3
    raised = stepped_counts(raised)
    if raised[-1 - end] == counts[-1 - end]:
        counts[:] = raised


def _length_at(field: SizeField, column: np.ndarray) -> float:
    """The element length the size field asks for at the middle of a column (k + 1, 2) of node positions."""
    middle = column[[0, -1]].mean(axis=0)[None]
    return float(field.checked_lengths(Stations(middle, norms(column[-1:] - column[:1]), np.zeros(1)))[0])


def _matched_counts(counts: list[np.ndarray], bends: list[Bend]) -> None:
    """Give the two arms of each mitred or soft bend the same count on their cuts (the larger), in place: a
    mitre's is one cut, a soft bend's block a grid between its two."""
    for k, bend in enumerate(bends):
        if (bend.mitred or bend.soft) and counts[k][-1] != counts[k + 1][0]:
            counts[k][-1] = counts[k + 1][0] = max(counts[k][-1], counts[k + 1][0])
            counts[k][:] = stepped_counts(counts[k])
            counts[k + 1][:] = stepped_counts(counts[k + 1])


def _fillet_block(assembly: Assembly, sides: StripSides, bend: Bend, cut_a: np.ndarray, cut_b: np.ndarray, gap: int,
                  length: float) -> None:
    """Mesh the block of a soft bend: cut A (ending the arm before, from Γ1 to Γ2), its inner fillet, the outer
    side from F_a to F_b (through the sharp corner O, a node, if there is one) and cut B, as one grid with
    elements about ``length`` long along the outer side, as many on the fillet."""
    inner, outer = bend.inner, 3 - bend.inner
    rims = {}
    for side in (1, 2):
        gamma, edges = (sides.gamma1, sides.gamma1_edges) if side == 1 else (sides.gamma2, sides.gamma2_edges)
        rims[side] = Rim(gamma, edges, sides.edge_names, f"GAMMA{side}")
    u_a, u_b = bend.before[outer - 1], bend.after[outer - 1]
    a, b = (cut_a, cut_b) if inner == 1 else (cut_a[::-1], cut_b[::-1])  # from the inner side out
    v = (bend.before[inner - 1], bend.after[inner - 1])
    fillet_length = rims[inner].curve.length * (v[1] - v[0])
    if bend.outer_sharp:  # O the corner of one element: the sharp-corner grid at O and a patch either side
        half = max(int(round(0.5 * fillet_length / length)), 1)
        made = fillet_corner_block(assembly.copy(), rims[inner], rims[outer], a, b, v, (u_a, bend.outer, u_b), half)
        if made is not None:
            trial = assembly.copy()
            quads, layer = fillet_corner_block(trial, rims[inner], rims[outer], a, b, v, (u_a, bend.outer, u_b), half)
            assembly.__dict__.update(trial.__dict__)
            assembly.add_quads(quads, gap, layer if inner == 1 else len(a) - 2 - layer)
            return
    along = rims[outer].curve.length * (u_b - u_a)
    count = max(int(round(along / length)), int(np.ceil(bend.turn / FILLET_STEP_DEGREES - 1e-9)), 1)
    if bend.outer_sharp:  # O a node: as many segments on either side of it
        half = (count + 1) // 2
        u = np.concatenate([np.linspace(u_a, bend.outer, half + 1), np.linspace(bend.outer, u_b, half + 1)[1:]])
    elif len(a) > 2:  # (even parts of its length and turn: a small fillet on the outer side gets nodes of its own)
        u = spread_on_rim(rims[outer].curve, u_a, u_b, count)
    else:  # (one layer: its elements are as thick as the sheet, the chord leaves out little of them, and the angles
        u = np.linspace(u_a, u_b, count + 1)  # are the better spread by length alone: 0.84 against 0.74)
    v = np.linspace(v[0], v[1], len(u))
    rim_out = np.concatenate([[a[-1]], assembly.rim_nodes(rims[outer], u[1:-1]), [b[-1]]])
    rim_in = np.concatenate([[a[0]], assembly.rim_nodes(rims[inner], v[1:-1]), [b[0]]])
    quads = assembly.patch(a, rim_out, b, rim_in)  # bottom cut A, right the outer side, top cut B, left the fillet
    k = len(a) - 1
    layer = np.repeat(np.arange(k), len(u) - 1)  # cell (i, j) at i (len(u) - 1) + j: i counts the layers from the fillet
    assembly.add_quads(quads, gap, layer if inner == 1 else k - 1 - layer)


def _corner_block(assembly: Assembly, sides: StripSides, bend: Bend, cut_a: np.ndarray, cut_b: np.ndarray, gap: int) -> None:
    """Mesh the corner block of ``bend`` between the column cut_a (ending the arm before) and cut_b
    (starting the arm after), both node indices from Γ1 to Γ2; its quads lie in the column gap ``gap``."""
    inner, outer = bend.inner, 3 - bend.inner
    a = cut_a if inner == 1 else cut_a[::-1]  # from R to F_a
    b = cut_b if inner == 1 else cut_b[::-1]  # from R to F_b
    assembly.alias[b[0]] = a[0]  # R, once
    b = np.concatenate([[a[0]], b[1:]])
    gamma, edges = (sides.gamma1, sides.gamma1_edges) if outer == 1 else (sides.gamma2, sides.gamma2_edges)
    rim = Rim(gamma, edges, sides.edge_names, f"GAMMA{outer}")
    corner = (bend.before[outer - 1], bend.after[outer - 1], bend.outer)
    quads = (grid_block if bend.outer_sharp else round_block)(assembly, rim, a, b, *corner)
    k = max(len(a), len(b)) - 1
    reach = norms(assembly.nodes[quads].mean(axis=1) - assembly.nodes[a[0]])
    width = 0.5 * (norms(assembly.nodes[a[-1]] - assembly.nodes[a[0]]) + norms(assembly.nodes[b[-1]] - assembly.nodes[b[0]]))
    ring = np.minimum((k * reach / width).astype(np.int64), k - 1)  # the layers bend round R: 0 there, k - 1 outside
    assembly.add_quads(quads, gap, ring if inner == 1 else k - 1 - ring)


def mesh_pieces(sides: StripSides, bends: list[Bend], field: SizeField, options: MeshOptions = MeshOptions(),
                end_counts: tuple[int | None, int | None] = (None, None)) -> QuadMesh:
    """The mesh of a strip with sharp ``bends`` (from :func:`~quadlayer_cad.core.bends.find_bends`) or round
    caps: its arms by the strip stages, its corners by blocks or shared mitre cuts, its caps by
    :func:`~quadlayer_cad.core.caps.cap_block` where their columns have layers. ``end_counts``: the layers
    its end columns at Π1 and Π2 must have (None: as the options ask), for a strip cut out of a branching
    face whose junctions take a given count; the columns step to them (and follow their axis's turn alone, not their
    sides': the fillets at the junctions would crowd them there). Not yet checked against the face (the caller runs
    the guard)."""
    if options.toward is Toward.BENDS:  # (the arms between sharp bends, and a face's arms between its junctions: even layers)
        options = options.but(bias=1.0)
    real = len(sides.edge_names)
    names = sides.edge_names + tuple(f"CUT_{k}" for k in range(2 * len(bends) + 2))
    arms = [arm_sides(sides, start, end, (None if k == 0 else real + 2 * k - 1, None if k == len(bends) else real + 2 * k), names)
            for k, (start, end) in enumerate(_arm_cuts(bends))]
    for k, bend in enumerate(bends):  # a mitre's two arms end on one cut: one name for it
        if bend.mitred:
            arms[k + 1] = replace(arms[k + 1], pi1_edges=arms[k].pi2_edges)
    columns = [_arm_columns(arm, field, options, end_counts == (None, None)) for arm in arms]
    counts = [layers_per_column(single, options) for single, _, _ in columns]
    for arm_counts, end, count in ((counts[0], 0, end_counts[0]), (counts[-1], -1, end_counts[1])):
        if count is not None:
            arm_counts[end] = count
            arm_counts[:] = stepped_counts(arm_counts)
    if len(arms) == 1 and None in end_counts and end_counts != (None, None) and _is_short(arms[0]):
        raised = max(c for c in end_counts if c is not None)  # a stub to a free end keeps its cut's count: no layer step in it
        counts[0][:] = np.maximum(counts[0], raised)
    _matched_counts(counts, bends)
    capped = (is_cap(sides, 1), is_cap(sides, 2))
    for arm_counts, end, cap in ((counts[0], 0, capped[0]), (counts[-1], -1, capped[1])):
        if cap and arm_counts[end] == 2 and cap_depth(sides, 1 if end == 0 else 2) >= DEEP_CAP:
            _stepped_to_three(arm_counts, end)
    if capped[0]:  # the cap is cut off at its chord: the arm ends there
        arms[0] = replace(arms[0], pi1=None, pi1_edges=(real + 2 * len(bends),))
    if capped[1]:
        arms[-1] = replace(arms[-1], pi2=None, pi2_edges=(real + 2 * len(bends) + 1,))
    meshes = [layered_mesh(arm, single, c, chordal, stations, options)
              for arm, (single, chordal, stations), c in zip(arms, columns, counts)]
    assembly = Assembly(meshes, (not capped[0], not capped[1]))
    shift, last = assembly.first_column, len(meshes) - 1
    for k, bend in enumerate(bends):
        cut_a = meshes[k].node_sets["PI2"] + assembly.offsets[k]
        cut_b = meshes[k + 1].node_sets["PI1"] + assembly.offsets[k + 1]
        if bend.mitred:
            assembly.alias[cut_b] = cut_a
        elif bend.soft:
            _fillet_block(assembly, sides, bend, cut_a, cut_b, int(shift[k + 1] - 1), _length_at(field, assembly.nodes[cut_a]))
        else:
            _corner_block(assembly, sides, bend, cut_a, cut_b, int(shift[k + 1] - 1))
    joined = bool(bends) or any(capped)  # one arm alone (of a face that branches) is smoothed as layered_mesh decides
    layered = max(int(c.max()) for c in counts) > 1
    smoothed = options.bias == 1.0 and joined and layered  # (as the assembly's mesh is: its caps beyond 3 layers or more are rated so)
    if capped[0]:
        cap_block(assembly, sides, 1, meshes[0].node_sets["PI1"], 0, smoothed)
    if capped[1]:
        cap_block(assembly, sides, 2, meshes[-1].node_sets["PI2"] + assembly.offsets[last], int(shift[-1] - 2), smoothed)
    mesh = assembly.mesh(meshes, sides.edge_names, (sides.face_name,), options.bias == 1.0 and joined,
                         "the layers do not fit round a bend or cap there: use fewer layers or a larger size" if layered
                         else "the elements do not fit round a bend there")
    if smoothed and options.smooth and end_counts == (None, None):  # (an arm of a face that branches: the face's search)
        mesh = _poor_raised(mesh, sides)
    return mesh


POOR_PIECE = 0.8
"""A strip meshed piece by piece in layers whose worst element is under this (a bend's block whose inner corner is sharp
and outer one round, 0.78 at two and four layers) has the nodes round its elements under it placed by a search that
raises the worst (:func:`~quadlayer_cad.core.node_search.raise_worst`), those on its long sides sliding along their
edges (but where a side has an edge twice: a ring's, opened by a cut through it), its ends' staying."""


def _poor_raised(mesh: QuadMesh, sides: StripSides) -> QuadMesh:
    """``mesh`` with the nodes round its elements under POOR_PIECE searched (as it is where none is, or none rises)."""
    poor = np.flatnonzero(scaled_jacobian(mesh.nodes, mesh.quads) < POOR_PIECE)
    if not len(poor):
        return mesh
    edges = list(sides.gamma1_edges) + list(sides.gamma2_edges)
    along = {e: c for e, c in zip(edges, sides.members(1) + sides.members(2)) if edges.count(e) == 1}  # (a ring opened at a cut has an edge twice)
    nodes, parameters = raise_worst_on_edges(mesh.nodes, mesh.quads, neighbourhood(mesh.quads, poor, rings=1), mesh.node_edge,
                                             mesh.node_parameter, along)
    return replace(mesh, nodes=nodes, node_parameter=parameters)
