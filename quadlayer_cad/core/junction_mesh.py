"""The junctions and wide patches of a branching face: their node counts, and their quads between the arms' cuts.

A plan (:func:`junction_plan`) picks a junction's template (a T, upright or oblique: corners chosen by its angles,
:mod:`quadlayer_cad.core.junction_corners`; a Y: the triangle primitive of :mod:`quadlayer_cad.core.junctions`; a cross:
a mapped patch; a round bead: a block of the strip and a cap on the chord across its foot) and settles the counts on its cuts (raising them in
place where the template needs it; the arms then step to them) and on its crotch runs, the stretches of the
face's boundary between its cuts. :func:`mesh_junction` and :func:`mesh_patch` put the quads in an
:class:`~quadlayer_cad.core.assembly.Assembly` that already holds the arms, whose cut nodes they share.
"""

from __future__ import annotations

import numpy as np

from ..errors import NotNarrowError
from .assembly import Assembly, Rim
from .bends import side_corners, side_piece
from .caps import chord_cap
from .curve import Curve, CurveChain
from .cuts import crotch_point
from .decomposition import Decomposition, Run
from .junction_corners import choose_corners, vertex_angles
from .junctions import T_DEGREES, arm_direction, y_block, y_counts
from .patch import interior_angles, quad_patch
from .planar import norms, turn_degrees, units
from .quality import signed_area
from .sizing import SizeField, Stations
from .wires import distance_on

__all__ = ["run_members", "run_curve", "run_count", "junction_plan", "mesh_junction", "mesh_patch", "junction_as_patch"]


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


def mesh_patch(assembly: Assembly, decomposition: Decomposition, patch, cut_nodes: dict, edges, names, field: SizeField,
               corners: bool = False) -> np.ndarray:
    """Quads of a wide patch (:func:`~quadlayer_cad.core.patch.quad_patch`): its boundary the narrow arms' cuts and the
    loop between them at the element length, one more segment on the longest run where the count is odd; with ``corners``,
    as :func:`patch_between` makes it, its sharp corners evened."""
    if corners:
        return patch_between(assembly, decomposition, list(patch.cuts), cut_nodes, edges, names, field, "a wide piece between arms",
                             corners=True)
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
    length = _asked_length(field, middle, 1.0)
    return quad_patch(assembly, loop, length)


REFLEX_DEGREES = 200.0
"""A node of a junction's loop whose interior angle is over this (a re-entrant corner of its run: a bar stepping in
thickness across from a stem) is a corner of the polygon a patch triangulates, never a side's middle (the chord past it
would run outside the face)."""
CONVEX_DEGREES = 150.0
"""A corner of the face inside a patch's run whose interior angle is under this is made a corner of that polygon too where
the run's free pieces allow (a side's middle there splits it between two quads: a square corner's 45° each, and beside a
re-entrant one the quad across it inverts, a lip leaving a block at a slant past a short flat)."""


class CornersUnfit(NotNarrowError):
    """No choice of a junction's corners among its loop's vertices fits its sides' counts (a junction under three beads
    in a row); ``centre`` (2,): where it is, so that it can be meshed as a patch instead."""

    def __init__(self, message: str, centre: np.ndarray):
        super().__init__(message)
        self.centre = centre


def junction_as_patch(assembly: Assembly, decomposition: Decomposition, j: int, cut_nodes: dict, edges, names,
                      field: SizeField) -> np.ndarray:
    """Quads of junction j as a patch (:func:`patch_between`), for a junction none of whose templates fit (a re-entrant
    corner in its run, which a mapped patch cannot take)."""
    x, y = decomposition.junctions[j].centre
    return patch_between(assembly, decomposition, list(decomposition.junctions[j].cuts), cut_nodes, edges, names, field,
                         f"the junction near ({x:.6g}, {y:.6g})")


