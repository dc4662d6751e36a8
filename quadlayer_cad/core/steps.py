"""Steps in a strip's thickness: where a side turns in at a sharp re-entrant corner R and straight out again at a
convex one C (a strip stepping from one thickness to another, a plateau, a notch), with the sides either side of
the step parallel::

        thick side                 the face R C is the step; the thin arm's cut A runs from R square
    ──────────────── C             across it; a block B of the thin strip, about as long as the strip
                     |             is thick there, lies between A and a second cut: the thick arm's end
                     R ─────────   is A with the step beside it (its end column steps to the count that
                     |  block |    takes), the block is a mapped junction of two cuts, and the thin arm
    ─────────────────F────────F'   runs on from the second cut.

Two steps facing each other along one thin side closer than three times the thickness (a notch) share one block
between their cuts; two at one place, either side of the strip, one cut; two on opposite sides facing each other over
a short thick part (a lap joint's overlap, a joggle), that part as one block between their cuts. R may be chamfered
(a fillet weld drawn as a triangle in it): the chamfer and the face are then the step's face. Where the thick part runs on to the strip's
end within twice its thickness (a lip at the end), it is the block, a junction of the step's cut alone. Steps are
looked for only where no branch point's cut is near: a step at a junction (a T whose bar is thicker on one side of
its stem) is that junction's.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .curve import CurveChain
from .cuts import ray_hit
from .planar import cross, norms, turn_degrees, units
from .wires import Wires

__all__ = ["Step", "find_steps", "step_blocks"]

STEP_CORNER_DEGREES = 40.0
"""A step's two corners turn by at least this much each (in, at R, and out again, at C): a step whose face leans by
45° (a chamfered step) is one, meshed at 0.71 (sin 135°, its corner's element), a taper of 30° is not."""
PARALLEL_DEGREES = 15.0
"""The sides before and after a step run parallel to one another within this ..."""
HEAD_DEGREES = 40.0
"""... or, where the thick part is a lip at the strip's end (a head: its block), within this (an arrow-shaped snap-fit
head, its sides ramping down to its tip)."""
SQUARE_DEGREES = 50.0
"""... and its face runs square to them within this."""
RUN_ON = 2.0
"""The thick side runs on past the step at least this many times as far as the step is high (else the corners are a
bend's or an end's)."""
END_BLOCK = 2.0
"""A thick part running on less than this many times its thickness to the strip's end is its block (no arm)."""
MIN_BLOCK = 0.25
"""A block shorter than this many thicknesses (another corner close beyond the step) is none: the step is left alone."""
END_CURVES = 3  #: a lip's end of this many curves at most (a face with a fillet at each corner) ...
END_TURN_DEGREES = 30.0  #: ... turning by twice STEP_CORNER_DEGREES up to 180° and this, with its corners
_AT_VERTEX = 1e-9  #: a cut's foot this close (a fraction of the wire) to a vertex lies on both its curves (a split edge's)
CORNER_DEGREES = 30.0
"""A vertex turning by this much is a corner the block and the arm beyond must leave room for."""
SHARED = 3.0
"""Two steps facing each other along a thin side shorter than this many times its thickness share one block."""
LOW_RIB = 3.0
"""Two steps back to back, their thick side (a rib's top) shorter than this many times the strip's thickness: the rib
and the strip under it are one block (stepping the layers up into it and down again would squeeze the templates)."""
WELD = 1.5
"""A step's re-entrant corner may be chamfered (a fillet weld drawn as a triangle in it: two re-entrant corners, each
turning by at least half STEP_CORNER_DEGREES) by a face up to this many times the thin part's thickness long (a weld
whose legs are as long as the plate is thick: 1.41)."""
JOGGLE = 8.0
"""Two steps on opposite sides facing each other over the thick part between them (a lap joint's overlap, a joggle),
closer together than this many times its thickness: the thick part is one block between their cuts. As an arm it was
refused up to 1.5 thicknesses long (shorter than wide), and 0.73-0.87 up to 8; as a block, 1.0 (a plain lap joint;
0.92 with its welds), the sizes asked for kept; a welded lap joint's thick arm, its end the cut and the weld's faces,
was refused at any length."""


@dataclass(frozen=True)
class Step:
    """A step of wire ``wire``: its re-entrant corner R at position ``reflex``, the foot F of the cut from R square
    across the thin side at position ``foot``, and which way round the loop runs (``face_after``: R, then the face
    to C; else C, the face, then R); ``thickness`` = |R F|; ``thin_side``: the thin side's edge index."""

    wire: int
    reflex: float
    foot: float
    face_after: bool
    thickness: float
    thin_side: int
    end_block: bool = False
    """Whether the thick side runs on only a little way to the strip's end (a lip at its end): the thick part is the
    block, a junction of the one cut."""
    thick_side: int = -1
    """The thick side's edge index (a low rib's top, where two steps share it)."""


def find_steps(wires: Wires) -> list[Step]:
    """The steps of every wire (see the module's picture), each with its cut from R across the thin side."""
    steps = []
    for w, chain in enumerate(wires.chains):
        turns, m = wires.vertex_turns(w), len(chain.curves)
        reflex_vertices = np.flatnonzero(turns <= -0.5 * STEP_CORNER_DEGREES)
        if not len(reflex_vertices):
            continue
        ends = wires.end_tangents(w)  # (m, 2, 2)
        for i in reflex_vertices:
            for face_after, faces in ((True, 1), (True, 2), (False, 1), (False, 2)):
                if faces == 2 and any(s.wire == w and s.reflex == w + float(chain.bounds[i]) and s.face_after == face_after for s in steps):
                    continue  # (a step of one face found: no second look)
                sign = 1 if face_after else -1
                face_edges = [(i + j) % m if face_after else (i - 1 - j) % m for j in range(faces)]
                corners = [(i + sign * (j + 1)) % m for j in range(faces)]  # C (the last) and, for two faces, R's chamfer's other end
                thin, thick = ((i - 1) % m if face_after else i), (i + sign * faces + (0 if face_after else -1)) % m
                if turns[corners[-1]] < STEP_CORNER_DEGREES or not all(_straight(ends[f]) for f in face_edges):
                    continue
                reflex_turn = float(turns[i] + (turns[corners[0]] if faces == 2 else 0.0))
                if reflex_turn > -STEP_CORNER_DEGREES or (faces == 2 and max(turns[i], turns[corners[0]]) > -0.5 * STEP_CORNER_DEGREES):
                    continue  # (R turns in by STEP_CORNER_DEGREES at once, or in two turns at the ends of a chamfer: a weld's face)
                along = ends[thin, 1] if face_after else ends[thin, 0]  # the thin side's direction at R
                beyond = ends[thick, 0] if face_after else ends[thick, 1]  # the thick side's, at C
                inward = np.array([-along[1], along[0]])  # (the face lies on the left of its wire)
                reflex = w + float(chain.bounds[i])
                r, c = wires.point(np.array([reflex, w + float(chain.bounds[corners[-1]])]))
                outward = units(c - r)  # from R to C
                face_length = float(norms(c - r))
                lean = abs(float(turn_degrees(along[None], beyond[None])[0]))
                if lean > (HEAD_DEGREES if faces == 1 else PARALLEL_DEGREES):  # (beyond PARALLEL_DEGREES only a head's, below)
                    continue
                if abs(float(turn_degrees(outward[None], -inward[None])[0])) > SQUARE_DEGREES:
                    continue
                foot = ray_hit(wires, r, inward)
                if foot is None:
                    continue  # (no strip's side across)
                thickness = float(norms(wires.point(np.array([foot]))[0] - r))
                far = (i - 1) % m if face_after else (i + 1) % m  # the thin side's other end: a notch's other corner?
                short = chain.curves[thin].length < thickness and turns[far] > -STEP_CORNER_DEGREES
                if short and (faces == 2 or not _low_rib_near_the_end(chain, ends, turns, i, face_after, thickness)):
                    continue  # (a short end; a notch's floor may be short, and a low rib's stub to the end)
                if faces == 2 and chain.curves[face_edges[0]].length > WELD * thickness:
                    continue  # (R's chamfer a weld's face, no longer than WELD times the thin part's thickness)
                end_block = faces == 1 and _ends_soon(chain, turns, i, face_after, foot - w, thickness, wires.edge_turns(w))
                if lean > PARALLEL_DEGREES and not end_block:
                    continue  # (a thick side leaning off the thin one: only a head at the strip's end, an arrow's)
                beside = turns[(thick + 1) % m if face_after else thick] <= -STEP_CORNER_DEGREES  # the thick side ends at a rib's foot
                if faces == 2 and beside:
                    continue  # (two faces only for a plain step: a weld's face and the plate's end)
                if not end_block and not beside and chain.curves[thick].length < RUN_ON * face_length:
                    continue  # (a bend's leg, a strip's end)
                if beside and not end_block and _straight_under(chain, turns, foot - w, face_after) < face_length:
                    continue  # (a bend's leg up to a stem's foot: a hat's wall, its top a T's bar, the flange's far side turning up at once)
                steps.append(Step(w, reflex, foot, face_after, thickness, int(thin), end_block, int(thick)))
    return steps


def _straight_under(chain: CurveChain, turns: np.ndarray, foot: float, backwards: bool) -> float:
    """How far the side across runs on from a step's cut foot (parameter ``foot`` on ``chain``) toward the thick part
    (back along the chain where ``backwards``) before it turns at a vertex by CORNER_DEGREES or more (``turns`` (m,)):
    under a step it runs straight on; past a bend's inner corner it turns up at the outer one at once."""
    corners = chain.bounds[:-1][np.abs(turns) >= CORNER_DEGREES]
    apart = ((foot - corners) if backwards else (corners - foot)) % 1.0
    apart = apart[apart > 1e-12]
    return float(apart.min()) * chain.length if len(apart) else np.inf


def step_blocks(wires: Wires, steps: list[Step]) -> list[tuple[tuple[float, float], ...]]:
    """For each block, its cuts (start, end) as a junction's: the first the step's (the thick arm on the left of the
    loop from its start on to its end), the second across the thin side one thickness further along (the thin arm's),
    or less where another corner of the face is near (half the way to it: a rib's, a groove's, the strip's end), or the
    step's facing it across a notch; or, for a lip at the strip's end (:attr:`Step.end_block`), the step's cut alone,
    the other way round (the lip is the block). Steps with no room for a block are left out."""
    blocks, paired = [], set()
    notched = [_partner(wires, steps, k, "thin_side", SHARED) for k in range(len(steps))]
    ribs = [None if notched[k] is not None else _partner(wires, steps, k, "thick_side", LOW_RIB) for k in range(len(steps))]
    joggles = [None if notched[k] is not None else _joggle_partner(wires, steps, k) for k in range(len(steps))]
    joggles = [j if j is None or notched[j] is None else None for j in joggles]  # (a notch's step is the notch's)
    partners: dict[int, set[int]] = {}  # steps back to back (a low rib's two, a joggle's), both ways
    for found in (ribs, joggles):
        for k, j in enumerate(found):
            if j is not None and found[j] == k:
                partners.setdefault(k, set()).add(j)
    for k, step in enumerate(steps):
        if k in paired or any(_same_cut(wires, step, other) for other in steps[:k]):
            continue  # (a step either side at one place, a strip thinning on both sides: one cut, both beside it)
        chain = wires.chains[step.wire]
        first = _cut(step.reflex, step.foot, step.face_after)
        side = chain.curves[step.thin_side].length
        if notched[k] is not None:
            paired.add(notched[k])
            other = steps[notched[k]]
            blocks.append((first, _cut(other.reflex, other.foot, other.face_after)))
            continue
        if k in partners:  # (a low rib's two steps, or a joggle's: the thick part between their cuts one block)
            chained = _chained(partners, k)  # (plateaus on both sides overlapping: a rib's steps and a joggle's, in a row)
            paired.update(chained)
            ends = [j for j in chained if len(partners[j]) == 1] if len(chained) > 2 else chained
            if len(ends) == 2:
                blocks.append(tuple(_cut(steps[j].reflex, steps[j].foot, steps[j].face_after)[::-1] for j in sorted(ends)))
            continue
        if step.end_block:  # the thick part to the strip's end is the block: the cut the other way round (it on the left)
            blocks.append((first[::-1],))
            continue
        away = -1.0 if step.face_after else 1.0  # along the thin side away from the step, in the wire's parameter
        length = min(step.thickness, 0.5 * min(side, _free_room(wires, step, away)))
        if length < MIN_BLOCK * step.thickness:
            continue
        r = wires.wrapped(step.wire, step.reflex - step.wire + away * length / chain.length)
        p = wires.point(np.array([r]))[0]
        along = units(wires.tangent(np.array([r]))[0])
        foot = ray_hit(wires, p, np.array([-along[1], along[0]]))
        if foot is None:
            continue
        blocks.append((first, _cut(r, foot, not step.face_after)))
    return blocks


def _low_rib_near_the_end(chain: CurveChain, ends: np.ndarray, turns: np.ndarray, i: int, face_after: bool, thickness: float) -> bool:
    """Whether the step at vertex i (``ends`` (m, 2, 2): the edges' end tangents, ``turns`` (m,): the vertices' turns)
    is a low rib's foot near the strip's end: its thick side (the rib's top) shorter than LOW_RIB thicknesses, then the
    rib's other corner, its straight other face and its other foot; its short thin side running to a convex corner
    (the strip's end: the stub beyond the rib is then an arm, however short)."""
    m = len(chain.curves)
    top, corner, face, foot, far = (i + 1, i + 2, i + 2, i + 3, i - 1) if face_after else (i - 2, i - 2, i - 3, i - 3, i + 1)
    return bool(chain.curves[top % m].length < LOW_RIB * thickness and turns[corner % m] >= STEP_CORNER_DEGREES
                and _straight(ends[face % m]) and turns[foot % m] <= -STEP_CORNER_DEGREES and turns[far % m] >= STEP_CORNER_DEGREES)


def _partner(wires: Wires, steps: list[Step], k: int, shared: str, within: float) -> int | None:
    """The step that shares step k's thin side (``shared`` "thin_side": facing it across a notch) or its thick side
    ("thick_side": back to back with it, a low rib's other foot), the other way round the loop, where that side is
    shorter than ``within`` times step k's thickness; None if there is none."""
    step = steps[k]
    edge = getattr(step, shared)
    if wires.chains[step.wire].curves[edge].length >= within * step.thickness:
        return None
    return next((j for j, other in enumerate(steps) if j != k and other.wire == step.wire and getattr(other, shared) == edge
                 and other.face_after != step.face_after), None)


def _chained(partners: dict[int, set[int]], k: int) -> list[int]:
    """The steps linked to step k by ``partners`` (each step's, both ways), k among them, ascending."""
    found, stack = {k}, [k]
    while stack:
        for j in partners[stack.pop()] - found:
            found.add(j)
            stack.append(j)
    return sorted(found)


def _joggle_partner(wires: Wires, steps: list[Step], k: int) -> int | None:
    """The step on the other side of the strip facing step k over the thick part between them (a lap joint's overlap,
    a joggle): each one's cut foot on the other's thick side, their cuts less than JOGGLE times the thick part's
    thickness (the two steps' thin thicknesses together) apart; None if there is none."""
    step = steps[k]
    chain = wires.chains[step.wire]

    def foot_side(s: Step) -> int:
        return int(chain.member(np.array([s.foot - s.wire]))[0][0])

    r, f = wires.point(np.array([step.reflex, step.foot]))
    across = units(f - r)
    for j, other in enumerate(steps):
        if j == k or other.wire != step.wire or foot_side(step) != other.thick_side or foot_side(other) != step.thick_side:
            continue
        apart = abs(float(cross(across, wires.point(np.array([other.reflex]))[0] - r)))
        if apart < JOGGLE * (step.thickness + other.thickness):
            return j
    return None


def _ends_soon(chain: CurveChain, turns: np.ndarray, i: int, face_after: bool, foot: float, thickness: float,
               curve_turns: np.ndarray) -> bool:
    """Whether past the step at vertex i the thick side runs into the strip's end within END_BLOCK times the thick
    part's thickness: a corner at its far end, the end, a corner, and then the side across that holds the cut's foot
    (parameter ``foot`` on the chain; or the curve on past it where they meet at less than CORNER_DEGREES: a snap hook's
    tapered beam, the foot just short of the head's top; or on the R of a step across at the same place: an arrow's
    head); or, for the corners, an end of up to END_CURVES curves (a head's rounded corners: fillet, face, fillet)
    turning by 2 STEP_CORNER_DEGREES to 180° + END_TURN_DEGREES with its corners, none re-entrant; and the step
    no higher than END_BLOCK times the thickness (a block, not a bend's other leg). ``turns`` (m,): the vertices'
    turns, ``curve_turns`` (m,): the turn along each curve (a fillet's arc; :meth:`~quadlayer_cad.core.wires.Wires.edge_turns`)."""
    m = len(chain.curves)
    face, thick = ((i, i + 1) if face_after else (i - 1, i - 2))
    height = chain.curves[face % m].length
    if m < 6 or chain.curves[thick % m].length >= END_BLOCK * (thickness + height) or height > END_BLOCK * thickness:
        return False
    step = 1 if face_after else -1
    far = (i + 2) % m if face_after else (i - 2) % m  # the vertex at the thick side's far end
    total, across = float(turns[far]), None
    for count in range(1, END_CURVES + 1):
        c = far + count - 1 if face_after else far - count  # the end's curves, in the loop's order or against it
        corner = (c + 1) % m if face_after else c % m  # the vertex past it
        total += float(curve_turns[c % m] + turns[corner])
        if count == 1 and min(turns[far], turns[corner]) >= STEP_CORNER_DEGREES:  # (two corners: the end one curve)
            across = (c + step) % m
            break
        if min(turns[corner], turns[far], curve_turns[c % m]) <= -CORNER_DEGREES:
            break  # (an end turns no way but round the strip: a re-entrant corner is a side's)
        if count > 1 and 2.0 * STEP_CORNER_DEGREES <= total <= 180.0 + END_TURN_DEGREES:
            across = (c + step) % m
            break
    if across is None:
        return False
    members = chain.member(np.array([foot - _AT_VERTEX, foot + _AT_VERTEX]) % 1.0)[0]  # (a foot on a vertex: either curve)
    beyond, joint = ((across + 1) % m, (across + 1) % m) if face_after else ((across - 1) % m, across)  # the curve on past it
    sides = [across] + ([beyond] if abs(turns[joint]) < CORNER_DEGREES else [])  # (the side across, on past a slight turn)
    if np.isin(members, sides).any():
        return True
    r_other = (beyond + 1) % m if face_after else beyond  # a step across at the same place: its R, past the face beyond `across`
    gap = abs((foot - float(chain.bounds[r_other]) + 0.5) % 1.0 - 0.5)  # (the foot there: an arrow's head, stepping out both ways)
    return bool(turns[r_other] <= -STEP_CORNER_DEGREES and gap <= _AT_VERTEX)


def _free_room(wires: Wires, step: Step, away: float) -> float:
    """How far along the strip from the step's corner R, away from the step, the nearest sharp corner of the face
    lies within the strip (a rib's, a groove's, the strip's end; inf if none): its block and the arm beyond must fit."""
    r, foot = wires.point(np.array([step.reflex, step.foot]))
    direction = away * units(wires.tangent(np.array([step.reflex + away * 1e-9]))[0])  # (the thin side just beside R)
    across = units(foot - r)
    nearest = np.inf
    for w, chain in enumerate(wires.chains):
        sharp = np.abs(wires.vertex_turns(w)) >= CORNER_DEGREES
        points = wires.point(w + chain.bounds[:-1][sharp])
        ahead, side = (points - r) @ direction, (points - r) @ across
        near = (ahead > 1e-9 * wires.length) & (side > -step.thickness) & (side < 2.0 * step.thickness)
        nearest = min(nearest, float(ahead[near].min(initial=np.inf)))
    return nearest


def _same_cut(wires: Wires, a: Step, b: Step) -> bool:
    """Whether two steps' cuts join the same two points (each one's foot the other's corner)."""
    ends = wires.point(np.array([a.reflex, a.foot, b.foot, b.reflex]))
    return bool(norms(ends[:2] - ends[2:]).max() <= 1e-9 * wires.length)


def _cut(on_side: float, foot: float, side_first: bool) -> tuple[float, float]:
    """A cut between a point on the thin side and its foot across, as (start, end): the piece beyond it (on the left
    of the loop from start on to end) is the one the loop enters from ``on_side`` forward if ``side_first``."""
    return (on_side, foot) if side_first else (foot, on_side)


def _straight(ends: np.ndarray) -> bool:
    """Whether an edge whose unit tangents at its two ends are ``ends`` (2, 2) runs straight (a line)."""
    return abs(float(turn_degrees(ends[:1], ends[1:])[0])) < 1e-6
