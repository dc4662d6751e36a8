"""The junctions and wide patches of a branching face: their node counts, and their quads between the arms' cuts.

A plan (:func:`junction_plan`) picks a junction's template (:mod:`quadlayer_cad.core.junctions`: a T's mapped
patch, a Y's triangle primitive, a cross's mapped patch) and settles the counts on its cuts (raising them in
place where the template needs it; the arms then step to them) and on its crotch runs, the stretches of the
face's boundary between its cuts. :func:`mesh_junction` and :func:`mesh_patch` put the quads in an
:class:`~quadlayer_cad.core.assembly.Assembly` that already holds the arms, whose cut nodes they share.
"""

from __future__ import annotations

import numpy as np

from ..errors import NotNarrowError
from .assembly import Assembly, Rim
from .bends import side_corners, side_piece
from .curve import Curve, CurveChain
from .cuts import crotch_point
from .decomposition import Decomposition, Run
from .junctions import T_DEGREES, arm_direction, is_t, t_block, y_block, y_counts
from .patch import quad_patch
from .sizing import SizeField, Stations
from .wires import distance_on

__all__ = ["run_members", "run_curve", "run_count", "junction_plan", "mesh_junction", "mesh_patch"]


def run_members(decomposition: Decomposition, edges, run: Run) -> tuple[list[Curve], list[int]]:
    """The curves along one run of a wire and their edge indices (none for an empty run); ``edges[w]``: the edge
    indices of wire w's members."""
    if abs(run.end - run.start) < 1e-12:
        return [], []
    chain, w, a = decomposition.wires.chain(run.start)
    b = run.end - w
    parts = [(a, b)] if b > a else [(a, 1.0), (0.0, b)]
    curves, ids = [], []
    for lo, hi in parts:
        if hi - lo <= 1e-12:
            continue
        piece, kept = side_piece(chain, edges[w], lo, hi)
        curves += list(piece.curves) if isinstance(piece, CurveChain) else [piece]
        ids += list(kept)
    return curves, ids


def run_curve(decomposition: Decomposition, edges, run: Run) -> tuple[Curve, tuple[int, ...]] | None:
    curves, ids = run_members(decomposition, edges, run)
    if not curves:
        return None
    return (CurveChain(curves) if len(curves) > 1 else curves[0]), tuple(ids)


def mesh_patch(assembly: Assembly, decomposition: Decomposition, patch, cut_nodes: dict, edges, names, field: SizeField) -> np.ndarray:
    """Quads of a wide patch (:func:`~quadlayer_cad.core.patch.quad_patch`): its boundary the narrow arms' cuts and the
    loop between them at the element length, one more segment on the longest run where the count is odd."""
    runs = [Run(decomposition.cuts[k].end, decomposition.cuts[nxt].start) for k, nxt in zip(patch.cuts, patch.cuts[1:] + patch.cuts[:1])]
    counts = [run_count(decomposition, edges, r, field) for r in runs]
    total = sum(len(cut_nodes[k]) - 1 for k in patch.cuts) + sum(counts)
    if total % 2:
        lengths = [0.0 if (made := run_curve(decomposition, edges, r)) is None else made[0].length for r in runs]
        if max(lengths) == 0.0:
            raise NotNarrowError("a wide piece between arms has an odd number of nodes round it and no free side to even it")
        counts[int(np.argmax(lengths))] += 1
    loop = []
    for k, nxt, run, n in zip(patch.cuts, patch.cuts[1:] + patch.cuts[:1], runs, counts):
        nodes = _run_nodes(assembly, decomposition, run, n, cut_nodes[k][-1], cut_nodes[nxt][0], edges, names)
        loop += [assembly.alias[cut_nodes[k][:-1]], assembly.alias[nodes[:-1]]]
    loop = np.concatenate(loop)
    middle = assembly.nodes[loop].mean(axis=0)[None]
    length = float(field.checked_lengths(Stations(middle, np.array([1.0]), np.zeros(1)))[0])
    return quad_patch(assembly, loop, length)


def run_count(decomposition: Decomposition, edges, run: Run, field: SizeField) -> int:
    """Segments on a crotch run: its length over the element length asked for at its middle, at least one."""
    made = run_curve(decomposition, edges, run)
    if made is None:
        return 0
    curve = made[0]
    middle = curve.point(np.array([0.5]))
    length = float(field.checked_lengths(Stations(middle, np.array([curve.length]), np.zeros(1)))[0])
    return max(1, int(round(curve.length / length)))


