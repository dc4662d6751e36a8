"""The Quad-Layer pipeline on a strip's sides (paper §4–§7), as public stages.

:func:`mesh_strip` takes Γ1 and Γ2 (arrays or Curves, both running from the Π1
end to the Π2 end). :func:`mesh_sides` takes a :class:`StripSides`, which also
says which boundary edge each piece of Γ1 and Γ2 is — the CAD adapter builds one
from a face so that every node is tied back to its CAD edge. It runs, in turn:

1. :func:`~quadlayer_cad.core.sides.check_ends`, :meth:`StripSides.boundary` (the face for the checks);
2. :func:`~quadlayer_cad.core.chordal.triangulate_boundary`: bubbles on Γ1, Γ2, triangulated;
3. :func:`~quadlayer_cad.core.axis_graph.check_not_branching`, :func:`~quadlayer_cad.core.bends.find_bends` (a strip with
   sharp bends or round caps goes to :func:`~quadlayer_cad.core.pieces.mesh_pieces`, which meshes
   its arms with these stages);
4. :func:`~quadlayer_cad.core.chordal.axis_of`: the chordal axis;
5. :func:`axis_stations`: bubbles on the axis with d(x);
6. :func:`single_layer`: the columns normal to the axis, smoothed;
7. :func:`layers_per_column`, :func:`layered_mesh`: layers, transitions, tagging;
8. :func:`~quadlayer_cad.core.guard.check_mesh`: the guard.

A piece-by-piece mesher (or ``benchmarks/stage_times.py``) calls the same stages.
"""

from __future__ import annotations

from dataclasses import replace
from typing import Callable, TypeVar

import numpy as np

from ..errors import InvertedElementError, NotNarrowError, OptionError, QuadLayerError, TooManyElementsError
from .axis_graph import check_not_branching
from .bend_sense import bend_sides, inner_side, resolved_toward
from .bends import find_bends
from .boundary import CORNER_DEGREES
from .bubbles import BubblePacking, initial_guess, pack_bubbles
from .chordal import ChordalAxis, axis_of, check_simple, triangulate_boundary
from .closed_form import closed_form_columns
from .curve import Curve, CurveChain, merged_parameters
from .guard import check_mesh
from .layers import Toward, build_layers, layer_counts
from .mesh import QuadMesh
from .options import MeshOptions, with_options
from .planar import norms, turn_degrees
from .quads import SingleLayer, column_widths, gamma1_is_left, station_columns
from .quality import scaled_jacobian
from .sides import StripSides, check_ends
from .sizing import AXIS_TURN, SizeField, SizeLike, Stations, Uniform, as_size_field, graded
from .smoothing import slide_boundary_nodes, smooth_interior, untangle
from .transitions import raised_transitions

__all__ = ["mesh_strip", "mesh_sides", "SingleLayer", "lengths_at", "axis_stations", "single_layer", "layers_per_column", "layered_mesh",
           "edge_tags", "place_end_nodes", "check_not_inverted"]

T = TypeVar("T")
_EVEN_513 = np.linspace(0.0, 1.0, 513)  #: the even part of the grid the size field is first asked on


def edge_tags(gamma: Curve, edges: tuple[int, ...], s: np.ndarray) -> tuple[np.ndarray, np.ndarray, list[np.ndarray]]:
    """The tie-back of nodes at parameters s (n,) on a long side ``gamma`` whose members are the edges
    ``edges``: edge index (n,), native parameter (n,) and, per member, a mask (n,) of the nodes on it."""
    if isinstance(gamma, CurveChain):
        member, _ = gamma.member(s)
        tol = 1e-12
        masks = [(s >= gamma.bounds[k] - tol) & (s <= gamma.bounds[k + 1] + tol) for k in range(len(gamma.curves))]
        return np.asarray(edges)[member], gamma.native_parameter(s), masks
    return np.full(len(s), edges[0]), gamma.native_parameter(s), [np.ones(len(s), bool)]


