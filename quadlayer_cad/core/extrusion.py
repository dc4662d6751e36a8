"""A section's quad mesh extruded into hexahedra: a profile's length, a tire's tread block.

The section is stepped ``layers`` times along its plane's normal (the face's own frame: +z for a face in
XY), node k of step j being node k + j N. Hex m + j M is quad m's between steps j and j + 1: corners 0-3
its quad at step j, 4-7 at step j + 1, so it is positively oriented as the quad runs counter-clockwise.
Sets carry over: a node set is every step's copy of its nodes, a face's or piece's element set every step's
hexes, an edge's or side's surface (:attr:`~quadlayer_cad.core.mesh.QuadMesh.surfaces`) the hex faces its
sides sweep (side i -> face 2 + i); START and END are the section's faces at the two ends. A second-order
section gives 20-node hexahedra (:mod:`.quadratic_solid`).
"""

from __future__ import annotations

import numpy as np

from .checks import positive_number, whole_number
from .mesh import QuadMesh
from .quadratic_solid import with_midside_nodes
from .solid_mesh import SolidMesh

__all__ = ["extrude"]


def stacked_sets(mesh: QuadMesh, steps: int, node_count: int, closed: bool = False) -> tuple[dict, dict, dict]:
    """The node sets, element sets and swept surfaces of a section swept in ``steps`` steps (``node_count`` nodes
    a copy; ``closed``: the last step ends on the first copy)."""
    copies = steps if closed else steps + 1
    M = len(mesh.quads)
    node_sets = {name: (ids[None, :] + node_count * np.arange(copies)[:, None]).ravel() for name, ids in mesh.node_sets.items()}
    element_sets = {name: (ids[None, :] + M * np.arange(steps)[:, None]).ravel() for name, ids in mesh.element_sets.items()}
    surfaces = {}
    for name, (elements, sides) in mesh.surfaces.items():
        surfaces[name] = ((elements[None, :] + M * np.arange(steps)[:, None]).ravel(), np.tile(2 + sides, steps))
    return node_sets, element_sets, surfaces


def extrude(mesh: QuadMesh, length: float, layers: int) -> SolidMesh:
    """``mesh`` extruded ``length`` along its plane's normal in ``layers`` even steps: hexahedra (layers M, 8), nodes in
    model coordinates (N (layers + 1), 3)."""
    layers = whole_number(layers, "layers")
    length = positive_number(length, "length must be a number > 0; got {value!r}")
    base = mesh.model_points()
    normal = np.array([0.0, 0.0, 1.0]) if mesh.frame is None else np.cross(mesh.frame[1], mesh.frame[2])
    steps = np.linspace(0.0, length, layers + 1)
    nodes = (base[None, :, :] + steps[:, None, None] * normal).reshape(-1, 3)
    N, M = len(base), len(mesh.quads)
    offset = N * np.arange(layers)[:, None, None]
    hexes = np.concatenate([mesh.quads[None] + offset, mesh.quads[None] + offset + N], axis=2).reshape(-1, 8)
    node_sets, element_sets, surfaces = stacked_sets(mesh, layers, N)
    surfaces["START"] = (np.arange(M), np.zeros(M, np.int64))
    surfaces["END"] = (np.arange(M) + M * (layers - 1), np.ones(M, np.int64))
    solid = SolidMesh(nodes, hexes, node_sets=node_sets, element_sets=element_sets, surfaces=surfaces)
    if mesh.order == 1:
        return solid
    index = np.arange(len(nodes))

    def place(points: np.ndarray, at: np.ndarray) -> np.ndarray:
        return mesh.model_points(points) + (at * length / layers)[:, None] * normal

    return with_midside_nodes(solid, mesh, index % N, index // N, np.arange(len(hexes)) // M, place)
