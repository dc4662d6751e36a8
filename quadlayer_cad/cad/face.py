"""mesh_face and mesh_faces: CAD faces in, layered Quad-Layer meshes out (checked against the faces).

Accepts a build123d Face / Sketch / closed Wire, a cadquery Face / Workplane /
Sketch, or a raw OCP TopoDS shape. All of them become one ``TopoDS_Face`` and
go through the same OCP path: outer wire -> exact edge curves -> ends found
(or given) -> Γ1, Γ2 -> the core pipeline. Edge k of the mesh (``EDGE_k``, node
set of the same name) is the k-th edge of the outer wire as :func:`face_edges`
returns them.
"""

from __future__ import annotations

import functools
import warnings
from dataclasses import replace
from typing import Callable, Sequence

import numpy as np

from ..core.branching import face_decomposition, mesh_branching
from ..core.laminate import mesh_stack
from ..core.layers import Toward
from ..core.mesh import QuadMesh
from ..core.options import STACK_OPTIONS, MeshOptions, with_options
from ..core.quality import scaled_jacobian
from ..core.ring import RingSides, mesh_ring
from ..core.ring_stack import mesh_ring_stack
from ..core.second_order import check_second_order, midside_nodes
from ..core.short_edges import POOR, short_edges_at_poor_elements
from ..core.sides import StripSides, sides_from_loop
from ..core.sizing import SizeLike
from ..core.strip import mesh_sides
from ..errors import (
    BranchingError,
    GeometryError,
    InvertedElementError,
    MeshCheckError,
    NotNarrowError,
    OptionError,
    QuadLayerError,
    QuadLayerWarning,
    TaperedError,
)
from .occ import edge_loop, face_frame, face_from_wire, hole_count, outer_edges, ring_edges, sub_shapes, to_plane_coordinates, wire_edges_of

__all__ = ["mesh_face", "mesh_faces", "axis_graph", "face_loops", "face_sides", "ring_sides", "face_in_plane", "to_topods_face", "face_edges", "pick_face"]


def _shape_of(obj):
    module = type(obj).__module__.split(".")[0]
    if module == "build123d":
        from .build123d import to_shape

        return to_shape(obj)
    if module == "cadquery":
        from .cadquery import to_shape

        return to_shape(obj)
    if module == "OCP":
        return obj
    wrapped = getattr(obj, "wrapped", None)
    if wrapped is not None:
        return wrapped
    raise GeometryError(
        f"cannot mesh an object of type {type(obj).__name__}; expected a build123d or cadquery Face, "
        "Sketch, Workplane or closed Wire, or an OCP TopoDS_Face"
    )


def to_topods_face(obj):
    """The single TopoDS_Face of a CAD object (a closed wire becomes a planar face)."""
    from OCP.TopAbs import TopAbs_EDGE, TopAbs_FACE, TopAbs_WIRE
    from OCP.TopoDS import TopoDS

    shape = _shape_of(obj)
    if shape is None or shape.IsNull():
        raise GeometryError("the shape is empty; expected one planar face")
    faces = sub_shapes(shape, TopAbs_FACE)
    if len(faces) == 1:
        return TopoDS.Face_s(faces[0])
    if len(faces) > 1:
        raise GeometryError(
            f"the shape holds {len(faces)} faces; expected exactly one: pick one with ql.pick_face(shape, i) "
            f"(or quadlayer mesh --face I), i from 0 to {len(faces) - 1}"
        )
    wires = sub_shapes(shape, TopAbs_WIRE)
    if len(wires) == 1:
        return face_from_wire(TopoDS.Wire_s(wires[0]))
    if not wires and sub_shapes(shape, TopAbs_EDGE):
        raise GeometryError("the shape holds loose edges and no wire; expected a face or a closed wire")
    raise GeometryError(f"the shape holds no face and {len(wires)} wires; expected one face or one closed wire")


