"""A branching face cut into pieces at the branch points of its chordal axis: junctions and arms (paper §8.3).

The face's wires are closed chains, the face on the left of each (:class:`~quadlayer_cad.core.wires.Wires`: a
*position* w + t is the point at normalised arc length t of wire w; a ring's walls run between two wires).
The axis graph of the wires' samples gives each branch point's junction triangle, whose three corners P0, P1,
P2 (counter-clockwise) lie on the wires; arm k leaves it across the side P_k P_{k+1} and, where both lie on
one wire, its boundary is that wire from P_k on to P_{k+1}.

Each arm is cut straight across from the crotch where it meets its neighbour (:mod:`quadlayer_cad.core.cuts`).
Junction triangles side by side are one junction (a cross); triangles much wider than the arms make a wide
patch (a hub), cut off where the arms leave it. A stub lower than it is wide (a nub: a rib, a flange a little past
its web, a round bead) is part of a junction of the two arms either side of it; a step in a strip's thickness (a notch, a
plateau, a lip at the end: :mod:`~quadlayer_cad.core.steps`) makes a block of the strip a junction of one or two
cuts.

Cut k runs from ``start`` (on the side its arm's loop run starts from, near P_k) to ``end`` (near P_{k+1});
the arm lies on the left of the loop from start on to end, the junction on the left of the cut from start
to end. The arms are the pieces between the junctions: walking the loop forward from a cut's start to the
next cut end, across that cut to its start, and on, until back.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import BranchingError, NotNarrowError
from .axis_graph import branch_triangles, counter_clockwise, triangle_neighbours
from .cuts import CROTCH_DEGREES, FILLET_REACH, arm_cut, crotch, crotch_point, ray_hit
from .planar import cross, next_rows, norms, turn_degrees, units
from .steps import CORNER_DEGREES, find_steps, step_blocks
from .wires import Wires, distance_on

__all__ = ["Cut", "Junction", "Run", "Crossing", "Decomposition", "Patch", "decompose", "with_cuts"]

_ELONGATED = 2.0
"""A wide region longer than this many times its widest triangle's circumcircle is a thick arm, not a hub."""
WIDE_RATIO = 3.0
"""The default ``hub_ratio``: a triangle whose circumcircle is this many times as wide as the arms is part of a
wide piece (a hub, a blob): the paper's width threshold (§8.3)."""
@dataclass(frozen=True)
class Cut:
    """A straight cut across an arm, from loop position ``start`` to ``end``; ``junction`` and ``arm`` say whose
    (``patch`` for a wide patch's, whose ``junction`` is -1)."""

    start: float
    end: float
    junction: int
    arm: int
    patch: int = -1


@dataclass(frozen=True)
class Patch:
    """A wide piece (a hub, a blob): where the triangulation's triangles are wider than the arms, with the branch
    points inside it. ``cuts``: where narrow arms leave it, in loop order; it lies on the left of each from start
    to end."""

    cuts: tuple[int, ...]


@dataclass(frozen=True)
class Junction:
    """A branch point: its centre (2,), its cuts (three, or four where two branch points are side by side; indices
    into the decomposition's cuts, counter-clockwise) and the crotches at its corners P0, P1, ... where arm k
    starts ((a, b) loop positions, or None)."""

    centre: np.ndarray
    cuts: tuple[int, int, int]
    crotches: tuple[tuple[float, float] | None, ...]


@dataclass(frozen=True)
class Run:
    """The loop from position ``start`` on to ``end`` (through 0 if end < start; empty if equal)."""

    start: float
    end: float


@dataclass(frozen=True)
class Crossing:
    """Cut ``cut`` walked from its end to its start (as an arm's boundary does)."""

    cut: int


@dataclass(frozen=True)
class Decomposition:
    """The loop, the cuts, the junctions and the arms (each its boundary: runs and crossings, counter-clockwise)."""

    wires: Wires
    cuts: tuple[Cut, ...]
    junctions: tuple[Junction, ...]
    arms: tuple[tuple[Run | Crossing, ...], ...]
    patches: tuple[Patch, ...] = ()

    def cut_points(self, k: int) -> np.ndarray:
        """The start and end (2, 2) of cut k."""
        cut = self.cuts[k]
        return self.wires.point(np.array([cut.start, cut.end]))


