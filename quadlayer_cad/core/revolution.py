"""A section's quad mesh revolved into hexahedra about an axis in its plane: a tire from its cross-section.

The axis is a line in the section's own 2D coordinates (by default its y axis, x = 0: the axis of an
axisymmetric analysis, x being the radius). Node k at angle θ is A + z U + r (cos θ V + sin θ N): A a point
of the axis, U its direction, z and r the node's distance along it and from it, V the direction from the axis
to the section and N the section plane's normal, so that every step turns the section towards N and the
hexes (corners 0-3 the quad at θ_j, 4-7 at θ_j+1) are positively oriented. A full turn (360°) closes on
itself. A node on the axis is one node for every angle: a quad with a side on the axis sweeps a wedge
(C3D6) instead of a hexahedron; a quad touching the axis at one corner only is refused.
Sets carry over as for :mod:`.extrusion`; START and END (not for a full turn) are the section's faces
at the first and last angle. A second-order section gives 20-node hexahedra and 15-node wedges, their
midside nodes on the exact circles (:mod:`.quadratic_solid`).
"""

from __future__ import annotations

import numpy as np

from ..errors import GeometryError, OptionError
from .checks import whole_number
from .mesh import QuadMesh
from .quadratic_solid import with_midside_nodes
from .solid_mesh import SolidMesh, hex_corner_jacobians, wedge_volumes

__all__ = ["revolve"]

_ON_AXIS = 1e-9  #: a node this close to the axis (relative to the section's size) is on it
_WEDGE_FACE = np.array([-1, 1, 3, 0])  #: a wedge's face swept by the quad's side l after its axis side (l = 0: none)


def _axis_frame(mesh: QuadMesh, axis) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """The axis point a (2,), its direction u (2,) and the direction v (2,) from it to the section, in the section's
    coordinates, and each node's distance z (N,) along it and r (N,) >= 0 from it (GeometryError where the section
    lies on both sides of it)."""
    try:
        points = np.array(axis, dtype=float).reshape(2, 2)
    except (TypeError, ValueError):
        raise OptionError(f"axis must be two points ((x0, y0), (x1, y1)) in the section's plane; got {axis!r}") from None
    a, u = points[0], points[1] - points[0]
    if not np.isfinite(points).all() or np.hypot(*u) == 0.0:
        raise OptionError(f"axis must be two distinct finite points in the section's plane; got {axis!r}")
    u = u / np.hypot(*u)
    v = np.array([u[1], -u[0]])
    offset = mesh.nodes - a
    z, r = offset @ u, offset @ v
    scale = _ON_AXIS * max(float(np.ptp(mesh.nodes, axis=0).max()), 1e-300)
    if r.min() < -scale and r.max() > scale:
        raise GeometryError(f"the section lies on both sides of the axis of revolution through ({a[0]:.6g}, {a[1]:.6g}) along "
                            f"({u[0]:.6g}, {u[1]:.6g}); expected it on one side (an axisymmetric section at x >= 0 about the y axis)")
    if r.max() <= scale:
        v, r = -v, -r
    r[np.abs(r) <= scale] = 0.0
    return a, u, v, z, r