def patch_between(assembly: Assembly, decomposition: Decomposition, cuts: list[int], cut_nodes: dict, edges, names,
                  field: SizeField, what: str, corners: bool = False) -> np.ndarray:
    """Quads (q, 4) of the piece bounded by ``cuts`` (loop order) and the runs between them, as a patch
    (:func:`~quadlayer_cad.core.patch.quad_patch`): its boundary the arms' cut nodes and its runs split at their sharp
    corners, each part at the element length (one segment more on the one of most where the count is odd), more on a
    part between two re-entrant corners an odd number of nodes apart, and with ``corners`` between two sharp corners
    (:func:`_corner_evening`), the loop started at a re-entrant corner (or a sharp one). NotNarrowError naming ``what`` (the
    piece and where it is) where two re-entrant corners lie an odd number of nodes apart, the count cannot be made even,
    or the loop has under six nodes (three corners)."""
    m = len(cuts)
    runs = [Run(decomposition.cuts[cuts[k]].end, decomposition.cuts[cuts[(k + 1) % m]].start) for k in range(m)]
    pieces = _loop_pieces(decomposition, cuts, runs, edges, {k: len(cut_nodes[k]) - 1 for k in cuts}, field)
    free = [i for i, piece in enumerate(pieces) if piece["cut"] is None and piece["count"]]
    if sum(piece["count"] for piece in pieces) % 2:
        if not free:
            raise NotNarrowError(f"{what} has an odd number of nodes round it and no free side to even it")
        pieces[max(free, key=lambda i: pieces[i]["count"])]["count"] += 1

    def loop_nodes(trial: Assembly) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """The loop (L,), the piece each segment on from a node is in (L,), and whether a node is a corner inside a run (L,)."""
        loop, piece_of, inside = [], [], []
        for k in range(m):
            mine = [i for i, piece in enumerate(pieces) if piece["cut"] is None and piece["run"] == k and piece["count"]]
            u = np.concatenate([[0.0]] + [np.linspace(pieces[i]["lo"], pieces[i]["hi"], pieces[i]["count"] + 1)[1:] for i in mine])
            nodes = _run_nodes(trial, decomposition, runs[k], len(u) - 1, cut_nodes[cuts[k]][-1], cut_nodes[cuts[(k + 1) % m]][0],
                               edges, names, u if mine else None)
            loop += [trial.alias[cut_nodes[cuts[k]][:-1]], trial.alias[nodes[:-1]]]
            run_pieces = np.repeat(mine, [pieces[i]["count"] for i in mine]) if mine else np.full(len(nodes) - 1, -1)
            piece_of += [np.full(len(cut_nodes[cuts[k]]) - 1, -1), run_pieces]
            inside += [np.zeros(len(cut_nodes[cuts[k]]) - 1, bool), np.r_[False, run_pieces[1:] != run_pieces[:-1]][:len(run_pieces)]]
        return np.concatenate(loop), np.concatenate(piece_of).astype(np.int64), np.concatenate(inside)

    trial = assembly.copy()
    loop, piece_of, inside = loop_nodes(trial)
    angles = interior_angles(trial.nodes[loop])
    reflex = np.flatnonzero(angles > REFLEX_DEGREES)
    if len(reflex) and ((reflex - reflex[0]) % 2).any():  # one more segment on a free piece between each two an odd number apart
        evened = _evening_pieces(reflex, piece_of, pieces)
        if evened is None:
            raise NotNarrowError(f"{what} has re-entrant corners an odd number of nodes apart")
        for i in evened:
            pieces[i]["count"] += 1
        trial = assembly.copy()
        loop, piece_of, inside = loop_nodes(trial)
        angles = interior_angles(trial.nodes[loop])
        reflex = np.flatnonzero(angles > REFLEX_DEGREES)
        if ((reflex - reflex[0]) % 2).any():
            raise NotNarrowError(f"{what} has re-entrant corners an odd number of nodes apart")
    convex = np.flatnonzero(inside & (angles < CONVEX_DEGREES))
    evened = _corner_evening(reflex, convex, piece_of, pieces) if corners else []
    if evened:
        for i in evened:
            pieces[i]["count"] += 1
        trial = assembly.copy()
        loop, piece_of, inside = loop_nodes(trial)
        angles = interior_angles(trial.nodes[loop])
        reflex, convex = np.flatnonzero(angles > REFLEX_DEGREES), np.flatnonzero(inside & (angles < CONVEX_DEGREES))
    if len(loop) < 6:  # (three corners at least, a side's middle between each two)
        raise NotNarrowError(f"{what} has {len(loop)} nodes round it, too few for a patch")
    assembly.__dict__.update(trial.__dict__)
    points = assembly.nodes[loop]
    first = reflex if len(reflex) or not corners else convex
    if len(first):  # (the loop's corners from there: every second node)
        loop = np.roll(loop, -int(first[0]))
    return quad_patch(assembly, loop, _asked_length(field, points.mean(axis=0)[None], 1.0))