def junction_plan(decomposition: Decomposition, j: int, edges, count: dict, field: SizeField) -> dict:
    """The template of junction j and its counts: the cuts' (in ``count``, raised in place where the template needs
    it) and its crotch runs'."""
    junction = decomposition.junctions[j]
    cuts = list(junction.cuts)
    m = len(cuts)
    runs = [Run(decomposition.cuts[cuts[k]].end, decomposition.cuts[cuts[(k + 1) % m]].start) for k in range(m)]
    directions = np.array([arm_direction(decomposition.cut_points(c)) for c in cuts])
    if m == 4:
        return _cross_plan(decomposition, junction, runs, directions, edges, count, field)
    if m != 3:
        x, y = junction.centre
        raise NotNarrowError(f"{m} arms meet near ({x:.6g}, {y:.6g}); junctions of three arms, and of four as a cross, are meshed")
    stem = is_t(directions)
    if stem is not None:
        a, b = cuts[(stem + 1) % 3], cuts[(stem + 2) % 3]
        count[a] = count[b] = max(count[a], count[b])
        return {"kind": "T", "stem": stem, "runs": runs,
                "run_counts": [run_count(decomposition, edges, r, field) for r in runs]}
    natural = np.array([run_count(decomposition, edges, r, field) for r in runs])
    free = np.array([run_curve(decomposition, edges, r) is not None for r in runs])
    corners = [None if crotch is None else crotch_point(crotch) for crotch in junction.crotches[1:] + junction.crotches[:1]]
    corner_at = [_corner_on(run, c) for run, c in zip(runs, corners)]
    natural = np.array([max(n, 2) if isinstance(at, float) else n for n, at in zip(natural, corner_at)])  # a node either side
    c, r, split = y_counts(np.array([count[k] for k in cuts]), natural, free, corner_at)
    for k, value in zip(cuts, c):
        count[k] = int(value)
    return {"kind": "Y", "runs": runs, "run_counts": [int(x) for x in r], "split": [int(x) for x in split], "corner_at": corner_at}


def _corner_on(run: Run, corner: float | None) -> str | float | None:
    """Where a run's crotch corner is: "start", "end", the fraction of the way along it (inside), or None."""
    if corner is None:
        return None
    if abs(run.start - corner) < 1e-12:
        return "start"
    if abs(run.end - corner) < 1e-12:
        return "end"
    along, total = distance_on(run.start, corner), distance_on(run.start, run.end)
    return along / total if 0.0 < along < total else None


def _cross_plan(decomposition: Decomposition, junction, runs: list[Run], directions: np.ndarray, edges, count: dict,
                field: SizeField) -> dict:
    """A cross's plan: its four arms in two pairs running on into each other, a mapped patch whose sides are the
    cuts (each with the crotch run after it); opposite sides made equal by stepping the arm with fewer."""
    cuts = list(junction.cuts)
    opposite = [float(np.degrees(np.arccos(np.clip(directions[k] @ directions[k + 2], -1.0, 1.0)))) for k in (0, 1)]
    if min(opposite) < T_DEGREES:
        x, y = junction.centre
        raise NotNarrowError(f"four arms meet near ({x:.6g}, {y:.6g}) but not as a cross (two pairs running on into each other, "
                             f"within {180 - T_DEGREES:g}° of straight); their directions are {_degrees(directions)}°")
    run_counts = [run_count(decomposition, edges, r, field) for r in runs]
    for k in (0, 1):
        a, b = cuts[k], cuts[k + 2]
        total = max(count[a] + run_counts[k], count[b] + run_counts[k + 2])
        count[a], count[b] = total - run_counts[k], total - run_counts[k + 2]
    return {"kind": "X", "runs": runs, "run_counts": run_counts}


def _degrees(directions: np.ndarray) -> list[float]:
    """The directions (k, 2) as angles in degrees from the x axis, for messages."""
    return np.round(np.degrees(np.arctan2(directions[:, 1], directions[:, 0])), 1).tolist()


