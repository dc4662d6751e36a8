"""A strip's sides: Γ1, Π2, Γ2, Π1 (:class:`StripSides`), and how a closed loop of edges splits into them.

The ends Π1 and Π2 are two single edges of the loop; the chains of edges
between them are the long sides. Without a hint, the pair of ends is the one
that makes the strip most slender: shortest chain / its width, the larger of
the longest end and the distance between the chains a quarter, half and three
quarters along them. A pair whose chains run out along a flange and back (two
inner-bend arcs, two webs between sharp bends, the two arcs of one fillet) has
chains far apart, so it is never taken.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import GeometryError, NotNarrowError, OptionError
from .boundary import FaceBoundary
from .chordal import MIN_SLENDERNESS
from .curve import Curve, CurveChain, PolylineCurve, as_curve
from .planar import norms
from .tolerance import MODEL_TOLERANCE

_BATCH = 16  #: candidate pairs of ends whose chains are measured at once

__all__ = ["StripSides", "check_ends", "check_no_kinks", "find_ends", "sides_from_loop", "loop_is_counter_clockwise"]


@dataclass(frozen=True)
class StripSides:
    """Γ1 and Γ2 (both from Π1 to Π2) and the boundary edges they are made of.

    gamma1_edges[k] is the edge index of member k of Γ1 (a CurveChain), or of Γ1
    itself; likewise gamma2_edges. pi1_edge, pi2_edge: edge indices of the ends,
    pi1, pi2 their curves (None: the straight segment between the corners).
    edge_names[i] names edge i.
    """

    gamma1: Curve
    gamma2: Curve
    gamma1_edges: tuple[int, ...]
    gamma2_edges: tuple[int, ...]
    pi1_edge: int
    pi2_edge: int
    edge_names: tuple[str, ...]
    face_name: str = "FACE"
    pi1: Curve | None = None
    pi2: Curve | None = None

    @classmethod
    def from_curves(cls, gamma1, gamma2, face_name: str = "FACE") -> "StripSides":
        """Sides with edges named GAMMA1_k, GAMMA2_k (one per chain member), PI1, PI2."""
        g1, g2 = as_curve(gamma1), as_curve(gamma2)
        m1 = len(g1.curves) if isinstance(g1, CurveChain) else 1
        m2 = len(g2.curves) if isinstance(g2, CurveChain) else 1
        names = tuple(f"GAMMA1_{k}" for k in range(m1)) + tuple(f"GAMMA2_{k}" for k in range(m2)) + ("PI1", "PI2")
        return cls(g1, g2, tuple(range(m1)), tuple(range(m1, m1 + m2)), m1 + m2, m1 + m2 + 1, names, face_name)

    def members(self, side: int) -> list[Curve]:
        """The edge curves of Γ1 (side 1) or Γ2 (side 2), in order from Π1 to Π2."""
        gamma = self.gamma1 if side == 1 else self.gamma2
        return list(gamma.curves) if isinstance(gamma, CurveChain) else [gamma]

    def end_curve(self, end: int) -> Curve:
        """Π1 (end 1) or Π2 (end 2) as a curve from its Γ1 corner to its Γ2 corner."""
        k = 0 if end == 1 else 1
        a, b = self.gamma1.ends()[0][k], self.gamma2.ends()[0][k]
        curve = self.pi1 if end == 1 else self.pi2
        if curve is None:
            return PolylineCurve(np.array([a, b]))
        start = curve.ends()[0][0]
        return curve if norms(start - a) <= norms(start - b) else curve.reversed()

    def boundary(self) -> FaceBoundary:
        """The face's boundary for the guard: Γ1, Π2, Γ2 backwards, Π1, with the edge indices."""
        curves = self.members(1) + [self.end_curve(2)] + [c.reversed() for c in self.members(2)[::-1]] + [self.end_curve(1).reversed()]
        edges = list(self.gamma1_edges) + [self.pi2_edge] + list(self.gamma2_edges[::-1]) + [self.pi1_edge]
        return FaceBoundary.from_loop(curves, edges)


def check_ends(sides: StripSides) -> None:
    """Raise GeometryError if Π1 or Π2 has zero length (Γ1 and Γ2 meet there)."""
    p1, p2 = sides.gamma1.ends()[0], sides.gamma2.ends()[0]
    scale = max(sides.gamma1.length, sides.gamma2.length)
    for k, name in enumerate(("Π1", "Π2")):
        if norms(p1[k] - p2[k]) <= MODEL_TOLERANCE * scale:
            raise GeometryError(
                f"the end {name} has zero length: Γ1 and Γ2 meet at ({p1[k][0]:.6g}, {p1[k][1]:.6g}); "
                "expected two long sides joined by two short ends"
            )


