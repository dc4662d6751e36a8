"""OpenCASCADE faces and edges -> core Curves (shared by the build123d and cadquery front ends).

Each edge is converted once to its exact rational B-spline (``GeomConvert``);
lines, arcs and splines convert without approximation, so every node the core
places on the resulting :class:`BSplineCurve` lies on the CAD edge to rounding.
Where the conversion changes the parametrisation (conics), the CAD parameter of
a node is recovered by projecting it on the edge's own curve; see
:class:`OccEdgeCurve`.
"""

from __future__ import annotations

import numpy as np

from ..core.bspline import BSplineCurve
from ..core.curve import Curve
from ..core.planar import next_rows, norms
from ..core.spline_path import SplinePath
from ..core.tolerance import MODEL_TOLERANCE
from ..errors import GeometryError, NotNarrowError

__all__ = ["OccEdgeCurve", "edge_curves", "outer_edges", "wire_edges_of", "sub_shapes", "edge_loop", "face_frame", "to_plane_coordinates",
           "face_from_wire", "vertex_distance"]

_PLANE_TOLERANCE = 1e-9


def _edge_spline(edge) -> tuple:
    """The exact rational B-spline of a TopoDS_Edge: (knots, poles (n, 3), weights (n,), degree,
    spline range, the edge's own curve, its first and last parameter, its tie-back or None).

    A line is read off its two ends (what GeomConvert would give: degree 1, the edge's own
    parameter, tie-back ("same",)); a circle arc in a plane parallel to XY gets the tie-back
    ("circle", centre, x axis, y axis, radius), an ellipse arc ("ellipse", centre, x axis, y axis, major radius,
    minor radius) (its spline's parameter is not its angle); anything else None (found when first needed)."""
    from OCP.BRep import BRep_Tool
    from OCP.BRepAdaptor import BRepAdaptor_Curve
    from OCP.GeomAbs import GeomAbs_Circle, GeomAbs_Ellipse, GeomAbs_Line

    adaptor = BRepAdaptor_Curve(edge)
    first, last = adaptor.FirstParameter(), adaptor.LastParameter()
    if not last - first > 0:
        raise GeometryError(f"an edge of the face is degenerate: parameter range [{first}, {last}]")
    kind = adaptor.GetType()
    if kind == GeomAbs_Line:
        poles = np.array([adaptor.Value(first).Coord(), adaptor.Value(last).Coord()])
        return np.array([first, first, last, last]), poles, np.ones(2), 1, (first, last), None, first, last, ("same",)
    curve = BRep_Tool.Curve_s(edge, first, last)
    if curve is None:
        raise GeometryError("an edge of the face has no 3D curve")
    spline = _exact_spline(curve, first, last)
    if spline.IsPeriodic():
        spline.SetNotPeriodic()
    n = spline.NbPoles()
    poles = np.array([spline.Pole(i).Coord() for i in range(1, n + 1)])
    weights = np.array([spline.Weight(i) for i in range(1, n + 1)]) if spline.IsRational() else np.ones(n)
    sequence = spline.KnotSequence()
    knots = np.array([sequence.Value(i) for i in range(sequence.Lower(), sequence.Upper() + 1)])
    circle = _circle_in_xy(adaptor.Circle()) if kind == GeomAbs_Circle else None
    tie = ("circle",) + circle if circle is not None else None
    if kind == GeomAbs_Ellipse:
        ellipse = _ellipse_in_xy(adaptor.Ellipse())
        tie = ("ellipse",) + ellipse if ellipse is not None else None
    return knots, poles, weights, spline.Degree(), (spline.FirstParameter(), spline.LastParameter()), curve, first, last, tie


