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
from os import PathLike
from typing import Mapping

import numpy as np

from .quality import aspect_ratio, angles, quality_summary, scaled_jacobian, skew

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
    layers: elements across each column (nodes are numbered column by column),
    0 when the count varies; transition_elements: indices of the quads of
    transition templates (see :mod:`quadlayer_cad.core.layers`).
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

    def __post_init__(self) -> None:
        setter = object.__setattr__
        setter(self, "nodes", _frozen(self.nodes, np.float64))
        setter(self, "quads", _frozen(self.quads, np.int64))
        setter(self, "node_edge", _frozen(self.node_edge, np.int64))
        setter(self, "node_parameter", _frozen(self.node_parameter, np.float64))
        setter(self, "element_face", _frozen(self.element_face, np.int64))
        setter(self, "transition_elements", _frozen(self.transition_elements, np.int64))
        setter(self, "node_sets", {k: _frozen(v, np.int64) for k, v in self.node_sets.items()})
        for name in ("axis", "stations", "boundary_bubbles"):
            value = getattr(self, name)
            if value is not None:
                setter(self, name, _frozen(value, np.float64))
        if self.nodes.ndim != 2 or self.nodes.shape[1] != 2:
            raise ValueError(f"nodes must be (N, 2); got {self.nodes.shape}")
        if self.quads.ndim != 2 or self.quads.shape[1] != 4:
            raise ValueError(f"quads must be (M, 4); got {self.quads.shape}")

    @property
    def element_sets(self) -> dict[str, np.ndarray]:
        """Face name -> element indices."""
        return {name: np.flatnonzero(self.element_face == f) for f, name in enumerate(self.face_names)}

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
        """Midpoints (M, 2), (M, 2) of each quad's two widthwise edges (the ones along a column).

        Nodes are numbered column by column, ``layers + 1`` to a column (see
        :mod:`quadlayer_cad.core.layers`), so an edge is widthwise when both its
        nodes are in the same column.
        """
        column = self.quads // (self.layers + 1)
        along = column == np.roll(column, -1, axis=1)  # (M, 4): edge i joins corner i to i + 1
        if not np.all(along.sum(axis=1) == 2):
            raise ValueError("this mesh's quads do not all have two widthwise edges")
        corners = self.nodes[self.quads]
        mid = 0.5 * (corners + np.roll(corners, -1, axis=1))
        first = np.argmax(along, axis=1)
        second = 3 - np.argmax(along[:, ::-1], axis=1)
        rows = np.arange(len(self.quads))
        return mid[rows, first], mid[rows, second]

    def element_lengths(self) -> np.ndarray:
        """Length (M,) of each element along the strip: the distance between its widthwise edge midpoints."""
        a, b = self.widthwise_midpoints()
        return np.linalg.norm(b - a, axis=1)

    def quality(self) -> dict[str, float]:
        """Summary: min/mean scaled Jacobian, inverted count, max aspect ratio, skew, angles."""
        return quality_summary(self.nodes, self.quads)

    def write(self, path: str | PathLike, file_format: str | None = None, element_type: str | None = None) -> None:
        """Write the mesh (.inp, .msh, .vtu by extension) atomically; needs the ``io`` extra.

        ``element_type`` names the Abaqus element (default CPS4; CPE4, CAX4, ...).
        """
        from ..io.export import write_mesh

        write_mesh(self, path, file_format, element_type)

    def plot(self, path: str | PathLike, *, axis: bool = True, bubbles: bool = False, colour_by_quality: bool = True) -> None:
        """Draw the mesh to a PNG (optionally the chordal axis and bubbles); needs the ``plot`` extra."""
        from ..io.plot import plot_mesh

        plot_mesh(self, path, axis=axis, bubbles=bubbles, colour_by_quality=colour_by_quality)

    def __repr__(self) -> str:
        q = self.quality()
        return (
            f"QuadMesh({len(self.nodes)} nodes, {len(self.quads)} quads, "
            f"min scaled Jacobian {q['min_scaled_jacobian']:.3f})"
        )