def decompose(wires: Wires, vertices: np.ndarray, triangles: np.ndarray, width: float = np.inf,
              hub_ratio: float = WIDE_RATIO) -> Decomposition:
    """The cuts at the branch points of the triangulation (vertices (n, 2), triangles (t, 3)) of the face bounded by
    ``wires``, and the arms between them. With the arms' ``width``, triangles whose circumradius passes ``hub_ratio`` / 2 times the width make wide patches,
    cut off where narrow arms leave them; their branch points are not junctions. NotNarrowError where the cuts
    cross or a walk finds no arm (branch points too close)."""
    cuts, patches = [], []
    branch_points, junction_corners, junction_triangles, nub_triangles = branch_triangles(vertices, triangles)
    radii = _circumradii(vertices[triangles])
    wide = radii > 0.5 * hub_ratio * width
    region, _ = _wide_regions(triangles, wide)
    for r in range(int(region.max()) + 1):  # a wide region much longer than its widest circle is a thick arm, no hub
        mine = region == r
        points = vertices[np.unique(triangles[mine])]
        if _extent(points) > _ELONGATED * 2.0 * radii[mine].max():
            wide[mine] = False
    for mouths in _wide_regions(triangles, wide)[1] if wide.any() else []:
        if not mouths:  # the whole face is wide: not narrow anywhere
            continue
        first = len(cuts)
        for a, b in mouths:
            corners = vertices[[a, b]]
            t = wires.located(corners)
            reach = FILLET_REACH * float(norms(corners[1] - corners[0]))
            crotches = tuple(crotch(wires, float(x), reach) for x in t)
            made = arm_cut(wires, corners, t, crotches, 0)
            if _along_boundary(wires, *made):
                continue  # (a fan into a corner of the patch, no arm: a double lap joint's overlap, its plates' ends)
            cuts.append(Cut(*made, -1, len(cuts) - first, len(patches)))
        patches.append(Patch(tuple(sorted(range(first, len(cuts)), key=lambda k: cuts[k].start))))
    narrow = [j for j, t in enumerate(junction_triangles) if not wide[t]]
    corner_crotches = _CornerCrotches(wires)
    crotch_sets = [_near_crotches(corner_crotches, junction_corners[j]) for j in narrow]
    groups = [[narrow[k] for k in group] for group in _touching(junction_corners[narrow], crotch_sets)]
    while True:  # junctions that cut an arm in the same place are one (a cross whose crotches are filleted)
        made = [_junction_cuts(corner_crotches, np.concatenate([junction_corners[j] for j in group])) for group in groups]
        pair = next(((a, b) for a in range(len(groups)) for b in range(a + 1, len(groups))
                     if _share_a_cut(made[a][0], made[b][0]) or _close_cuts(wires, made[a][0], made[b][0])), None)
        if pair is None:
            break
        groups[pair[0]] = groups[pair[0]] + groups.pop(pair[1])
    junctions = []
    for group, (kept, crotches) in zip(groups, made):
        if len(kept) < 2:
            continue
        first = len(cuts)
        cuts += [Cut(start, end, len(junctions), i) for i, (start, end) in enumerate(kept)]
        centre = branch_points[list(group)].mean(axis=0)
        junctions.append(Junction(centre, tuple(range(first, first + len(kept))), crotches))
    _add_nub_junctions(wires, vertices, triangles, nub_triangles[~wide[nub_triangles]], junction_corners[narrow], corner_crotches, cuts, junctions)
    _add_step_junctions(wires, cuts, junctions)
    _check_cuts(wires, cuts)
    return Decomposition(wires, tuple(cuts), tuple(junctions), _arms(wires, cuts), tuple(patches))


def with_cuts(decomposition: Decomposition, given: tuple) -> Decomposition:
    """The decomposition with the cuts a user gave (((x0, y0), (x1, y1)) pairs of boundary points), each in place of
    the automatic cut nearest it; OptionError for a point off the boundary."""
    from ..errors import OptionError

    if not given:
        return decomposition
    wires, cuts = decomposition.wires, list(decomposition.cuts)
    tolerance = 1e-6 * float(np.ptp(wires.chains[0].polyline(), axis=0).max())
    for pair in given:
        points = np.array(pair, dtype=float)
        t = wires.located(points)
        off = norms(wires.point(t) - points)
        if (off > tolerance).any():
            x, y = points[int(np.argmax(off))]
            raise OptionError(f"the cut's point ({x:.6g}, {y:.6g}) is {off.max():.3g} off the face's boundary; a cut joins two "
                              "points on it, across an arm")
        ends = np.array([decomposition.cut_points(k) for k in range(len(cuts))])  # (c, 2, 2)
        straight = norms(ends[:, 0] - points[0]) + norms(ends[:, 1] - points[1])
        crossed = norms(ends[:, 0] - points[1]) + norms(ends[:, 1] - points[0])
        k = int(np.argmin(np.minimum(straight, crossed)))
        start, end = (t[0], t[1]) if straight[k] <= crossed[k] else (t[1], t[0])
        cuts[k] = Cut(float(start), float(end), cuts[k].junction, cuts[k].arm, cuts[k].patch)
    _check_cuts(wires, cuts)
    return Decomposition(wires, tuple(cuts), decomposition.junctions, _arms(wires, cuts), decomposition.patches)