def _evening_pieces(reflex: np.ndarray, piece_of: np.ndarray, pieces: list[dict]) -> list[int] | None:
    """The free pieces of a junction's loop to give one more segment each so that its re-entrant corners (loop positions
    ``reflex`` (r,), sorted) all lie an even number of nodes apart (a patch pairs its triangles into quads only then): one
    between each two neighbouring corners an odd number apart, its longest by count (``piece_of`` (L,): the piece each
    segment on from a node is in, -1 on a cut). The loop's count stays even: the odd gaps are an even number. None where
    such a gap has no free piece."""
    chosen = []
    ends = np.concatenate([reflex[1:], [reflex[0] + len(piece_of)]])
    for a, b in zip(reflex, ends):
        if (b - a) % 2 == 0:
            continue
        inside = [int(i) for i in dict.fromkeys(piece_of[np.arange(a, b) % len(piece_of)].tolist()) if i >= 0 and i not in chosen]
        if not inside:
            return None
        chosen.append(max(inside, key=lambda i: pieces[i]["count"]))
    return chosen


def _corner_evening(reflex: np.ndarray, convex: np.ndarray, piece_of: np.ndarray, pieces: list[dict]) -> list[int]:
    """The free pieces to give one more segment each so that the loop's sharp convex corners (positions ``convex`` (c,))
    lie an even number of nodes from its re-entrant ones (``reflex`` (r,), an even number apart already) and from each
    other, as far as pieces between them allow: in each stretch from one re-entrant corner to the next (the whole loop
    where there is none), one on the longest free piece of each odd gap between neighbouring corners, all but one of
    them where the stretch has an odd number of odd gaps with no free piece (so the loop's count and the re-entrant
    corners' parity stay)."""
    if not len(convex):
        return []
    size = len(piece_of)
    anchors = reflex if len(reflex) else convex[:1]
    chosen = []
    for a, b in zip(anchors, np.concatenate([anchors[1:], [anchors[0] + size]])):
        between = [int(p) for p in np.sort((convex - a) % size + a) if a < p < b]
        fixable, stuck = [], 0
        for lo, hi in zip([int(a)] + between, between + [int(b)]):
            if (hi - lo) % 2 == 0:
                continue
            free = [int(i) for i in dict.fromkeys(piece_of[np.arange(lo, hi) % size].tolist()) if i >= 0 and i not in chosen]
            if free:
                fixable.append(max(free, key=lambda i: pieces[i]["count"]))
                chosen.append(fixable[-1])
            else:
                stuck += 1
        if stuck % 2 and fixable:
            chosen.remove(min(fixable, key=lambda i: pieces[i]["count"]))
    return chosen


def run_count(decomposition: Decomposition, edges, run: Run, field: SizeField) -> int:
    """Segments on a crotch run: its length over the element length asked for at its middle, at least one."""
    made = run_curve(decomposition, edges, run)
    if made is None:
        return 0
    curve = made[0]
    middle = curve.point(np.array([0.5]))
    length = _asked_length(field, middle, curve.length)
    return max(1, int(round(curve.length / length)))


