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

import math
from dataclasses import dataclass, field

import numpy as np

from ..errors import BranchingError
from .cdt import check_no_steiner_points
from .crossing import refuse_crossing
from .planar import cross, norms

__all__ = ["triangle_neighbours", "branch_points", "check_not_branching", "strip_has_junctions", "AxisGraph", "loops_graph", "loops_triangulation",
           "branch_triangles", "counter_clockwise"]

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


def _arm_is_long(vertices, triangles, neighbours, junction: int, slot: int, to_junction: bool = False) -> bool:
    """Whether the arm leaving ``junction`` across its edge ``slot`` is longer than it is wide: its
    length along the edge midpoints from the junction's centre, its width the longest edge of the
    junction triangle or crossed on the way (a fan into a corner is shorter than the junction is wide).
    With ``to_junction``, an arm that reaches another junction counts as long however short it is (two
    junction triangles side by side are where four arms cross). (A walk of a few steps: in Python floats,
    which numpy's per-call overhead on 2-vectors would make several times slower.)"""
    corners = vertices[triangles[junction]]
    x, y = (float(v) for v in corners.mean(axis=0))
    length, width = 0.0, float(norms(corners - corners[[1, 2, 0]]).max())
    here, across = junction, slot
    for _ in range(len(triangles)):
        (ax, ay), (bx, by) = vertices[triangles[here, across]].tolist(), vertices[triangles[here, _NEXT[across]]].tolist()
        mx, my = 0.5 * (ax + bx), 0.5 * (ay + by)
        width = max(width, math.sqrt((bx - ax) * (bx - ax) + (by - ay) * (by - ay)))
        length += math.sqrt((mx - x) * (mx - x) + (my - y) * (my - y))
        x, y = mx, my
        if length > width:
            return True
        there = int(neighbours[here, across])
        around = neighbours[there].tolist()
        back = around.index(here)
        onward = [j for j in range(3) if j != back and around[j] >= 0]
        if len(onward) != 1:  # a terminal (the arm's tip is its far corner) or another junction
            if not onward:
                tx, ty = vertices[triangles[there, (back + 2) % 3]].tolist()
                length += math.sqrt((tx - x) * (tx - x) + (ty - y) * (ty - y))
            elif to_junction:
                return True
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


def strip_has_junctions(triangles: np.ndarray, gamma1_count: int, count: int) -> bool:
    """Whether any of the triangles (t, 3) of a strip's vertices [Γ1 (gamma1_count); Γ2] (``count`` in all, each side
    from Π1 to Π2, as :func:`~quadlayer_cad.core.cdt.triangulate_strip` numbers them) is a junction: has no boundary
    edge (consecutive nodes of a side, or an end: Π1 from 0 to gamma1_count, Π2 from gamma1_count - 1 to count - 1).
    Found from the numbering alone, without the neighbour search (a long strip's takes a tenth of its time)."""
    a, b = triangles, triangles[:, _NEXT]
    lo, hi = np.minimum(a, b), np.maximum(a, b)
    along = (hi - lo == 1) & ((hi < gamma1_count) | (lo >= gamma1_count))
    ends = ((lo == 0) & (hi == gamma1_count)) | ((lo == gamma1_count - 1) & (hi == count - 1))
    return bool((~(along | ends).any(axis=1)).any())


def check_not_branching(vertices: np.ndarray, triangles: np.ndarray, gamma1_count: int | None = None) -> None:
    """Raise BranchingError (a NotNarrowError) where the face's chordal axis branches into three arms (see :func:`branch_points`).
    ``gamma1_count``: where the vertices are a strip's [Γ1; Γ2], how many are on Γ1 (a strip with no junction triangle,
    :func:`strip_has_junctions`, is not searched)."""
    if gamma1_count is not None and not strip_has_junctions(triangles, gamma1_count, len(vertices)):
        return
    centres = branch_points(vertices, triangles)
    if len(centres):
        x, y = centres[0]
        more = f" (and at {len(centres) - 1} more place(s))" if len(centres) > 1 else ""
        raise BranchingError(
            f"the face branches near ({x:.6g}, {y:.6g}) into 3 arms{more}: it is no one strip (two long sides joined by "
            "two short ends). ql.mesh_face cuts a face that branches into arms at its branch points and meshes them as "
            "one; where it says this, one of the arms there is about as short as it is wide (a stub), too short to be "
            "an arm of its own: lengthen it, or take it off"
        )


