"""Verdict quadrilateral quality metrics, vectorised over elements.

Definitions follow the Verdict library (Sandia), for planar quads with corners
P0..P3 counter-clockwise and edges e_i = P_{i+1} - P_i:

- scaled Jacobian: min over corners of (e_{i-1} × e_i) / (|e_{i-1}| |e_i|);
  1 for a rectangle, sin 60° = 0.866 for a 60° rhombus, < 0 when inverted;
  0 for a degenerate (zero-length edge) quad.
- aspect ratio: ½ h_max (|e0|+|e1|+|e2|+|e3|) / (|e0 × e1| + |e2 × e3|); 1 for a square.
- skew: |X̂1 · X̂2| with principal axes X1 = P1+P2−P0−P3, X2 = P2+P3−P0−P1.
- minimum / maximum interior angle in degrees (the maximum becomes 360 − max
  when a corner's signed area is negative, as Verdict does).

All functions take nodes (N, 2) and quads (M, 4) and return (M,) arrays.
"""

from __future__ import annotations

import numpy as np

from .planar import cross, norms

__all__ = [
    "scaled_jacobian",
    "opposite_edge_ratio",
    "aspect_ratio",
    "skew",
    "angles",
    "corner_angles",
    "quality_summary",
    "signed_area",
    "corner_jacobian_ratio",
    "corner_jacobians",
    "corner_jacobians_and_areas",
    "corner_rows",
    "corner_jacobians_of_edges",
    "opposite_edge_ratio_of_lengths",
    "opposite_edge_ratio_of_rows",
    "edge_terms",
    "corner_jacobian_rows",
]

_COLLAPSED = 1e-9  #: an edge this much shorter than its quad's longest has collapsed
_TINY = np.finfo(float).tiny
_NEXT = np.array([1, 2, 3, 0])  #: index of corner i + 1 (an np.roll along the corners, without its overhead)
_PREV = np.array([3, 0, 1, 2])  #: index of corner i - 1


