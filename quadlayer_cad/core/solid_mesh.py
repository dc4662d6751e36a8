"""SolidMesh: the 3D mesh a section grows into by extrusion or revolution (:mod:`.extrusion`, :mod:`.revolution`).

Node order of a hexahedron (Abaqus C3D8, VTK_HEXAHEDRON) and of a wedge (C3D6, VTK_WEDGE)::

        7 ------- 6              5
       /|        /|             /|\\
      4 ------- 5 |            3 --4
      | 3 ------|-2            | 2 |
      |/        |/             |/ \\|
      0 ------- 1              0 --1

Faces (0-based; Abaqus S(f + 1)): a hex's 0 = (0 3 2 1) and 1 = (4 5 6 7) are the section's quad at the start
and at the end of the element's step; 2 + i is the face swept by the quad's side i (2: 0 1 5 4, 3: 1 2 6 5,
4: 2 3 7 6, 5: 3 0 4 7). A wedge's 0 = (0 2 1) and 1 = (3 4 5) are its triangles, 2 = (0 1 4 3),
3 = (1 2 5 4), 4 = (2 0 3 5) its quads. Every element is positively oriented (its corners' Jacobians > 0).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from os import PathLike
from types import MappingProxyType
from typing import Mapping

import numpy as np

from ..errors import GeometryError

__all__ = ["SolidMesh", "HEX_FACES", "WEDGE_FACES"]

HEX_FACES = ((0, 3, 2, 1), (4, 5, 6, 7), (0, 1, 5, 4), (1, 2, 6, 5), (2, 3, 7, 6), (3, 0, 4, 7))
"""A hexahedron's faces as its corners, each counter-clockwise seen from outside (Abaqus S1..S6)."""
WEDGE_FACES = ((0, 2, 1), (3, 4, 5), (0, 1, 4, 3), (1, 2, 5, 4), (2, 0, 3, 5))
"""A wedge's faces as its corners, each counter-clockwise seen from outside (Abaqus S1..S5)."""


def _frozen(a, dtype) -> np.ndarray:
    a = np.array(a, dtype=dtype)
    a.setflags(write=False)
    return a


@dataclass(frozen=True, eq=False)
class SolidMesh:
    """A 3D mesh of hexahedra and wedges.

    nodes (N, 3); hexes (H, 8) and wedges (W, 6), node indices (see the module for their order), or, second order,
    (H, 20) and (W, 15): the corners, then a midside node per edge (:mod:`.quadratic_solid`); elements
    are numbered hexes first, then wedges (element k < H is hexes[k], else wedges[k - H]). node_sets and
    element_sets: name -> indices; surfaces: name -> (elements (k,), faces (k,)), a face as in
    :data:`HEX_FACES` or :data:`WEDGE_FACES` (Abaqus S(face + 1)).
    """

    nodes: np.ndarray
    hexes: np.ndarray
    wedges: np.ndarray = field(default_factory=lambda: np.zeros((0, 6), np.int64))
    node_sets: Mapping[str, np.ndarray] = field(default_factory=dict)
    element_sets: Mapping[str, np.ndarray] = field(default_factory=dict)
    surfaces: Mapping[str, tuple[np.ndarray, np.ndarray]] = field(default_factory=dict)

    def __post_init__(self) -> None:
        setter = object.__setattr__
        setter(self, "nodes", _frozen(self.nodes, np.float64))
        hexes, wedges = np.asarray(self.hexes), np.asarray(self.wedges)
        setter(self, "hexes", _frozen(hexes if hexes.ndim == 2 else hexes.reshape(-1, 8), np.int64))
        setter(self, "wedges", _frozen(wedges if wedges.ndim == 2 else wedges.reshape(-1, 6), np.int64))
        setter(self, "node_sets", MappingProxyType({k: _frozen(v, np.int64) for k, v in self.node_sets.items()}))
        setter(self, "element_sets", MappingProxyType({k: _frozen(v, np.int64) for k, v in self.element_sets.items()}))
        setter(self, "surfaces", MappingProxyType({k: (_frozen(e, np.int64), _frozen(f, np.int64)) for k, (e, f) in self.surfaces.items()}))
        if self.nodes.ndim != 2 or self.nodes.shape[1] != 3:
            raise GeometryError(f"a SolidMesh's nodes must be (N, 3); got {self.nodes.shape}")

    @property
    def element_count(self) -> int:
        return len(self.hexes) + len(self.wedges)

    @property
    def order(self) -> int:
        """1 for 8-node hexahedra (6-node wedges), 2 for 20-node ones (15-node wedges)."""
        return 2 if self.hexes.shape[1] == 20 or self.wedges.shape[1] == 15 else 1

    def corner_jacobians(self) -> np.ndarray:
        """The Jacobian determinant at each hexahedron corner (H, 8) (the triple product of its three edges there,
        in the corner's right-handed order); > 0 everywhere for a positively oriented hex."""
        return hex_corner_jacobians(self.nodes, self.hexes)

    def write(self, path: str | PathLike, element_type: str | None = None, *, reduced: bool = False, hybrid: bool = False,
              solver: str = "abaqus") -> None:
        """Write the mesh (.inp, .vtu by extension) atomically: Abaqus C3D8 (C3D8R, C3D8H, C3D8RH with ``reduced``,
        ``hybrid``, or ``element_type`` by name) and C3D6 wedges, every set and surface; VTK with the sets as arrays.
        ``solver="calculix"``: the same .inp, refused with hybrid elements (CalculiX has none)."""
        from ..io.solid_export import write_solid

        write_solid(self, path, element_type, reduced, hybrid, solver)

    def __repr__(self) -> str:
        return f"SolidMesh({len(self.nodes)} nodes, {len(self.hexes)} hexahedra, {len(self.wedges)} wedges)"


