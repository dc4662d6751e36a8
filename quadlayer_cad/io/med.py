"""The MED file (.med) of Salome and Code_Aster, through meshio: node groups and element groups as families.

A MED file names groups through families: each node (each element) has one family number, and a family
stands for the groups its members share. Here the node groups are the mesh's node sets (EDGE_3, GAMMA1,
PI1, a second-order mesh's midside nodes with their sides), the element groups its element sets (FACE, the
pieces of a face that branches) for the quads, and its surfaces (an edge's or a side's boundary sides) for
line elements (SEG2, SEG3 second order) on the boundary, each boundary side once. Node families are
numbered from 1, element families from -1 (MED's convention), family 0 the members of no group.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ..core.mesh import QuadMesh
from ..core.surfaces import boundary_sides
from ..errors import MeshIOError

__all__ = ["write_med"]


def _families(membership: np.ndarray, names: list[str], sign: int) -> tuple[np.ndarray, dict[int, list[str]]]:
    """Family numbers (n,) of members with ``membership`` (n, g) bool in groups ``names`` (g,), and family -> group
    names; 0 for a member of no group, the others counted from ``sign`` (1 or -1)."""
    if not len(names):
        return np.zeros(len(membership), np.int64), {}
    patterns, number = np.unique(membership, axis=0, return_inverse=True)
    number = number.ravel()
    empty = ~patterns.any(axis=1)
    ids = np.zeros(len(patterns), np.int64)
    ids[~empty] = sign * np.arange(1, int((~empty).sum()) + 1)
    families = {int(ids[k]): [names[g] for g in np.flatnonzero(patterns[k])] for k in np.flatnonzero(~empty)}
    return ids[number], families


def write_med(mesh: QuadMesh, path: Path, points: np.ndarray, nine: bool = False) -> None:
    """Write ``mesh`` with nodes ``points`` (N, 3) to ``path`` as MED with its node and element groups (meshio, h5py);
    ``nine``: a second-order mesh's quads with 9 nodes."""
    try:
        import h5py  # noqa: F401  (meshio's MED writer needs it)
        import meshio
    except ImportError:  # pragma: no cover - exercised only without the extra
        raise MeshIOError("writing .med files needs meshio and h5py: pip install 'quadlayer_cad[io]'") from None
    from meshio.med import _med

    _med.meshio_to_med_type.setdefault("quad9", "QU9")  # MED has 9-node quads (corners, sides, centre); meshio 5.3's tables not
    _med.med_to_meshio_type.setdefault("QU9", "quad9")
    _, elements, node_sets = mesh.element_nodes(nine)
    node_names = list(node_sets)
    in_node_set = np.zeros((len(points), len(node_names)), bool)
    for g, name in enumerate(node_names):
        in_node_set[node_sets[name], g] = True
    node_family, node_groups = _families(in_node_set, node_names, 1)

    sides = boundary_sides(mesh.quads)
    key = sides[0] * 4 + sides[1]
    surfaces = mesh.surfaces
    line_names = list(surfaces)
    on_surface = np.zeros((len(key), len(line_names)), bool)
    for g, name in enumerate(line_names):
        e, s = surfaces[name]
        on_surface[:, g] = np.isin(key, e * 4 + s)
    quad_names = list(mesh.element_sets)
    in_element_set = np.zeros((len(mesh.quads), len(quad_names)), bool)
    for g, name in enumerate(quad_names):
        in_element_set[mesh.element_sets[name], g] = True
    both = line_names + [n for n in quad_names if n not in line_names]
    membership = np.zeros((len(key) + len(mesh.quads), len(both)), bool)
    membership[: len(key), : len(line_names)] = on_surface
    for g, name in enumerate(quad_names):
        membership[len(key):, both.index(name)] = in_element_set[:, g]
    element_family, element_groups = _families(membership, both, -1)

    ends = [mesh.quads[sides[0], sides[1]], mesh.quads[sides[0], (sides[1] + 1) % 4]]
    if mesh.midside is not None:
        ends.append(len(mesh.nodes) + mesh.midside.of_element[sides[0], sides[1]])
    lines = np.column_stack(ends)
    kinds = ("line", "quad") if mesh.midside is None else ("line3", "quad9" if nine else "quad8")
    out = meshio.Mesh(points, [(kinds[0], lines), (kinds[1], elements)],
                      point_data={"point_tags": node_family},
                      cell_data={"cell_tags": [element_family[: len(key)], element_family[len(key):]]})
    out.point_tags = node_groups
    out.cell_tags = element_groups
    meshio.write(str(path), out, file_format="med")
