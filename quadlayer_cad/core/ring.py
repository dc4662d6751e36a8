"""Rings: a face between an outer and an inner closed wire, narrow all round, meshed as a closed strip.

The method is the strip's with a closed axis: bubbles packed periodically on both loops
(diameters a fraction of the local width), their constrained Delaunay triangulation with the
inner loop as a hole, the chords joining the outer loop to the inner one taken in order round the
ring, their midpoints smoothed into a closed chordal axis, bubbles packed periodically on it with
d(x), and at each the line normal to the axis meeting the two loops: a closed ring of columns,
split into layers as a strip's are. Γ1 is the outer loop and Γ2 the inner one (``toward`` and
the node sets OUTER and INNER say so). The guard checks both loops.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import GeometryError, NotNarrowError, OptionError
from .assembly import dropped_aliases
from .bends import side_corners
from .boundary import FaceBoundary
from .bubbles import initial_guess, pack_bubbles
from .closed_form import concentric_ring_columns
from .curve import Curve, CurveChain, PolylineCurve
from .guard import check_mesh
from .intersect import intersect_lines
from .layers import Toward, build_layers, layer_counts, stepped_counts
from .mesh import QuadMesh
from .options import MeshOptions
from .planar import cross, next_rows, norms, previous_rows, units
from .sizing import AXIS_TURN, SizeLike, Stations, Uniform, as_size_field, graded
from .smoothing import slide_boundary_nodes, smooth_interior
from .strip import check_not_inverted, edge_tags
from .transitions import raised_transitions
from .width import local_widths

__all__ = ["RingSides", "mesh_ring", "ring_columns", "outer_is_left", "closed_columns", "closing_column_dropped", "RING_SLENDERNESS"]

RING_SLENDERNESS = 2 * np.pi
"""A ring is narrow when it is at least this many times as long round the hole as it is wide anywhere (for
an annulus: its mean radius at least its wall): a plate with a small hole, or a strip with one, is not."""
_SMOOTHING_SWEEPS = 8


@dataclass(frozen=True)
class RingSides:
    """The two closed loops of a ring, both counter-clockwise: ``outer`` and ``inner`` (CurveChains or
    single curves), the edge index of each member, the edge names and the face's name."""

    outer: Curve
    inner: Curve
    outer_edges: tuple[int, ...]
    inner_edges: tuple[int, ...]
    edge_names: tuple[str, ...]
    face_name: str = "FACE"

    @classmethod
    def from_loops(cls, outer: list[Curve], inner: list[Curve], outer_edges, inner_edges, edge_names, face_name="FACE"):
        """Rings sides from the loops' curves in loop order (either way round)."""
        loops = []
        for curves, edges in ((outer, list(outer_edges)), (inner, list(inner_edges))):
            if sum(c.swept_area() for c in curves) < 0:
                curves, edges = [c.reversed() for c in curves[::-1]], edges[::-1]
            loops.append((CurveChain(curves) if len(curves) > 1 else curves[0], tuple(edges)))
        (o, oe), (i, ie) = loops
        return cls(o, i, oe, ie, tuple(edge_names), face_name)

    def members(self, loop: Curve) -> list[Curve]:
        return list(loop.curves) if isinstance(loop, CurveChain) else [loop]

    def boundaries(self) -> tuple[FaceBoundary, FaceBoundary]:
        """The outer loop and the hole, for the guard."""
        return (FaceBoundary.from_loop(self.members(self.outer), self.outer_edges),
                FaceBoundary.from_loop(self.members(self.inner), self.inner_edges, hole=True))


def _hole_point(points: np.ndarray) -> np.ndarray:
    """A point inside the counter-clockwise polygon points (n, 2): a thousandth of its longest side to the left
    of that side's middle (inside the triangle the hole's triangulation puts there)."""
    side = next_rows(points) - points
    k = int(np.argmax(norms(side)))
    return points[k] + 0.5 * side[k] + 1e-3 * np.array([-side[k, 1], side[k, 0]])