def _run_nodes(assembly: Assembly, decomposition: Decomposition, run: Run, segments: int, first: int, last: int,
               edges, names, u: np.ndarray | None = None) -> np.ndarray:
    """Node indices along a crotch or bar run from node ``first`` to node ``last``: ``segments`` even segments (or at
    parameters ``u``), the inner nodes new and tied back; for an empty run, ``first`` aliased to ``last``'s node."""
    made = run_curve(decomposition, edges, run)
    if made is None:
        assembly.alias[assembly.alias == first] = assembly.alias[last]
        return np.array([last])
    curve, ids = made
    u = np.linspace(0.0, 1.0, segments + 1) if u is None else np.array(u, dtype=float)
    corners, _ = side_corners(curve)
    for c in corners:  # a sharp corner inside the run is a node: the nearest inner one moves onto it
        k = 1 + int(np.argmin(np.abs(u[1:-1] - c))) if len(u) > 2 else 0
        if not k or (u[k - 1] >= c) or (u[k + 1] <= c) or np.isclose(u, c, atol=1e-12).sum() > 1:
            x, y = curve.point(np.array([c]))[0]
            raise NotNarrowError(f"a junction's side has a corner at ({x:.6g}, {y:.6g}) that no node of it can take; give a cut "
                                 "through it (cuts=) or round it")
        u[k] = c
    inner = assembly.rim_nodes(Rim(curve, ids, names, "JUNCTION_RIM"), u[1:-1]) if len(u) > 2 else np.zeros(0, np.int64)
    return np.concatenate([[first], inner, [last]])


def mesh_junction(assembly: Assembly, decomposition: Decomposition, j: int, plan: dict, cut_nodes: dict, edges, names) -> np.ndarray:
    """Quads of junction j by its plan's template."""
    cuts = list(decomposition.junctions[j].cuts)
    runs = plan["runs"]
    along = [cut_nodes[k] for k in cuts]  # each from the cut's start to its end
    if plan["kind"] == "T":
        s = plan["stem"]
        a, b = (s + 1) % 3, (s + 2) % 3
        before = _run_nodes(assembly, decomposition, runs[b], plan["run_counts"][b], along[b][-1], along[s][0], edges, names)
        after = _run_nodes(assembly, decomposition, runs[s], plan["run_counts"][s], along[s][-1], along[a][0], edges, names)
        stem_side = np.concatenate([before, along[s][1:-1], after])
        stem_side = assembly.alias[stem_side]
        curve = run_curve(decomposition, edges, runs[a])[0]
        u = curve.locate(assembly.nodes[stem_side[::-1]])
        u[0], u[-1] = 0.0, 1.0
        u = np.maximum.accumulate(u)
        if (np.diff(u) <= 1e-9).any():
            u = np.linspace(0.0, 1.0, len(u))
        bottom = _run_nodes(assembly, decomposition, runs[a], len(u) - 1, along[a][-1], along[b][0], edges, names, u)
        return t_block(assembly, stem_side, assembly.alias[along[a]], bottom, assembly.alias[along[b]])
    if plan["kind"] == "X":
        sides = []
        for k in range(4):
            run = _run_nodes(assembly, decomposition, runs[k], plan["run_counts"][k], along[k][-1], along[(k + 1) % 4][0], edges, names)
            sides.append(np.concatenate([along[k][:-1], run]))
        sides = [assembly.alias[side] for side in sides]
        return assembly.patch(sides[0], sides[1], sides[2][::-1], sides[3][::-1])
    sides = []
    corner_runs = []
    for k in range(3):
        segments, split, at = plan["run_counts"][k], plan["split"][k], plan["corner_at"][k]
        u = None
        if isinstance(at, float):  # the crotch inside the run is its corner V: split segments before it, the rest after
            u = np.concatenate([np.linspace(0.0, at, split + 1), np.linspace(at, 1.0, segments - split + 1)[1:]])
        nodes = _run_nodes(assembly, decomposition, runs[k], segments, along[k][-1], along[(k + 1) % 3][0], edges, names, u)
        corner_runs.append((assembly.alias[nodes], split if len(nodes) > 1 else 0))
    for k in range(3):
        run_in, split_in = corner_runs[k - 1]
        run_out, split_out = corner_runs[k]
        side = np.concatenate([run_in[split_in:], assembly.alias[along[k][1:-1]], run_out[: split_out + 1]])
        sides.append(assembly.alias[side])
    return y_block(assembly, sides)
