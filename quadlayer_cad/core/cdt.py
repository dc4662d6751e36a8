"""Constrained Delaunay triangulation of a strip's boundary nodes (``triangle``, no Steiner points).

A long strip is triangulated in overlapping chunks: Delaunay edges of a narrow
strip depend only on nodes within about a width of them, so each chunk keeps
only what lies well inside its overlap and the pieces agree with one global
triangulation while costing less (``triangle``'s O(n log n) on short pieces).
"""

from __future__ import annotations

import numpy as np
from scipy.spatial import cKDTree

from ..errors import GeometryError

__all__ = ["triangulate_strip", "CHUNK_NODES"]

CHUNK_NODES = 4000  #: Γ1 nodes per chunk; strips with fewer nodes in all are triangulated at once
_OVERLAP = 96  #: nodes each chunk reaches past its core on either side (about 30 widths)


def check_no_steiner_points(vertices: np.ndarray, result: dict) -> None:
    """Raise GeometryError if ``triangle``'s ``result`` has vertices besides the given ones (n, 2): it added a
    Steiner point where two boundary segments cross (the boundary crosses itself)."""
    out = result.get("vertices", np.empty((0, 2)))
    if len(out) != len(vertices):
        extra = out[len(vertices):] if len(out) > len(vertices) else out[:1]
        x, y = extra[0] if len(extra) else (np.nan, np.nan)
        raise GeometryError(
            f"the profile intersects itself (or its two long sides touch) near ({x:.6g}, {y:.6g}); "
            "expected a simple closed boundary"
        )


def _triangulate_polygon(p1: np.ndarray, p2: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Triangles (t, 3) and edges (e, 2) of the polygon Γ1, Π2, Γ2 reversed, Π1; indices into [p1; p2]."""
    import triangle

    n1, n2 = len(p1), len(p2)
    vertices = np.concatenate([p1, p2])
    i1, i2 = np.arange(n1), n1 + np.arange(n2)
    segments = np.concatenate(
        [np.column_stack([i1[:-1], i1[1:]]), np.column_stack([i2[:-1], i2[1:]]), [[i1[0], i2[0]], [i1[-1], i2[-1]]]]
    )
    result = triangle.triangulate({"vertices": vertices, "segments": segments}, "pQe")
    check_no_steiner_points(vertices, result)
    return np.asarray(result["triangles"], dtype=np.int64), np.asarray(result["edges"], dtype=np.int64)


def _cuts(p1: np.ndarray, p2: np.ndarray, chunk: int) -> tuple[np.ndarray, np.ndarray]:
    """Chunk boundaries: Γ1 indices (k,) and the facing Γ2 indices (k,), both ascending, ends included."""
    c1 = np.arange(0, len(p1) - 1, chunk)[1:]
    _, c2 = cKDTree(p2).query(p1[c1])
    c2 = np.maximum.accumulate(np.asarray(c2, dtype=np.int64))
    keep = (np.diff(np.concatenate([[0], c2])) > 2 * _OVERLAP) & (c2 < len(p2) - 2 * _OVERLAP)
    c1, c2 = c1[keep], c2[keep]
    return np.concatenate([[0], c1, [len(p1)]]), np.concatenate([[0], c2, [len(p2)]])


def triangulate_strip(p1: np.ndarray, p2: np.ndarray, chunk: int = CHUNK_NODES) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Constrained Delaunay triangulation of the polygon Γ1, Π2, Γ2 reversed, Π1.

    p1 (n1, 2), p2 (n2, 2): nodes of Γ1 and Γ2, both from the Π1 end to the Π2 end.
    Returns vertices (n1 + n2, 2) = [p1; p2], triangles (t, 3) and edges (e, 2).
    Raises GeometryError when ``triangle`` would need a Steiner point (the boundary crosses itself).
    """
    n1, n2 = len(p1), len(p2)
    vertices = np.concatenate([p1, p2])
    if n1 + n2 <= 2 * chunk + 4 * _OVERLAP:
        triangles, edges = _triangulate_polygon(p1, p2)
        return vertices, triangles, edges
    cut1, cut2 = _cuts(p1, p2, chunk)
    triangles, edges = [], []
    for k in range(len(cut1) - 1):
        a1, b1 = max(cut1[k] - _OVERLAP, 0), min(cut1[k + 1] + _OVERLAP, n1)
        a2, b2 = max(cut2[k] - _OVERLAP, 0), min(cut2[k + 1] + _OVERLAP, n2)
        t, e = _triangulate_polygon(p1[a1:b1], p2[a2:b2])
        to_global = np.concatenate([np.arange(a1, b1), n1 + np.arange(a2, b2)])
        t, e = to_global[t], to_global[e]
        triangles.append(t[_in_core(t, n1, cut1[k], cut1[k + 1], cut2[k], cut2[k + 1])])
        edges.append(e[_in_core(e, n1, cut1[k], cut1[k + 1], cut2[k], cut2[k + 1])])
    return vertices, np.concatenate(triangles), np.concatenate(edges)


def _in_core(items: np.ndarray, n1: int, lo1: int, hi1: int, lo2: int, hi2: int) -> np.ndarray:
    """Mask (r,) of triangles or edges (r, c) owned by the chunk core [lo1, hi1) on Γ1, [lo2, hi2) on Γ2.

    An item is owned by the chunk that holds its smallest Γ1 vertex; an item
    with no Γ1 vertex by the chunk that holds its smallest Γ2 vertex.
    """
    on1 = items < n1
    first1 = np.where(on1, items, np.iinfo(np.int64).max).min(axis=1)
    first2 = np.where(~on1, items - n1, np.iinfo(np.int64).max).min(axis=1)
    has1 = on1.any(axis=1)
    return np.where(has1, (first1 >= lo1) & (first1 < hi1), (first2 >= lo2) & (first2 < hi2))