def _exact_spline(curve, first: float, last: float):
    """The B-spline of a Geom_Curve between its parameters first and last: GeomConvert's, exact for lines,
    conics, Bézier and B-spline curves; an offset curve (what ``offset`` and ``offset_2d`` make of a spline)
    has none, so it is approximated to a hundredth of :data:`MODEL_TOLERANCE` of its size, keeping its
    parameter, or GeometryError."""
    from OCP.Geom import Geom_OffsetCurve, Geom_TrimmedCurve
    from OCP.GeomAbs import GeomAbs_C2
    from OCP.GeomConvert import GeomConvert, GeomConvert_ApproxCurve

    trimmed = Geom_TrimmedCurve(curve, first, last)
    basis = curve.BasisCurve() if hasattr(curve, "BasisCurve") and not isinstance(curve, Geom_OffsetCurve) else curve
    if not isinstance(basis, Geom_OffsetCurve):
        return GeomConvert.CurveToBSplineCurve_s(trimmed)
    probe = np.linspace(first, last, 9)
    size = max(np.ptp(np.array([curve.Value(t).Coord() for t in probe]), axis=0).max(), 1e-300)
    approx = GeomConvert_ApproxCurve(trimmed, 0.01 * MODEL_TOLERANCE * size, GeomAbs_C2, 2000, 9)
    if not approx.HasResult() or approx.MaxError() > MODEL_TOLERANCE * size:
        raise GeometryError(f"an offset-curve edge could not be made a B-spline to {MODEL_TOLERANCE:g} of its size "
                            f"(best {approx.MaxError() / size if approx.HasResult() else float('nan'):.3g})")
    return approx.Curve()


class OccEdgeCurve(BSplineCurve):
    """An OCP ``TopoDS_Edge`` as an exact B-spline in its own direction (orientation ignored).

    ``native_parameter`` returns the edge's own curve parameter (BRep_Tool.Curve).
    Use :func:`edge_curves` to convert the edges of a face together (faster).
    """

    def __init__(self, edge, _converted: tuple | None = None):
        knots, poles, weights, degree, u_range, curve, first, last, tie, path = _converted or _converted_edges([edge])[0]
        self._geom, self._first, self._last = curve, first, last
        self.z = float(poles[:, 2].sum()) / len(poles)  # the mean height
        super().__init__(knots, poles[:, :2], degree, weights, u_range, path=path)
        if self.length <= 1e-12:
            raise GeometryError(f"an edge of the face has zero length ({self.length:.3g})")
        self._tie_back = tie

    def _tie(self):
        """How to get the edge's own parameter: ("same",) when the B-spline's parameter is the
        edge's (lines; anything else not a circle is checked at 5 points when first asked),
        ("circle", centre, x axis, y axis, radius) for a circle arc in the XY plane, else ("project",):
        one OCC projection per point."""
        if self._tie_back is None:
            first, last = self._first, self._last
            same = max(abs(self.u_range[0] - first), abs(self.u_range[1] - last)) <= 1e-12 * max(1.0, abs(last))
            self._tie_back = ("same",) if same and self._agrees_at_5_points() else ("project",)
        return self._tie_back

    def _agrees_at_5_points(self) -> bool:
        probe = np.linspace(self._first, self._last, 5)
        own = np.array([[p.X(), p.Y()] for p in (self._geom.Value(t) for t in probe)])
        return float(np.abs(self._point_u(probe) - own).max()) <= MODEL_TOLERANCE * self.length

    def native_parameter(self, s):
        return self.native_from_spline(self.spline_parameter(s))

    def native_from_spline(self, u: np.ndarray, points: np.ndarray | None = None) -> np.ndarray:
        """The edge's own parameter (n,) at B-spline parameters u (n,); ``points`` (n, 2): the
        curve there, if already known (else evaluated when the tie-back needs them)."""
        tie = self._tie()
        if tie[0] == "same":
            return u
        if points is None:
            points = self._point_u(u)
        if tie[0] in ("circle", "ellipse"):  # the (eccentric) angle about the centre, exactly, in [first, last]
            centre, x_axis, y_axis = tie[1:4]
            d = points - centre
            major, minor = (1.0, 1.0) if tie[0] == "circle" else tie[4:6]
            angle = np.arctan2((d @ y_axis) / minor, (d @ x_axis) / major)
            slack = 1e-9 * (self._last - self._first)
            return self._first + np.mod(angle - self._first + slack, 2 * np.pi) - slack
        from OCP.GeomAPI import GeomAPI_ProjectPointOnCurve
        from OCP.gp import gp_Pnt

        out = np.empty(len(u))
        for i, (x, y) in enumerate(points):  # one OCC projection per point
            projector = GeomAPI_ProjectPointOnCurve(gp_Pnt(x, y, self.z), self._geom, self._first, self._last)
            out[i] = projector.LowerDistanceParameter() if projector.NbPoints() else np.nan
        return out


    def native_range(self) -> tuple[float, float]:
        """The edge's own first and last parameter."""
        return self._first, self._last

    def native_form(self) -> tuple | None:
        tie = self._tie_back  # known from the conversion for lines and circles; anything else has no form
        if tie is None:
            return None
        return tie if tie[0] == "circle" else super().native_form() if tie[0] == "same" else None

    def native_point(self, t) -> np.ndarray:
        """Points (n, 2) of the edge at its own parameters t (n,): what :meth:`native_parameter` inverts."""
        t = np.atleast_1d(np.asarray(t, dtype=float))
        tie = self._tie()
        if tie[0] == "same":
            return self._point_u(t)
        if tie[0] == "circle":
            _, centre, x_axis, y_axis, radius = tie
            return centre + radius * (np.cos(t)[:, None] * x_axis + np.sin(t)[:, None] * y_axis)
        if tie[0] == "ellipse":
            _, centre, x_axis, y_axis, major, minor = tie
            return centre + major * np.cos(t)[:, None] * x_axis + minor * np.sin(t)[:, None] * y_axis
        return np.array([[p.X(), p.Y()] for p in map(self._geom.Value, t)]).reshape(len(t), 2)


