"""Mesh files via meshio: a small registry of formats by extension.

=========  ===========  ==================================================
extension  format       what is written
=========  ===========  ==================================================
.inp       Abaqus       *NODE, *ELEMENT (CPS4 by default), one *NSET per
                        boundary edge and side, one *ELSET per face
.msh       Gmsh 2.2     nodes, quads, physical tag = face index + 1
.vtu       VTK XML      nodes, quads, face tag, scaled Jacobian, edge tag
=========  ===========  ==================================================
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import Callable

import numpy as np

from ..core.mesh import QuadMesh
from ..core.quality import scaled_jacobian
from ..errors import MeshIOError
from .atomic import atomic_path

__all__ = ["write_mesh", "check_format", "FORMATS"]


def _meshio():
    try:
        import meshio
    except ImportError:  # pragma: no cover - exercised only without the extra
        raise MeshIOError("writing meshes needs meshio: pip install 'quadlayer_cad[io]'") from None
    return meshio


def _write_abaqus(mesh: QuadMesh, path: Path, points: np.ndarray, element_type: str = "CPS4") -> None:
    meshio = _meshio()
    flat = mesh.frame is None or np.all(points[:, 2] == 0.0)  # a face in the XY plane, or asked for locally
    out = meshio.Mesh(
        points[:, :2] if flat else points,
        [("quad", mesh.quads)],
        point_sets={name: np.asarray(ids) for name, ids in mesh.node_sets.items()},
        cell_sets={name: [ids] for name, ids in mesh.element_sets.items()},
    )
    out.cells[0].type = element_type
    meshio.abaqus.write(str(path), out, translate_cell_names=False)


def _write_gmsh(mesh: QuadMesh, path: Path, points: np.ndarray, element_type: str | None = None) -> None:
    meshio = _meshio()
    tag = mesh.element_face.astype(np.int32) + 1
    out = meshio.Mesh(points, [("quad", mesh.quads)], cell_data={"gmsh:physical": [tag], "gmsh:geometrical": [tag]})
    meshio.write(str(path), out, file_format="gmsh22", binary=False)


def _write_vtu(mesh: QuadMesh, path: Path, points: np.ndarray, element_type: str | None = None) -> None:
    meshio = _meshio()
    out = meshio.Mesh(
        points,
        [("quad", mesh.quads)],
        point_data={"edge": mesh.node_edge.astype(np.int32)},
        cell_data={"face": [mesh.element_face.astype(np.int32)], "scaled_jacobian": [scaled_jacobian(mesh.nodes, mesh.quads)]},
    )
    meshio.write(str(path), out, file_format="vtu")


FORMATS: dict[str, Callable[..., None]] = {".inp": _write_abaqus, ".msh": _write_gmsh, ".vtu": _write_vtu}


def check_format(path: str | os.PathLike, file_format: str | None = None) -> Callable[..., None]:
    """The writer for ``path`` (by ``file_format`` or the extension), or MeshIOError naming the formats
    there are: call it before meshing, so that a typo in a file name costs nothing."""
    path = Path(path)
    key = ("." + file_format.lstrip(".")) if file_format else path.suffix.lower()
    writer = FORMATS.get(key)
    if writer is None:
        raise MeshIOError(f"unknown mesh format {key!r} for {path.name}; expected one of {', '.join(sorted(FORMATS))}")
    return writer


def write_mesh(mesh: QuadMesh, path: str | os.PathLike, file_format: str | None = None, element_type: str | None = None,
               local: bool = False) -> None:
    """Write ``mesh`` to ``path`` atomically; the format comes from ``file_format`` or the extension.
    The nodes go out in model coordinates, or in the face's own plane with ``local=True``."""
    path = Path(path)
    writer = check_format(path, file_format)
    points = np.column_stack([mesh.nodes, np.zeros(len(mesh.nodes))]) if local else mesh.model_points()
    try:
        with atomic_path(path) as temporary:
            if element_type is None:
                writer(mesh, temporary, points)
            else:
                writer(mesh, temporary, points, element_type)
    except MeshIOError:
        raise
    except OSError as exc:
        raise MeshIOError(f"cannot write {path}: {exc.strerror or exc}") from exc