def _edges(nodes: np.ndarray, quads: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Corner points (M, 4, 2) and edges e_i = P_{i+1} - P_i (M, 4, 2)."""
    p = np.asarray(nodes, dtype=float)[np.asarray(quads)]
    return p, p[:, _NEXT] - p


def corner_jacobians(nodes: np.ndarray, quads: np.ndarray) -> np.ndarray:
    """Scaled corner Jacobians (M, 4): (e_{i-1} × e_i) / (|e_{i-1}| |e_i|).

    A corner with an edge shorter than 1e-9 of its quad's longest edge is
    degenerate (the quad has collapsed to a triangle there) and scores 0.
    """
    return corner_jacobians_of_edges(_edges(nodes, quads)[1])


def corner_jacobians_and_areas(nodes: np.ndarray, quads: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """:func:`corner_jacobians` (M, 4) and :func:`signed_area` (M,) from one pass over the corners."""
    p, e = _edges(nodes, quads)
    return corner_jacobians_of_edges(e), 0.5 * cross(p, p[:, _NEXT]).sum(axis=1)


def corner_jacobians_of_edges(e: np.ndarray, length: np.ndarray | None = None) -> np.ndarray:
    """Scaled corner Jacobians (M, 4) of quads with edges e (M, 4, 2) (see :func:`corner_jacobians`); ``length``:
    the edges' lengths (M, 4), if already known."""
    length = norms(e) if length is None else length
    return corner_jacobian_rows(e[:, :, 0].T, e[:, :, 1].T, length.T).T


def corner_jacobian_rows(ex: np.ndarray, ey: np.ndarray, length: np.ndarray) -> np.ndarray:
    """Scaled corner Jacobians (4, M), row i at corner P_i, of edges e_i = (ex[i], ey[i]) (4, M) of lengths (4, M)."""
    before = length[_PREV]
    denominator = before * length
    j = (ex[_PREV] * ey - ey[_PREV] * ex) / np.maximum(denominator, _TINY)  # where the maximum binds, the corner is degenerate
    degenerate = (denominator <= _TINY) | (np.minimum(before, length) <= _COLLAPSED * length.max(axis=0))
    return np.where(degenerate, 0.0, j)


def corner_jacobian_ratio(nodes: np.ndarray, quads: np.ndarray) -> np.ndarray:
    """min / mean of the (unscaled) corner Jacobians (M,): what gmsh's getElementQualities(..., "minSJ")
    returns for linear quads. Not Verdict's scaled Jacobian: a 60° rhombus scores 1 here, 0.866 there."""
    _, e = _edges(nodes, quads)
    j = cross(e[:, _PREV], e)
    return j.min(axis=1) / j.mean(axis=1)


def corner_rows(nodes: np.ndarray, quads: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Edge lengths |e_i| (4, M) and scaled corner Jacobians (4, M) (:func:`corner_jacobians`, transposed), row i
    for edge e_i and corner P_i: the same numbers, worked out on contiguous rows of one coordinate (about three
    times faster than the (M, 4, 2) layout on hundreds of quads; what smoothing asks for at every sweep)."""
    corners = np.asarray(quads).T
    x, y = nodes[:, 0][corners], nodes[:, 1][corners]
    ex, ey = x[_NEXT] - x, y[_NEXT] - y
    length = np.sqrt(ex * ex + ey * ey)
    return length, corner_jacobian_rows(ex, ey, length)


def scaled_jacobian(nodes: np.ndarray, quads: np.ndarray) -> np.ndarray:
    """Verdict scaled Jacobian (M,), in [-1, 1]."""
    return np.clip(corner_rows(np.asarray(nodes, dtype=float), quads)[1].min(axis=0), -1.0, 1.0)


def signed_area(nodes: np.ndarray, quads: np.ndarray) -> np.ndarray:
    """Signed area (M,) by the shoelace formula; > 0 for counter-clockwise quads."""
    p, _ = _edges(nodes, quads)
    return 0.5 * cross(p, p[:, _NEXT]).sum(axis=1)


def opposite_edge_ratio(nodes: np.ndarray, quads: np.ndarray) -> np.ndarray:
    """The smaller of the two opposite-edge length ratios (M,), each taken <= 1: 1 for a
    parallelogram, however thin; towards 0 as a quad tapers into a triangle."""
    return opposite_edge_ratio_of_lengths(norms(_edges(nodes, quads)[1]))


def opposite_edge_ratio_of_lengths(length: np.ndarray) -> np.ndarray:
    """:func:`opposite_edge_ratio` (M,) of quads whose edges are ``length`` (M, 4) long."""
    return opposite_edge_ratio_of_rows(length.T)


def opposite_edge_ratio_of_rows(length: np.ndarray) -> np.ndarray:
    """:func:`opposite_edge_ratio` (M,) of quads whose edges are ``length`` (4, M) long, a row an edge (:func:`corner_rows`)."""
    near, far = length[:2], length[2:]  # the opposite edges 0 and 2, 1 and 3
    ratio = np.minimum(near, far) / np.maximum(np.maximum(near, far), _TINY)
    return np.minimum(ratio[0], ratio[1])


def edge_terms(nodes: np.ndarray, quads: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Edges e_i (M, 4, 2), their lengths (M, 4) and the scaled corner Jacobians (M, 4), in one pass: what a
    quality and its gradient share."""
    _, e = _edges(nodes, quads)
    length = norms(e)
    return e, length, corner_jacobians_of_edges(e, length)


def aspect_ratio(nodes: np.ndarray, quads: np.ndarray) -> np.ndarray:
    """Verdict aspect ratio (M,); 1 for a square, large for slivers, inf if degenerate."""
    _, e = _edges(nodes, quads)
    length = norms(e)
    denominator = np.abs(cross(e[:, 0], e[:, 1])) + np.abs(cross(e[:, 2], e[:, 3]))
    with np.errstate(invalid="ignore", divide="ignore"):
        ratio = 0.5 * length.max(axis=1) * length.sum(axis=1) / denominator
    return np.where(denominator > _TINY, ratio, np.inf)


def skew(nodes: np.ndarray, quads: np.ndarray) -> np.ndarray:
    """Verdict skew (M,): 0 for a rectangle, towards 1 as the quad shears."""
    p, _ = _edges(nodes, quads)
    x1 = p[:, 1] + p[:, 2] - p[:, 0] - p[:, 3]
    x2 = p[:, 2] + p[:, 3] - p[:, 0] - p[:, 1]
    n1, n2 = norms(x1), norms(x2)
    ok = (n1 > _TINY) & (n2 > _TINY)
    with np.errstate(invalid="ignore", divide="ignore"):
        value = np.abs(np.einsum("ij,ij->i", x1, x2)) / (n1 * n2)
    return np.where(ok, value, 0.0)


def angles(nodes: np.ndarray, quads: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Minimum and maximum interior angle in degrees, each (M,)."""
    _, e = _edges(nodes, quads)
    length = norms(e)
    nxt = e[:, _NEXT]
    denominator = length * length[:, _NEXT]
    with np.errstate(invalid="ignore", divide="ignore"):
        cosine = -np.einsum("mij,mij->mi", e, nxt) / denominator
    corner = np.degrees(np.arccos(np.clip(cosine, -1.0, 1.0)))
    degenerate = (denominator <= _TINY).any(axis=1)
    smallest = np.where(degenerate, 360.0, corner.min(axis=1))
    largest = corner.max(axis=1)
    folded = (cross(e, nxt) < 0).any(axis=1)
    largest = np.where(folded, 360.0 - largest, largest)
    return smallest, np.where(degenerate, 0.0, largest)


def corner_angles(nodes: np.ndarray, quads: np.ndarray) -> np.ndarray:
    """Each quad's interior angle (M, 4) at each corner, in degrees, 0 to 360: from the edge to the next corner round
    counter-clockwise to the edge to the one before (above 180 where a quad is not convex there)."""
    p = nodes[quads]
    ahead, behind = p[:, _NEXT] - p, p[:, _PREV] - p
    return np.degrees(np.arctan2(cross(ahead, behind), (ahead * behind).sum(axis=-1))) % 360.0


def quality_summary(nodes: np.ndarray, quads: np.ndarray) -> dict[str, float]:
    """Summary statistics of all metrics, as plain floats."""
    sj = scaled_jacobian(nodes, quads)
    ar = aspect_ratio(nodes, quads)
    sk = skew(nodes, quads)
    lo, hi = angles(nodes, quads)
    return {
        "elements": int(len(quads)),
        "min_scaled_jacobian": float(sj.min()),
        "mean_scaled_jacobian": float(sj.mean()),
        "inverted": int((sj <= 0).sum()),
        "below_0.5": int((sj < 0.5).sum()),
        "max_aspect_ratio": float(ar.max()),
        "mean_aspect_ratio": float(ar.mean()),
        "max_skew": float(sk.max()),
        "min_angle": float(lo.min()),
        "max_angle": float(hi.max()),
    }