def check_no_kinks(sides: StripSides, boundary: FaceBoundary) -> None:
    """Raise NotNarrowError where a long side turns sharply: a corner of ``boundary`` (the face's,
    see :meth:`StripSides.boundary`) between two edges of Γ1, or of Γ2, or inside one."""
    m = len(boundary.curves)
    if not len(boundary.corners):
        return
    at = boundary.corners.astype(np.int64) % m
    before = boundary.edges[np.where(boundary.corners == np.floor(boundary.corners), at - 1, at)]
    after = boundary.edges[at]
    side = np.zeros(int(boundary.edges.max()) + 1, np.int64)  # 1 on Γ1, 2 on Γ2, 0 on an end
    side[list(sides.gamma1_edges)], side[list(sides.gamma2_edges)] = 1, 2
    kink = (side[before] == side[after]) & (side[after] > 0)
    if not kink.any():
        return
    q = int(np.argmax(kink))
    x, y = boundary.corner_points[q]
    names = sides.edge_names
    where = f"where {names[before[q]]} meets {names[after[q]]}" if before[q] != after[q] else f"inside {names[after[q]]}"
    more = f" (and {int(kink.sum()) - 1} more)" if kink.sum() > 1 else ""
    raise NotNarrowError(
        f"a long side has a sharp corner: it turns by {abs(boundary.turns[q]):.3g}° at once at ({x:.6g}, {y:.6g}), "
        f"{where}{more}; sharp bends inside a long side are not meshed yet. Round each bend on both sides (an inner radius r > 0 "
        "and an outer radius r + thickness), e.g. with build123d's fillet() on the bend vertices, or make the "
        "profile with quadlayer_cad.cad.profiles.bent_strip(points, bend_radius, thickness). If the side is a "
        "smooth curve drawn as a polygon, draw it as a spline instead"
    )


def _loop_points(chords: np.ndarray, cumulative: np.ndarray, position: np.ndarray) -> np.ndarray:
    """Points (n, 2) at arc-length positions (n,) along the loop (taken round it), each on its
    curve's chord ``chords`` (m, 2, 2) at its fraction of the curve's length; the curves'
    cumulative lengths are (m + 1,). Within a sagitta of the curve: enough to tell a strip's
    width from a part's length, and no curve is evaluated."""
    position = np.mod(position, cumulative[-1])
    k = cumulative[1:-1].searchsorted(position, side="right")  # the curve each position is on
    step = (chords[:, 1] - chords[:, 0]) / (cumulative[1:] - cumulative[:-1])[:, None]  # (m, 2): chord per unit length
    return chords[k, 0] + (position - cumulative[k])[:, None] * step[k]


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
    i, j = np.arange(m)[:, None], np.arange(m)[None, :]
    a, b = ((j - i >= 2) & ((i - j) % m >= 2)).nonzero()  # every pair a < b of edges that do not touch
    cumulative = np.concatenate([[0.0], length.cumsum()])
    chain1 = cumulative[b] - cumulative[a + 1]
    chain2 = cumulative[-1] - chain1 - length[a] - length[b]
    # the width of a strip with these ends: the longer end, or the distance between the chains a
    # quarter, half and three quarters along if larger (about the width for a strip's sides; as
    # far as the part is long for a wrong pair, whose chains run out along a flange and back).
    # The end lengths alone bound the slenderness from above, so the chains are measured for the
    # most promising pairs only, a batch at a time, until no other pair could do better.
    bound = np.minimum(chain1, chain2) / np.maximum(length[a], length[b])
    order = np.argsort(-bound, kind="stable")
    chords = np.array([c.ends()[0] for c in curves])  # (m, 2, 2)
    f = np.array([0.25, 0.5, 0.75])
    first, best_slenderness = int(order[0]), -np.inf
    for at in range(0, len(order), _BATCH):
        batch = order[at : at + _BATCH]
        if bound[batch[0]] <= best_slenderness:
            break
        p1 = _loop_points(chords, cumulative, (cumulative[a[batch] + 1][:, None] + f * chain1[batch, None]).ravel())
        p2 = _loop_points(chords, cumulative, (cumulative[b[batch] + 1][:, None] + (1.0 - f) * chain2[batch, None]).ravel())
        across = norms(p1 - p2).reshape(len(batch), 3).max(axis=1)
        slenderness = np.minimum(bound[batch], np.minimum(chain1[batch], chain2[batch]) / across)
        k = int(slenderness.argmax())
        if slenderness[k] > best_slenderness:
            first, best_slenderness = int(batch[k]), float(slenderness[k])
    best = (int(a[first]), int(b[first]))
    if bound[first] < MIN_SLENDERNESS:  # the sides far apart too (a face that branches, or bulges) is told later
        raise NotNarrowError(
            f"the face is not a narrow strip: with the best choice of ends (edges {best[0]} and {best[1]}) its "
            f"long sides are only {bound[first]:.3g} times as long as its ends; expected at least {MIN_SLENDERNESS:g}"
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
            raise OptionError(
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