def _ellipse_in_xy(ellipse) -> tuple | None:
    """Centre (2,), in-plane axes (2,), (2,), major and minor radius of a gp_Elips in a plane parallel to XY, else None."""
    position = ellipse.Position()
    x, y, c = position.XDirection(), position.YDirection(), position.Location()
    if abs(x.Z()) > 1e-12 or abs(y.Z()) > 1e-12:
        return None
    return np.array([c.X(), c.Y()]), np.array([x.X(), x.Y()]), np.array([y.X(), y.Y()]), float(ellipse.MajorRadius()), float(ellipse.MinorRadius())


def _circle_in_xy(circle) -> tuple[np.ndarray, np.ndarray, np.ndarray, float] | None:
    """Centre (2,), in-plane axes (2,), (2,) and radius of a gp_Circ lying in a plane parallel to XY, else None."""
    position = circle.Position()
    x, y, c = position.XDirection(), position.YDirection(), position.Location()
    if abs(x.Z()) > 1e-12 or abs(y.Z()) > 1e-12:
        return None
    return np.array([c.X(), c.Y()]), np.array([x.X(), x.Y()]), np.array([y.X(), y.Y()]), float(circle.Radius())


def face_frame(face) -> tuple[np.ndarray, np.ndarray, np.ndarray] | None:
    """The plane of a planar TopoDS_Face as (origin (3,), x axis (3,), y axis (3,)): the frame its
    surface carries (for a face sketched on a build123d Plane, most often that plane, so its sketch
    coordinates are kept; for a face parallel to XY, the global X and Y axes at its height).
    None for a face in the XY plane itself. GeometryError for a face that is not planar."""
    from OCP.BRepAdaptor import BRepAdaptor_Surface
    from OCP.GeomAbs import GeomAbs_Plane

    surface = BRepAdaptor_Surface(face, False)  # unrestricted: the plane alone, without the face's UV bounds
    if surface.GetType() != GeomAbs_Plane:
        raise GeometryError(f"the face is not planar (its surface is of type {surface.GetType().name}); expected a planar face")
    position = surface.Plane().Position()
    normal, origin = np.array(position.Direction().Coord()), np.array(position.Location().Coord())
    if abs(abs(normal[2]) - 1.0) <= _PLANE_TOLERANCE:
        if abs(origin[2]) <= _PLANE_TOLERANCE * max(1.0, float(np.abs(origin).max())):
            return None
        return np.array([0.0, 0.0, origin[2]]), np.array([1.0, 0.0, 0.0]), np.array([0.0, 1.0, 0.0])
    return origin, np.array(position.XDirection().Coord()), np.array(position.YDirection().Coord())