def junction_plan(decomposition: Decomposition, j: int, edges, count: dict, field: SizeField, rank: int = 0) -> dict:
    """The template of junction j and its counts: the cuts' (in ``count``, raised in place where the template needs
    it) and its crotch runs'. ``rank`` k > 0: the k-th next best plan, where the best did not fit (a cross's patch or a
    Y's triangle between its crotches first, then the corners chosen by the angles; IndexError where there is none)."""
    junction = decomposition.junctions[j]
    cuts = list(junction.cuts)
    m = len(cuts)
    runs = [Run(decomposition.cuts[cuts[k]].end, decomposition.cuts[cuts[(k + 1) % m]].start) for k in range(m)]
    directions = np.array([arm_direction(decomposition.cut_points(c)) for c in cuts])
    if m == 4 and _is_cross(directions) and not any(_has_corners(decomposition, edges, r) for r in runs):
        if rank:  # the cross's patch did not fit: corners chosen by the angles
            return _corner_plan(decomposition, junction, runs, edges, count, field, rank - 1)
        return _cross_plan(decomposition, junction, runs, edges, count, field)
    if m > 5:
        x, y = junction.centre
        raise NotNarrowError(f"{m} arms meet near ({x:.6g}, {y:.6g}); junctions of three to five arms are meshed")
    if m == 2 and (beads := _bead_runs(decomposition, edges, runs)):
        if len(beads) == 1:  # segments across the bead's foot: the run across's
            chord = run_count(decomposition, edges, runs[1 - beads[0]], field)
        else:  # two facing each other: the chord across the first's foot at the element length there
            foot = decomposition.cut_points(cuts[1])[0] - decomposition.cut_points(cuts[0])[1]
            middle = np.mean([decomposition.cut_points(k).mean(axis=0) for k in cuts], axis=0)[None]
            chord = max(1, int(round(float(norms(foot)) / _asked_length(field, middle, 1.0))))
        if chord >= _CAP_CHORD:
            if rank:  # the bead's block and cap did not fit: corners chosen by the angles
                return _corner_plan(decomposition, junction, runs, edges, count, field, rank - 1)
            return _bead_plan(cuts, runs, beads, chord, count)
    if m != 3:  # four arms that are no cross (a K), five (a star)
        return _corner_plan(decomposition, junction, runs, edges, count, field, rank)
    if None in junction.crotches or any(_has_corners(decomposition, edges, r) for r in runs):
        return _corner_plan(decomposition, junction, runs, edges, count, field, rank)  # a T, upright or oblique; a nub at a Y
    if rank:  # the Y's triangle between its crotches did not fit: corners chosen by the angles
        return _corner_plan(decomposition, junction, runs, edges, count, field, rank - 1)
    natural = np.array([run_count(decomposition, edges, r, field) for r in runs])
    free = np.array([run_curve(decomposition, edges, r) is not None for r in runs])
    corners = [None if crotch is None else crotch_point(crotch) for crotch in junction.crotches[1:] + junction.crotches[:1]]
    corner_at = [_corner_on(run, c) for run, c in zip(runs, corners)]
    natural = np.array([max(n, 2) if isinstance(at, float) else n for n, at in zip(natural, corner_at)])  # a node either side
    c, r, split = y_counts(np.array([count[k] for k in cuts]), natural, free, corner_at)
    for k, value in zip(cuts, c):
        count[k] = int(value)
    return {"kind": "Y", "runs": runs, "run_counts": [int(x) for x in r], "split": [int(x) for x in split], "corner_at": corner_at}


def _has_corners(decomposition: Decomposition, edges, run: Run) -> bool:
    """Whether a run has sharp corners inside it (a bar's end standing past a Y's or a cross's crotch: a nub; its
    corners are then among the junction's vertices, :func:`_corner_plan`)."""
    made = run_curve(decomposition, edges, run)
    return made is not None and len(side_corners(made[0])[0]) > 0


def _loop_pieces(decomposition: Decomposition, cuts: list[int], runs: list[Run], edges, count: dict, field: SizeField) -> list[dict]:
    """A junction's loop as pieces: cut 0, the parts of run 0 between its sharp corners, cut 1, ... Each piece:
    its ``cut`` (or None) or ``run`` index with the run parameters ``lo``, ``hi`` of the part, its natural ``count``,
    unit ``tangents`` (2, 2) at its start and end (None for an empty run), and its ``start`` point (2,)."""
    pieces = []
    for k, (cut, run) in enumerate(zip(cuts, runs)):
        start, end = decomposition.cut_points(cut)
        pieces.append({"cut": cut, "run": None, "count": count[cut], "tangents": np.array([units(end - start)] * 2), "start": start})
        made = run_curve(decomposition, edges, run)
        if made is None:
            pieces.append({"cut": None, "run": k, "lo": 0.0, "hi": 0.0, "count": 0, "tangents": None, "start": end})
            continue
        curve = made[0]
        bounds = np.concatenate([[0.0], side_corners(curve)[0], [1.0]])
        for lo, hi in zip(bounds[:-1], bounds[1:]):
            for a, b, round_top in _round_parts(curve, float(lo), float(hi)):
                middle = curve.point(np.array([0.5 * (a + b)]))
                length = _asked_length(field, middle, curve.length)
                step = 1e-9 * (b - a)
                ends = curve.point(np.array([a, b]))
                tangents = np.array([units(ends[1] - ends[0])] * 2) if round_top else units(curve.tangent(np.array([a + step, b - step])))
                pieces.append({"cut": None, "run": k, "lo": a, "hi": b, "count": max(1, int(round((b - a) * curve.length / length))),
                               "tangents": tangents, "start": ends[0],
                               "along": (lambda f, c=curve, a=a, b=b: c.point(a + f * (b - a))) if round_top else None})
    return pieces