def mesh_sides(sides: StripSides, size: SizeLike, options: MeshOptions = MeshOptions(), advise: bool = True,
               look_for_branches: bool = True, steps_too: bool = False) -> QuadMesh:
    """Quad-Layer mesh of the strip described by ``sides``, checked against its face (the guard).

    ``size``: element length d(x) along the axis (number, SizeField, callable);
    ``options``: see :class:`~quadlayer_cad.core.options.MeshOptions`. Where the columns cannot
    be untangled, the error names a larger size that meshes (2 or 4 times a number size, tried;
    not with ``advise=False``). Where a long side has a sharp corner no bend's, the NotNarrowError is a
    BranchingError if the face branches there (not looked for with ``look_for_branches=False``: for a caller
    that tries the face as a branching one next, and asks again only if that does not mesh it). ``steps_too``: a
    step's corners are lone corners too (:func:`~quadlayer_cad.core.bends.lone_corner`: for a step its block could
    not take).
    A strip that bends (:mod:`quadlayer_cad.core.bend_sense`) also has
    node sets INNER and OUTER, its long sides on the inside and the outside of its bends.
    """
    options = options.but(toward=resolved_toward(sides, options.toward))
    mesh = _mesh_sides(sides, size, options, advise=advise, look_for_branches=look_for_branches, steps_too=steps_too)
    inner = inner_side(sides)
    if inner is None:
        return mesh
    sets = dict(mesh.node_sets)
    sets["INNER"], sets["OUTER"] = sets[f"GAMMA{inner}"], sets[f"GAMMA{3 - inner}"]
    return replace(mesh, node_sets=sets)


def _mesh_sides(sides: StripSides, size: SizeLike, options: MeshOptions, advise: bool, look_for_branches: bool = True,
                steps_too: bool = False) -> QuadMesh:
    from .caps import check_end_corners
    from .pieces import mesh_pieces, needs_pieces  # (they mesh each arm with the stages here)

    field = as_size_field(size)
    check_ends(sides)
    check_end_corners(sides)
    boundary = sides.boundary()

    try:
        bends = find_bends(sides, lengths_at(sides, field), steps_too)
    except NotNarrowError:  # a corner that is no bend's: say so, unless the face branches there
        if look_for_branches:
            unsettled = replace(options.settings, max_iterations=0)  # (the bubbles as first spaced: only the topology counts)
            triangulation = triangulate_boundary(sides.gamma1, sides.gamma2, options.fraction, unsettled)
            check_not_branching(triangulation.vertices, triangulation.triangles, len(triangulation.boundary1.points))
        raise
    if options.columns is not None and bends:  # (round caps alone: the columns between them are counted)
        raise OptionError(f"columns={options.columns} counts the columns along one strip's axis; this one is meshed piece by piece "
                          "(it has sharp bends), each piece as the size asks: give size= alone")
    if bends:  # each arm is triangulated where it needs it; the guard checks how they fit together
        check_simple(sides.gamma1, sides.gamma2)
        mesh = _advised(lambda: mesh_pieces(sides, bends, field, options), sides, size, options, advise)
        check_mesh(mesh.nodes, mesh.quads, mesh.node_edge, mesh.node_parameter, boundary, mesh.edge_names)
        return mesh
    closed = closed_form_columns(sides, field.length, options.columns) if isinstance(field, Uniform) else None
    if closed is not None:  # four straight edges, or an annular sector: the columns in closed form
        check_simple(sides.gamma1, sides.gamma2)
        single, chordal, points = closed
        mesh = layered_mesh(sides, single, layers_per_column(single, options), chordal, points, options, smooth=False)
        check_mesh(mesh.nodes, mesh.quads, mesh.node_edge, mesh.node_parameter, boundary, mesh.edge_names)
        return mesh
    triangulation = triangulate_boundary(sides.gamma1, sides.gamma2, options.fraction, options.settings)
    check_not_branching(triangulation.vertices, triangulation.triangles, len(triangulation.boundary1.points))
    if needs_pieces(sides, bends, options):
        mesh = mesh_pieces(sides, bends, field, options)
        check_mesh(mesh.nodes, mesh.quads, mesh.node_edge, mesh.node_parameter, boundary, mesh.edge_names)
        return mesh
    chordal = axis_of(triangulation)
    stations = axis_stations(sides, chordal, field, options)
    single = _advised(lambda: single_layer(sides, chordal, stations.s, options.smooth), sides, size, options, advise)
    mesh = layered_mesh(sides, single, layers_per_column(single, options), chordal, stations.points, options)
    check_mesh(mesh.nodes, mesh.quads, mesh.node_edge, mesh.node_parameter, boundary, mesh.edge_names)
    return mesh