def _ring_chords(outer: np.ndarray, inner: np.ndarray) -> np.ndarray:
    """The edges (c, 2) of the constrained Delaunay triangulation of the ring between the closed polygons outer
    (n1, 2) and inner (n2, 2) that join an outer vertex i to an inner one n1 + j, in order round the ring."""
    import triangle

    n1, n2 = len(outer), len(inner)
    vertices = np.concatenate([outer, inner])
    loop1, loop2 = np.arange(n1), n1 + np.arange(n2)
    segments = np.concatenate([np.column_stack([loop1, np.roll(loop1, -1)]), np.column_stack([loop2, np.roll(loop2, -1)])])
    result = triangle.triangulate({"vertices": vertices, "segments": segments, "holes": _hole_point(inner)[None]}, "pQe")
    if len(result.get("vertices", [])) != len(vertices):
        raise GeometryError("the ring's two loops cross or touch; expected an inner wire inside the outer one, apart from it")
    edges = np.sort(np.asarray(result["edges"], dtype=np.int64), axis=1)
    chords = edges[(edges[:, 0] < n1) & (edges[:, 1] >= n1)]
    if not len(chords):
        raise NotNarrowError("the ring's chordal axis does not go round it; expected an outer and an inner loop apart by a narrow gap")
    i0 = int(chords[:, 0].min())  # the first outer vertex with chords: the ring is read from there
    i, j = (chords[:, 0] - i0) % n1, chords[:, 1] - n1
    first = np.zeros(n2, bool)
    first[j[i == 0]] = True  # the inner vertices joined to it: a run round the inner loop
    start = int(np.flatnonzero(first & ~np.roll(first, 1))[0]) if not first.all() else 0
    aligned = (j - start) % n2
    expected = i * (n2 / n1)  # about where round the inner loop outer vertex i faces
    aligned = aligned + n2 * np.round((expected - aligned) / n2)  # past the seam at the end: one more time round
    order = np.lexsort((aligned, i))
    if (np.diff(aligned[order]) < 0).any():
        raise NotNarrowError("the ring's chordal axis branches; expected one closed axis round the ring")
    return chords[order]


def _periodic_smooth(points: np.ndarray, sweeps: int) -> np.ndarray:
    p = points.copy()
    for _ in range(sweeps):
        p = 0.25 * previous_rows(p) + 0.5 * p + 0.25 * next_rows(p)
    return p


def _crossings(loop: Curve, x: np.ndarray, d: np.ndarray, guess: np.ndarray) -> np.ndarray:
    """Parameters (n,) where the lines x + t d meet the closed ``loop``, starting from ``guess`` (n,)."""
    u, ok = intersect_lines(loop, x, d, guess)
    if not ok.all():
        raise NotNarrowError("a line across the ring does not meet one of its loops; expected a narrow gap all round")
    return u


def mesh_ring(ring: RingSides, size: SizeLike, options: MeshOptions = MeshOptions()) -> QuadMesh:
    """Quad-Layer mesh of the ring between ``ring.outer`` and ``ring.inner``, checked by the guard on both loops.

    ``options.layers`` per column (or more where a column is wider than ``width_threshold``), graded by
    ``bias`` towards ``toward`` (gamma1: the outer loop, gamma2: the inner one).
    """
    from .ring_bends import loop_corners, mesh_bent_ring  # (it meshes the opened ring with the strip's pieces)

    if options.toward is Toward.BENDS:  # (a ring's layers stay even with it)
        options = options.but(bias=1.0)
    if options.columns is not None:
        raise OptionError(f"columns={options.columns} counts the columns along a strip with two ends; a ring's are as the size asks: "
                          "give size= alone")
    if len(loop_corners(ring.outer)[0]) or len(loop_corners(ring.inner)[0]):
        _narrow_widths(ring)
        return mesh_bent_ring(ring, size, options)
    field = as_size_field(size)
    closed = concentric_ring_columns(ring.outer, ring.inner, field.length, options.max_elements) if isinstance(field, Uniform) else None
    if closed is not None:  # two concentric circles: the columns in closed form, once the ring is known to be narrow
        _narrow_widths(ring)
        return _ring_mesh(ring, *closed, options)
    return _ring_mesh(ring, *ring_columns(ring, size, options), options)