ROUND_TOP_DEGREES = 90.0
"""A piece of a junction's run (between its sharp corners) that turns by more than this (a bead's half circle, a nub with a
round top) is split into parts turning by about ROUND_PART_DEGREES each: their ends are vertices the corners may take, and
the vertex angles there and at its ends are its parts' chords' (the element there has them, not the tangents' 180°). One
chord across a bead would leave it out."""
ROUND_PART_DEGREES = 60.0
_TURN_SAMPLES = 33  #: tangents along a run's piece, for how far it turns


def _round_parts(curve: Curve, lo: float, hi: float) -> list[tuple[float, float, bool]]:
    """The piece of ``curve`` from parameter ``lo`` to ``hi`` as parts (start, end, whether it is a round top's): itself,
    or, where it turns by more than ROUND_TOP_DEGREES, parts turning by equal amounts of about ROUND_PART_DEGREES."""
    step = 1e-9 * (hi - lo)
    u = np.linspace(lo + step, hi - step, _TURN_SAMPLES)
    along = units(curve.tangent(u))
    turned = np.concatenate([[0.0], np.cumsum(np.abs(turn_degrees(along[:-1], along[1:])))])
    if turned[-1] <= ROUND_TOP_DEGREES:
        return [(lo, hi, False)]
    parts = int(np.ceil(turned[-1] / ROUND_PART_DEGREES - 1e-6))
    at = np.concatenate([[lo], np.interp(turned[-1] * np.arange(1, parts) / parts, turned, u), [hi]])
    return [(float(a), float(b), True) for a, b in zip(at[:-1], at[1:])]


def _corner_plan(decomposition: Decomposition, junction, runs: list[Run], edges, count: dict, field: SizeField, rank: int = 0) -> dict:
    """A junction's plan by :func:`~quadlayer_cad.core.junction_corners.choose_corners` (its ``rank``-th next best):
    its corners among the vertices of its loop (the cuts' ends and the sharp corners of its runs), and the counts of
    its cuts (raised in ``count``) and of the pieces of its runs."""
    cuts = list(junction.cuts)
    pieces = _loop_pieces(decomposition, cuts, runs, edges, count, field)
    tangents = [piece["tangents"] for piece in pieces]
    vertex_of = np.zeros(len(pieces), np.int64)
    made = [i for i, t in enumerate(tangents) if t is not None]
    for v, i in enumerate(made):
        vertex_of[i] = v
    for i in range(len(pieces)):
        if tangents[i] is None:
            vertex_of[i] = vertex_of[(i + 1) % len(pieces)]  # an empty run starts where the next cut does
    arriving = np.array([tangents[made[v - 1]][1] for v in range(len(made))])
    leaving = np.array([tangents[i][0] for i in made])
    is_cut = np.array([piece["cut"] is not None for piece in pieces])
    free = np.array([t is not None for t in tangents]) & ~is_cut
    try:
        corners, chosen, _ = choose_corners(vertex_angles(arriving, leaving), vertex_of,
                                            np.array([piece["count"] for piece in pieces]), is_cut, free,
                                            np.array([piece["start"] for piece in pieces]), rank, [piece.get("along") for piece in pieces])
    except ValueError:
        x, y = junction.centre
        raise CornersUnfit(f"the junction near ({x:.6g}, {y:.6g}) has no corners whose sides its counts fit; use another "
                           "number of layers or another size", junction.centre) from None
    for piece, value in zip(pieces, chosen):
        piece["count"] = int(value)
        if piece["cut"] is not None:
            count[piece["cut"]] = int(value)
    return {"kind": "C", "runs": runs, "corners": corners, "pieces": pieces}


def _bead_runs(decomposition: Decomposition, edges, runs: list[Run]) -> list[int]:
    """Which of a two-arm junction's runs are round beads' (one smooth piece turning by more than ROUND_TOP_DEGREES,
    no sharp corner inside): none, one, or both (two beads facing each other)."""
    def round_top(run: Run) -> bool:
        made = run_curve(decomposition, edges, run)
        return made is not None and not len(side_corners(made[0])[0]) and _round_parts(made[0], 0.0, 1.0)[0][2]

    return [r for r, run in enumerate(runs) if round_top(run)]


