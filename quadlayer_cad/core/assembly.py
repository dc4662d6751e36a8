"""Pieces' meshes put together into one: the arms of a bent strip, its corner blocks and end caps.

An :class:`Assembly` starts from the arms' QuadMeshes, one after the other, and grows as the
templates add nodes and quads. Where two pieces share a column (a mitre cut, the corner R
of a block), the second piece's nodes are *aliased* to the first's and dropped at the end
(:meth:`Assembly.mesh`). Nodes are only ever appended: each array is replaced, never
changed in place, so :meth:`Assembly.copy` is cheap and a template can be tried on a copy.
"""

from __future__ import annotations

from copy import copy
from dataclasses import dataclass

import numpy as np

from .coons import coons_grid, grid_quads
from .curve import Curve
from .mesh import QuadMesh
from .node_search import neighbourhood
from .planar import cross
from .quality import scaled_jacobian
from .smoothing import smooth_interior
from .strip import check_not_inverted, edge_tags
from .surfaces import boundary_sides

__all__ = ["Rim", "Assembly", "dropped_aliases", "SMOOTHED_RINGS"]

SMOOTHED_RINGS = 3
"""How many rings of elements round a template :meth:`Assembly.smoothed_worst` smooths to rate it."""


def dropped_aliases(alias: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """For nodes (N,) each standing for node alias[i] (itself, or one it is merged into): which are kept
    (N,) bool, and each node's index (N,) among the kept ones (a merged node's: its alias's)."""
    keep = alias == np.arange(len(alias))
    return keep, (np.cumsum(keep) - 1)[alias]


@dataclass(frozen=True)
class Rim:
    """A piece of the face's boundary that a template puts nodes on: ``curve`` (a side, an end), the
    tie-back edge indices of its members, the edge names, and the node set of the side its nodes join."""

    curve: Curve
    edges: tuple[int, ...]
    edge_names: tuple[str, ...]
    side_set: str


class Assembly:
    """Nodes (N, 2) with their tags node_edge (N,), node_parameter (N,), node_column (N,) and alias (N,)
    (the node each stands for); quads, element_column and element_layer as lists of per-piece arrays;
    node sets as lists of index arrays per name."""

    def __init__(self, meshes: list[QuadMesh], ends_kept: tuple[bool, bool] = (True, True)):
        """The arms' meshes (from Π1 to Π2) one after the other, their columns numbered on from one arm to
        the next (``first_column[k]``: arm k's first); the node sets of the arms' edges and sides are
        kept, those of the cuts (CUT_...) are not, nor PI1 and PI2 but of the strip's own ends
        (``ends_kept``: whether Π1, Π2 are still the first and last arm's, not cut off for a cap)."""
        self.offsets = np.concatenate([[0], np.cumsum([len(m.nodes) for m in meshes])])
        self.first_column = np.concatenate([[0], np.cumsum([m.node_column.max() + 1 for m in meshes])])
        self.nodes = np.concatenate([m.nodes for m in meshes])
        self.node_edge = np.concatenate([m.node_edge for m in meshes])
        self.node_parameter = np.concatenate([m.node_parameter for m in meshes])
        self.node_column = np.concatenate([np.where(m.node_column >= 0, m.node_column + c, -1) for m, c in zip(meshes, self.first_column)])
        self.quads = [m.quads + o for m, o in zip(meshes, self.offsets)]
        self.element_column = [m.element_column + c for m, c in zip(meshes, self.first_column)]
        self.element_layer = [m.element_layer for m in meshes]
        self.element_face = [m.element_face for m in meshes]
        self.alias = np.arange(len(self.nodes))
        self.sets: dict[str, list[np.ndarray]] = {}
        last = len(meshes) - 1
        for k, (mesh, o) in enumerate(zip(meshes, self.offsets)):
            for name, ids in mesh.node_sets.items():
                inside = (name == "PI1" and (k > 0 or not ends_kept[0])) or (name == "PI2" and (k < last or not ends_kept[1]))
                if not name.startswith("CUT_") and not inside:
                    self.add_to_set(name, ids + o)

    def copy(self) -> "Assembly":
        """A copy to try a template on."""
        twin = copy(self)
        twin.sets = {name: list(parts) for name, parts in self.sets.items()}
        for name in ("quads", "element_column", "element_layer", "element_face"):
            setattr(twin, name, list(getattr(self, name)))
        return twin

    def add_nodes(self, points: np.ndarray, edge: np.ndarray | None = None, parameter: np.ndarray | None = None) -> np.ndarray:
        """Append nodes (n, 2) with their tags (n,), (n,) (None: interior nodes); returns their indices (n,)."""
        n = len(points)
        ids = len(self.nodes) + np.arange(n)
        self.nodes = np.concatenate([self.nodes, points])
        self.node_edge = np.concatenate([self.node_edge, np.full(n, -1) if edge is None else edge])
        self.node_parameter = np.concatenate([self.node_parameter, np.full(n, np.nan) if parameter is None else parameter])
        self.node_column = np.concatenate([self.node_column, np.full(n, -1)])
        self.alias = np.concatenate([self.alias, ids])
        return ids

    def add_to_set(self, name: str, ids: np.ndarray) -> None:
        self.sets.setdefault(name, []).append(np.asarray(ids, np.int64))

    def add_quads(self, quads: np.ndarray, column: int, layer: np.ndarray, face: np.ndarray | None = None) -> None:
        """Append quads (q, 4) lying in the column gap ``column``, in the layers (q,), of the faces (q,) (0 by default)."""
        self.quads.append(quads)
        self.element_column.append(np.full(len(quads), column))
        self.element_layer.append(layer)
        self.element_face.append(np.zeros(len(quads), np.int64) if face is None else face)

    def rim_nodes(self, rim: Rim, u: np.ndarray) -> np.ndarray:
        """New nodes at parameters u (n,) of ``rim``, tied back and put in their edges' and side's node sets."""
        edge, parameter, masks = edge_tags(rim.curve, rim.edges, u)
        ids = self.add_nodes(rim.curve.point(u), edge, parameter)
        for e, mask in zip(rim.edges, masks):
            if mask.any():
                self.add_to_set(rim.edge_names[e], ids[mask])
        self.add_to_set(rim.side_set, ids)
        return ids

    def spoke(self, start: int, end: int, segments: int) -> np.ndarray:
        """Indices (segments + 1,) of nodes evenly spaced on the straight line from node start to node end,
        the inner ones new interior nodes."""
        t = np.linspace(0.0, 1.0, segments + 1)[1:-1, None]
        inner = self.add_nodes((1 - t) * self.nodes[start] + t * self.nodes[end])
        return np.concatenate([[start], inner, [end]])

    def patch(self, bottom: np.ndarray, right: np.ndarray, top: np.ndarray, left: np.ndarray) -> np.ndarray:
        """Quads (counter-clockwise) of the structured grid of the four-sided patch whose sides are the node
        indices bottom (n,) from c00 to c10, right (m,) from c10 to c11, top (n,) from c01 to c11 and left
        (m,) from c00 to c01 (:func:`~quadlayer_cad.core.coons.coons_grid`); its inner nodes are added."""
        return self.patch_grid(bottom, right, top, left)[0]

    def patch_grid(self, bottom: np.ndarray, right: np.ndarray, top: np.ndarray, left: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """:meth:`patch`'s quads ((n - 1) (m - 1), 4), cell (i, j) at row i (n - 1) + j, and the grid's node
        indices (n, m): node (i, j) is i along bottom and top, j along left and right."""
        grid = coons_grid(self.nodes[bottom], self.nodes[right], self.nodes[top], self.nodes[left])
        n, m = grid.shape[:2]
        ids = np.empty((n, m), np.int64)
        ids[:, 0], ids[0], ids[-1], ids[:, -1] = bottom, left, right, top
        if n > 2 and m > 2:
            ids[1:-1, 1:-1] = self.add_nodes(grid[1:-1, 1:-1].reshape(-1, 2)).reshape(n - 2, m - 2)
        quads = grid_quads(ids)
        corners = self.nodes[[bottom[0], bottom[-1], top[-1], top[0]]]
        return (quads[:, ::-1] if cross(corners, np.roll(corners, -1, axis=0)).sum() < 0 else quads), ids

    def _kept(self, real_edges: int, extra: np.ndarray = np.zeros((0, 4), np.int64)):
        """:func:`dropped_aliases` of the assembly (keep (N,), new (N,)), the nodes (n, 2) kept, their node_edge (n,) and
        node_parameter (n,) with the cuts' tags (edges ``real_edges`` and on) cleared, and the quads (m, 4) so far and
        ``extra`` (e, 4) in that numbering."""
        keep, new = dropped_aliases(self.alias)
        node_edge, node_parameter = self.node_edge[keep], self.node_parameter[keep]
        cut = node_edge >= real_edges
        node_edge[cut], node_parameter[cut] = -1, np.nan
        return keep, new, self.nodes[keep], node_edge, node_parameter, new[np.concatenate(self.quads + [extra])]

    def smoothed_worst(self, extra: np.ndarray, real_edges: int) -> float:
        """The worst scaled Jacobian of the quads ``extra`` (e, 4) and those touching them, once the interior of
        the quads so far and them is smoothed as :meth:`mesh` smooths it (the cuts' nodes, edges ``real_edges`` and
        on, are interior): how a template about to be added will fare in the mesh, where its rating alone does not
        foresee the smoothing. The nodes on the boundary of the quads so far stay (a cut whose other side is not
        meshed yet), and so do those over :data:`SMOOTHED_RINGS` rings of elements from them (the smoothing's effect
        fades within a few elements, and the whole of it would cost several times the template)."""
        *_, nodes, node_edge, _, quads = self._kept(real_edges, extra)
        added = np.arange(len(quads) - len(extra), len(quads))
        region = np.zeros(len(nodes), bool)
        region[neighbourhood(quads, added, SMOOTHED_RINGS)] = True
        local = quads[region[quads].any(axis=1)]
        movable = (node_edge < 0) & region
        elements, sides = boundary_sides(quads)
        movable[quads[elements, sides]] = False
        near = np.isin(local, quads[added]).any(axis=1)
        return float(scaled_jacobian(smooth_interior(nodes, local, movable), local[near]).min())

    def mesh(self, meshes: list[QuadMesh], edge_names: tuple[str, ...], face_names: tuple[str, ...], smooth: bool,
             advice: str | None) -> QuadMesh:
        """The QuadMesh of the assembly of the arms' ``meshes``: aliased nodes dropped, the tags of the cuts'
        edges (those past ``edge_names``) cleared, the interior smoothed (with ``smooth`` and more than one
        layer), and InvertedElementError with ``advice`` if an element is inverted (no check with None: the
        caller smooths and checks)."""
        keep, new, nodes, node_edge, node_parameter, quads = self._kept(len(edge_names))
        layers = max(m.layers for m in meshes)
        if layers > 1 and smooth:
            nodes = smooth_interior(nodes, quads, node_edge < 0)
        if advice is not None:
            check_not_inverted(nodes, quads, advice)
        first_quad = np.concatenate([[0], np.cumsum([len(m.quads) for m in meshes])])

        def joined(name: str):
            parts = [getattr(m, name) for m in meshes if getattr(m, name) is not None]
            return np.concatenate(parts) if parts else None

        return QuadMesh(
            nodes=nodes,
            quads=quads,
            node_edge=node_edge,
            node_parameter=node_parameter,
            element_face=np.concatenate(self.element_face),
            edge_names=edge_names,
            face_names=face_names,
            node_sets={name: np.unique(new[np.concatenate(parts)]) for name, parts in self.sets.items()},
            axis=joined("axis"),
            stations=joined("stations"),
            boundary_bubbles=joined("boundary_bubbles"),
            layers=layers,
            transition_elements=np.concatenate([m.transition_elements + o for m, o in zip(meshes, first_quad)]),
            node_column=self.node_column[keep],
            element_column=np.concatenate(self.element_column),
            element_layer=np.concatenate(self.element_layer),
        )
