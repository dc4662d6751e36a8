"""Splitting a closed loop of edges into Γ1, Π2, Γ2, Π1.

The ends Π1 and Π2 are two single edges of the loop; the chains of edges
between them are the long sides. Without a hint, the pair of ends is the one
that makes the strip most slender (shortest chain / longest end), preferring
pairs whose four corners are real corners (turning by 30° or more) over pairs
that meet their neighbours tangentially, as fillets do.
"""

from __future__ import annotations

import numpy as np

from ..errors import GeometryError, NotNarrowError
from .chordal import MIN_SLENDERNESS
from .curve import Curve, CurveChain
from .planar import norms
from .strip import StripSides

__all__ = ["find_ends", "sides_from_loop", "loop_is_counter_clockwise"]

_CORNER_DEGREES = 30.0


def _turning_degrees(curves: list[Curve]) -> np.ndarray:
    """Turning angle (m,) at the start vertex of each curve of the loop."""
    ends = np.array([c.ends()[1] for c in curves])  # (m, 2, 2): tangents at each curve's start and end
    ends /= np.maximum(norms(ends), 1e-300)[..., None]
    out, into = ends[:, 0], np.concatenate([ends[-1:, 1], ends[:-1, 1]])  # into: the previous curve's end
    return np.degrees(np.arccos(np.einsum("ij,ij->i", out, into).clip(-1.0, 1.0)))


def loop_is_counter_clockwise(curves: list[Curve]) -> bool:
    """Whether the closed loop of curves (in order) runs counter-clockwise (encloses a positive area)."""
    return sum(c.swept_area() for c in curves) > 0


def find_ends(curves: list[Curve]) -> tuple[int, int]:
    """Indices (a, b), a < b, of the two end edges of a closed loop of curves."""
    m = len(curves)
    if m < 4:
        raise NotNarrowError(
            f"the outer boundary has {m} edge(s); a narrow strip needs at least 4: "
            "two long sides and two short ends"
        )
    length = np.array([c.length for c in curves])
    corner = _turning_degrees(curves) >= _CORNER_DEGREES
    i, j = np.arange(m)[:, None], np.arange(m)[None, :]
    a, b = ((j - i >= 2) & ((i - j) % m >= 2)).nonzero()  # every pair a < b of edges that do not touch
    cumulative = np.concatenate([[0.0], length.cumsum()])
    chain1 = cumulative[b] - cumulative[a + 1]
    chain2 = cumulative[-1] - chain1 - length[a] - length[b]
    slenderness = np.minimum(chain1, chain2) / np.maximum(length[a], length[b])
    sharp = corner[a] & corner[(a + 1) % m] & corner[b] & corner[(b + 1) % m]
    pick = int(np.lexsort((slenderness, sharp))[-1])  # sharp corners first, then the most slender
    first = int(((sharp == sharp[pick]) & (slenderness == slenderness[pick])).argmax())
    best, best_key = (int(a[first]), int(b[first])), (bool(sharp[first]), float(slenderness[first]))
    if best_key[1] < MIN_SLENDERNESS:
        raise NotNarrowError(
            f"the face is not a narrow strip: with the best choice of ends (edges {best[0]} and {best[1]}) its "
            f"long sides are only {best_key[1]:.3g} times as long as its ends; expected at least {MIN_SLENDERNESS:g}"
        )
    return best


def sides_from_loop(
    curves: list[Curve],
    edge_ids: list[int],
    edge_names: tuple[str, ...],
    ends: tuple[int, int] | None = None,
    face_name: str = "FACE",
) -> StripSides:
    """StripSides of a closed loop of curves (in loop order, each running along the loop).

    ``edge_ids[k]`` is the edge index of curve k; ``ends`` are positions in the
    loop of Π1 and Π2 (found by :func:`find_ends` when None). Γ1 is chosen so
    that it lies to the left of the axis, so quads (N1j, N2j, N2j+1, N1j+1) are
    counter-clockwise.
    """
    m = len(curves)
    if ends is None:
        a, b = find_ends(curves)
    else:
        a, b = sorted(int(e) % m for e in ends)
        if a == b or (b - a) < 2 or (a - b) % m < 2:
            raise GeometryError(
                f"the ends must be two edges that do not touch each other; got loop positions {a} and {b}"
            )
    if not loop_is_counter_clockwise(curves):
        curves = [c.reversed() for c in curves[::-1]]
        edge_ids = list(edge_ids)[::-1]
        a, b = sorted((m - 1 - a, m - 1 - b))
    chain1 = list(range(a + 1, b))  # runs Π1 -> Π2, right of the axis: Γ2
    chain2 = [k % m for k in range(b + 1, a + m)]  # runs Π2 -> Π1; reversed it is Γ1
    gamma2 = [curves[k] for k in chain1]
    gamma1 = [curves[k].reversed() for k in chain2[::-1]]
    return StripSides(
        gamma1=CurveChain(gamma1) if len(gamma1) > 1 else gamma1[0],
        gamma2=CurveChain(gamma2) if len(gamma2) > 1 else gamma2[0],
        gamma1_edges=tuple(edge_ids[k] for k in chain2[::-1]),
        gamma2_edges=tuple(edge_ids[k] for k in chain1),
        pi1_edge=edge_ids[a],
        pi2_edge=edge_ids[b],
        edge_names=edge_names,
        face_name=face_name,
        pi1=curves[a],
        pi2=curves[b],
    )