@dataclass(frozen=True)
class AxisGraph:
    """The chordal axis of a whole face as a graph (paper §8.3): its branch points, the tips of its arms,
    and the arms between them.

    branch_points (b, 2): centres of the junction triangles whose three arms are all longer than wide (or
    reach another junction: where four arms cross, two branch points side by side);
    tips (e, 2): the far corners of the terminal triangles that end an arm; arms: one polyline (k, 2) per
    arm, through the midpoints of the interior edges it crosses, from a node to a node (a loop, as round
    a ring, is closed: its first point again at its end); arm_nodes (a, 2): each arm's two nodes as
    indices into [branch_points; tips] (-1 for a loop's); junction_corners (b, 3, 2): the corners of each
    branch point's junction triangle, counter-clockwise (the arms leave it across its three sides).
    """

    branch_points: np.ndarray
    tips: np.ndarray
    arms: tuple[np.ndarray, ...]
    arm_nodes: np.ndarray
    junction_corners: np.ndarray = field(default_factory=lambda: np.zeros((0, 3, 2)))

    @classmethod
    def of_triangulation(cls, vertices: np.ndarray, triangles: np.ndarray) -> "AxisGraph":
        """The graph of a constrained Delaunay triangulation (vertices (n, 2), triangles (t, 3)) of a face's
        boundary nodes, holes left out. A junction with a short arm (a fan into a sharp corner) counts as a
        sleeve: the axis runs on through it."""
        neighbours = triangle_neighbours(triangles)
        interior = (neighbours >= 0).sum(axis=1)
        junctions = _junction_triangles(vertices, triangles, neighbours)
        centres = vertices[triangles[junctions]].mean(axis=1).reshape(len(junctions), 2)
        node_of = {j: k for k, j in enumerate(junctions)}
        tips, arms, arm_nodes = [], [], []
        seen = np.zeros((len(triangles), 3), bool)  # interior edges walked (either way)

        def walk(start: int, slot: int, first_node: int, first_point: np.ndarray) -> None:
            points, here, across = [first_point], start, slot
            for _ in range(len(triangles) + 1):
                seen[here, across] = True
                a, b = vertices[triangles[here, across]], vertices[triangles[here, _NEXT[across]]]
                points.append(0.5 * (a + b))
                there = int(neighbours[here, across])
                back = int(np.argmax(neighbours[there] == here))
                seen[there, back] = True
                if there in node_of:  # another branch point
                    points.append(centres[node_of[there]])
                    arms.append(np.array(points))
                    arm_nodes.append((first_node, node_of[there]))
                    return
                onward = [j for j in range(3) if j != back and neighbours[there, j] >= 0]
                if not onward:  # a terminal triangle: the arm ends at its far corner
                    tips.append(vertices[triangles[there, (back + 2) % 3]])
                    points.append(tips[-1])
                    arms.append(np.array(points))
                    arm_nodes.append((first_node, len(junctions) + len(tips) - 1))
                    return
                ahead = onward[0] if len(onward) == 1 else _straightest(vertices, triangles, there, back, onward)
                if seen[there, ahead]:
                    if first_node < 0:  # round a loop, back where it started
                        arms.append(np.array(points[1:] + [points[1]]))
                        arm_nodes.append((-1, -1))
                    elif first_node >= len(junctions):  # a fan into a corner that joins an arm already walked
                        tips.pop()
                    return
                here, across = there, ahead
            raise RuntimeError("the axis walk did not end")  # a triangulation that is not a face's

        for j in junctions:
            for slot in range(3):
                if not seen[j, slot]:
                    walk(j, slot, node_of[j], centres[node_of[j]])
        for t in np.flatnonzero(interior == 1):  # arms from a tip to a tip (a strip), not yet walked
            slot = int(np.argmax(neighbours[t] >= 0))
            if not seen[t, slot]:
                tips.append(vertices[triangles[t, (slot + 2) % 3]])
                walk(int(t), slot, len(junctions) + len(tips) - 1, tips[-1])
        for t in np.flatnonzero(interior == 2):  # loops: a ring with no branch point
            slot = int(np.argmax(neighbours[t] >= 0))
            if not seen[t, slot]:
                walk(int(t), slot, -1, np.zeros(2))
        corners = counter_clockwise(vertices[triangles[junctions]].reshape(len(junctions), 3, 2))
        return cls(centres, np.array(tips).reshape(len(tips), 2), tuple(arms), np.array(arm_nodes, np.int64).reshape(len(arms), 2), corners)


def _junction_triangles(vertices: np.ndarray, triangles: np.ndarray, neighbours: np.ndarray) -> list[int]:
    """The triangles with three interior edges whose arms are all long (not a fan into a sharp corner)."""
    found, long = _long_arms(vertices, triangles, neighbours)
    return found[long.all(axis=1)].tolist()


