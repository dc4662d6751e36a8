"""The chordal axis as a graph: where the constrained Delaunay triangulation of a face branches.

In the triangulation of a face's boundary nodes (no Steiner points), a triangle
has 1, 2 or 3 *interior* edges (edges it shares with another triangle):

- a terminal triangle (1) closes an arm, as at a round end or a corner;
- a sleeve triangle (2) carries the axis straight through;
- a junction triangle (3) is where the chordal axis branches (paper §8.3).

From a junction, each of its three interior edges starts an *arm*: the run of
sleeve triangles beyond it, up to a terminal or another junction. A sharp corner
also makes a junction, with one short arm (a fan into the corner), so the face
branches only where all three arms are longer than they are wide.
"""

from __future__ import annotations

import numpy as np

from ..errors import BranchingError
from .planar import norms

__all__ = ["triangle_neighbours", "branch_points", "check_not_branching"]

_NEXT = np.array([1, 2, 0])


def triangle_neighbours(triangles: np.ndarray) -> np.ndarray:
    """Neighbours (t, 3) int64 of triangles (t, 3): entry j is the triangle across the edge from
    corner j to corner j + 1, or -1 where that edge is on the boundary."""
    t = len(triangles)
    a, b = triangles.ravel(), triangles[:, _NEXT].ravel()
    key = np.minimum(a, b) * (int(triangles.max(initial=0)) + 1) + np.maximum(a, b)
    order = key.argsort(kind="stable")
    twice = key[order][1:] == key[order][:-1]
    first, second = order[:-1][twice], order[1:][twice]
    neighbour = np.full(3 * t, -1, np.int64)
    neighbour[first], neighbour[second] = second // 3, first // 3
    return neighbour.reshape(t, 3)


def _arm_is_long(vertices, triangles, neighbours, junction: int, slot: int) -> bool:
    """Whether the arm leaving ``junction`` across its edge ``slot`` is longer than it is wide: its
    length along the edge midpoints from the junction's centre, its width the longest edge of the
    junction triangle or crossed on the way (a fan into a corner is shorter than the junction is wide)."""
    corners = vertices[triangles[junction]]
    point = corners.mean(axis=0)
    length, width = 0.0, float(norms(corners - corners[[1, 2, 0]]).max())
    here, across = junction, slot
    for _ in range(len(triangles)):
        a, b = vertices[triangles[here, across]], vertices[triangles[here, _NEXT[across]]]
        middle = 0.5 * (a + b)
        width = max(width, float(norms(b - a)))
        length += float(norms(middle - point))
        point = middle
        if length > width:
            return True
        there = int(neighbours[here, across])
        back = int(np.argmax(neighbours[there] == here))
        onward = [j for j in range(3) if j != back and neighbours[there, j] >= 0]
        if len(onward) != 1:  # a terminal (the arm's tip is its far corner) or another junction
            if not onward:
                length += float(norms(vertices[triangles[there, (back + 2) % 3]] - point))
            return length > width
        here, across = there, onward[0]
    return False


def branch_points(vertices: np.ndarray, triangles: np.ndarray) -> np.ndarray:
    """Centres (k, 2) of the junction triangles whose three arms are all longer than wide.

    vertices (n, 2), triangles (t, 3): a constrained Delaunay triangulation of a face.
    """
    neighbours = triangle_neighbours(triangles)
    junctions = (neighbours >= 0).all(axis=1).nonzero()[0]
    found = [
        j for j in junctions
        if all(_arm_is_long(vertices, triangles, neighbours, int(j), slot) for slot in range(3))
    ]
    return vertices[triangles[found]].mean(axis=1).reshape(len(found), 2)


def check_not_branching(vertices: np.ndarray, triangles: np.ndarray) -> None:
    """Raise BranchingError (a NotNarrowError) where the face's chordal axis branches into three arms (see :func:`branch_points`)."""
    centres = branch_points(vertices, triangles)
    if len(centres):
        x, y = centres[0]
        more = f" (and at {len(centres) - 1} more place(s))" if len(centres) > 1 else ""
        raise BranchingError(
            f"the face branches near ({x:.6g}, {y:.6g}) into 3 arms{more}; the method meshes one strip "
            "(two long sides joined by two short ends) and branching faces (a T, a Y, a web between flanges) "
            "are not meshed yet. Faces cut apart at the branch mesh one by one, but their meshes do not share "
            "nodes along the cut"
        )