def to_plane_coordinates(face, frame: tuple[np.ndarray, np.ndarray, np.ndarray]):
    """A copy of ``face`` moved rigidly so that ``frame`` becomes the XY plane (its x, y axes X and Y):
    the same edges in the same order, with the same parameters."""
    from OCP.BRepBuilderAPI import BRepBuilderAPI_Transform
    from OCP.gp import gp_Ax3, gp_Dir, gp_Pnt, gp_Trsf
    from OCP.TopoDS import TopoDS

    origin, x_axis, y_axis = frame
    transform = gp_Trsf()
    transform.SetTransformation(gp_Ax3(gp_Pnt(*origin), gp_Dir(*np.cross(x_axis, y_axis)), gp_Dir(*x_axis)))
    return TopoDS.Face_s(BRepBuilderAPI_Transform(face, transform, True).Shape())


def face_from_wire(wire):
    """A planar TopoDS_Face bounded by a closed TopoDS_Wire."""
    from OCP.BRep import BRep_Tool
    from OCP.BRepBuilderAPI import BRepBuilderAPI_MakeFace
    from OCP.TopExp import TopExp

    if not BRep_Tool.IsClosed_s(wire):
        from OCP.TopoDS import TopoDS_Vertex

        first, last = TopoDS_Vertex(), TopoDS_Vertex()
        TopExp.Vertices_s(wire, first, last)
        a, b = BRep_Tool.Pnt_s(first), BRep_Tool.Pnt_s(last)
        raise GeometryError(
            f"the wire is open: its ends ({a.X():.6g}, {a.Y():.6g}) and ({b.X():.6g}, {b.Y():.6g}) are "
            f"{a.Distance(b):.3g} apart; expected a closed profile"
        )
    maker = BRepBuilderAPI_MakeFace(wire, True)
    if not maker.IsDone():
        raise GeometryError("no planar face can be made from the wire; expected a closed planar profile")
    return maker.Face()


def sub_shapes(shape, kind) -> list:
    """The sub-shapes of ``shape`` of TopAbs type ``kind``, in exploration order."""
    from OCP.TopExp import TopExp_Explorer

    found = []
    explorer = TopExp_Explorer(shape, kind)
    while explorer.More():
        found.append(explorer.Current())
        explorer.Next()
    return found


def wire_edges(wire, face) -> list:
    """The edges (TopoDS_Edge) of one wire of ``face``, in connected order."""
    from OCP.BRepTools import BRepTools_WireExplorer

    edges = []
    walker = BRepTools_WireExplorer(wire, face)
    while walker.More():
        edges.append(walker.Current())
        walker.Next()
    return edges


def hole_count(face) -> int:
    """How many inner wires (holes) the face has."""
    from OCP.TopAbs import TopAbs_WIRE

    return max(len(sub_shapes(face, TopAbs_WIRE)) - 1, 0)


def outer_edges(face) -> list:
    """Edges (TopoDS_Edge) of the face's single outer wire, in connected order."""
    from OCP.BRepTools import BRepTools
    from OCP.TopAbs import TopAbs_WIRE

    wires = len(sub_shapes(face, TopAbs_WIRE))
    if wires == 0:
        raise GeometryError("the face has no boundary wire")
    if wires > 1:
        raise NotNarrowError(
            f"the face has {wires - 1} hole(s); expected a narrow four-sided strip without holes, or a ring (one hole)"
        )
    return wire_edges(BRepTools.OuterWire_s(face), face)


def wire_edges_of(face) -> list[list]:
    """Edges (TopoDS_Edge) of each wire of the face, each in connected order: the outer wire's, then each hole's."""
    from OCP.BRepTools import BRepTools
    from OCP.TopAbs import TopAbs_WIRE
    from OCP.TopoDS import TopoDS

    outer = BRepTools.OuterWire_s(face)
    inner = [TopoDS.Wire_s(w) for w in sub_shapes(face, TopAbs_WIRE) if not w.IsSame(outer)]
    return [wire_edges(w, face) for w in [outer] + inner]