def pick_face(obj, index: int | None):
    """Face ``index`` (from 0) of a CAD object holding several (a STEP file's shape, a Sketch), as an
    OCP TopoDS_Face; the object itself when ``index`` is None."""
    from OCP.TopAbs import TopAbs_FACE
    from OCP.TopoDS import TopoDS

    if index is None:
        return obj
    faces = sub_shapes(_shape_of(obj), TopAbs_FACE)
    if isinstance(index, bool) or not isinstance(index, int) or not 0 <= index < len(faces):
        raise OptionError(f"face {index!r} is out of range: the shape holds {len(faces)} face(s), 0 to {len(faces) - 1}")
    return TopoDS.Face_s(faces[index])


def face_edges(face) -> list:
    """The edges (TopoDS_Edge) of a face, in the order the mesh numbers them: the outer wire's, then (a face
    with holes: a ring, a frame) each inner wire's."""
    return [edge for wire in wire_edges_of(to_topods_face(face)) for edge in wire]


def _end_positions(edges: list, ends: Sequence) -> tuple:
    """The loop positions of the ends a user gave: each end an edge index, an edge, or a tuple of
    them (an end of several consecutive edges)."""
    if isinstance(ends, (str, bytes)) or not hasattr(ends, "__len__") or len(ends) != 2:
        raise OptionError(f"ends must name two ends (edges, edge indices, or tuples of them); got {ends!r:.60}")
    return tuple(tuple(_edge_position(edges, e) for e in end) if isinstance(end, (list, tuple)) else _edge_position(edges, end)
                 for end in ends)


def _edge_position(edges: list, end) -> int:
    """The position in ``edges`` of an end edge given as an index or as the edge itself."""
    if isinstance(end, (int, np.integer)) and not isinstance(end, bool):
        if not 0 <= end < len(edges):
            raise OptionError(f"end edge index {end} is out of range; the outer wire has {len(edges)} edges (0 to {len(edges) - 1})")
        return int(end)
    try:
        target = _shape_of(end)
    except GeometryError:
        raise OptionError(f"an end in ends= must be an edge or an edge index; got {type(end).__name__}") from None
    match = [k for k, e in enumerate(edges) if e.IsSame(target)]
    if not match:
        raise OptionError("an end edge given in ends= is not an edge of the face's outer wire; give edges of ql.face_edges(face), or their indices")
    return match[0]


def mesh_face(face, size: SizeLike, *, ends: Sequence | None = None, name: str = "FACE", **options) -> QuadMesh:
    """Quad-Layer mesh of a planar, narrow, four-sided face, checked against the face before it is returned.

    ``size``: element length d(x) (a number, a SizeField such as ``ql.UniformAspect(1.0)``, or a
    callable on (n, 2) points). ``ends``: optionally the two short sides Π1, Π2, as edges or as
    indices into :func:`face_edges`, an end of several consecutive edges as a tuple of them; by
    default they are found (see :mod:`quadlayer_cad.core.sides`).
    ``name``: the face's element set name.
    A face in any plane is meshed in its own plane's 2D coordinates; ``mesh.frame`` says which,
    and ``mesh.write`` puts the nodes back in model coordinates (``local=True``: the 2D ones).
    Raises NotNarrowError when the face is not a narrow strip (BranchingError where it branches),
    GeometryError for non-planar faces or faces with holes,
    MeshCheckError if a mesh would not cover the face, OptionError for a bad option.
    """
    checked = MeshOptions.from_keywords(options, "mesh_face")
    _check_name(name, "name")
    topods = to_topods_face(face)
    mesh = _first_order(face, topods, size, ends, name, checked)
    _warn_of_short_edges(mesh, topods)
    return mesh if checked.order == 1 else _second_order(mesh, topods)