def _circumradii(corners: np.ndarray) -> np.ndarray:
    """Circumradii (t,) of triangles with corners (t, 3, 2)."""
    a, b, c = (norms(corners[:, (k + 1) % 3] - corners[:, (k + 2) % 3]) for k in range(3))
    twice_area = np.abs(cross(corners[:, 1] - corners[:, 0], corners[:, 2] - corners[:, 0]))
    return a * b * c / np.maximum(2.0 * twice_area, 1e-300)


def _extent(points: np.ndarray) -> float:
    """How long a cloud of points (n, 2) is: its spread along its principal axis."""
    centred = points - points.mean(axis=0)
    axis = np.linalg.svd(centred, full_matrices=False)[2][0]
    return float(np.ptp(centred @ axis))


def _wide_regions(triangles: np.ndarray, wide: np.ndarray) -> tuple[np.ndarray, list[list[tuple[int, int]]]]:
    """The wide triangles joined into regions: each triangle's region (t,) (-1: narrow) and, for each region, its
    mouths: the sides (a, b) (vertex indices, as the wide triangle runs, so the arm beyond is the loop from a on
    to b) it shares with a narrow triangle."""
    neighbours = triangle_neighbours(triangles)
    region = np.full(len(triangles), -1)
    regions = []
    for seed in np.flatnonzero(wide):
        if region[seed] >= 0:
            continue
        stack, mouths = [int(seed)], []
        region[seed] = len(regions)
        while stack:
            here = stack.pop()
            for j in range(3):
                there = int(neighbours[here, j])
                if there < 0:
                    continue
                if wide[there]:
                    if region[there] < 0:
                        region[there] = len(regions)
                        stack.append(there)
                else:
                    mouths.append((int(triangles[here, j]), int(triangles[here, (j + 1) % 3])))
        regions.append(mouths)
    return region, regions


NUB_CORNER_DEGREES = 45.0
"""A nub's corners: the face's boundary turns by at least this much (convex) at each ..."""
NUB_TURN_DEGREES = 100.0
"""... and by at least this much at all of them together (at least two): a stub turning the boundary round, not the
fan into one sharp corner (a bend's outer corner, 90°) or a chamfered one (two of 45°)."""


def _add_nub_junctions(wires: Wires, vertices: np.ndarray, triangles: np.ndarray, found: np.ndarray, taken: np.ndarray,
                       corner_crotches: _CornerCrotches, cuts: list[Cut], junctions: list[Junction]) -> None:
    """Junctions of two arms and a nub from the triangles ``found`` (k,) with one short arm (from
    :func:`~quadlayer_cad.core.axis_graph.branch_triangles`, outside wide patches: a nub too low to be an arm of the
    axis, a trapezoid's or chamfered rib's halves), added to ``cuts`` and ``junctions``: the triangles side by side
    are grouped, and a group is a junction where its cuts keep two arms and the run between them is a nub's
    (:func:`_junction_cuts`). Left out: triangles touching a junction already found (``taken`` (b, 3, 2): their
    triangles' corners), and groups whose cuts would cross or repeat another's."""
    corners = counter_clockwise(vertices[triangles[found]].reshape(len(found), 3, 2))
    scale = 1e-9 * (1.0 + float(np.abs(vertices).max()))
    if len(taken):
        corners = corners[~(norms(corners[:, :, None, :] - taken.reshape(1, 1, -1, 2)) < scale).any(axis=(1, 2))]
    for group in _touching(corners, [set() for _ in corners]):
        kept, crotches = _junction_cuts(corner_crotches, corners[group].reshape(-1, 2))
        if len(kept) != 2 or any(_share_a_cut(kept, [(c.start, c.end)]) for c in cuts):
            continue
        made = [Cut(start, end, len(junctions), i) for i, (start, end) in enumerate(kept)]
        try:
            _check_cuts(wires, cuts + made)
        except NotNarrowError:
            continue
        cuts += made
        junctions.append(Junction(corners[group].reshape(-1, 2).mean(axis=0), (len(cuts) - 2, len(cuts) - 1), crotches))


AT_A_CUT = 0.25
"""A step whose corner lies within this many thicknesses of a cut's end is that junction's (a T whose bar is thicker on
one side of its stem, a thick foot's shoulder under two lips): no block of its own."""