def _narrow_widths(ring: RingSides) -> list[tuple[np.ndarray, np.ndarray]]:
    """The local widths of the ring (as :func:`~quadlayer_cad.core.width.local_widths` gives them), or
    NotNarrowError where it is not narrow all round."""
    outer, inner = ring.outer, ring.inner
    widths = local_widths(outer, inner)
    widest = float(max(w.max() for _, w in widths))
    if 0.5 * (outer.length + inner.length) < RING_SLENDERNESS * widest:
        raise NotNarrowError(
            f"the face has 1 hole but is not a narrow ring: round the hole it is about {0.5 * (outer.length + inner.length):.4g} "
            f"long and up to {widest:.4g} wide; expected it at least {RING_SLENDERNESS:.3g} times as long as it is wide anywhere "
            "(a gap narrow all round the hole)"
        )
    return widths


def ring_columns(ring: RingSides, size: SizeLike, options: MeshOptions = MeshOptions()):
    """The closed ring of columns: parameters u1 (n,) on the outer loop and u2 (n,) on the inner one, the
    stations (n, 2) on the closed chordal axis, and that axis; NotNarrowError for a face with a hole that is
    not a narrow ring (or whose wires turn at once)."""
    field = as_size_field(size)
    outer, inner = ring.outer, ring.inner
    widths = _narrow_widths(ring)
    for loop, name in ((outer, "outer"), (inner, "inner")):
        corners, turns = side_corners(loop)
        if len(corners):
            x, y = loop.point(corners[:1])[0]
            raise NotNarrowError(
                f"the ring's {name} wire turns at once, by {abs(turns[0]):.3g}°, at ({x:.6g}, {y:.6g}); stacks of rings with "
                "sharp corners are not meshed yet: round the corners (fillet() in build123d)"
            )
    packings = []
    for curve, (grid, width) in zip((outer, inner), widths):
        packings.append(pack_bubbles(curve, lambda s, g=grid, w=width: options.fraction * np.interp(s, g, w), options.settings,
                                     periodic=True, pinned=False))
    p1, p2 = packings[0].points, packings[1].points
    chords = _ring_chords(p1, p2)
    n1 = len(p1)
    vertices = np.concatenate([p1, p2])
    middle = _periodic_smooth(0.5 * (vertices[chords[:, 0]] + vertices[chords[:, 1]]), _SMOOTHING_SWEEPS)
    width = norms(vertices[chords[:, 0]] - vertices[chords[:, 1]])
    axis = PolylineCurve(np.concatenate([middle, middle[:1]]))
    if axis.length < RING_SLENDERNESS * float(np.median(width)):
        raise NotNarrowError(
            f"the face with a hole is not a narrow ring: its axis is {axis.length:.4g} long round the hole and the gap is "
            f"typically {float(np.median(width)):.4g} wide; expected an axis at least {RING_SLENDERNESS:.3g} times the width"
        )
    chord_s = axis.sample_parameters()[:-1]  # (c,): each chord's place on the axis
    s1, s2 = packings[0].s[chords[:, 0]], packings[1].s[chords[:, 1] - n1]
    bend = np.maximum(np.abs(outer.curvature(s1)), np.abs(inner.curvature(s2))) if field.uses_geometry else np.zeros(len(middle))
    asked = np.minimum(field.checked_lengths(Stations(middle, width, bend)),
                       AXIS_TURN / np.maximum(np.abs(axis.curvature(chord_s)), 1e-300))  # (no column turning by more)
    lengths = _periodic_graded(chord_s * axis.length, asked, axis.length, options.grading)

    def diameter(s: np.ndarray) -> np.ndarray:
        return np.interp(s, np.concatenate([chord_s, [1.0]]), np.concatenate([lengths, lengths[:1]]))

    start = initial_guess(axis, diameter, max_bubbles=options.max_elements + 1)
    stations = pack_bubbles(axis, diameter, options.settings, periodic=True, initial=start, pinned=False)  # no seam
    x = stations.points  # (n, 2)
    tangent = next_rows(x) - previous_rows(x)
    d = units(np.column_stack([tangent[:, 1], -tangent[:, 0]]))  # the axis normal
    nearest = np.searchsorted(chord_s, stations.s).clip(0, len(chord_s) - 1)
    u1 = _crossings(outer, x, d, s1[nearest])
    u2 = _crossings(inner, x, d, s2[nearest])
    return u1, u2, x, axis