def _warn_of_short_edges(mesh: QuadMesh, topods) -> None:
    """A QuadLayerWarning where a face edge far shorter than the elements forces a poor one
    (:mod:`quadlayer_cad.core.short_edges`); the face's curves are made only where an element is poor."""
    quality = scaled_jacobian(mesh.nodes, mesh.quads)
    if quality.min() >= POOR:
        return
    local, _ = face_in_plane(topods)
    curves = [c for edges in wire_edges_of(local) for c in edge_loop(edges)]
    short = short_edges_at_poor_elements(mesh.nodes, mesh.quads, curves, quality)
    if short:
        e = short[0]
        where = "" if mesh.frame is None else " (in the face's own plane, mesh.frame)"
        more = f" ({len(short) - 1} more such edge(s))" if len(short) > 1 else ""
        warnings.warn(QuadLayerWarning(
            f"the face's edge from ({e.start[0]:.6g}, {e.start[1]:.6g}) to ({e.end[0]:.6g}, {e.end[1]:.6g}){where} is {e.length:.3g} long, "
            f"{e.element_length / e.length:.3g} times shorter than the element beside it ({e.element_length:.3g}){more}: every face "
            f"vertex is a node, so that element is poor (scaled Jacobian {e.quality:.3g}). Line up the shapes the face was drawn "
            "from, or take the edge out of the CAD model"), stacklevel=3)


def _second_order(mesh: QuadMesh, topods) -> QuadMesh:
    """``mesh`` with a midside node on every side, on the face's exact edges along its boundary, checked at the
    Gauss points (:mod:`quadlayer_cad.core.second_order`)."""
    local, _ = face_in_plane(topods)
    loops = [edge_loop(edges) for edges in wire_edges_of(local)]
    starts = np.cumsum([0] + [len(curves) for curves in loops])
    midside = midside_nodes(mesh.nodes, mesh.quads, loops, [list(range(a, b)) for a, b in zip(starts[:-1], starts[1:])])
    check_second_order(mesh.nodes[mesh.quads], midside.points[midside.of_element])
    return replace(mesh, midside=midside)


def _first_order(face, topods, size: SizeLike, ends, name: str, checked: MeshOptions) -> QuadMesh:
    """:func:`mesh_face`'s 4-node mesh."""
    if hole_count(topods):
        if ends is not None:
            raise OptionError("ends= names a strip's two short ends; a face with holes has none")
        if hole_count(topods) > 1:  # a frame, a ladder, a wheel with spokes: only as a network of arms
            refused = (f"the face has {hole_count(topods)} holes; a face with more than one is meshed only where its pieces "
                       "are narrow arms between branch points (a frame, a wheel with spokes)")
            try:
                branching = _mesh_if_branching(topods, size, checked, name, BranchingError(refused))
            except BranchingError as exc:
                raise BranchingError(f"{refused}; here {exc}") from None
            if not isinstance(branching, QuadMesh):
                raise NotNarrowError(refused)
            return branching
        try:
            mesh = _mesh_ring(topods, size, checked, name)
        except NotNarrowError:  # a ring with branches (a seal's bulb with fins)?
            refused = ("the face has 1 hole and branches (a ring with fins, arms crossing round a hole); it is meshed where its "
                       "pieces are narrow arms between branch points")
            try:  # (where it branches, why its pieces did not mesh says more than that it is no ring)
                branching = _mesh_if_branching(topods, size, checked, name, BranchingError(refused))
            except BranchingError as branched:
                raise BranchingError(f"{refused}; here {branched}") from None
            if not isinstance(branching, QuadMesh):
                raise
            return branching
        if checked.cuts:
            raise OptionError("cuts= moves the cuts of a face that branches; this face is one ring and has none")
        return mesh
    local, frame = face_in_plane(topods)
    curves = edge_loop(outer_edges(local))  # converted once, for the strip and, if it branches, the pieces
    sides = None
    try:
        sides, _ = _sides(face, ends, name, frame, curves)
        looked = ends is not None  # (the advice's larger sizes, and whether it branches at a sharp corner, only if no branching)
        mesh = mesh_sides(sides, size, checked, advise=looked, look_for_branches=looked)
    except (NotNarrowError, InvertedElementError, MeshCheckError) as exc:
        if ends is not None:
            raise
        strip_error = functools.cache(functools.partial(_looked_for_branches, exc, sides, size, checked))  # (asked at most once)
        branching = _mesh_if_branching(topods, size, checked, name, strip_error, [curves], frame)  # a face that branches is no one strip
        if isinstance(branching, QuadMesh):
            return branching
        exc = strip_error()
        if isinstance(exc, BranchingError):
            raise exc from None
        if sides is not None and type(exc) is NotNarrowError:  # a step no block of the branching face took: its corners as lone corners
            try:
                mesh = mesh_sides(sides, size, checked, advise=False, steps_too=True)
                return mesh if frame is None else replace(mesh, frame=frame)
            except NotNarrowError:
                pass
        if branching is None and (blob := _blob_at_an_end(topods, size, checked, name, curves, frame)) is not None:
            return blob  # (no branch point, no piece wide at hub_ratio: a blob at an arm's end, a bulb flat's bulb)
        if sides is None:
            raise exc from None
        if isinstance(exc, InvertedElementError):  # one strip after all: say which larger size meshes, if one does
            try:
                mesh_sides(sides, size, checked)
            except InvertedElementError as advised:
                exc = advised
        raise type(exc)(f"{exc}. {_ends_taken(sides) if branching is None else _branches_too(exc, branching)}") from None
    mesh = mesh if frame is None else replace(mesh, frame=frame)
    if ends is None:  # (a poor strip round corners of a face that steps or branches: its pieces', if better)
        mesh = _better_in_pieces(mesh, topods, size, checked, name, curves, frame)
    if checked.cuts and len(mesh.element_sets) == 1:
        raise OptionError("cuts= moves the cuts of a face that branches; this face is one strip and has none")
    return mesh