def _asked_length(field: SizeField, point: np.ndarray, width: float) -> float:
    """The element length ``field`` asks for at ``point`` (1, 2), told the width there."""
    return float(field.checked_lengths(Stations(point, np.array([width]), np.zeros(1)))[0])


_CAP_CHORD = 3
"""A round bead whose foot takes this many segments or more is a cap on the chord across its foot (:func:`_bead_plan`:
0.866 at any finer size); across fewer, the corners of its junction are chosen (a trapezoid on two points of its
arc, 0.924; a cap on a chord of two segments is two quarters at 0.707)."""


def _bead_plan(cuts: list[int], runs: list[Run], beads: list[int], chord: int, count: dict) -> dict:
    """A round bead's plan (or two facing each other, ``beads``): the block of the strip between the junction's two cuts a
    mapped patch (both cuts raised to the larger count; the run across and the chord across each bead's foot ``chord``
    segments), and each bead beyond its chord a cap on it (:func:`~quadlayer_cad.core.caps.chord_cap`: its corners at
    the foot are the chord's 90°, not the 180° the arc leaves the cuts at)."""
    top = max(count[k] for k in cuts)
    for k in cuts:
        count[k] = top
    return {"kind": "B", "runs": runs, "beads": beads, "chord": chord}


def _bead_block(assembly: Assembly, decomposition: Decomposition, plan: dict, along: list, edges, names) -> np.ndarray:
    """Quads of a junction planned by :func:`_bead_plan`: the block's mapped patch, then the cap on each chord."""
    runs, n = plan["runs"], plan["chord"]
    sides, caps = [along[0], None, along[1], None], []
    for r in range(2):  # run r runs from cut r's end to the next cut's start
        first, last = int(along[r][-1]), int(along[1 - r][0])
        if r in plan["beads"]:
            chord = assembly.spoke(first, last, n)  # across the bead's foot, as the loop runs
            caps.append((r, chord))
        else:
            chord = _run_nodes(assembly, decomposition, runs[r], n, first, last, edges, names)
        sides[1 + 2 * r] = chord
    sides = [assembly.alias[side] for side in sides]
    quads = [assembly.patch(sides[0], sides[1], sides[2][::-1], sides[3][::-1])]
    for r, chord in caps:
        curve, ids = run_curve(decomposition, edges, runs[r])
        cap = chord_cap(assembly, Rim(curve, ids, names, "JUNCTION_RIM"), assembly.alias[chord])
        quads.append(np.where((signed_area(assembly.nodes, cap) < 0)[:, None], cap[:, ::-1], cap))
    return np.concatenate(quads)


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


def _is_cross(directions: np.ndarray) -> bool:
    """Whether four arms (unit directions (4, 2), in order round the junction) are two pairs running on into each
    other, within 180° − T_DEGREES of straight."""
    opposite = [float(np.degrees(np.arccos(np.clip(directions[k] @ directions[k + 2], -1.0, 1.0)))) for k in (0, 1)]
    return min(opposite) >= T_DEGREES


def _cross_plan(decomposition: Decomposition, junction, runs: list[Run], edges, count: dict, field: SizeField) -> dict:
    """A cross's plan: its four arms in two pairs running on into each other, a mapped patch whose sides are the
    cuts (each with the crotch run after it); opposite sides made equal by stepping the arm with fewer."""
    cuts = list(junction.cuts)
    run_counts = [run_count(decomposition, edges, r, field) for r in runs]
    for k in (0, 1):
        a, b = cuts[k], cuts[k + 2]
        total = max(count[a] + run_counts[k], count[b] + run_counts[k + 2])
        count[a], count[b] = total - run_counts[k], total - run_counts[k + 2]
    return {"kind": "X", "runs": runs, "run_counts": run_counts}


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
    taken = set()
    for c in corners:  # a sharp corner inside the run is a node: the nearest inner one moves onto it (one corner a node)
        k = 1 + int(np.argmin(np.abs(u[1:-1] - c))) if len(u) > 2 else 0
        if not k or k in taken or (u[k - 1] >= c) or (u[k + 1] <= c) or np.isclose(u, c, atol=1e-12).sum() > 1:
            x, y = curve.point(np.array([c]))[0]
            raise NotNarrowError(f"a junction's side has a corner at ({x:.6g}, {y:.6g}) that no node of it can take; give a cut "
                                 "through it (cuts=) or round it")
        u[k] = c
        taken.add(k)
    inner = assembly.rim_nodes(Rim(curve, ids, names, "JUNCTION_RIM"), u[1:-1]) if len(u) > 2 else np.zeros(0, np.int64)
    return np.concatenate([[first], inner, [last]])