def lengths_at(sides: StripSides, field: SizeField):
    """The element lengths (n,) the size field asks for at points (n, 2) on the sides (told the width there
    as the distance across, and the sides' curvature)."""
    def lengths(points: np.ndarray) -> np.ndarray:
        if not field.uses_geometry:
            return field.checked_lengths(Stations(points, np.full(len(points), np.nan), np.full(len(points), np.nan)))
        g1, g2 = sides.gamma1, sides.gamma2
        u1, u2 = g1.locate(points), g2.locate(points)
        width = norms(g1.point(u1) - points) + norms(g2.point(u2) - points)  # one of them is 0: the point is on a side
        bend = np.maximum(np.abs(g1.curvature(u1)), np.abs(g2.curvature(u2)))
        return field.checked_lengths(Stations(points, width, bend))

    return lengths


def layers_per_column(single: SingleLayer, options: MeshOptions) -> np.ndarray:
    """Layers (n,) of each column: ``options.layers``, or more where a column is wider than
    ``options.width_threshold`` (at most ``max_layers``; see :func:`~quadlayer_cad.core.layers.layer_counts`)."""
    width = norms(single.row1 - single.row2)
    return layer_counts(width, options.width_threshold, options.layers, max(options.max_layers, options.layers))


def axis_stations(sides: StripSides, chordal: ChordalAxis, field: SizeField, options: MeshOptions = MeshOptions(),
                  follow_sides: bool = True) -> BubblePacking:
    """The stations: bubble packing on the axis with diameters d(x), graded (paper §7, step 1).

    The size field is evaluated on a grid along the axis (refined until the grid
    is finer than half the lengths it asks for), told the local width and the
    sides' curvature there (measured only if the field uses them), limited by
    :func:`graded`, and interpolated for the bubbles. No column turns by more than
    :data:`~quadlayer_cad.core.sizing.AXIS_TURN`: the axis, nor, with ``follow_sides``, either side (an
    inner side bent much tighter than the axis).
    """
    axis, g1, g2 = chordal.curve, sides.gamma1, sides.gamma2
    geometry = merged_parameters(chordal.chord_s[::12], _EVEN_513)
    if field.uses_geometry:
        columns = station_columns(axis, g1, g2, geometry, *chordal.side_guess(geometry))
        width = column_widths(g1, g2, columns)
        bend = np.maximum(np.abs(g1.curvature(columns.u1)), np.abs(g2.curvature(columns.u2)))
    else:
        width = bend = np.full(len(geometry), np.nan)

    def ask(s: np.ndarray) -> np.ndarray:
        at = Stations(axis.point(s), np.interp(s, geometry, width), np.interp(s, geometry, bend))
        return field.checked_lengths(at)

    grid, lengths = geometry, ask(geometry)
    for _ in range(20):
        spacing = (grid[1:] - grid[:-1]) * axis.length
        coarse = spacing > 0.5 * np.minimum(lengths[1:], lengths[:-1])
        if not coarse.any():
            break
        if len(grid) > 8 * (options.max_elements + 1):
            _too_many(options.max_elements, axis.length)
        extra = 0.5 * (grid[1:] + grid[:-1])[coarse]
        grid = merged_parameters(grid, extra)
        lengths = ask(grid)
    if options.columns is None:  # (a column count given is the user's)
        axis_bend = axis.curvature(grid)
        lengths = np.minimum(lengths, AXIS_TURN / np.maximum(np.abs(axis_bend), 1e-300))
        if follow_sides:
            lengths = _side_turn_limited(sides, chordal, grid, lengths, axis_bend)
    lengths = graded(grid * axis.length, lengths, options.grading)
    if options.columns is not None:
        return _counted_stations(axis, grid, lengths, options.columns)

    def diameter(s: np.ndarray) -> np.ndarray:
        return np.interp(s, grid, lengths)

    try:
        start = initial_guess(axis, diameter, max_bubbles=options.max_elements + 1)
    except TooManyElementsError:
        _too_many(options.max_elements, axis.length)
    return pack_bubbles(axis, diameter, options.settings, periodic=False, initial=start)