def ring_edges(face) -> tuple[list, list]:
    """Edges (TopoDS_Edge) of the outer wire and of the one inner wire of a face with one hole, each in connected order."""
    wires = wire_edges_of(face)
    if len(wires) != 2:
        raise NotNarrowError(
            f"the face has {len(wires) - 1} hole(s); a ring is a face with one hole (faces with more are meshed where they branch)"
        )
    return wires[0], wires[1]


def _homogeneous(poles: np.ndarray, weights: np.ndarray) -> np.ndarray:
    """Homogeneous control points (w x, w y, w) (n, 3) of poles (n, 3) with weights (n,)."""
    out = poles * weights[:, None]
    out[:, 2] = weights
    return out


def _converted_edges(edges) -> list[tuple]:
    """:func:`_edge_spline` of each edge with its SplinePath appended, all measured in one go."""
    converted = []
    for k, edge in enumerate(edges):
        try:
            converted.append(_edge_spline(edge))
        except GeometryError as exc:
            raise GeometryError(f"edge {k} of the outer wire: {exc}") from None
    splines = [(knots, _homogeneous(poles, weights), degree, u_range) for knots, poles, weights, degree, u_range, *_ in converted]
    try:
        paths = SplinePath.from_bsplines(splines)
    except GeometryError as exc:
        raise GeometryError(f"an edge of the outer wire: {exc}") from None
    return [c + (path,) for c, path in zip(converted, paths)]


def edge_curves(edges) -> list[OccEdgeCurve]:
    """The OccEdgeCurve of each TopoDS_Edge, converted and measured together."""
    curves = []
    for k, converted in enumerate(_converted_edges(edges)):
        try:
            curves.append(OccEdgeCurve(edges[k], converted))
        except GeometryError as exc:
            raise GeometryError(f"edge {k} of the outer wire: {exc}") from None
    return curves


def edge_loop(edges) -> list[Curve]:
    """Curves of the wire's edges, each running along the wire (reversed edges flipped); GeometryError where they do not
    join end to end round it (an invalid face: a wire open, or its edges out of order)."""
    from OCP.TopAbs import TopAbs_REVERSED

    curves = [c.reversed() if e.Orientation() == TopAbs_REVERSED else c for c, e in zip(edge_curves(edges), edges)]
    ends = np.array([c.ends()[0] for c in curves])  # (m, 2, 2): each curve's start and end
    gaps = norms(ends[:, 1] - next_rows(ends[:, 0]))
    tolerance = 1e-7 * sum(c.length for c in curves)
    if (gaps > tolerance).any():
        k = int(np.argmax(gaps))
        (x0, y0), (x1, y1) = ends[k, 1], ends[(k + 1) % len(curves), 0]
        raise GeometryError(
            f"a wire of the face is not one closed loop: its edge {k} ends at ({x0:.6g}, {y0:.6g}), {gaps[k]:.3g} from where "
            f"the next one starts ({x1:.6g}, {y1:.6g}); expected edges joined end to end round each wire (the face is not "
            "valid: see its is_valid, or make it again, e.g. with make_face from a closed wire)"
        )
    return curves


def vertex_distance(edge, points: np.ndarray, z: float = 0.0) -> np.ndarray:
    """Distances (n,) from points (n, 2) at height z to a TopoDS_Edge, computed by OCC itself."""
    from OCP.BRepBuilderAPI import BRepBuilderAPI_MakeVertex
    from OCP.BRepExtrema import BRepExtrema_DistShapeShape
    from OCP.gp import gp_Pnt

    out = np.empty(len(points))
    for i, (x, y) in enumerate(np.asarray(points, dtype=float)):
        vertex = BRepBuilderAPI_MakeVertex(gp_Pnt(x, y, z)).Vertex()
        out[i] = BRepExtrema_DistShapeShape(vertex, edge).Value()
    return out