def revolve(mesh: QuadMesh, angle: float = 360.0, segments: int = 36, axis=((0.0, 0.0), (0.0, 1.0))) -> SolidMesh:
    """``mesh`` revolved by ``angle`` degrees (0 < angle <= 360) in ``segments`` even steps about ``axis`` (two points
    in the section's own 2D coordinates): hexahedra, and wedges where a quad has a side on the axis; nodes in model
    coordinates."""
    segments = whole_number(segments, "segments")
    try:
        angle = float(angle)
    except (TypeError, ValueError):
        raise OptionError(f"angle must be a number of degrees in (0, 360]; got {angle!r}") from None
    if not (0.0 < angle <= 360.0):
        raise OptionError(f"angle must be a number of degrees in (0, 360]; got {angle!r}")
    a, u, v, z, r = _axis_frame(mesh, axis)
    closed = abs(angle - 360.0) <= 1e-9
    if mesh.frame is None:
        origin, x_axis, y_axis = np.zeros(3), np.array([1.0, 0.0, 0.0]), np.array([0.0, 1.0, 0.0])
    else:
        origin, x_axis, y_axis = mesh.frame
    to_model = np.column_stack([x_axis, y_axis])  # (3, 2): a 2D vector into the model
    A, U, V, N = origin + to_model @ a, to_model @ u, to_model @ v, np.cross(x_axis, y_axis)
    copies = segments if closed else segments + 1
    theta = np.radians(angle) * np.arange(copies) / segments
    nodes = (A + z[None, :, None] * U + r[None, :, None] * (np.cos(theta)[:, None, None] * V + np.sin(theta)[:, None, None] * N))
    count = len(mesh.nodes)
    on_axis = r == 0.0
    alias = np.arange(copies * count).reshape(copies, count)
    alias[:, on_axis] = np.flatnonzero(on_axis)  # every angle's copy of an axis node is the first
    kept = np.unique(alias)
    number = np.full(copies * count, -1)
    number[kept] = np.arange(len(kept))
    index = number[alias]  # (copies, N): each copy's node number

    touching = on_axis[mesh.quads]  # (M, 4)
    axis_corners = touching.sum(axis=1)
    rotation = np.argmax(touching & touching[:, [1, 2, 3, 0]], axis=1)  # the side on the axis (wedges)
    is_wedge = axis_corners == 2
    side_on_axis = (touching & touching[:, [1, 2, 3, 0]]).any(axis=1)
    bad = (axis_corners > 0) & ~(is_wedge & side_on_axis)
    if bad.any():
        m = int(np.flatnonzero(bad)[0])
        x, y = mesh.nodes[mesh.quads[m][touching[m]][0]]
        raise GeometryError(f"a quad touches the axis of revolution at ({x:.6g}, {y:.6g}) with {int(axis_corners[m])} corner(s) but not "
                            "along a side; a section may meet the axis only along whole sides (they sweep wedges)")
    following = (np.arange(segments) + 1) % copies
    hex_quads = np.flatnonzero(~is_wedge)
    wedge_quads = np.flatnonzero(is_wedge)
    here, there = index[:segments], index[following]  # (segments, N)
    hexes = np.concatenate([here[:, mesh.quads[hex_quads]], there[:, mesh.quads[hex_quads]]], axis=2).reshape(-1, 8)
    local = mesh.quads[wedge_quads][np.arange(len(wedge_quads))[:, None], (rotation[wedge_quads][:, None] + np.arange(4)) % 4]
    qa, qb, qc, qd = local.T  # a, b on the axis
    wedges = np.stack([here[:, qa], here[:, qd], there[:, qd], here[:, qb], here[:, qc], there[:, qc]], axis=2).reshape(-1, 6)
    flipped = np.zeros(len(wedges), bool)
    if len(wedges):
        flipped = wedge_volumes(nodes.reshape(-1, 3)[kept], wedges) < 0.0
        wedges[flipped] = wedges[flipped][:, [0, 2, 1, 3, 5, 4]]
    solid_nodes = nodes.reshape(-1, 3)[kept]
    if len(hexes) and (hex_corner_jacobians(solid_nodes, hexes) <= 0.0).any():  # pragma: no cover - by construction
        raise GeometryError("a revolved hexahedron is not positively oriented")

    M, H = len(mesh.quads), len(hexes)
    element = np.empty((segments, M), np.int64)  # each (step, quad)'s element number: hexes first, then wedges
    element[:, hex_quads] = np.arange(H).reshape(segments, -1)
    element[:, wedge_quads] = H + np.arange(len(wedges)).reshape(segments, -1)
    wedge_at = np.full(M, -1)
    wedge_at[wedge_quads] = np.arange(len(wedge_quads))
    flip = flipped.reshape(segments, -1) if len(wedges) else np.zeros((segments, 0), bool)

    node_sets = {name: np.unique(index[:, ids]) for name, ids in mesh.node_sets.items()}
    element_sets = {name: element[:, ids].ravel() for name, ids in mesh.element_sets.items()}
    surfaces = {}
    for name, (quads, sides) in mesh.surfaces.items():
        wedge = is_wedge[quads]
        face = np.where(wedge, _WEDGE_FACE[(sides - rotation[quads]) % 4], 2 + sides)
        keep = face >= 0  # not the side on the axis
        surfaces[name] = (element[:, quads[keep]].ravel(), np.tile(face[keep], segments))
    if not closed:
        first_face = np.where(is_wedge, 2, 0)
        last_face = np.where(is_wedge, 4, 1)
        if len(wedges):  # a flipped wedge has its step-j quad as face 4 and its step-j+1 quad as face 2
            first_face[wedge_quads] = np.where(flip[0, wedge_at[wedge_quads]], 4, 2)
            last_face[wedge_quads] = np.where(flip[-1, wedge_at[wedge_quads]], 2, 4)
        surfaces["START"] = (element[0], first_face)
        surfaces["END"] = (element[-1], last_face)
    solid = SolidMesh(solid_nodes, hexes, wedges, node_sets=node_sets, element_sets=element_sets, surfaces=surfaces)
    if mesh.order == 1:
        return solid

    def place(points: np.ndarray, at: np.ndarray) -> np.ndarray:  # section points at fractional steps, on their circles
        offset = points - a
        along, away = offset @ u, np.maximum(offset @ v, 0.0)
        turn = np.radians(angle) * at / segments
        return A + along[:, None] * U + away[:, None] * (np.cos(turn)[:, None] * V + np.sin(turn)[:, None] * N)

    steps = np.concatenate([np.repeat(np.arange(segments), len(hex_quads)), np.repeat(np.arange(segments), len(wedge_quads))])
    return with_midside_nodes(solid, mesh, kept % count, kept // count, steps, place)