BLOB_RATIOS = (2.0, 1.5)
"""A face that is no strip and has no branch point nor a piece wide at the default ``hub_ratio`` is tried once more with
each of these in turn: a bulb flat's bulb, a disc 2-3 times as wide as the bar it ends, is a patch at 2 or 1.5 (at 3 it
was refused as no narrow strip, its ends the bar's foot and the bulb's arc)."""


def _blob_at_an_end(topods, size: SizeLike, options: MeshOptions, name: str, curves: list, frame) -> QuadMesh | None:
    """The face meshed piece by piece with ``hub_ratio`` the first of BLOB_RATIOS that finds a wide piece and meshes, where
    the user left it at its default (else None; a QuadLayerError there leaves the strip's error to be told)."""
    if options.hub_ratio != MeshOptions().hub_ratio:
        return None
    for ratio in BLOB_RATIOS:
        if (blob := _in_pieces(topods, size, replace(options, hub_ratio=ratio), name, curves, frame)) is not None:
            return blob
    return None


def _in_pieces(topods, size: SizeLike, options: MeshOptions, name: str, curves: list, frame) -> QuadMesh | None:
    """The face meshed piece by piece (:func:`_mesh_if_branching`, its outer wire's ``curves`` in its plane, that plane's
    ``frame``), or None where it has no pieces or meshing them raises any QuadLayerError (an element inverted, a size
    field's count): a second try's, where the strip's mesh or error stands."""
    try:
        pieces = _mesh_if_branching(topods, size, options, name, NotNarrowError("a second try"), [curves], frame)
    except QuadLayerError:
        return None
    return pieces if isinstance(pieces, QuadMesh) else None


PIECES_BELOW = 0.68
"""A strip mesh whose worst element is below this (a sharp bend's 0.707) is compared with the face's mesh piece by piece."""


def _better_in_pieces(strip: QuadMesh, topods, size: SizeLike, options: MeshOptions, name: str, curves: list, frame) -> QuadMesh:
    """The strip mesh of a face, or, where its worst element is below PIECES_BELOW, the face's mesh piece by piece
    (:func:`_mesh_if_branching`) if the face steps or branches and that mesh's worst element is better: a welded lap
    joint met the strip pipeline's lone corners at its welds at one overlap (0.35 and 0.66), and meshes at 0.92 in pieces."""
    worst = float(scaled_jacobian(strip.nodes, strip.quads).min())
    if worst >= PIECES_BELOW:
        return strip
    pieces = _in_pieces(topods, size, options, name, curves, frame)  # (where it fails, the strip stands)
    if pieces is not None and float(scaled_jacobian(pieces.nodes, pieces.quads).min()) > worst:
        return pieces
    return strip