def _add_step_junctions(wires: Wires, cuts: list[Cut], junctions: list[Junction]) -> None:
    """The blocks beside the steps in a strip's thickness (:mod:`~quadlayer_cad.core.steps`) as junctions of two cuts
    (one for a lip at a strip's end), added to ``cuts`` and ``junctions``; a step at a cut already made (within AT_A_CUT of its thickness: a step at a
    branch point is that junction's) or in a junction's or a wide patch's boundary between its cuts (a rib that is a nub), and blocks
    whose cuts would cross another's, are left out."""
    steps = find_steps(wires)
    if not steps:
        return
    made = wires.point(np.array([p for c in cuts for p in (c.start, c.end)])) if cuts else np.zeros((0, 2))
    runs = [(cuts[k].end, cuts[nxt].start) for j in junctions for k, nxt in zip(j.cuts, j.cuts[1:] + j.cuts[:1])]
    for patch in {c.patch for c in cuts} - {-1}:  # (a wide patch meshes the steps in its own boundary: a V-ring's lip at its body's corner)
        mouths = sorted((c for c in cuts if c.patch == patch), key=lambda c: c.start)
        runs += [(a.end, b.start) for a, b in zip(mouths, mouths[1:] + mouths[:1])]
    steps = [step for step in steps
             if (not len(made) or norms(made - wires.point(np.array([step.reflex]))[0]).min() > AT_A_CUT * step.thickness)
             and not _within([step.reflex], runs)]  # (nor in a junction's boundary)
    blocks = step_blocks(wires, steps)
    bounds = [[(ends[k][1], ends[(k + 1) % len(ends)][0]) for k in range(len(ends))] for ends in blocks]  # each block's runs
    for i, ends in enumerate(blocks):
        if any(_within([p for c in ends for p in c], bounds[j]) for j in range(len(blocks)) if j != i):
            continue  # (inside another block: a step above a groove's floor is that notch's, its corners in the notch's run)
        block = [Cut(*c, len(junctions), k) for k, c in enumerate(ends)]
        try:
            _check_cuts(wires, cuts + block)
        except NotNarrowError:
            continue
        cuts += block
        junctions.append(Junction(wires.point(np.ravel(ends)).mean(axis=0), tuple(range(len(cuts) - len(block), len(cuts))),
                                  (None,) * len(block)))


def _within(positions: list[float], runs: list[tuple[float, float]]) -> bool:
    """Whether any of the loop ``positions`` lies strictly inside any of the ``runs`` (start, end)."""
    return any(1e-9 < distance_on(a, p) < distance_on(a, b) - 1e-9 for a, b in runs for p in positions)


def _is_nub(wires: Wires, a: float, b: float, across: tuple[float, float]) -> bool:
    """Whether the wire from position a on to b (on one wire) turns round a nub: at least two vertices inside it turn
    convexly by NUB_CORNER_DEGREES or more, by NUB_TURN_DEGREES or more together; or, round a round top (a bead, a
    half-round rib), it turns convexly by NUB_TURN_DEGREES or more, and so does it with the run ``across`` (from
    position across[0] on to across[1]) together, the run across convexly by less than ACROSS_A_BEAD_DEGREES: a bead's
    arc turns by 180° and the strip's side across it not at all, while a bend's two sides turn by as much as each other,
    the opposite ways round the loop. Round on both sides, it is two beads facing each other where neither stands off
    its chord by more than the arms' cuts are long; a disc between two arms is a hub."""
    if int(np.floor(b)) != int(np.floor(a)):
        return False
    if _ends_in_corners(wires, a, b):
        return True
    turning, turning_across = _turning(wires, a, b), _turning(wires, *across)
    if (min(turning, turning_across) >= 0.5 * NUB_TURN_DEGREES
            and min(_turning(wires, a, b, convex=True), _turning(wires, *across, convex=True)) >= NUB_TURN_DEGREES):
        turning = turning_across = NUB_TURN_DEGREES  # (round on both sides with a bead's concave foot in a run: beads offset)
    if turning < NUB_TURN_DEGREES:
        return False
    if turning_across >= NUB_TURN_DEGREES:  # round on both sides: two beads facing each other, if both are low
        ends = wires.point(np.array([a, b, across[0], across[1]]))
        width = float(min(norms(ends[1] - ends[2]), norms(ends[3] - ends[0])))  # the cuts' lengths
        return max(_height(wires, a, b), _height(wires, *across)) <= width
    return turning + turning_across >= NUB_TURN_DEGREES and turning_across < ACROSS_A_BEAD_DEGREES