_CORNER_EDGES = np.array([[1, 3, 4], [2, 0, 5], [3, 1, 6], [0, 2, 7], [7, 5, 0], [4, 6, 1], [5, 7, 2], [6, 4, 3]])
"""For each hex corner, its three neighbours in right-handed order (for a positively oriented hex)."""


def hex_corner_jacobians(nodes: np.ndarray, hexes: np.ndarray) -> np.ndarray:
    """Triple products (H, 8) of the three edges at each corner of hexes (H, 8): all > 0 when positively oriented."""
    p = nodes[hexes[:, :8]]  # (H, 8, 3): the corners
    a, b, c = (p[:, _CORNER_EDGES[:, k]] - p for k in range(3))
    return np.einsum("hki,hki->hk", np.cross(a, b), c)


def wedge_volumes(nodes: np.ndarray, wedges: np.ndarray) -> np.ndarray:
    """Signed volumes (W,) of wedges (W, 6) (three tetrahedra each): > 0 when positively oriented."""
    p = nodes[wedges[:, :6]]
    total = np.zeros(len(wedges))
    for a, b, c, d in ((0, 1, 2, 3), (1, 2, 3, 4), (2, 3, 4, 5)):
        total += np.einsum("wi,wi->w", np.cross(p[:, b] - p[:, a], p[:, c] - p[:, a]), p[:, d] - p[:, a]) / 6.0
    return total


_GAUSS = np.array([-1.0, 1.0]) / np.sqrt(3.0)


def hex_volumes(nodes: np.ndarray, hexes: np.ndarray) -> np.ndarray:
    """Volumes (H,) of trilinear hexahedra (H, 8), by 2 x 2 x 2 Gauss points (exact: the Jacobian's determinant is of
    degree 2 at most in each direction); < 0 for an inverted one."""
    p = nodes[hexes[:, :8]]  # (H, 8, 3): the corners
    signs = np.array([[-1, -1, -1], [1, -1, -1], [1, 1, -1], [-1, 1, -1], [-1, -1, 1], [1, -1, 1], [1, 1, 1], [-1, 1, 1]], float)
    total = np.zeros(len(hexes))
    for xi in _GAUSS:
        for eta in _GAUSS:
            for zeta in _GAUSS:
                point = np.array([xi, eta, zeta])
                derivative = np.empty((8, 3))  # dN_k / d(xi, eta, zeta)
                for d in range(3):
                    others = [e for e in range(3) if e != d]
                    derivative[:, d] = signs[:, d] / 8.0 * np.prod(1.0 + signs[:, others] * point[others], axis=1)
                jacobian = np.einsum("hki,kd->hid", p, derivative)  # (H, 3, 3)
                total += np.linalg.det(jacobian)
    return total