def mesh_junction(assembly: Assembly, decomposition: Decomposition, j: int, plan: dict, cut_nodes: dict, edges, names) -> np.ndarray:
    """Quads of junction j by its plan's template."""
    cuts = list(decomposition.junctions[j].cuts)
    runs = plan["runs"]
    along = [cut_nodes[k] for k in cuts]  # each from the cut's start to its end
    if plan["kind"] == "C":
        return _corner_block(assembly, decomposition, plan, along, edges, names)
    if plan["kind"] == "B":
        return _bead_block(assembly, decomposition, plan, along, edges, names)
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


def _corner_block(assembly: Assembly, decomposition: Decomposition, plan: dict, along: list, edges, names) -> np.ndarray:
    """Quads of a junction planned by :func:`_corner_plan`: a mapped patch on four corners (a side that is a whole
    run takes its nodes across from the opposite side's), or the polygon primitive on three or five."""
    runs, corners, pieces = plan["runs"], list(plan["corners"]), plan["pieces"]
    order = [k for k, piece in enumerate(pieces) if piece["cut"] is not None]
    along_of = {i: along[n] for n, i in enumerate(order)}  # the cut pieces' nodes, from start to end
    side_of = (np.searchsorted(corners, np.arange(len(pieces)), side="right") - 1) % len(corners)
    parts = {}  # run k: its pieces
    for i, piece in enumerate(pieces):
        if piece["cut"] is None:
            parts.setdefault(piece["run"], []).append(i)
    whole = {}  # side: the run that is all of it (one piece), for a mapped patch
    if len(corners) == 4:
        for k in range(4):
            mine = [i for i in range(len(pieces)) if side_of[i] == k and pieces[i]["count"]]
            if len(mine) == 1 and pieces[mine[0]]["cut"] is None and len(parts[pieces[mine[0]]["run"]]) == 1:
                whole[k] = mine[0]
        whole = {k: i for k, i in whole.items() if (k + 2) % 4 not in whole}  # across from a side that is not one
    nodes: dict = {}

    def side_nodes(k: int) -> np.ndarray:
        ids = [i for i in np.roll(np.arange(len(pieces)), -corners[k]) if side_of[i] == k]
        return assembly.alias[np.concatenate([nodes[ids[0]][:1]] + [nodes[i][1:] for i in ids])]

    def make_run(r: int, u=None) -> None:
        mine = parts[r]
        first, last = along_of[(mine[0] - 1) % len(pieces)][-1], along_of[(mine[-1] + 1) % len(pieces)][0]
        if u is None:
            u = np.concatenate([[0.0]] + [np.linspace(pieces[i]["lo"], pieces[i]["hi"], pieces[i]["count"] + 1)[1:] for i in mine])
        made = _run_nodes(assembly, decomposition, runs[r], len(u) - 1, first, last, edges, names, u)
        made = assembly.alias[made]  # (the nodes made first: they lengthen the alias array)
        at = np.cumsum([0] + [pieces[i]["count"] for i in mine])
        for i, a, b in zip(mine, at[:-1], at[1:]):
            nodes[i] = made[a:b + 1]

    for i in order:
        nodes[i] = assembly.alias[along_of[i]]
    late = {pieces[i]["run"] for i in whole.values()}
    for r in parts:
        if r not in late:
            make_run(r)
    for k, i in whole.items():
        opposite = side_nodes((k + 2) % 4)
        curve = run_curve(decomposition, edges, runs[pieces[i]["run"]])[0]
        u = curve.locate(assembly.nodes[opposite[::-1]])
        u[0], u[-1] = 0.0, 1.0
        u = np.maximum.accumulate(u)
        make_run(pieces[i]["run"], None if (np.diff(u) <= 1e-9).any() else u)
    for i in order:  # the cut ends may have been aliased onto an empty run's far node
        nodes[i] = assembly.alias[nodes[i]]
    sides = [side_nodes(k) for k in range(len(corners))]
    if len(corners) != 4:
        return y_block(assembly, sides)
    return assembly.patch(sides[0], sides[1], sides[2][::-1], sides[3][::-1])