def _ends_in_corners(wires: Wires, a: float, b: float) -> bool:
    """Whether the wire from position a on to b (on one wire) turns round an end with corners: at least two vertices
    inside it turn convexly by NUB_CORNER_DEGREES or more, by NUB_TURN_DEGREES or more together (a nub's, a rib's, a
    flange's end a little past its web)."""
    turns = _vertex_turns(wires, a, b)
    sharp = turns[turns >= NUB_CORNER_DEGREES]
    return len(sharp) >= 2 and float(sharp.sum()) >= NUB_TURN_DEGREES


def _height(wires: Wires, a: float, b: float) -> float:
    """How far the wire from position a on to b (on one wire) stands off the chord between its ends, at most."""
    w = int(np.floor(a))
    p = wires.point((a + distance_on(a, b) * np.linspace(0.0, 1.0, _TURN_SAMPLES) - w) % 1.0 + w)
    chord = p[-1] - p[0]
    return float(np.abs(cross(chord, p - p[0])).max() / max(float(norms(chord)), 1e-300))


ACROSS_A_BEAD_DEGREES = 45.0  #: the side across a round nub turns convexly by less than this (a bead on a strip or a tube)
_TURN_SAMPLES = 65  #: tangents along a run, for how far it turns


def _vertex_turns(wires: Wires, a: float, b: float) -> np.ndarray:
    """The turns in degrees (k,) of the wire's vertices strictly inside the run from position a on to b (one wire)."""
    w = int(np.floor(a))
    along = (wires.chains[w].bounds[:-1] - (a - w)) % 1.0
    return wires.vertex_turns(w)[(along > 1e-9) & (along < distance_on(a, b) - 1e-9)]


def _turning(wires: Wires, a: float, b: float, convex: bool = False) -> float:
    """How far in degrees the wire turns from position a on to b (> 0 turning left: convex), its own curves and the vertices
    inside (with ``convex``, its convex turns alone); 0 where a and b are on different wires."""
    w = int(np.floor(a))
    span = distance_on(a, b) - 2e-9
    if int(np.floor(b)) != w or span <= 0.0:
        return 0.0
    p = a + 1e-9 + span * np.linspace(0.0, 1.0, _TURN_SAMPLES)
    tangents = wires.tangent((p - w) % 1.0 + w)
    turns = turn_degrees(tangents[:-1], tangents[1:])
    return float((np.maximum(turns, 0.0) if convex else turns).sum())


def _junction_cuts(corner_crotches: _CornerCrotches, corners: np.ndarray, near: float = 1.0) -> tuple[list[tuple[float, float]], tuple]:
    """The cuts (start, end) of the arms of the junction whose triangles have ``corners`` (k, 2) (repeats allowed),
    fans along a side left out, and the crotch where each kept arm starts (looked for ``near`` times as far as
    :func:`_corner_reach` says). Two arms are kept only where the run between them either way is a nub's
    (:func:`_is_nub`: the nub is then part of the junction)."""
    wires = corner_crotches.wires
    corners = corners[np.unique(corners.round(12), axis=0, return_index=True)[1]]  # (a repeat: the same to 12 digits)
    centre = corners.mean(axis=0)
    order = np.argsort(np.arctan2(corners[:, 1] - centre[1], corners[:, 0] - centre[0]))  # counter-clockwise round it
    t, crotches = corner_crotches(corners[order], near)
    first = int(np.argmin(t))  # from the first along the wires (as the outer wire runs)
    corners, t, crotches = np.roll(corners[order], -first, axis=0), np.roll(t, -first), crotches[first:] + crotches[:first]
    made = [arm_cut(wires, corners, t, crotches, k) for k in range(len(t))]
    n = len(t)
    same = [crotches[k] is not None and crotches[k] == crotches[(k + 1) % n] for k in range(n)]  # two corners in one crotch
    kept = [k for k, (start, end) in enumerate(made) if not same[k] and not _along_boundary(wires, start, end)]  # nor a fan along a side
    kept = [k for i, k in enumerate(kept) if all(not _share_a_cut([made[k]], [made[j]]) for j in kept[:i])]  # (two corners' cuts to one crotch: one)
    stubs = [k for k, (start, end) in enumerate(made) if not same[k] and k not in kept and _stub_end(wires, start, end)]
    if len(kept) == 1 and len(stubs) == 2:  # a head: the arm ends in a bar whose two stubs are no longer than thick ...
        nub = None if near != 1.0 or _closes_round(wires, [made[k] for k in sorted(kept + stubs)]) else (
            _junction_cuts(corner_crotches, corners, NEAR_CROTCH))  # ... or a nub whose far corner took a crotch across the strip
        if nub is not None and len(nub[0]) == 2 and _convex_between(wires, nub[0]):
            return nub
        kept = sorted(kept + stubs)
    if len(kept) == 1 and (stub := _stub_across(wires, made[kept[0]], crotches)) is not None:  # a nub near the strip's end
        (a, b), (c, d) = made[kept[0]], stub
        if _is_nub(wires, b, c, (d, a)) or _is_nub(wires, d, a, (b, c)):
            return [made[kept[0]], stub], (crotches[kept[0]], None)
    if len(kept) == 2 and not any(_is_nub(wires, float(t[(a + 1) % n]), float(t[b]), (float(t[(b + 1) % n]), float(t[a])))
                                  for a, b in (kept, kept[::-1])):
        kept = kept[:1]  # (two arms and fans: an arm running on round a corner, no junction)
    return [made[k] for k in kept], tuple(crotches[k] for k in kept)