def _branches_too(exc: Exception, branching: NotNarrowError) -> str:
    """What to tell a user whose face, refused as a strip (``exc``), branches, and was refused as a branching face too
    (``branching``): not which ends were taken (a face that branches is cut into arms, each with its own)."""
    if str(branching) == str(exc):
        return "The face branches: cut into arms at its branch points, it was refused for the same reason, in one of its arms"
    return f"The face branches, and cut into arms at its branch points it was refused too: {branching}"


def _looked_for_branches(exc: Exception, sides: StripSides | None, size: SizeLike, options: MeshOptions) -> Exception:
    """The strip pipeline's error ``exc`` as it is where it looks whether the face branches at a sharp corner (a
    BranchingError then): mesh_sides asked again, where it said only that a long side has a corner no bend's."""
    if sides is None or not isinstance(exc, NotNarrowError) or isinstance(exc, BranchingError):
        return exc
    try:
        mesh_sides(sides, size, options, advise=False)
    except NotNarrowError as looked:
        return looked
    return exc


def _mesh_if_branching(topods, size: SizeLike, options: MeshOptions, name: str, refused: Exception | Callable[[], Exception],
                       loops: list | None = None, frame=None) -> QuadMesh | NotNarrowError | None:
    """The mesh of a face that branches (:mod:`quadlayer_cad.core.branching`), or None if it does not branch.
    Where it branches but cannot be cut into arms, BranchingError saying why if ``refused`` (the strip
    pipeline's error, or a function that gives it: asked only then) said it branches, else TaperedError where a piece
    of it tapers to a point (a hook's barb: the strip pipeline's error would not say so); else the branching pipeline's
    NotNarrowError, returned (the strip's error says more, but not that the face branches). ``loops``: its wires'
    curves in its plane (the outer one's, then the hole's) and ``frame`` that plane's, if already made."""
    if loops is None:
        local, frame = face_in_plane(topods)
        loops = [edge_loop(edges) for edges in wire_edges_of(local)]
    starts = np.cumsum([0] + [len(curves) for curves in loops])
    names = tuple(f"EDGE_{k}" for k in range(int(starts[-1])))
    try:
        decomposition = face_decomposition(loops, options.hub_ratio)
        if not decomposition.junctions and not decomposition.patches:
            return None
        mesh = mesh_branching(loops, [range(a, b) for a, b in zip(starts[:-1], starts[1:])], names, size, options, name, decomposition)
    except NotNarrowError as exc:
        if isinstance(refused() if callable(refused) else refused, BranchingError):
            raise BranchingError(str(exc)) from None
        if isinstance(exc, TaperedError):  # (a piece beyond a branch point tapers to a point, a hook's barb: that, not the strip's error)
            raise TaperedError(str(exc)) from None
        if type(exc) is BranchingError:  # (it branches, at points too close together to cut between: that, not a corner's advice)
            raise BranchingError(str(exc)) from None
        return exc
    return mesh if frame is None else replace(mesh, frame=frame)


def face_loops(face, spacing: float) -> list[np.ndarray]:
    """The wires of a face (the outer one first, then its holes) as closed polygons (n, 2) through points
    of its exact edges about ``spacing`` apart (the first point not repeated), in the face's own plane."""
    from OCP.BRepTools import BRepTools
    from OCP.TopAbs import TopAbs_WIRE
    from OCP.TopoDS import TopoDS

    from .occ import sub_shapes, wire_edges

    local, _ = face_in_plane(to_topods_face(face))
    outer = BRepTools.OuterWire_s(local)
    wires = [outer] + [TopoDS.Wire_s(w) for w in sub_shapes(local, TopAbs_WIRE) if not w.IsSame(outer)]
    loops = []
    for wire in wires:
        curves = edge_loop(wire_edges(wire, local))
        loops.append(np.concatenate([c.point(np.linspace(0.0, 1.0, max(2, int(np.ceil(c.length / spacing))) + 1))[:-1] for c in curves]))
    return loops


def axis_graph(face, spacing: float):
    """The chordal axis of a whole face as a graph (:class:`~quadlayer_cad.core.axis_graph.AxisGraph`: branch
    points, arm tips, arms), read from the constrained Delaunay triangulation of its wires sampled about
    ``spacing`` apart (a third of the narrowest width resolves it; :func:`face_loops`), in the face's own
    plane: where :func:`mesh_face` cuts a face that branches (a T, a Y, an I-beam) into arms."""
    from ..core.axis_graph import loops_graph

    return loops_graph(face_loops(face, spacing))[0]


