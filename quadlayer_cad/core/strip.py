"""The single-layer Quad-Layer pipeline on two side curves (paper §4, steps 1–5 and smoothing).

:func:`mesh_strip` takes Γ1 and Γ2 (arrays or Curves, both running from the Π1
end to the Π2 end). :func:`mesh_sides` takes a :class:`StripSides`, which also
says which boundary edge each piece of Γ1 and Γ2 is — the CAD adapter builds one
from a face so that every node is tied back to its CAD edge.
"""

from __future__ import annotations

import numpy as np

from ..errors import InvertedElementError, QuadLayerError, SizeFieldError
from .axis_graph import check_not_branching
from .bubbles import BubbleSettings, initial_guess, pack_bubbles
from .chordal import axis_of, triangulate_boundary
from .curve import Curve, CurveChain, merged_parameters
from .guard import check_mesh
from .mesh import QuadMesh
from .planar import norms
from .layers import Toward, build_layers, layer_counts
from .quads import column_widths, gamma1_is_left, station_columns
from .quality import scaled_jacobian
from .options import MeshOptions, with_options
from .sizing import SizeField, SizeLike, Stations, as_size_field, graded
from .sides import StripSides, check_ends, check_no_kinks
from .smoothing import slide_boundary_nodes, smooth_interior, untangle

__all__ = ["mesh_strip", "mesh_sides", "check_not_inverted", "place_end_nodes"]

_EVEN_513 = np.linspace(0.0, 1.0, 513)  #: the even part of the grid the size field is first asked on


def _edge_tags(gamma: Curve, edges: tuple[int, ...], s: np.ndarray) -> tuple[np.ndarray, np.ndarray, list[np.ndarray]]:
    """Edge index (n,), native parameter (n,) and, per member, a mask (n,) of the nodes on it."""
    if isinstance(gamma, CurveChain):
        member, _ = gamma.member(s)
        tol = 1e-12
        masks = [(s >= gamma.bounds[k] - tol) & (s <= gamma.bounds[k + 1] + tol) for k in range(len(gamma.curves))]
        return np.asarray(edges)[member], gamma.native_parameter(s), masks
    return np.full(len(s), edges[0]), gamma.native_parameter(s), [np.ones(len(s), bool)]


def mesh_sides(sides: StripSides, size: SizeLike, options: MeshOptions = MeshOptions()) -> QuadMesh:
    """Quad-Layer mesh of the strip described by ``sides``, checked against its face (the guard).

    ``size``: element length d(x) along the axis (number, SizeField, callable);
    ``options``: see :class:`~quadlayer_cad.core.options.MeshOptions`. Where the columns cannot
    be untangled, the error names a larger size that meshes (2 or 4 times a number size, tried).
    """
    return _mesh_sides(sides, size, options, advise=True)


def _mesh_sides(sides: StripSides, size: SizeLike, options: MeshOptions, advise: bool) -> QuadMesh:
    field = as_size_field(size)
    check_ends(sides)
    boundary = sides.boundary()
    triangulation = triangulate_boundary(sides.gamma1, sides.gamma2, options.fraction, options.settings)
    check_not_branching(triangulation.vertices, triangulation.triangles)
    check_no_kinks(sides, boundary)
    chordal = axis_of(triangulation)
    stations = _axis_stations(sides, chordal, field, options.grading, options.max_elements, options.settings)
    try:
        u1, u2, row1, row2 = _single_layer(sides, chordal, stations.s, options.smooth)
    except InvertedElementError as exc:
        if not advise:
            raise
        advice = _larger_size_advice(size, lambda larger: _mesh_sides(sides, larger, options, advise=False))
        raise InvertedElementError(f"{exc}; {advice}") from None
    max_layers = max(options.max_layers, options.layers)
    counts = layer_counts(norms(row1 - row2), options.width_threshold, options.layers, max_layers)
    mesh = _layered_mesh(sides, u1, u2, row1, row2, counts, chordal, stations.points, options.bias, options.toward)
    check_mesh(mesh.nodes, mesh.quads, mesh.node_edge, mesh.node_parameter, boundary, mesh.edge_names)
    return mesh