class _CornerCrotches:
    """The wire positions of a junction's corners and the crotch each lies in, each worked out once per decomposition
    (the grouping of the junction triangles asks, then their cuts)."""

    def __init__(self, wires: Wires):
        self.wires = wires
        self._position: dict[tuple[float, float], float] = {}
        self._crotch: dict[tuple[float, float], tuple | None] = {}

    def __call__(self, corners: np.ndarray, near: float = 1.0) -> tuple[np.ndarray, tuple]:
        """The wire positions (k,) of a junction's corners (k, 2), in their order round it, and the crotch each lies in
        ((a, b) positions, or None), looked for within ``near`` times the junction's size."""
        keys = [tuple(c) for c in corners.tolist()]
        missing = [k for k in dict.fromkeys(keys) if k not in self._position]
        if missing:
            self._position.update(zip(missing, self.wires.located(np.array(missing)).tolist()))
        t = np.array([self._position[k] for k in keys])
        reach = near * _corner_reach(corners)
        for x in t.tolist():
            if (x, reach) not in self._crotch:
                self._crotch[x, reach] = crotch(self.wires, x, reach)
        return t, tuple(self._crotch[x, reach] for x in t.tolist())


def _corner_reach(corners: np.ndarray) -> float:
    """How far from a junction's corners (k, 2) a crotch is looked for: FILLET_REACH times its longest side."""
    return FILLET_REACH * float(norms(corners - next_rows(corners)).max())


def _near_crotches(corner_crotches: _CornerCrotches, corners: np.ndarray) -> set:
    """The crotches a junction triangle's corners (3, 2) lie in whose cut-from point is within the triangle's size
    of it (a K's two triangles share theirs; a hole's far side is no crotch of the triangle beyond it)."""
    _, crotches = corner_crotches(corners)
    reach = _corner_reach(corners)
    found = [c for c in crotches if c is not None]
    points = corner_crotches.wires.point(np.array([crotch_point(c) for c in found])) if found else np.zeros((0, 2))
    return {c for c, p in zip(found, points) if norms(corners - p).min() <= reach}


def _share_a_cut(a: list[tuple[float, float]], b: list[tuple[float, float]]) -> bool:
    """Whether two junctions' cuts (loop positions) have one in common, either way round."""
    close = lambda x, y: min(distance_on(x, y), distance_on(y, x)) < 1e-9  # noqa: E731  (on one wire, either way round)
    return any((close(p, r) and close(q, u)) or (close(p, u) and close(q, r)) for p, q in a for r, u in b)


CLOSE = 0.5
"""Two junctions whose cuts of one arm lie closer than this many times the cut's length are one: the arm between
them would be a sliver."""


def _close_cuts(wires: Wires, a: list[tuple[float, float]], b: list[tuple[float, float]]) -> bool:
    """Whether a cut of one junction and a cut of the other (loop positions) lie within CLOSE times their length of
    each other (their middles), across one arm."""
    if not a or not b:
        return False
    ends_a = wires.point(np.array(a).ravel()).reshape(-1, 2, 2)
    ends_b = wires.point(np.array(b).ravel()).reshape(-1, 2, 2)
    middles_a, middles_b = ends_a.mean(axis=1), ends_b.mean(axis=1)
    lengths = np.minimum(norms(ends_a[:, 1] - ends_a[:, 0])[:, None], norms(ends_b[:, 1] - ends_b[:, 0])[None, :])
    return bool((norms(middles_a[:, None] - middles_b[None]) < CLOSE * lengths).any())