def _check_name(name, option: str) -> None:
    """An element set name: a non-empty string (the mesh files name sets by it)."""
    if not isinstance(name, str) or not name.strip():
        raise OptionError(f"{option} must be a non-empty string naming the face's element set; got {name!r}")


def _ends_taken(sides: StripSides) -> str:
    """What to tell a user whose face failed with ends that were guessed: which they were, how to choose others."""
    described = []
    for end in (1, 2):
        p = sides.end_curve(end).ends()[0]
        names = " + ".join(sides.edge_names[e] for e in sides.end_edges(end))
        described.append(f"{names} (from ({p[0][0]:.6g}, {p[0][1]:.6g}) to ({p[1][0]:.6g}, {p[1][1]:.6g}))")
    return (
        f"The short ends were taken to be {described[0]} and {described[1]}; if the strip's ends are other "
        "edges, give them: ends=(i, j), indices into ql.face_edges(face) (EDGE_i is edge i), or the edges themselves; "
        "an end of several edges as a tuple, ends=((i, k), j)"
    )


def face_sides(face, ends: Sequence | None = None, name: str = "FACE") -> StripSides:
    """Γ1, Γ2 and the edge tags of a narrow face, as :func:`mesh_face` sees them (in the face's own
    plane coordinates, see :func:`face_in_plane`)."""
    return _sides(face, ends, name)[0]


_OWN = object()  #: face_in_plane's default: the face's own plane


def face_in_plane(face, frame=_OWN):
    """The TopoDS_Face of ``face`` moved into the XY plane, and the frame it came from.

    A face in any plane is meshed in its own 2D coordinates: the frame (origin (3,), x axis (3,),
    y axis (3,)) is the plane's (:func:`~quadlayer_cad.cad.occ.face_frame`), None for a face
    already in the XY plane. Give ``frame`` (None: the XY plane) to move the face by another
    face's frame, as the plies of a stack are; GeometryError if it does not lie in that plane.
    """
    topods = to_topods_face(face)
    own = frame is _OWN
    if own:
        frame = face_frame(topods)
    local = topods if frame is None else to_plane_coordinates(topods, frame)
    if not own and face_frame(local) is not None:  # moved by its own frame, a face is in the XY plane
        raise GeometryError("the faces do not lie in one plane; expected the plies of a stack in the same plane")
    return local, frame


def ring_sides(face, name: str = "FACE") -> RingSides:
    """The two wires of a face with one hole (in its own plane's coordinates), as the ring mesher takes them;
    edge k is :func:`face_edges` ``(face)[k]``: the outer wire's first, then the inner wire's."""
    return _ring_sides(to_topods_face(face), name)[0]


def _ring_sides(topods, name: str, frame=_OWN) -> tuple[RingSides, tuple | None]:
    local, frame = face_in_plane(topods, frame)
    outer, inner = ring_edges(local)
    names = tuple(f"EDGE_{k}" for k in range(len(outer) + len(inner)))
    return RingSides.from_loops(edge_loop(outer), edge_loop(inner), range(len(outer)), range(len(outer), len(names)), names, name), frame


def _mesh_ring(topods, size: SizeLike, options: MeshOptions, name: str) -> QuadMesh:
    """The mesh of a face with one hole, as a closed strip (:mod:`quadlayer_cad.core.ring`), in its own plane."""
    ring, frame = _ring_sides(topods, name)
    wall = {Toward.INNER: Toward.GAMMA2, Toward.OUTER: Toward.GAMMA1}  # a ring's GAMMA2 is its hole's wire, INNER
    mesh = mesh_ring(ring, size, options.but(toward=wall.get(options.toward, options.toward)))
    return mesh if frame is None else replace(mesh, frame=frame)


