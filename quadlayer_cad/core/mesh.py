"""QuadMesh: the result, immutable arrays plus the tags that tie it back to the geometry.

Local node order of a quad (counter-clockwise)::

    3 --------- 2
    |           |
    |           |
    0 --------- 1

Tie-back: ``node_edge[i]`` is the index of the boundary edge (a CAD edge for
:func:`~quadlayer_cad.mesh_face`) that node i lies on, -1 for an interior node;
``node_parameter[i]`` is the node's parameter on that edge (the CAD edge's own
parameter). A corner node belongs to two edges; ``node_sets`` lists every node
of each edge, corners included. ``element_face[m]`` is the face tag of element m.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import cached_property
from os import PathLike
from types import MappingProxyType
from typing import TYPE_CHECKING, Mapping

import numpy as np

from ..errors import GeometryError
from .quality import angles, aspect_ratio, quality_summary, scaled_jacobian, skew
from .surfaces import mesh_surfaces

if TYPE_CHECKING:
    from .second_order import Midside
    from .solid_mesh import SolidMesh

__all__ = ["QuadMesh"]


def _frozen(a: np.ndarray, dtype) -> np.ndarray:
    a = np.array(a, dtype=dtype)
    a.setflags(write=False)
    return a


@dataclass(frozen=True, eq=False)
class QuadMesh:
    """A conforming quadrilateral mesh of one or more faces.

    nodes (N, 2) float64; quads (M, 4) int64 counter-clockwise;
    node_edge (N,) int64; node_parameter (N,) float64 (NaN for interior nodes);
    element_face (M,) int64; edge_names[k] names edge k; face_names[f] names face f;
    node_sets: name -> node indices; axis (K, 2): the chordal axis polyline;
    stations (S, 2): the axis bubble centres; boundary_bubbles (B, 2): stage-1 nodes;
    layers: the most elements any column has across it (nodes are numbered column by column);
    node_column (N,): each node's column, -1 for a transition template's own nodes;
    element_column (M,): the gap between columns j and j + 1 each element lies in;
    element_layer (M,): its layer there, 0 at Γ1; transition_elements: indices of the quads of
    transition templates (see :mod:`quadlayer_cad.core.layers`); frame: the plane
    the nodes are 2D coordinates in, (origin (3,), x axis (3,), y axis (3,)), so that
    node (x, y) is the model point origin + x X + y Y; None for the XY plane;
    piece_sets: name -> element indices of each piece of a face meshed piece by piece where it branches
    (``FACE_ARM_0``, ``FACE_JUNCTION_0``, ...), element sets beside the faces'; midside: a second-order mesh's
    midside nodes (:class:`~quadlayer_cad.core.second_order.Midside`), None for 4-node quads; edge_face (E,): the
    face each edge bounds where the mesh is of several faces (a stack of plies; -1: the edge is on the outside), so
    that an edge between two plies has a surface on each: its own ply's element sides.
    """

    nodes: np.ndarray
    quads: np.ndarray
    node_edge: np.ndarray
    node_parameter: np.ndarray
    element_face: np.ndarray
    edge_names: tuple[str, ...] = ()
    face_names: tuple[str, ...] = ("FACE",)
    node_sets: Mapping[str, np.ndarray] = field(default_factory=dict)
    axis: np.ndarray | None = None
    stations: np.ndarray | None = None
    boundary_bubbles: np.ndarray | None = None
    layers: int = 1
    transition_elements: np.ndarray = field(default_factory=lambda: np.zeros(0, np.int64))
    frame: tuple | None = None
    node_column: np.ndarray | None = None
    element_column: np.ndarray | None = None
    element_layer: np.ndarray | None = None
    piece_sets: Mapping[str, np.ndarray] = field(default_factory=dict)
    midside: "Midside | None" = None
    edge_face: np.ndarray | None = None

    def __post_init__(self) -> None:
        setter = object.__setattr__
        setter(self, "nodes", _frozen(self.nodes, np.float64))
        setter(self, "quads", _frozen(self.quads, np.int64))
        setter(self, "node_edge", _frozen(self.node_edge, np.int64))
        setter(self, "node_parameter", _frozen(self.node_parameter, np.float64))
        setter(self, "element_face", _frozen(self.element_face, np.int64))
        setter(self, "transition_elements", _frozen(self.transition_elements, np.int64))
        setter(self, "node_sets", MappingProxyType({k: _frozen(v, np.int64) for k, v in self.node_sets.items()}))
        setter(self, "piece_sets", MappingProxyType({k: _frozen(v, np.int64) for k, v in self.piece_sets.items()}))
        for name, size in (("node_column", len(self.nodes)), ("element_column", len(self.quads)), ("element_layer", len(self.quads))):
            value = getattr(self, name)
            setter(self, name, _frozen(np.zeros(size, np.int64) if value is None else value, np.int64))
        for name in ("axis", "stations", "boundary_bubbles"):
            value = getattr(self, name)
            if value is not None:
                setter(self, name, _frozen(value, np.float64))
        if self.frame is not None:
            setter(self, "frame", tuple(_frozen(v, np.float64) for v in self.frame))
        setter(self, "edge_face", _frozen(np.full(len(self.edge_names), -1) if self.edge_face is None else self.edge_face, np.int64))
        if self.midside is not None:
            m = self.midside
            setter(self, "midside", type(m)(_frozen(m.points, np.float64), _frozen(m.of_element, np.int64), _frozen(m.edge, np.int64),
                                            _frozen(m.parameter, np.float64)))
        if self.nodes.ndim != 2 or self.nodes.shape[1] != 2:
            raise GeometryError(f"a QuadMesh's nodes must be (N, 2); got {self.nodes.shape}")
        if self.quads.ndim != 2 or self.quads.shape[1] != 4:
            raise GeometryError(f"a QuadMesh's quads must be (M, 4); got {self.quads.shape}")

    @property
    def order(self) -> int:
        """1 for 4-node quads; 2 for 8-node quads (:attr:`midside` holds their midside nodes)."""
        return 1 if self.midside is None else 2

    def element_nodes(self, nine: bool = False) -> tuple[np.ndarray, np.ndarray, dict[str, np.ndarray]]:
        """The nodes (N + S, 2), the elements (M, 4) or (M, 8) (corners, then the midside node of side i) and the node
        sets of the mesh as written: for a second-order mesh, the midside nodes after the corners, each in the sets
        whose surfaces hold its side. ``nine``: 9-node quads (M, 9), a centre node after the midside ones (where the
        8-node element maps its centre: half the midside nodes' sum less a quarter of the corners')."""
        if self.midside is None:
            return self.nodes, self.quads, dict(self.node_sets)
        n, m = len(self.nodes), self.midside
        sets = dict(self.node_sets)
        for name, (elements, sides) in self.surfaces.items():
            sets[name] = np.concatenate([sets[name], n + np.unique(m.of_element[elements, sides])])
        points = np.concatenate([self.nodes, m.points])
        elements = np.concatenate([self.quads, n + m.of_element], axis=1)
        if nine:
            centres = 0.5 * m.points[m.of_element].sum(axis=1) - 0.25 * self.nodes[self.quads].sum(axis=1)
            elements = np.column_stack([elements, len(points) + np.arange(len(self.quads))])
            points = np.concatenate([points, centres])
        return points, elements, sets

    @property
    def element_sets(self) -> Mapping[str, np.ndarray]:
        """Face name -> element indices (read-only), and the piece sets of a branching face (each arm and junction)."""
        faces = {name: _frozen(np.flatnonzero(self.element_face == f), np.int64) for f, name in enumerate(self.face_names)}
        return MappingProxyType({**faces, **self.piece_sets})

    @cached_property
    def surfaces(self) -> Mapping[str, tuple[np.ndarray, np.ndarray]]:
        """Node set name -> the element sides on the mesh's boundary along it: elements (k,) and sides (k,),
        side i joining corners i and i + 1 (Abaqus S(i + 1)); sets with no boundary side are left out. The
        CAD edges' surfaces share the boundary out, each side to one edge (see :mod:`quadlayer_cad.core.surfaces`).
        Found once per mesh (the writers and element_nodes ask for it several times)."""
        found = mesh_surfaces(self.quads, dict(self.node_sets), self.edge_names, self.node_edge, self.element_face, self.edge_face)
        return MappingProxyType({name: (_frozen(e, np.int64), _frozen(s, np.int64)) for name, (e, s) in found.items()})

    def model_points(self, points: np.ndarray | None = None) -> np.ndarray:
        """The nodes (or ``points`` (n, 2) in the face's plane) as points (N, 3) in model coordinates (the face's own
        plane put back)."""
        points = self.nodes if points is None else np.asarray(points, dtype=float)
        if self.frame is None:
            return np.column_stack([points, np.zeros(len(points))])
        origin, x_axis, y_axis = self.frame
        return origin + points[:, :1] * x_axis + points[:, 1:] * y_axis

    def element_quality(self) -> dict[str, np.ndarray]:
        """Per-element metrics, each (M,): scaled_jacobian, aspect_ratio, skew, min_angle, max_angle."""
        lo, hi = angles(self.nodes, self.quads)
        return {
            "scaled_jacobian": scaled_jacobian(self.nodes, self.quads),
            "aspect_ratio": aspect_ratio(self.nodes, self.quads),
            "skew": skew(self.nodes, self.quads),
            "min_angle": lo,
            "max_angle": hi,
        }

    def widthwise_midpoints(self) -> tuple[np.ndarray, np.ndarray]:
        """Midpoints (M, 2), (M, 2) of each quad's two widthwise edges (the ones along a column, both
        nodes in one column). A transition template's quad has one: its other midpoint is taken on
        the neighbouring column's line, halfway across it."""
        column = self.node_column[self.quads]  # (M, 4)
        along = (column == column[:, [1, 2, 3, 0]]) & (column >= 0)  # (M, 4): edge i joins corner i to i + 1
        corners = self.nodes[self.quads]
        mid = 0.5 * (corners + corners[:, [1, 2, 3, 0]])
        rows = np.arange(len(self.quads))
        first = np.argmax(along, axis=1)
        second = 3 - np.argmax(along[:, ::-1], axis=1)
        a, b = mid[rows, first], mid[rows, second].copy()
        single = along.sum(axis=1) == 1  # template quads: the other side is the neighbouring column's line
        if single.any():
            j = self.element_column[single]
            own = column[single, first[single]]
            other = np.where(own == j, j + 1, j)
            ends = np.array([np.flatnonzero(self.node_column == c)[[0, -1]] for c in other])  # (t, 2): its Γ1 and Γ2 nodes
            b[single] = self.nodes[ends].mean(axis=1)
        return a, b

    def element_lengths(self) -> np.ndarray:
        """Length (M,) of each element along the strip: the distance between its widthwise edge midpoints."""
        a, b = self.widthwise_midpoints()
        return np.linalg.norm(b - a, axis=1)

    def quality(self) -> dict[str, float]:
        """Summary: min/mean scaled Jacobian, inverted count, max aspect ratio, skew, angles (of the corners' quads); for
        a second-order mesh also ``min_gauss_jacobian_ratio``: the least, over the elements, of the smallest Jacobian
        determinant at the 3 x 3 Gauss points over the largest (1 for a parallelogram, <= 0 folded)."""
        summary = quality_summary(self.nodes, self.quads)
        if self.midside is not None:
            from .second_order import gauss_jacobians

            det = gauss_jacobians(self.nodes[self.quads], self.midside.points[self.midside.of_element])
            summary["min_gauss_jacobian_ratio"] = float((det.min(axis=1) / det.max(axis=1)).min())
        return summary

    def write(self, path: str | PathLike, file_format: str | None = None, element_type: str | None = None,
              local: bool = False, *, analysis: str | None = None, reduced: bool = False, hybrid: bool = False,
              solver: str = "abaqus", nine_nodes: bool = False) -> None:
        """Write the mesh (.inp, .msh, .vtu by extension) atomically; needs the ``io`` extra.

        The .inp element: ``analysis`` ("plane_stress", the default, "plane_strain" or "axisymmetric", or a
        ``ql.Analysis``) with ``reduced`` integration (R) and ``hybrid`` pressure (H: incompressible rubber),
        or ``element_type`` by its Abaqus name (CPS4, CPE4RH, CAX4H, ...); an .inp's nodes are the face's own
        2D coordinates (axisymmetric: x the radius, y the axis of revolution, every node at x >= 0), and every
        node set on the boundary is also an element-based surface SURF_<set> (:attr:`surfaces`); ``solver``:
        "abaqus" or "calculix" (the same file; CalculiX has no hybrid elements). ``nine_nodes``: a second-order
        mesh as 9-node quads, a centre node in each (.msh, .vtu, .med; Abaqus has none). The .msh
        and .vtu nodes go out in model coordinates (:meth:`model_points`), or with ``local=True`` as the 2D
        coordinates in the face's own plane.
        """
        from ..io.export import write_mesh

        write_mesh(self, path, file_format, element_type, local, analysis, reduced, hybrid, solver, nine_nodes)

    def extrude(self, length: float, layers: int) -> "SolidMesh":
        """The mesh extruded ``length`` along its plane's normal in ``layers`` steps: hexahedra, with every set and
        surface carried over, and START and END surfaces (:mod:`quadlayer_cad.core.extrusion`)."""
        from .extrusion import extrude

        return extrude(self, length, layers)

    def revolve(self, angle: float = 360.0, segments: int = 36, axis=((0.0, 0.0), (0.0, 1.0))) -> "SolidMesh":
        """The mesh revolved ``angle`` degrees in ``segments`` steps about ``axis`` (two points in the section's own
        plane; by default its y axis, x being the radius): hexahedra, wedges where a quad has a side on the axis,
        every set and surface carried over (:mod:`quadlayer_cad.core.revolution`)."""
        from .revolution import revolve

        return revolve(self, angle, segments, axis)

    def plot(self, path: str | PathLike, *, axis: bool = True, bubbles: bool = False, colour_by_quality: bool = True,
             colour_by: str = "scaled_jacobian", outline=None, insets: int | None = None) -> None:
        """Draw the mesh to a PNG; needs the ``plot`` extra. ``colour_by``: scaled_jacobian, aspect_ratio, skew, min_angle
        or max_angle; ``outline``: the CAD face, drawn over the mesh in magenta (a corner cut off would show); ``insets``:
        close-ups of the worst elements (3 by default for a mesh over 8 times as long as wide); optionally the
        chordal axis and the bubbles."""
        from ..io.plot import plot_mesh

        plot_mesh(self, path, axis=axis, bubbles=bubbles, colour_by_quality=colour_by_quality, colour_by=colour_by, outline=outline,
                  insets=insets)

    def to_build123d(self):
        """The mesh as a build123d Compound of planar faces, one per element, in model coordinates (labelled by face),
        to show beside the CAD model (ocp_vscode's ``show``); needs the ``cad`` extra."""
        import build123d as bd

        points, polygons = self.nodes, self.quads
        if self.midside is not None:
            points, elements, _ = self.element_nodes()
            polygons = elements[:, [0, 4, 1, 5, 2, 6, 3, 7]]
        model = self.model_points(points)
        faces = [bd.Face(bd.Wire.make_polygon([tuple(p) for p in model[row]], close=True)) for row in polygons.tolist()]
        compound = bd.Compound(faces)
        compound.label = f"{', '.join(self.face_names)}: {len(faces)} quads"
        return compound

    def __repr__(self) -> str:
        q = self.quality()
        return (
            f"QuadMesh({len(self.nodes)} nodes, {len(self.quads)} quads, "
            f"min scaled Jacobian {q['min_scaled_jacobian']:.3f})"
        )