def _touching(corners: np.ndarray, crotch_sets: list[set]) -> list[list[int]]:
    """Junction triangles (corners (b, 3, 2), and the crotches their corners lie in) grouped where they share a
    corner or a crotch: two side by side are one junction of four arms (a cross), or of three and a fan along a side
    (a T whose crotches are filleted); two at one crotch are one of four (a K: two arms leaving a bar at one
    place)."""
    group = list(range(len(corners)))

    def root(i: int) -> int:
        while group[i] != i:
            i = group[i]
        return i

    for a in range(len(corners)):
        for b in range(a + 1, len(corners)):
            shared = (norms(corners[a][:, None, :] - corners[b][None, :, :]) < 1e-9 * (1.0 + float(np.abs(corners).max()))).sum()
            if shared >= 1 or crotch_sets[a] & crotch_sets[b]:
                group[root(b)] = root(a)
    groups: dict[int, list[int]] = {}
    for i in range(len(corners)):
        groups.setdefault(root(i), []).append(i)
    return list(groups.values())


NEAR_CROTCH = 0.5
"""Where a head's junction would not close round (:func:`_closes_round`), its corners' crotches are looked for again this
many times as far: a rib's triangle whose corner across the strip found the crotch of a rib on the other side."""


def _convex_between(wires: Wires, cuts: list[tuple[float, float]]) -> bool:
    """Whether the two runs of the wire between two cuts (start, end) each lie on one wire with no crotch inside: a rib's
    top and the straight side across it, not a lip over a slot's cavity."""
    (a, b), (c, d) = cuts
    return all(int(np.floor(x)) == int(np.floor(y)) and (_vertex_turns(wires, x, y) >= -CROTCH_DEGREES).all() for x, y in ((b, c), (d, a)))


HEAD_RUN = 3.0
"""A head's junction (an arm ending in a bar with two stubs) has no run of its boundary between its cuts longer than this many
times its longest cut: a longer one runs along an arm the junction would swallow."""


def _closes_round(wires: Wires, cuts: list[tuple[float, float]]) -> bool:
    """Whether the junction of ``cuts`` (start, end), in loop order, closes round a head: each run of its boundary from a
    cut's end on to the next cut's start lies on one wire and is at most HEAD_RUN times as long as the longest cut (not
    round a rib across the strip whose arm beyond it the junction would swallow)."""
    ends = wires.point(np.array(cuts).ravel()).reshape(-1, 2, 2)
    longest = float(norms(ends[:, 1] - ends[:, 0]).max())
    for (_, end), (start, _) in zip(cuts, cuts[1:] + cuts[:1]):
        if int(np.floor(end)) != int(np.floor(start)):
            return False
        if distance_on(end, start) * wires.chain(end)[0].length > HEAD_RUN * longest:
            return False
    return True


STUB = 2.5
"""A cut whose arm's boundary (the loop from its start on to its end) is at most this many times as long as the
cut is no arm's: a fan into a corner, or a cut along a side."""


def _along_boundary(wires: Wires, start: float, end: float) -> bool:
    """Whether the wire between start and end (either way) is at most STUB times as long as the straight cut
    between them: a cut along a side or round a corner, not across an arm."""
    chord = float(norms(np.subtract(*wires.point(np.array([start, end])))))
    chain, _, _ = wires.chain(start)
    return min(distance_on(start, end), distance_on(end, start)) * chain.length <= STUB * chord + 1e-12 * wires.length


def _stub_end(wires: Wires, start: float, end: float) -> bool:
    """Whether the wire the short way between a cut's ends (as :func:`_along_boundary` measures it) is a stub's end with
    corners (:func:`_ends_in_corners`), not a fan into a corner (which turns round one): at the head of an arm (a
    rail's, a stubby flange standing no further past its web's root fillets than it is thick), the two stubs are arms,
    however short."""
    run = (start, end) if distance_on(start, end) <= distance_on(end, start) else (end, start)
    return int(np.floor(run[0])) == int(np.floor(run[1])) and _ends_in_corners(wires, *run)


STUB_END_DEGREES = 150.0
"""A stub's end: its boundary beyond its cut turns by at least this much (two square corners, a round cap)."""
PARALLEL_DEGREES = 20.0
"""A stub's cut runs across the strip: within this of parallel to the junction's other cut, and about as long."""


