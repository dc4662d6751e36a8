"""3D mesh files (:class:`~quadlayer_cad.core.solid_mesh.SolidMesh`): .inp (Abaqus C3D8 family and C3D6) and .vtu.

==========  ================================================================
extension   what is written
==========  ================================================================
.inp        *NODE, *ELEMENT blocks (hexahedra C3D8, C3D8R, C3D8H, C3D8RH;
            wedges C3D6, C3D6H; second order C3D20..., C3D15...), every
            *NSET, *ELSET, and *SURFACE (S1..S6)
.msh        Gmsh 4.1: a volume per element set, a surface per surface (its faces
            as quads and triangles), each a named physical group
.vtu        hexahedra and wedges, a 0/1 array per node set and element set
==========  ================================================================
"""

from __future__ import annotations

import os
import re
from pathlib import Path

import numpy as np

from ..core.solid_mesh import SolidMesh
from ..errors import MeshIOError, OptionError
from .abaqus import write_abaqus_solid
from .atomic import atomic_path
from .element_types import for_solver
from .gmsh import write_gmsh41_solid

__all__ = ["write_solid", "solid_element_types"]

_HEX = re.compile(r"^C3D(8|20)(R?)(H?)$")


def solid_element_types(element_type: str | None, reduced: bool, hybrid: bool, order: int = 1) -> tuple[str, str]:
    """The Abaqus names of the hexahedra and of the wedges of a solid of ``order`` 1 or 2: by ``element_type`` (C3D8,
    C3D8R, C3D8H, C3D8RH; C3D20, ...) or by ``reduced`` and ``hybrid``; the wedges C3D6 or C3D15 (H where hybrid:
    Abaqus has no reduced wedge)."""
    nodes = 8 if order == 1 else 20
    if element_type is not None:
        match = _HEX.match(str(element_type).strip().upper())
        if match is None or reduced or hybrid or int(match.group(1)) != nodes:
            raise OptionError(f"the hexahedra's element type must be one of C3D{nodes}, C3D{nodes}R, C3D{nodes}H, C3D{nodes}RH (not with "
                              f"reduced= or hybrid=); got {element_type!r}")
        reduced, hybrid = bool(match.group(2)), bool(match.group(3))
    return f"C3D{nodes}{'R' if reduced else ''}{'H' if hybrid else ''}", f"C3D{6 if order == 1 else 15}{'H' if hybrid else ''}"


def _write_vtu(mesh: SolidMesh, path: Path, hex_type: str, wedge_type: str) -> None:
    from .export import _meshio

    meshio = _meshio()
    from meshio._mesh import topological_dimension

    topological_dimension.setdefault("wedge15", 3)  # meshio's vtu writer knows VTK_QUADRATIC_WEDGE, its Mesh's table (5.3) not
    kinds = ("hexahedron", "wedge") if mesh.order == 1 else ("hexahedron20", "wedge15")
    cells = [(kind, data) for kind, data in zip(kinds, (mesh.hexes, mesh.wedges)) if len(data)]
    first = {kinds[0]: 0, kinds[1]: len(mesh.hexes)}
    cell_data = {}
    for name, ids in mesh.element_sets.items():
        member = np.isin(np.arange(mesh.element_count), ids).astype(np.int32)
        cell_data[f"set_{name}"] = [member[first[kind]:first[kind] + len(data)] for kind, data in cells]
    point_data = {f"set_{name}": np.isin(np.arange(len(mesh.nodes)), ids).astype(np.int32) for name, ids in mesh.node_sets.items()}
    meshio.write(str(path), meshio.Mesh(mesh.nodes, cells, point_data=point_data, cell_data=cell_data), file_format="vtu")


def _write_inp(mesh: SolidMesh, path: Path, hex_type: str, wedge_type: str) -> None:
    write_abaqus_solid(mesh, path, hex_type, wedge_type)


def _write_msh(mesh: SolidMesh, path: Path, hex_type: str, wedge_type: str) -> None:
    write_gmsh41_solid(mesh, path)


FORMATS = {".inp": _write_inp, ".msh": _write_msh, ".vtu": _write_vtu}


def write_solid(mesh: SolidMesh, path: str | os.PathLike, element_type: str | None = None, reduced: bool = False,
                hybrid: bool = False, solver: str = "abaqus") -> None:
    """Write a 3D ``mesh`` to ``path`` (.inp or .vtu, by extension) atomically: a failure leaves no half file."""
    path = Path(path)
    writer = FORMATS.get(path.suffix.lower())
    if writer is None:
        raise MeshIOError(f"unknown 3D mesh format {path.suffix!r} for {path.name}; expected one of {', '.join(sorted(FORMATS))}")
    hex_type, wedge_type = solid_element_types(element_type, reduced, hybrid, mesh.order)
    for_solver(hex_type, hex_type.endswith("H"), solver)
    try:
        with atomic_path(path) as temporary:
            writer(mesh, temporary, hex_type, wedge_type)
    except MeshIOError:
        raise
    except OSError as exc:
        raise MeshIOError(f"cannot write {path}: {exc.strerror or exc}") from exc