def _sides(face, ends: Sequence | None, name: str, frame=_OWN, curves: list | None = None) -> tuple[StripSides, tuple | None]:
    """The face's StripSides in its plane's coordinates, and that plane's frame (see :func:`face_in_plane`);
    ``curves``: its outer wire's curves in the plane of ``frame`` (:func:`~quadlayer_cad.cad.occ.edge_loop`), if
    already made."""
    topods = to_topods_face(face)
    positions = None if ends is None else _end_positions(outer_edges(topods), ends)  # edges given as the face's own
    if curves is None:
        local, frame = face_in_plane(topods, frame)
        curves = edge_loop(outer_edges(local))
    names = tuple(f"EDGE_{k}" for k in range(len(curves)))
    return sides_from_loop(curves, list(range(len(curves))), names, positions, face_name=name), frame


def mesh_faces(faces: Sequence, size: SizeLike, *, names: Sequence[str] | None = None, **options) -> QuadMesh:
    """One conforming mesh of a stack of narrow faces sharing long sides (tire plies, a coating).

    ``names``: element set name per face (default FACE_0, FACE_1, ...); edge k
    of face i is named ``<name>_EDGE_k``, so a shared edge has a node set under
    both faces' names, holding the same (shared) nodes. ``layers`` applies to
    each ply; each ply's elements are checked against its own face.
    """
    checked = MeshOptions.from_keywords(options, "mesh_faces", STACK_OPTIONS)
    if isinstance(faces, (str, bytes)) or not hasattr(faces, "__iter__"):
        raise GeometryError(f"mesh_faces takes a list of faces (the plies of a stack); got {type(faces).__name__}")
    faces = list(faces)
    if len(faces) < 2:
        raise GeometryError(f"mesh_faces needs a stack of at least two faces; got {len(faces)} (use mesh_face for one)")
    names = list(names) if names is not None else [f"FACE_{i}" for i in range(len(faces))]
    if len(names) != len(faces):
        raise OptionError(f"got {len(names)} names for {len(faces)} faces")
    for each in names:
        _check_name(each, "names")
    plies, edge_names = [], []
    frame = face_in_plane(faces[0])[1]
    if all(hole_count(to_topods_face(face)) == 1 for face in faces):  # a stack of rings: a coated tube
        for face, name in zip(faces, names):
            ring, _ = _ring_sides(to_topods_face(face), name, frame)
            shift = len(edge_names)
            edge_names += [f"{name}_{edge}" for edge in ring.edge_names]
            plies.append(replace(ring, outer_edges=tuple(e + shift for e in ring.outer_edges),
                                 inner_edges=tuple(e + shift for e in ring.inner_edges)))
        mesh = mesh_ring_stack([replace(ply, edge_names=tuple(edge_names)) for ply in plies], size, checked)
        return replace(mesh, frame=frame, edge_face=_edge_faces(mesh, [len(ply.edge_names) for ply in plies]))
    for face, name in zip(faces, names):
        sides, _ = _sides(face, None, name, frame)
        shift = len(edge_names)
        edge_names += [f"{name}_{edge}" for edge in sides.edge_names]
        plies.append(replace(
            sides,
            gamma1_edges=tuple(e + shift for e in sides.gamma1_edges),
            gamma2_edges=tuple(e + shift for e in sides.gamma2_edges),
            pi1_edges=tuple(e + shift for e in sides.pi1_edges),
            pi2_edges=tuple(e + shift for e in sides.pi2_edges),
        ))
    counts = [len(ply.edge_names) for ply in plies]
    plies = [replace(ply, edge_names=tuple(edge_names)) for ply in plies]
    mesh = mesh_stack(plies, size, checked)
    return replace(mesh, frame=frame, edge_face=_edge_faces(mesh, counts))


def _edge_faces(mesh: QuadMesh, counts: list[int]) -> np.ndarray:
    """Each edge's ply (E,), the plies having ``counts`` edges each, numbered in order: an edge between two plies has a
    surface on each, its own ply's element sides (:func:`~quadlayer_cad.core.surfaces.mesh_surfaces`)."""
    return np.repeat(np.arange(len(counts)), counts)


with_options(mesh_face)
with_options(mesh_faces, STACK_OPTIONS)
