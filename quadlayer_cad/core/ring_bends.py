"""Rings with sharp corners (a square tube drawn as two rectangles, a coating round a profile with corners).

The ring is opened by one straight cut across it, far from every corner, into a strip whose two ends
are that cut; the strip's bends are meshed as any strip's (:mod:`quadlayer_cad.core.pieces`), and its
two end columns, which lie on the same cut, are made one. The guard then checks both wires.
"""

from __future__ import annotations

import numpy as np

from ..errors import NotNarrowError
from .assembly import dropped_aliases
from .bends import find_bends, side_corners, side_piece
from .curve import Curve, CurveChain
from .guard import check_mesh
from .intersect import intersect_lines
from .mesh import QuadMesh
from .options import MeshOptions
from .planar import norms, turn_degrees, units
from .sides import StripSides
from .sizing import SizeLike, as_size_field

__all__ = ["loop_corners", "opened_loop", "mesh_bent_ring"]


def loop_corners(loop: Curve) -> tuple[np.ndarray, np.ndarray]:
    """The corners of a closed loop: parameters (k,) and signed turns (k,), the vertex where it closes too."""
    s, turns = side_corners(loop)
    members = loop.curves if isinstance(loop, CurveChain) else [loop]
    closing = float(turn_degrees(members[-1].ends()[1][1:], members[0].ends()[1][:1])[0])
    if abs(closing) >= 0.5:
        s, turns = np.concatenate([[0.0], s]), np.concatenate([[closing], turns])
    return s, turns


def opened_loop(loop: Curve, edges: tuple[int, ...], at: float) -> tuple[Curve, tuple[int, ...]]:
    """The closed ``loop`` run from its parameter ``at`` once round back to it, as a chain, and its members' edges."""
    pieces = [side_piece(loop, edges, lo, hi) for lo, hi in ((at, 1.0), (0.0, at)) if hi - lo > 1e-12]
    members = [m for curve, _ in pieces for m in (curve.curves if isinstance(curve, CurveChain) else [curve])]
    ids = tuple(e for _, piece_edges in pieces for e in piece_edges)
    return (CurveChain(members) if len(members) > 1 else members[0]), ids


def _cut(ring) -> tuple[float, float]:
    """Parameters on the outer and the inner wire of a straight cut across the ring, as far as can be from
    every corner: from the outer wire's point farthest from them, along its inward normal."""
    corners = np.concatenate([ring.outer.point(loop_corners(ring.outer)[0]), ring.inner.point(loop_corners(ring.inner)[0])])
    s = np.linspace(0.0, 1.0, 513)[:-1]
    points = ring.outer.point(s)
    far = norms(points[:, None] - corners[None]).min(axis=1) if len(corners) else np.ones(len(s))
    at = float(s[int(np.argmax(far))])
    p, t = ring.outer.point(np.array([at]))[0], units(ring.outer.tangent(np.array([at]))[0])
    inward = np.array([-t[1], t[0]])  # the outer wire runs counter-clockwise: the face on its left
    guess = ring.inner.locate(p[None])
    u, ok = intersect_lines(ring.inner, p[None], inward[None], guess)
    if not ok[0] or (ring.inner.point(u)[0] - p) @ inward <= 0:
        raise NotNarrowError("no straight cut crosses the ring from its outer wire to its inner one; expected a narrow gap")
    return at, float(u[0])


def mesh_bent_ring(ring, size: SizeLike, options: MeshOptions = MeshOptions()) -> QuadMesh:
    """The mesh of a ring whose wires turn at once: opened by one cut into a strip of sharp bends, meshed as
    one, its two ends made one; checked by the guard on both wires."""
    from .pieces import mesh_pieces
    from .strip import lengths_at

    field = as_size_field(size)
    at_outer, at_inner = _cut(ring)
    g1, e1 = opened_loop(ring.outer, ring.outer_edges, at_outer)
    g2, e2 = opened_loop(ring.inner, ring.inner_edges, at_inner)
    real = len(ring.edge_names)
    names = ring.edge_names + ("CUT_START", "CUT_END")
    sides = StripSides(g1, g2, e1, e2, (real,), (real + 1,), names, ring.face_name)
    bends = find_bends(sides, lengths_at(sides, field))
    mesh = mesh_pieces(sides, bends, field, options)
    start, end = mesh.node_sets["PI1"], mesh.node_sets["PI2"]
    if len(start) != len(end) or norms(mesh.nodes[start] - mesh.nodes[end]).max() > 1e-9 * ring.outer.length:
        raise NotNarrowError("the ring's two ends at its cut do not match; use a uniform number of layers")
    alias = np.arange(len(mesh.nodes))
    alias[end] = start
    keep, index = dropped_aliases(alias)
    node_edge, node_parameter = mesh.node_edge[keep].copy(), mesh.node_parameter[keep].copy()
    cut = node_edge >= real
    node_edge[cut], node_parameter[cut] = -1, np.nan
    sets = {name: np.unique(index[ids]) for name, ids in mesh.node_sets.items() if name not in ("PI1", "PI2", "CUT_START", "CUT_END")}
    sets["OUTER"], sets["INNER"] = sets["GAMMA1"], sets["GAMMA2"]
    nodes, quads = mesh.nodes[keep], index[mesh.quads]
    boundary, hole = ring.boundaries()
    check_mesh(nodes, quads, node_edge, node_parameter, boundary, ring.edge_names, holes=[hole])
    return QuadMesh(
        nodes=nodes, quads=quads, node_edge=node_edge, node_parameter=node_parameter, element_face=mesh.element_face,
        edge_names=ring.edge_names, face_names=(ring.face_name,), node_sets=sets, axis=mesh.axis, stations=mesh.stations,
        boundary_bubbles=mesh.boundary_bubbles, layers=mesh.layers, transition_elements=mesh.transition_elements,
        node_column=mesh.node_column[keep], element_column=mesh.element_column, element_layer=mesh.element_layer,
    )