def _axis_stations(sides: StripSides, chordal, field: SizeField, grading: float, max_elements: int, settings: BubbleSettings):
    """Bubble packing on the axis with diameters d(x), graded.

    The size field is evaluated on a grid along the axis (refined until the grid
    is finer than half the lengths it asks for), told the local width and the
    sides' curvature there (measured only if the field uses them), limited by
    :func:`graded`, and interpolated for the bubbles.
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
        if len(grid) > 8 * (max_elements + 1):
            _too_many(max_elements, axis.length)
        extra = 0.5 * (grid[1:] + grid[:-1])[coarse]
        grid = merged_parameters(grid, extra)
        lengths = ask(grid)
    lengths = graded(grid * axis.length, lengths, grading)

    def diameter(s: np.ndarray) -> np.ndarray:
        return np.interp(s, grid, lengths)

    try:
        start = initial_guess(axis, diameter, max_bubbles=max_elements + 1)
    except SizeFieldError as exc:
        if "cap" not in str(exc):
            raise
        _too_many(max_elements, axis.length)
    return pack_bubbles(axis, diameter, settings, periodic=False, initial=start)


def _too_many(max_elements: int, length: float):
    raise SizeFieldError(
        f"the size field asks for more than max_elements={max_elements} elements along an axis of length "
        f"{length:.6g}; use a larger size or raise max_elements"
    ) from None


def _single_layer(sides: StripSides, chordal, stations: np.ndarray, smooth: bool) -> tuple[np.ndarray, ...]:
    """Parameters u1 (n,) on Γ1 and u2 (n,) on Γ2 of the single-layer columns, smoothed and checked,
    and the column ends there, Γ1.point(u1) (n, 2) and Γ2.point(u2) (n, 2)."""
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
    return u[0::2], u[1::2], nodes[0::2], nodes[1::2]  # the nodes are the curves' points at u, exactly


_LARGER = (2.0, 4.0)  #: the multiples of a failing element length tried before a larger one is advised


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
            f"{int((sj <= 0).sum())} element(s) stay inverted after smoothing, the worst near "
            f"({centre[0]:.6g}, {centre[1]:.6g}) with scaled Jacobian {sj[m]:.3g}; {advice}"
        )


def _layered_mesh(sides: StripSides, u1, u2, row1, row2, counts, chordal, stations, ratio: float, toward: Toward) -> QuadMesh:
    """The QuadMesh of columns (u1, u2), from row1 (n, 2) on Γ1 to row2 (n, 2) on Γ2, split into
    counts[j] layers, with every boundary node tagged."""
    g1, g2 = sides.gamma1, sides.gamma2
    u_mid = 0.5 * (u2[:-1] + u2[1:])
    gamma2_mid = g2.point(u_mid) if (counts[1:] != counts[:-1]).any() else None  # only transitions need it
    built = build_layers(row1, row2, counts, gamma2_mid, gamma1_is_left(g1, g2), ratio, toward)
    nodes = built.nodes
    node_edge = np.full(len(nodes), -1, np.int64)
    node_parameter = np.full(len(nodes), np.nan)
    node_sets: dict[str, np.ndarray] = {}
    on_columns = built.column >= 0
    ids1 = (on_columns & (built.layer == 0)).nonzero()[0]
    last = (on_columns & (built.layer == counts[np.maximum(built.column, 0)])).nonzero()[0]
    ids2 = np.concatenate([last, built.e_nodes])
    params2 = np.concatenate([u2, u_mid[built.e_elements]])
    order = np.argsort(params2, kind="stable")
    ids2, params2 = ids2[order], params2[order]
    for side, ids, u, gamma, edges in (("GAMMA1", ids1, u1, g1, sides.gamma1_edges), ("GAMMA2", ids2, params2, g2, sides.gamma2_edges)):
        e, p, masks = _edge_tags(gamma, edges, u)
        node_edge[ids], node_parameter[ids] = e, p
        node_sets[side] = ids
        for edge, mask in zip(edges, masks):
            node_sets[sides.edge_names[edge]] = ids[mask]
    n = len(u1)
    for name, column, edge, end in (("PI1", 0, sides.pi1_edge, 1), ("PI2", n - 1, sides.pi2_edge, 2)):
        ids = (built.column == column).nonzero()[0]
        place_end_nodes(sides, end, ids, nodes, node_edge, node_parameter)
        node_sets[name] = ids
        node_sets[sides.edge_names[edge]] = ids
    if counts.max() > 1:  # one layer: these are the quads _single_layer smoothed and checked
        if ratio == 1.0:  # smoothing would undo a deliberate bias
            nodes = smooth_interior(nodes, built.quads, node_edge < 0)
        check_not_inverted(nodes, built.quads, "the layers do not fit there: use fewer layers, a larger width_threshold or a larger size")
    uniform = len(built.e_nodes) == 0 and bool((counts == counts[0]).all())
    return QuadMesh(
        nodes=nodes,
        quads=built.quads,
        node_edge=node_edge,
        node_parameter=node_parameter,
        element_face=np.zeros(len(built.quads), np.int64),
        edge_names=sides.edge_names,
        face_names=(sides.face_name,),
        node_sets=node_sets,
        axis=chordal.curve.polyline(),
        stations=stations,
        boundary_bubbles=np.concatenate([chordal.boundary1.points, chordal.boundary2.points]),
        layers=int(counts[0]) if uniform else 0,
        transition_elements=built.templates,
    )


def place_end_nodes(sides: StripSides, end: int, ids: np.ndarray, nodes: np.ndarray, node_edge: np.ndarray,
                    node_parameter: np.ndarray) -> None:
    """Put the inner nodes of an end column on Π1 (end 1) or Π2 (end 2) and tag them, in place.

    ids (c + 1,): the column's nodes from its Γ1 corner to its Γ2 corner, in nodes (N, 2); each
    inner one goes to the point of Π at its fraction of the way along the straight column, so a
    round end keeps them spread as they were (not piled on its corners) and a straight one keeps
    them where they are; node_edge (N,) and node_parameter (N,) get Π's edge and parameter there.
    """
    inner = ids[1:-1]
    if len(inner):
        curve = sides.end_curve(end)
        t = norms(nodes[inner] - nodes[ids[0]]) / norms(nodes[ids[-1]] - nodes[ids[0]])
        nodes[inner] = curve.point(t)
        node_parameter[inner] = curve.native_parameter(t)
        node_edge[inner] = sides.pi1_edge if end == 1 else sides.pi2_edge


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