def _side_turn_limited(sides: StripSides, chordal: ChordalAxis, s: np.ndarray, lengths: np.ndarray, bend: np.ndarray) -> np.ndarray:
    """The element lengths (n,) asked for at axis parameters s (n,), ascending, where the axis's curvature is ``bend``
    (n,), shortened where a side turns by more than AXIS_TURN across a column that long (between the side's parameters
    facing either end of the column, from the chords) and the axis turns at least half as far with it there: round a
    bend, not at a fillet where the side turns and the axis hardly does (a bead's foot, an arm's root). Three passes: a
    side's turn may all be in the shorter columns too."""
    axis = chordal.curve
    turned = np.concatenate([[0.0], np.cumsum(0.5 * (bend[1:] + bend[:-1]) * np.diff(s))]) * axis.length  # the axis's heading
    headings = [turned] + [_heading(gamma, u) for gamma, u in zip((sides.gamma1, sides.gamma2), chordal.side_guess(s))]
    for _ in range(3):
        lo = np.clip(s - 0.5 * lengths / axis.length, 0.0, 1.0)
        hi = np.clip(s + 0.5 * lengths / axis.length, 0.0, 1.0)
        axis_turn, *side_turns = (np.abs(np.interp(hi, s, h) - np.interp(lo, s, h)) for h in headings)
        side_turn = np.maximum(*side_turns)
        rate = np.where(axis_turn >= 0.5 * side_turn, side_turn / (np.maximum(hi - lo, 1e-300) * axis.length), 0.0)
        lengths = np.minimum(lengths, AXIS_TURN / np.maximum(rate, 1e-300))
    return lengths


def _heading(curve: Curve, s: np.ndarray) -> np.ndarray:
    """The direction (n,) of ``curve`` at parameters s (n,), ascending, in radians, unwrapped."""
    t = curve.tangent(s)
    return np.unwrap(np.arctan2(t[:, 1], t[:, 0]))


def _counted_stations(axis: Curve, grid: np.ndarray, lengths: np.ndarray, columns: int) -> BubblePacking:
    """``columns`` + 1 stations on the axis spread as the element lengths (p,) at parameters grid (p,) ask: equal steps
    of the count of elements they ask for, integral of ds / d(s) (where a bubble packing would put them, its
    diameters all scaled by one factor so that exactly that many fit)."""
    density = 1.0 / lengths
    count = np.concatenate([[0.0], np.cumsum(0.5 * (density[1:] + density[:-1]) * np.diff(grid) * axis.length)])
    s = np.interp(np.linspace(0.0, count[-1], columns + 1), count, grid)
    s[0], s[-1] = 0.0, 1.0
    return BubblePacking(s, axis.point(s), np.interp(s, grid, lengths) * count[-1] / columns, 0, True)


def _too_many(max_elements: int, length: float):
    raise TooManyElementsError(
        f"the size field asks for more than max_elements={max_elements} elements along an axis of length "
        f"{length:.6g}; use a larger size or raise max_elements"
    ) from None