def _slid(ring: RingSides, u1: np.ndarray, u2: np.ndarray, stations: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The columns' ends u1 (n,), u2 (n,) slid along the two wires where that betters the single-layer quads
    (as a strip's are, :func:`~quadlayer_cad.core.smoothing.slide_boundary_nodes`; a node next to where a
    wire's parameter closes slides away from it only)."""
    n = len(u1)
    nodes = np.empty((2 * n, 2))
    nodes[0::2], nodes[1::2] = ring.outer.point(u1), ring.inner.point(u2)
    j = np.arange(n)
    quads = np.column_stack([2 * j, 2 * j + 1, 2 * ((j + 1) % n) + 1, 2 * ((j + 1) % n)])
    if not outer_is_left(stations, nodes[0]):
        quads = quads[:, ::-1]
    third = j % 3
    if n % 3 == 1:
        third[-1] = 1  # the last column touches the first: no two neighbours in one colour
    node_curve = np.tile([0, 1], n)
    colours = node_curve * 3 + np.repeat(third, 2)
    u = np.empty(2 * n)
    u[0::2], u[1::2] = u1, u2
    _, u, _ = slide_boundary_nodes(nodes, quads, [ring.outer, ring.inner], node_curve, u, np.ones(2 * n, bool), colours)
    return u[0::2], u[1::2]


def _periodic_graded(arc: np.ndarray, lengths: np.ndarray, perimeter: float, grading: float) -> np.ndarray:
    """:func:`~quadlayer_cad.core.sizing.graded` round a closed axis: lengths (m,) at arc positions (m,) limited
    across the closure too (the sequence taken three times round)."""
    m = len(arc)
    tripled = graded(np.concatenate([arc - perimeter, arc, arc + perimeter]), np.tile(lengths, 3), grading)
    return tripled[m : 2 * m]


def outer_is_left(stations: np.ndarray, outer_point: np.ndarray) -> bool:
    """Whether the outer wire (through ``outer_point``, the first column's end on it) lies left of the
    direction the stations (n, 2) run round the ring: which way round its quads are numbered."""
    return bool(cross(stations[1 % len(stations)] - stations[0], outer_point - stations[0]) > 0)


def closed_columns(n: int) -> np.ndarray:
    """Indices (n + 1,) of a ring's n columns with the first again at the end: the ring closes there."""
    return np.concatenate([np.arange(n), [0]])


def closing_column_dropped(column: np.ndarray, n: int) -> tuple[np.ndarray, np.ndarray]:
    """The nodes kept (N,) and their new indices (N,) once the nodes of the closing column n (of the column
    numbers (N,) of layers built on :func:`closed_columns`) are made those of column 0."""
    alias = np.arange(len(column))
    alias[column == n] = np.flatnonzero(column == 0)
    return dropped_aliases(alias)


def _periodic_counts(counts: np.ndarray) -> np.ndarray:
    """``stepped_counts`` round a closed ring of columns (n,)."""
    n = len(counts)
    return stepped_counts(np.tile(counts, 3))[n : 2 * n]


def _periodic_middle(u: np.ndarray) -> np.ndarray:
    """Parameters (n,) halfway between u[j] and u[j + 1] round a closed loop (u (n + 1,), wrapping once)."""
    step = np.mod(u[1:] - u[:-1], 1.0)
    step = np.where(step > 0.5, step - 1.0, step)
    return np.mod(u[:-1] + 0.5 * step, 1.0)


def _ring_mesh(ring: RingSides, u1: np.ndarray, u2: np.ndarray, stations: np.ndarray, axis, options: MeshOptions) -> QuadMesh:
    """The layered ring of columns from the outer loop at u1 (n,) to the inner one at u2 (n,), checked."""
    outer, inner = ring.outer, ring.inner
    n = len(u1)
    if options.smooth:
        u1, u2 = _slid(ring, u1, u2, stations)
    row1, row2 = outer.point(u1), inner.point(u2)
    width = norms(row1 - row2)
    counts = _periodic_counts(layer_counts(width, options.width_threshold, options.layers, max(options.max_layers, options.layers)))
    closed = closed_columns(n)
    u2c = u2[closed]
    mid2 = inner.point(_periodic_middle(u2c))
    built = build_layers(row1[closed], row2[closed], counts[closed], mid2, outer_is_left(stations, row1[0]), options.bias, options.toward)
    keep, index = closing_column_dropped(built.column, n)
    nodes, quads = built.nodes[keep], index[built.quads]
    column, layer = built.column[keep], built.layer[keep]
    node_edge = np.full(len(nodes), -1, np.int64)
    node_parameter = np.full(len(nodes), np.nan)
    sets: dict[str, np.ndarray] = {}
    on_columns = column >= 0
    top = counts[np.maximum(column, 0)]
    ids1 = (on_columns & (layer == 0)).nonzero()[0]
    ids2 = np.concatenate([(on_columns & (layer == top)).nonzero()[0], index[built.e_nodes]])
    params2 = np.concatenate([u2[column[(on_columns & (layer == top))]], _periodic_middle(u2c)[built.e_elements]])
    for loop_name, ids, u, curve, edges in (("OUTER", ids1, u1[column[ids1]], outer, ring.outer_edges),
                                            ("INNER", ids2, params2, inner, ring.inner_edges)):
        e, p, masks = edge_tags(curve, edges, u)
        node_edge[ids], node_parameter[ids] = e, p
        sets[loop_name] = sets["GAMMA1" if loop_name == "OUTER" else "GAMMA2"] = ids
        for edge, mask in zip(edges, masks):
            sets[ring.edge_names[edge]] = ids[mask]
    if counts.max() > 1 and options.bias == 1.0 and len(built.templates):  # (as a strip's: round the transitions alone)
        nodes = smooth_interior(nodes, quads, node_edge < 0)
    if len(built.templates):
        nodes = raised_transitions(nodes, quads, built.templates, node_edge, node_parameter,
                                   [(outer, ids1, u1[column[ids1]]), (inner, ids2, params2)])
    check_not_inverted(nodes, quads, "the ring's columns cross there: use a larger size or fewer layers")
    boundary, hole = ring.boundaries()
    check_mesh(nodes, quads, node_edge, node_parameter, boundary, ring.edge_names, holes=[hole])
    return QuadMesh(
        nodes=nodes, quads=quads, node_edge=node_edge, node_parameter=node_parameter,
        element_face=np.zeros(len(quads), np.int64), edge_names=ring.edge_names, face_names=(ring.face_name,),
        node_sets=sets, axis=axis.polyline(), stations=stations, layers=int(counts.max()),
        transition_elements=built.templates, node_column=column, element_column=np.minimum(built.element_column, n - 1),
        element_layer=built.element_layer,
    )