def _stub_across(wires: Wires, kept: tuple[float, float], crotches: tuple) -> tuple[float, float] | None:
    """The cut (start, end) across the stub of the strip past a nub near its end, if there is one: from a crotch of the
    junction (the nub's far foot; not one of the ``kept`` cut's ends) straight across the strip, parallel to that cut
    (:func:`_stub_cut`), the nub on the side the kept cut starts from or on the one it ends on. The triangulation's
    corners there may lie anywhere on the stub (on a round end too), so the cut is made, not picked among the corners'
    cuts."""
    ends = wires.point(np.array(kept))
    direction = units(ends[1] - ends[0])
    for one in dict.fromkeys(c for c in crotches if c is not None):
        at = crotch_point(one)
        p = wires.point(np.array([at]))[0]
        if norms(ends - p).min() <= 1e-9 * wires.length:
            continue
        for sign in (1.0, -1.0):  # (the crotch on the side the kept cut starts from, or on the side it ends on)
            foot = ray_hit(wires, p, sign * direction)
            if foot is None or int(np.floor(foot)) != int(np.floor(at)):
                continue
            cut = (float(foot), float(at)) if sign > 0 else (float(at), float(foot))
            if _stub_cut(wires, kept, cut) and (_vertex_turns(wires, *cut) > -CORNER_DEGREES).all():
                return cut  # (the strip's end beyond it, no rib's or groove's foot: no stretch between two ribs)
    return None


def _stub_cut(wires: Wires, kept: tuple[float, float], cut: tuple[float, float]) -> bool:
    """Whether ``cut`` (start, end) is the cut across a stub of the strip past a nub
    near its end: about parallel to the junction's ``kept`` cut and as long (the opposite way round the loop), the
    boundary beyond it (from its start on to its end) turning the strip round."""
    a, b = (wires.point(np.array(c)) for c in (kept, cut))
    da, db = a[1] - a[0], b[1] - b[0]
    la, lb = float(norms(da)), float(norms(db))
    if not 0.5 * la <= lb <= 2.0 * la or float(da @ db) >= 0.0:
        return False
    if abs(float(cross(da, db))) > np.sin(np.radians(PARALLEL_DEGREES)) * la * lb:
        return False
    return _turning(wires, *cut) >= STUB_END_DEGREES


def _check_cuts(wires: Wires, cuts: list[Cut]) -> None:
    """NotNarrowError where two cuts cross (their branch points are closer than the arms are wide)."""
    ends = np.array([wires.point(np.array([c.start, c.end])) for c in cuts]).reshape(len(cuts), 2, 2)
    scale = 1e-9 * wires.length
    for i in range(len(cuts)):
        for j in range(i + 1, len(cuts)):
            (a, b), (c, d) = ends[i], ends[j]
            if min(norms(np.array([a - c, a - d, b - c, b - d]))) < scale:
                continue  # they share an end (a sharp crotch)
            sides_ab = cross(b - a, c - a) * cross(b - a, d - a)
            sides_cd = cross(d - c, a - c) * cross(d - c, b - c)
            if sides_ab < 0 and sides_cd < 0:
                x, y = a
                raise BranchingError(
                    f"the face branches twice within one arm's width near ({x:.6g}, {y:.6g}) (where four arms cross, "
                    "or two branches leave one place); the cuts at the two branch points cross. Faces whose branch points "
                    "are at least an arm's width apart are meshed"
                )


def _next_end(start: float, end: float) -> float:
    """How far on from a cut's start another cut's end lies, for the walk: along its wire, past 0 (an end at the
    start itself is the farthest); inf on another wire."""
    d = distance_on(start, end)
    return d if d > 1e-12 else 1.0 + d


def _arms(wires: Wires, cuts: list[Cut]) -> tuple[tuple[Run | Crossing, ...], ...]:
    """Each arm's boundary: from a cut's start forward along the loop to the next cut end, across that cut to its
    start, and on until back at the first start. BranchingError, naming the cut the walk started from, if it comes
    back to a cut it has crossed before without closing (its arm's side runs past where a cut is missing or astray)."""
    ends = sorted(range(len(cuts)), key=lambda k: cuts[k].end)
    done, arms = set(), []
    for first in range(len(cuts)):
        if first in done:
            continue
        boundary, k = [], first
        for _ in range(len(cuts) + 1):
            done.add(k)
            nxt = min(ends, key=lambda e: _next_end(cuts[k].start, cuts[e].end))
            boundary += [Run(cuts[k].start, cuts[nxt].end), Crossing(nxt)]
            k = nxt
            if k == first:
                break
            if k in done:
                x, y = wires.point(np.array([cuts[first].start, cuts[first].end])).mean(axis=0)  # (the arm that does not close)
                raise BranchingError(f"the face branches at points closer together than its arms are wide near ({x:.6g}, {y:.6g}): "
                                     "the cuts at its branch points do not split it into arms; faces whose branch points are "
                                     "at least an arm's width apart are meshed (two beads or ribs a little apart: move them "
                                     "apart, or join them into one; a stub standing out less far than it is thick: make it "
                                     "longer, or leave it out)")
        arms.append(tuple(boundary))
    return tuple(arms)