def single_layer(sides: StripSides, chordal: ChordalAxis, stations: np.ndarray, smooth: bool = True) -> SingleLayer:
    """The single-layer columns at axis stations (n,) (paper §7, step 2): where the lines normal to the
    axis meet Γ1 and Γ2, untangled and, with ``smooth``, slid along the sides to improve the quads
    (step 3); InvertedElementError if one stays inverted."""
    g1, g2 = sides.gamma1, sides.gamma2
    columns = station_columns(chordal.curve, g1, g2, stations, *chordal.side_guess(stations))
    u1, u2 = untangle(columns.u1), untangle(columns.u2)
    n = len(u1)
    single = build_layers(g1.point(u1), g2.point(u2), np.ones(n, np.int64), None, gamma1_is_left(g1, g2))
    nodes, quads = single.nodes, single.quads  # node 2j = N1j, 2j + 1 = N2j
    u = np.empty(2 * n)
    u[0::2], u[1::2] = u1, u2
    if smooth:
        node_curve = np.tile([0, 1], n)
        movable = np.ones(2 * n, bool)
        movable[[0, 1, -2, -1]] = False
        colours = node_curve * 2 + (np.arange(2 * n) // 2) % 2
        nodes, u, quality = slide_boundary_nodes(nodes, quads, [g1, g2], node_curve, u, movable, colours)
    if not smooth or quality.min() <= 0:  # smoothing's quality is at most the scaled Jacobian: > 0 means none inverted
        check_not_inverted(nodes, quads, "the elements asked for there are too short for how tightly the strip bends")
    _check_columns_apart(nodes[0::2], nodes[1::2], chordal.curve.point(stations))
    return SingleLayer(u[0::2], u[1::2], nodes[0::2], nodes[1::2])  # the nodes are the curves' points at u, exactly


PINCHED = 0.01
"""Two neighbouring columns closer than this many times their stations' distance on the axis at both their ends pinch
an element to a sliver: the columns fan across a part of the face too wide for one strip (a disc between two arms)."""


def _check_columns_apart(row1: np.ndarray, row2: np.ndarray, stations: np.ndarray) -> None:
    """NotNarrowError where two neighbouring columns (their ends row1, row2 (n, 2) on Γ1 and Γ2, their stations (n, 2)
    on the axis) come closer than PINCHED times their stations' distance at both ends."""
    apart = np.maximum(norms(np.diff(row1, axis=0)), norms(np.diff(row2, axis=0)))
    ratio = apart / np.maximum(norms(np.diff(stations, axis=0)), 1e-300)
    if ratio.min() < PINCHED:
        j = int(np.argmin(ratio))
        x, y = stations[j:j + 2].mean(axis=0)
        raise NotNarrowError(
            f"two columns near ({x:.6g}, {y:.6g}) come within {apart[j]:.3g} of each other at both "
            f"ends, {ratio[j]:.3g} times their distance on the axis (at least {PINCHED:g} is needed): the face is too wide "
            f"there ({norms(row1[j:j + 1] - row2[j:j + 1])[0]:.3g} across) for one strip's columns (mesh_face without "
            "ends= meshes such a part as a patch of its own)"
        )


_LARGER = (2.0, 4.0)  #: the multiples of a failing element length tried before a larger one is advised


def _advised(make: Callable[[], T], sides: StripSides, size: SizeLike, options: MeshOptions, advise: bool) -> T:
    """What ``make()`` makes, or its InvertedElementError with the larger size that meshes the strip added (with ``advise``)."""
    try:
        return make()
    except InvertedElementError as exc:
        if not advise:
            raise
        advice = _larger_size_advice(size, lambda larger: _mesh_sides(sides, larger, options, advise=False))
        raise InvertedElementError(f"{exc}; {advice}") from None


def _larger_size_advice(size, retry) -> str:
    """Advice that works when followed: the first of 2 and 4 times ``size`` with which ``retry(size)``
    meshes (only a plain number is tried), or that a larger size does not help."""
    if isinstance(size, bool) or not isinstance(size, (int, float, np.integer, np.floating)):
        return "longer elements there may help (only a plain number size is tried for advice)"
    for factor in _LARGER:
        try:
            retry(factor * float(size))
        except QuadLayerError:
            continue
        return f"use a larger size: size={factor * float(size):.6g} meshes this face"
    return f"larger sizes do not help here (size={_LARGER[-1] * float(size):.6g} fails too)"


def check_not_inverted(nodes: np.ndarray, quads: np.ndarray, advice: str) -> None:
    """Raise InvertedElementError, saying where and ``advice``, if any quad is inverted or degenerate."""
    sj = scaled_jacobian(nodes, quads)
    if (sj <= 0).any():
        m = int(np.argmin(sj))
        centre = nodes[quads[m]].mean(axis=0)
        raise InvertedElementError(
            f"{int((sj <= 0).sum())} element(s) are inverted, the worst near "
            f"({centre[0]:.6g}, {centre[1]:.6g}) with scaled Jacobian {sj[m]:.3g}; {advice}"
        )


def layered_mesh(sides: StripSides, single: SingleLayer, counts: np.ndarray, chordal: ChordalAxis | None, stations: np.ndarray,
                 options: MeshOptions = MeshOptions(), smooth: bool = True) -> QuadMesh:
    """The QuadMesh of the single-layer columns split into counts[j] layers (n,) (paper §7), graded by
    ``options.bias`` towards ``options.toward``, the inner nodes smoothed where a layer transition is (even layers of
    straight columns are what smoothing settles to: it raised no model's worst or mean element; not if biased), and every
    boundary node tagged with its edge and parameter (:func:`edge_tags`, :func:`place_end_nodes`).
    ``stations`` (n, 2): the axis bubble centres, and ``chordal`` the axis (None: none was made, as for
    a short arm between two bends), kept in the mesh for pictures. ``smooth=False`` leaves the inner nodes where the
    layers put them (columns in closed form: straight, split evenly, already what smoothing settles to)."""
    row1, row2, ratio = single.row1, single.row2, options.bias
    toward = bend_sides(row1, row2, gamma1_is_left(sides.gamma1, sides.gamma2)) if options.toward is Toward.BENDS else options.toward
    even = ratio == 1.0 or (isinstance(toward, np.ndarray) and not toward.any())
    built, node_edge, node_parameter, node_sets, on_sides = _tagged_layers(sides, single, counts, ratio, toward, False)
    nodes = built.nodes
    if counts.max() > 1:  # one layer: these are the quads single_layer smoothed and checked
        if len(built.templates):
            built, nodes, node_edge, node_parameter, node_sets = _placed_transitions(
                sides, single, counts, ratio, toward, even and smooth, (built, node_edge, node_parameter, node_sets, on_sides))
        check_not_inverted(nodes, built.quads, "the layers do not fit there: use fewer layers, a larger width_threshold or a larger size")
    return QuadMesh(
        nodes=nodes,
        quads=built.quads,
        node_edge=node_edge,
        node_parameter=node_parameter,
        element_face=np.zeros(len(built.quads), np.int64),
        edge_names=sides.edge_names,
        face_names=(sides.face_name,),
        node_sets=node_sets,
        axis=None if chordal is None else chordal.curve.polyline(),
        stations=stations,
        boundary_bubbles=None if chordal is None else np.concatenate([chordal.boundary1.points, chordal.boundary2.points]),
        layers=int(counts.max()),
        transition_elements=built.templates,
        node_column=built.column,
        element_column=built.element_column,
        element_layer=built.element_layer,
    )


def _tagged_layers(sides: StripSides, single: SingleLayer, counts: np.ndarray, ratio: float | None, toward, at_gamma1: bool) -> tuple:
    """The columns split into layers (:func:`~quadlayer_cad.core.layers.build_layers`, the transition templates at Γ1
    where ``at_gamma1``, else at Γ2) and every boundary node tagged with its edge and parameter: (LayeredColumns,
    node_edge (N,), node_parameter (N,), node sets, and each long side as (curve, its nodes (k,), their parameters (k,)))."""
    u1, u2, g1, g2 = single.u1, single.u2, sides.gamma1, sides.gamma2
    changes = (counts[1:] != counts[:-1]).any()  # (only transitions need a side's midpoints)
    u_mid = 0.5 * (u1[:-1] + u1[1:]) if at_gamma1 else 0.5 * (u2[:-1] + u2[1:])
    side_mid = (g1 if at_gamma1 else g2).point(u_mid) if changes else None
    built = build_layers(single.row1, single.row2, counts, side_mid, gamma1_is_left(g1, g2), ratio, toward, at_gamma1)
    node_edge = np.full(len(built.nodes), -1, np.int64)
    node_parameter = np.full(len(built.nodes), np.nan)
    node_sets: dict[str, np.ndarray] = {}
    on_columns = built.column >= 0
    ids = [(on_columns & (built.layer == 0)).nonzero()[0], (on_columns & (built.layer == counts[np.maximum(built.column, 0)])).nonzero()[0]]
    params = [u1, u2]
    with_e = 0 if at_gamma1 else 1  # (the side the templates' nodes E are on)
    ids[with_e] = np.concatenate([ids[with_e], built.e_nodes])
    params[with_e] = np.concatenate([params[with_e], u_mid[built.e_elements]])
    order = np.argsort(params[with_e], kind="stable")
    ids[with_e], params[with_e] = ids[with_e][order], params[with_e][order]
    for side, on, u, gamma, edges in zip(("GAMMA1", "GAMMA2"), ids, params, (g1, g2), (sides.gamma1_edges, sides.gamma2_edges)):
        e, p, masks = edge_tags(gamma, edges, u)
        node_edge[on], node_parameter[on] = e, p
        node_sets[side] = on
        for edge, mask in zip(edges, masks):
            node_sets[sides.edge_names[edge]] = on[mask]
    n = len(u1)
    for name, column, end in (("PI1", 0, 1), ("PI2", n - 1, 2)):
        on = (built.column == column).nonzero()[0]
        for edge, members in place_end_nodes(sides, end, on, built.nodes, node_edge, node_parameter).items():
            node_sets[sides.edge_names[edge]] = members
        node_sets[name] = on
    return built, node_edge, node_parameter, node_sets, [(g1, ids[0], params[0]), (g2, ids[1], params[1])]


def _placed_transitions(sides: StripSides, single: SingleLayer, counts: np.ndarray, ratio: float | None, toward, smooth: bool,
                        tagged: tuple) -> tuple:
    """The layers' nodes with each transition template's worst element raised (:func:`~quadlayer_cad.core.transitions.raised_transitions`;
    ``smooth``: the inner nodes smoothed first): (LayeredColumns, nodes (N, 2), node_edge (N,), node_parameter (N,), node sets).
    ``tagged``: :func:`_tagged_layers`' layers with the templates at Γ2. Where every template is a 1 -> 2 one and placing each
    at the straight strip's optimum leaves one short of the bound (the next column, in a bend, at 0.84), the templates
    are tried at Γ1: mirrored, on a lip bent the other way, the optimum reaches it, and no search is needed (about 6 ms
    saved on the Y seal, whose lips are then meshed as mirror images). Else the search from the templates at Γ2."""
    one_to_two = (np.minimum(counts[:-1], counts[1:])[counts[1:] != counts[:-1]] == 1).all()
    tried = []
    for at_gamma1 in (False, True) if one_to_two else (False,):
        built, node_edge, node_parameter, node_sets, on_sides = tagged if not at_gamma1 else _tagged_layers(sides, single, counts, ratio, toward, True)
        nodes = smooth_interior(built.nodes, built.quads, node_edge < 0) if smooth else built.nodes
        parameters = node_parameter.copy()
        placed = raised_transitions(nodes, built.quads, built.templates, node_edge, parameters, on_sides, search=False)
        if placed is not None:
            return built, placed, node_edge, parameters, node_sets
        tried.append((built, nodes, node_edge, node_parameter, node_sets, on_sides))
    built, nodes, node_edge, node_parameter, node_sets, on_sides = tried[0]
    nodes = raised_transitions(nodes, built.quads, built.templates, node_edge, node_parameter, on_sides)
    return built, nodes, node_edge, node_parameter, node_sets


def place_end_nodes(sides: StripSides, end: int, ids: np.ndarray, nodes: np.ndarray, node_edge: np.ndarray,
                    node_parameter: np.ndarray) -> dict[int, np.ndarray]:
    """Put the inner nodes of an end column on Π1 (end 1) or Π2 (end 2) and tag them, in place;
    returns each of Π's edges with the column's nodes on it (its corners included).

    ids (c + 1,): the column's nodes from its Γ1 corner to its Γ2 corner, in nodes (N, 2); each
    inner one goes to the point of Π at its fraction of the way along the straight column, so a
    round end keeps them spread as they were (not piled on its corners) and a straight edge keeps
    them where they are; node_edge (N,) and node_parameter (N,) get Π's edge and parameter there.
    """
    inner = ids[1:-1]
    given, edges = (sides.pi1 if end == 1 else sides.pi2), sides.end_edges(end)
    if len(edges) == 1:  # one edge: every node of the column is on it
        if len(inner):
            if given is not None and given.native_form() == ("line",):  # straight: onto it (on it but for rounding)
                curve = given
                t = curve.locate(nodes[inner])
                nodes[inner] = curve.point(t)
            else:  # along Π as along the straight column: a round end keeps them apart
                curve = sides.end_curve(end)
                t = norms(nodes[inner] - nodes[ids[0]]) / norms(nodes[ids[-1]] - nodes[ids[0]])
                if given is not None:  # (on the segment between the corners, where Π is None, they are already)
                    nodes[inner] = curve.point(t)
            node_parameter[inner] = curve.native_parameter(t)
            node_edge[inner] = edges[0]
        return {edges[0]: ids}
    members, edges = sides.end_members(end)
    curve = CurveChain(members)  # an end of several edges: along it by arc length as along the column,
    t = norms(nodes[ids] - nodes[ids[0]]) / norms(nodes[ids[-1]] - nodes[ids[0]])
    cut = sides.is_cut(edges)  # a branching face's cut, with steps beside it
    _on_corners(curve, t, sides, end, cut)  # and a node at each corner inside it
    nodes[inner] = curve.point(t[1:-1])
    e, p, masks = edge_tags(curve, edges, t)
    for v in np.flatnonzero(cut[:-1] != cut[1:]):  # where a cut meets an edge of the face, the node is on the edge's end
        real = v + int(cut[v])
        at = np.abs(t - curve.bounds[v + 1]) <= 1e-12
        e[at], p[at] = edges[real], members[real].native_parameter(np.array([0.0 if real > v else 1.0]))[0]
    node_edge[inner], node_parameter[inner] = e[1:-1], p[1:-1]
    return {edge: ids[mask] for edge, mask in zip(edges, masks)}


def _on_corners(chain: CurveChain, t: np.ndarray, sides: StripSides, end: int, cut: np.ndarray) -> None:
    """Move, in place, the nearest of the column's fractions t (c + 1,) along an end of several edges onto each vertex
    inside it where the end turns (a chamfered end's corners) or a cut begins (``cut`` (k,): which of the chain's
    members are cuts; a piece of a branching face meets the strip there), or OptionError saying how many layers it
    needs."""
    tangents = np.array([c.ends()[1] for c in chain.curves])  # (k, 2, 2)
    turn = turn_degrees(tangents[:-1, 1], tangents[1:, 0])  # at each vertex inside the end
    corners = chain.bounds[1:-1][(np.abs(turn) >= CORNER_DEGREES) | cut[:-1] | cut[1:]]
    if not len(corners):
        return
    if len(t) - 2 < len(corners):
        names = " + ".join(sides.edge_names[e] for e in sides.end_edges(end))
        raise OptionError(
            f"the end {names} has {len(corners)} corner(s) inside it (as a chamfered end has), and each must be a "
            f"node: it needs at least {len(corners) + 1} layers; got {len(t) - 1} (use layers={len(corners) + 1})"
        )
    taken = []  # the column node each corner takes: the nearest one after the last taken, leaving one for each next corner
    for k, corner in enumerate(corners):
        free = np.arange(taken[-1] + 1 if taken else 1, len(t) - 1 - (len(corners) - 1 - k))
        taken.append(int(free[np.argmin(np.abs(t[free] - corner))]))
    anchors = np.concatenate([[0], taken, [len(t) - 1]])  # pinned: the column's two ends and the corners; the rest spread between
    t[:] = np.interp(np.arange(len(t)), anchors, np.concatenate([[0.0], corners, [1.0]]))


def mesh_strip(gamma1, gamma2, size: SizeLike, **options) -> QuadMesh:
    """Quad-Layer mesh of the strip between two side curves, checked against it before it is returned.

    gamma1, gamma2: (n, 2) polylines or :class:`Curve` objects, both running
    from the Π1 end to the Π2 end; Π1 and Π2 are the straight segments joining
    their starts and their ends. ``size`` is the element length d(x): a number,
    a :class:`~quadlayer_cad.core.sizing.SizeField` or a callable on (n, 2) points.
    """
    checked = MeshOptions.from_keywords(options, "mesh_strip")
    return mesh_sides(StripSides.from_curves(gamma1, gamma2), size, checked)


with_options(mesh_strip)
