"""The Abaqus input file (.inp), written by us: nodes, elements, node and element sets, element-based surfaces.

::

    *HEADING
    *NODE                                    1-based, in the face's own plane (x, y)
    *ELEMENT, TYPE=CPE4H                     corners counter-clockwise (CPE8H: then the midside nodes)
    *ELSET, ELSET=FACE                       one per face, and per piece of a face that branches
    *NSET, NSET=EDGE_3                       one per CAD edge and per side (GAMMA1, PI1, OUTER, ...)
    *SURFACE, TYPE=ELEMENT, NAME=SURF_EDGE_3 one per node set on the boundary: element, S1..S4 lines

Face label S(i + 1) is the side from corner i to corner i + 1. meshio's writer would name a quad CAX4P
and cannot write surfaces, so the file is written here. Names of sets and surfaces must start with a
letter and hold letters, digits and underscores (Abaqus truncates them at 80 characters: refused).
"""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np

from ..core.mesh import QuadMesh
from ..core.solid_mesh import SolidMesh
from ..errors import MeshIOError
from .element_types import Analysis, ElementType

__all__ = ["write_abaqus", "write_abaqus_solid", "SURFACE_PREFIX"]

SURFACE_PREFIX = "SURF_"
"""A node set's surface is named SURF_ and the set's name (EDGE_3 -> SURF_EDGE_3)."""
_PER_LINE = 16  #: set members on a data line (Abaqus reads at most 16)
_NAME = re.compile(r"^[A-Za-z][A-Za-z0-9_]{0,79}$")
_ON_AXIS = 1e-9  #: a node this close to x = 0 (relative to the mesh's size) is on the axis of revolution


def _check_name(name: str, what: str) -> None:
    if not _NAME.match(name):
        raise MeshIOError(f"the {what} name {name!r} cannot go into an .inp file; expected a letter, then letters, digits or "
                          "underscores (80 at most)")


def _check_names(element_sets, node_sets, surfaces) -> None:
    """MeshIOError for a set's or surface's name an .inp cannot hold."""
    for name in [*element_sets, *node_sets]:
        _check_name(name, "set")
    for name in surfaces:
        _check_name(SURFACE_PREFIX + name, "surface")


def _radii(points: np.ndarray) -> np.ndarray:
    """The x coordinates (N,) of an axisymmetric mesh, those within _ON_AXIS of 0 put on it; MeshIOError for a node at
    negative radius."""
    x = points[:, 0].copy()
    scale = _ON_AXIS * max(float(np.ptp(points, axis=0).max()), float(np.abs(points).max()), 1e-300)
    x[np.abs(x) <= scale] = 0.0
    if (x < 0.0).any():
        i = int(np.argmin(x))
        raise MeshIOError(f"an axisymmetric mesh needs every node at x >= 0 (x is the radius, y the axis of revolution); node "
                          f"{i + 1} is at ({points[i, 0]:.6g}, {points[i, 1]:.6g}). Draw the section at x >= 0 (on build123d's "
                          "Plane.XZ x is X and y is Z), or choose plane_strain")
    return x


def _id_lines(ids: np.ndarray) -> list[str]:
    """1-based ids, _PER_LINE to a line."""
    ids = np.asarray(ids, dtype=np.int64) + 1
    return [", ".join(map(str, ids[k:k + _PER_LINE])) for k in range(0, len(ids), _PER_LINE)]


def write_abaqus(mesh: QuadMesh, path: Path, element: ElementType) -> None:
    """Write ``mesh`` to ``path`` as an Abaqus input file of ``element`` quads, nodes in the face's own 2D coordinates."""
    points, elements, node_sets = mesh.element_nodes()
    points = points.copy()
    if element.analysis is Analysis.AXISYMMETRIC:
        points[:, 0] = _radii(points)
    surfaces = mesh.surfaces
    _check_names(mesh.element_sets, mesh.node_sets, surfaces)
    axis = "; x is the radius, y the axis of revolution" if element.analysis is Analysis.AXISYMMETRIC else ""
    lines = ["*HEADING", f"quadlayer_cad mesh of {', '.join(mesh.face_names)}: {element.analysis.value}, {element.name}; "
             f"nodes in the face's own plane (x, y){axis}", "*NODE"]
    lines += [f"{i + 1}, {x!r}, {y!r}" for i, (x, y) in enumerate(points.tolist())]
    lines += _elements(element.name, elements, 0)
    lines += _sets_and_surfaces(mesh.element_sets, node_sets, surfaces)
    path.write_text("\n".join(lines) + "\n")


def _elements(name: str, connectivity: np.ndarray, first: int) -> list[str]:
    """An *ELEMENT block of elements numbered from ``first`` + 1."""
    if not len(connectivity):
        return []
    rows = (connectivity + 1).tolist()
    return [f"*ELEMENT, TYPE={name}"] + [", ".join(map(str, [first + m + 1, *row])) for m, row in enumerate(rows)]


def _sets_and_surfaces(element_sets, node_sets, surfaces) -> list[str]:
    """The *ELSET, *NSET and *SURFACE blocks (0-based ids in, 1-based out; a face f is S(f + 1))."""
    lines = []
    for name, ids in element_sets.items():
        lines.append(f"*ELSET, ELSET={name}")
        lines += _id_lines(ids)
    for name, ids in node_sets.items():
        lines.append(f"*NSET, NSET={name}")
        lines += _id_lines(np.sort(ids))
    for name, (elements, faces) in surfaces.items():
        lines.append(f"*SURFACE, TYPE=ELEMENT, NAME={SURFACE_PREFIX}{name}")
        lines += [f"{m + 1}, S{f + 1}" for m, f in zip(elements.tolist(), faces.tolist())]
    return lines


def write_abaqus_solid(mesh: SolidMesh, path: Path, hex_type: str, wedge_type: str) -> None:
    """Write a 3D ``mesh`` to ``path``: its hexahedra as ``hex_type`` (C3D8, ...), its wedges as ``wedge_type``, every set
    and surface."""
    _check_names(mesh.element_sets, mesh.node_sets, mesh.surfaces)
    lines = ["*HEADING", f"quadlayer_cad solid mesh: {len(mesh.hexes)} {hex_type}, {len(mesh.wedges)} {wedge_type}", "*NODE"]
    lines += [f"{i + 1}, {x!r}, {y!r}, {z!r}" for i, (x, y, z) in enumerate(mesh.nodes.tolist())]
    lines += _elements(hex_type, mesh.hexes, 0) + _elements(wedge_type, mesh.wedges, len(mesh.hexes))
    lines += _sets_and_surfaces(mesh.element_sets, mesh.node_sets, mesh.surfaces)
    path.write_text("\n".join(lines) + "\n")