def _long_arms(vertices: np.ndarray, triangles: np.ndarray, neighbours: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The triangles with three interior edges (k,) and which of their arms are long (k, 3) bool (reaching another
    such triangle counts as long, :func:`_arm_is_long`)."""
    found = np.flatnonzero((neighbours >= 0).all(axis=1))
    long = np.array([[_arm_is_long(vertices, triangles, neighbours, int(j), slot, to_junction=True) for slot in range(3)]
                     for j in found], bool).reshape(len(found), 3)
    return found, long


def counter_clockwise(corners: np.ndarray) -> np.ndarray:
    """Triangles' corners (k, 3, 2), each triangle's turned counter-clockwise."""
    clockwise = cross(corners[:, 1] - corners[:, 0], corners[:, 2] - corners[:, 0]) < 0
    corners[clockwise] = corners[clockwise][:, ::-1]
    return corners


def branch_triangles(vertices: np.ndarray, triangles: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """The branch points of a triangulation (:meth:`AxisGraph.of_triangulation`'s, without walking its arms): their
    centres (b, 2), their junction triangles' corners (b, 3, 2), counter-clockwise, and those triangles (b,); and the
    triangles (k,) with three interior edges of which exactly one arm is short: where a bar meets a stub shorter than
    it is wide (a nub, a low rib, a flange standing a little past a web), or a fan into a sharp corner (a bend's);
    which of the two it is, the caller tells from the face's corners."""
    found, long = _long_arms(vertices, triangles, triangle_neighbours(triangles))
    junctions = found[long.all(axis=1)]
    corners = vertices[triangles[junctions]].reshape(len(junctions), 3, 2)
    return corners.mean(axis=1), counter_clockwise(corners), junctions, found[long.sum(axis=1) == 2]


def _straightest(vertices, triangles, here: int, back: int, onward: list[int]) -> int:
    """The way on through a junction with a short arm: the interior edge other than the short arm's (the
    one whose far side is longer)."""
    lengths = [float(norms(vertices[triangles[here, j]] - vertices[triangles[here, _NEXT[j]]])) for j in onward]
    return onward[int(np.argmax(lengths))]


def loops_graph(loops: list[np.ndarray]) -> tuple[AxisGraph, np.ndarray, np.ndarray]:
    """The axis graph of the face bounded by closed polygons ``loops`` (the outer one first, then the holes;
    each (n, 2), counter-clockwise or not, its first point not repeated): the graph, and the constrained
    Delaunay triangulation it was read from (vertices (N, 2), triangles (t, 3))."""
    vertices, triangles = loops_triangulation(loops)
    return AxisGraph.of_triangulation(vertices, triangles), vertices, triangles


def loops_triangulation(loops: list[np.ndarray]) -> tuple[np.ndarray, np.ndarray]:
    """The constrained Delaunay triangulation (vertices (N, 2), triangles (t, 3)) of the face bounded by closed
    polygons ``loops`` (as :func:`loops_graph` takes them), holes left out."""
    import triangle

    for loop in loops:  # (triangle may crash on a loop that crosses itself)
        refuse_crossing(loop)
    vertices = np.concatenate(loops)
    starts = np.concatenate([[0], np.cumsum([len(p) for p in loops])])
    segments = np.concatenate([np.column_stack([np.arange(a, b), np.roll(np.arange(a, b), -1)]) for a, b in zip(starts[:-1], starts[1:])])
    holes = [_inside(p) for p in loops[1:]]
    data = {"vertices": vertices, "segments": segments}
    if holes:
        data["holes"] = np.array(holes)
    result = triangle.triangulate(data, "pQ")
    check_no_steiner_points(vertices, result)
    return vertices, np.asarray(result["triangles"], dtype=np.int64)


def _inside(polygon: np.ndarray) -> np.ndarray:
    """A point just inside the closed polygon (n, 2), either way round: beside the middle of its longest side,
    on the side its area says is in."""
    side = np.roll(polygon, -1, axis=0) - polygon
    area = 0.5 * float((polygon[:, 0] * np.roll(polygon[:, 1], -1) - np.roll(polygon[:, 0], -1) * polygon[:, 1]).sum())
    k = int(np.argmax(norms(side)))
    left = np.array([-side[k, 1], side[k, 0]]) * (1.0 if area > 0 else -1.0)
    return polygon[k] + 0.5 * side[k] + 1e-3 * left
