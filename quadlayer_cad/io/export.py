"""Mesh files: a small registry of formats by extension.

=========  ===========  ==================================================
extension  format       what is written
=========  ===========  ==================================================
.inp       Abaqus       *NODE (the face's own 2D coordinates), *ELEMENT of
                        the analysis's type (CPS4 by default; see
                        :mod:`quadlayer_cad.io.element_types`), one *ELSET
                        per face and piece, one *NSET per CAD edge and side,
                        one *SURFACE per boundary set (:mod:`.abaqus`)
.msh       Gmsh 4.1     nodes, quads per face or piece, line elements per
                        CAD edge, named physical groups for every edge, side,
                        face and piece (:mod:`.gmsh`)
.vtu       VTK XML      nodes, quads, face tag, scaled Jacobian, edge tag,
                        and a 0/1 array per node set and element set (meshio)
.med       MED          Salome / Code_Aster: node groups per set, element
                        groups per face and piece (quads) and per edge and
                        side (boundary lines), as families (:mod:`.med`)
=========  ===========  ==================================================
"""

from __future__ import annotations

import os
from dataclasses import replace
from pathlib import Path
from typing import Callable

import numpy as np

from ..core.mesh import QuadMesh
from ..core.quality import scaled_jacobian
from ..errors import MeshIOError, OptionError
from .abaqus import write_abaqus
from .atomic import atomic_path
from .element_types import Analysis, ElementType, for_solver
from .element_types import element_type as _element_type
from .gmsh import write_gmsh41
from .med import write_med

__all__ = ["write_mesh", "check_format", "FORMATS"]


def _meshio():
    try:
        import meshio
    except ImportError:  # pragma: no cover - exercised only without the extra
        raise MeshIOError("writing meshes needs meshio: pip install 'quadlayer_cad[io]'") from None
    return meshio


def _write_abaqus(mesh: QuadMesh, path: Path, points: np.ndarray, element: ElementType, nine: bool) -> None:
    if nine:
        raise OptionError("Abaqus and CalculiX have no 9-node plane elements (their second-order quads are CPE8 & co.): write "
                          "nine_nodes=False for an .inp, or a .msh, .vtu or .med file")
    write_abaqus(mesh, path, element)


def _write_gmsh(mesh: QuadMesh, path: Path, points: np.ndarray, element: ElementType, nine: bool) -> None:
    write_gmsh41(mesh, path, points, nine)


def _write_vtu(mesh: QuadMesh, path: Path, points: np.ndarray, element: ElementType, nine: bool) -> None:
    meshio = _meshio()
    _, elements, node_sets = mesh.element_nodes(nine)
    edge = np.concatenate([mesh.node_edge, [] if mesh.midside is None else mesh.midside.edge, np.full(len(mesh.quads) if nine else 0, -1)])
    point_data = {"edge": edge.astype(np.int32)}
    cell_data = {"face": [mesh.element_face.astype(np.int32)], "scaled_jacobian": [scaled_jacobian(mesh.nodes, mesh.quads)]}
    for name, ids in node_sets.items():  # 1 on the set's nodes: ParaView's threshold picks a set out
        point_data[f"set_{name}"] = np.isin(np.arange(len(points)), ids).astype(np.int32)
    for name, ids in mesh.element_sets.items():
        cell_data[f"set_{name}"] = [np.isin(np.arange(len(mesh.quads)), ids).astype(np.int32)]
    kind = "quad" if mesh.order == 1 else ("quad9" if nine else "quad8")
    meshio.write(str(path), meshio.Mesh(points, [(kind, elements)], point_data=point_data, cell_data=cell_data), file_format="vtu")


def _write_med(mesh: QuadMesh, path: Path, points: np.ndarray, element: ElementType, nine: bool) -> None:
    write_med(mesh, path, points, nine)


FORMATS: dict[str, Callable[..., None]] = {".inp": _write_abaqus, ".msh": _write_gmsh, ".vtu": _write_vtu, ".med": _write_med}


def check_format(path: str | os.PathLike, file_format: str | None = None) -> Callable[..., None]:
    """The writer for ``path`` (by ``file_format`` or the extension), or MeshIOError naming the formats
    there are: call it before meshing, so that a typo in a file name costs nothing."""
    path = Path(path)
    key = ("." + file_format.lstrip(".")) if file_format else path.suffix.lower()
    writer = FORMATS.get(key)
    if writer is None:
        raise MeshIOError(f"unknown mesh format {key!r} for {path.name}; expected one of {', '.join(sorted(FORMATS))}")
    return writer


def _element(element_type: str | ElementType | None, analysis: Analysis | str | None, reduced: bool, hybrid: bool) -> ElementType:
    """The element type asked for: by name, by analysis, or CPS4."""
    if isinstance(element_type, ElementType):
        if analysis is not None or reduced or hybrid:
            raise OptionError("give the element type or the analysis (with reduced, hybrid), not both")
        return element_type
    if element_type is not None:
        if analysis is not None or reduced or hybrid:
            raise OptionError(f"give the element type ({element_type!r}) or the analysis (with reduced, hybrid), not both")
        return _element_type(name=element_type)
    return _element_type(Analysis.PLANE_STRESS if analysis is None else analysis, reduced=reduced, hybrid=hybrid)


def write_mesh(mesh: QuadMesh, path: str | os.PathLike, file_format: str | None = None, element_type: str | ElementType | None = None,
               local: bool = False, analysis: Analysis | str | None = None, reduced: bool = False, hybrid: bool = False,
               solver: str = "abaqus", nine_nodes: bool = False) -> None:
    """Write ``mesh`` to ``path`` atomically; the format comes from ``file_format`` or the extension.
    The nodes go out in model coordinates, or in the face's own plane with ``local=True`` (.inp: always in
    the face's own plane, as 2D elements need). The .inp element type: ``element_type`` by name (CPE4H, ...),
    or ``analysis`` ("plane_stress", "plane_strain", "axisymmetric") with ``reduced`` and ``hybrid``; ``solver``:
    "abaqus" or "calculix" (which has no hybrid elements)."""
    path = Path(path)
    writer = check_format(path, file_format)
    element = _element(element_type, analysis, reduced, hybrid)
    if element.order != mesh.order:
        if element_type is not None:
            raise OptionError(f"the element type {element.name} has {4 * element.order} nodes; the mesh's quads have {4 * mesh.order} "
                              f"({replace(element, order=mesh.order).name})")
        element = replace(element, order=mesh.order)
    for_solver(element.name, element.hybrid, solver)
    if nine_nodes and mesh.order != 2:
        raise OptionError("nine_nodes=True writes a second-order mesh's quads with 9 nodes; this mesh has 4-node quads (mesh it with order=2)")
    flat = mesh.element_nodes(nine_nodes)[0]
    points = np.column_stack([flat, np.zeros(len(flat))]) if local else mesh.model_points(flat)
    try:
        with atomic_path(path) as temporary:
            writer(mesh, temporary, points, element, nine_nodes)
    except MeshIOError:
        raise
    except OSError as exc:
        raise MeshIOError(f"cannot write {path}: {exc.strerror or exc}") from exc
