"""Round end caps with layers: the cap cut off at its chord and meshed as two quarter blocks.

A strip's end Π is a *cap* when it is smooth and leaves its corners at :data:`CAP_DEGREES` or
more to its chord (a semicircle leaves them at 90°; a straight cut at 0°). With one layer the
end column is the chord and the cap is left to the chord correction, as for any curved end.
With k >= 2 layers the strip's last column is the chord, straight, and the cap beyond it is
split by the line from the chord's middle node c, normal to the chord, to the point T where it
meets the cap; each half is a corner block (:func:`~quadlayer_cad.core.corner_blocks.round_block`)
with its corner R at c::

          T
       .--+--.            quarter 1: c, A and the cap from A to T
     /    |    \\          quarter 2: c, T and the cap from T to B
    A --- c --- B   (the chord: the strip's end column, k segments)
"""

from __future__ import annotations

import numpy as np

from .assembly import Assembly, Rim
from .bends import side_corners
from .corner_blocks import round_block
from .curve import Curve, CurveChain
from .intersect import intersect_lines
from .planar import norms, turn_degrees, units
from .sides import StripSides

__all__ = ["CAP_DEGREES", "is_cap", "cap_block"]

CAP_DEGREES = 30.0
"""An end that leaves its corners at this angle or more to its chord, smoothly, is a round cap."""


def _end_curve(sides: StripSides, end: int) -> tuple[Curve, tuple[int, ...]]:
    members, edges = sides.end_members(end)
    return (CurveChain(members) if len(members) > 1 else members[0]), edges


def is_cap(sides: StripSides, end: int) -> bool:
    """Whether Π1 (end 1) or Π2 (end 2) is a round cap (see :data:`CAP_DEGREES`)."""
    if (sides.pi1 if end == 1 else sides.pi2) is None:
        return False
    curve, _ = _end_curve(sides, end)
    if len(side_corners(curve)[0]):
        return False  # a chamfered end: corners inside it
    points, tangent = curve.ends()
    chord = np.tile(points[1] - points[0], (2, 1))
    return bool((np.abs(turn_degrees(chord, tangent)) >= CAP_DEGREES).all())


def cap_block(assembly: Assembly, sides: StripSides, end: int, column: np.ndarray, gap: int) -> None:
    """Mesh the cap of Π1 (end 1) or Π2 (end 2) beyond the straight column (k + 1,) of node indices from
    its Γ1 corner A to its Γ2 corner B, k >= 2, into ``assembly``; its quads lie in the column gap ``gap``."""
    curve, edges = _end_curve(sides, end)
    rim = Rim(curve, edges, sides.edge_names, "PI1" if end == 1 else "PI2")
    k = len(column) - 1
    half = k // 2
    middle, a, b = assembly.nodes[column[[half, 0, -1]]]
    normal = units(np.array([a[1] - b[1], b[0] - a[0]]))
    outward = curve.point(np.array([0.5]))[0] - middle
    normal = normal if normal @ outward >= 0 else -normal
    guess = curve.locate((middle + norms(outward) * normal)[None])
    u_t, ok = intersect_lines(curve, middle[None], normal[None], guess)
    u_t = u_t if ok[0] else np.array([0.5])
    top = assembly.rim_nodes(rim, u_t)[0]
    assembly.add_to_set(sides.edge_names[edges[0]], column[:1])
    assembly.add_to_set(sides.edge_names[edges[-1]], column[-1:])
    assembly.add_to_set(rim.side_set, column[[0, -1]])
    rise = assembly.spoke(column[half], top, max(half, k - half))
    u_t = float(u_t[0])
    quads = np.concatenate([
        round_block(assembly, rim, column[half::-1], rise, 0.0, u_t, 0.5 * u_t),
        round_block(assembly, rim, rise, column[half:], u_t, 1.0, 0.5 * (u_t + 1.0)),
    ])
    along = (assembly.nodes[quads].mean(axis=1) - a) @ (b - a) / ((b - a) @ (b - a))
    assembly.add_quads(quads, gap, np.clip((k * along).astype(np.int64), 0, k - 1))  # the layer across the strip it faces
