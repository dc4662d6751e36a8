"""A junction's template chosen from its own corners: which boundary vertices are the corners of its patches.

A junction's boundary is a loop of pieces, its arms' cuts and the crotch runs between them (a run may be
empty: two cuts from one sharp crotch). The vertices between the pieces have interior angles α. An all-quad
mesh gives each boundary node some number q of elements: a patch corner has q = 1 (its element takes all
of α: at best sin α), a node along a side q = 2 (α / 2 each: sin(α / 2)). With Σ (2 − q) = 4 over the
boundary (a disc) the piece is one mapped patch on four corners; with three corners it needs one inner
node of valence 3 (the triangle primitive: three patches round it, at best sin 120° = 0.866); with five, one of
valence 5 (five patches: sin 72° = 0.951, a star of five arms).

:func:`choose_corners` tries every set of three, four or five vertices as the corners, estimates the worst
element from the angles, and, for the best, the least change of the pieces' counts that makes it fit: a
mapped patch's opposite sides equal, the triangle's total even with every side under half of it. A cut's
count only rises (its arm steps to more layers there, costing :data:`STEP_COST` a segment); a run's may
fall to a quarter of its natural count or rise by two (1 a segment). So an oblique T (a stem at 45°) is a triangle whose corners
are the bar's far corners and the stem's, not its crotches, and a right-angled T is the mapped patch.
"""

from __future__ import annotations

import itertools

import numpy as np

from .coons import coons_grid, grid_quads
from .junctions import spoke_counts
from .quality import scaled_jacobian

__all__ = ["STEP_COST", "vertex_angles", "choose_corners", "template_quality"]

STEP_COST = 3
"""The cost of one more segment on a cut (its arm steps to one more layer there), against 1 for moving a run's."""
_RUN_COARSEST, _RUN_MORE = 4, 2  #: a run may take as few as a quarter of its natural count (one at least), or two more
_CUT_STEPS = (0, 1, 2)  #: how many segments a cut's count may rise
_WORK = 2_000_000  #: count sets times corner sets tried at most (narrower ranges beyond: a junction of many corners)
_FEWEST_OPTIONS = 64
_LEVEL = 0.02  #: estimated qualities this close are one level: the cheaper counts win


def vertex_angles(directions_in: np.ndarray, directions_out: np.ndarray) -> np.ndarray:
    """Interior angles (n,) in degrees of a counter-clockwise loop at its vertices, from the direction (n, 2) the
    boundary arrives in and the direction (n, 2) it leaves in (a left turn of θ: 180° − θ)."""
    a, b = directions_in, directions_out
    turn = np.degrees(np.arctan2(a[:, 0] * b[:, 1] - a[:, 1] * b[:, 0], (a * b).sum(axis=1)))
    return 180.0 - turn


def _estimate(angles: np.ndarray, corners: tuple[int, ...]) -> float:
    """The worst element's scaled Jacobian as the angles allow (vertices (n,), corners among them)."""
    is_corner = np.zeros(len(angles), bool)
    is_corner[list(corners)] = True
    shares = np.where(is_corner, angles, angles / 2.0)
    quality = np.where(shares < 180.0, np.sin(np.radians(np.clip(shares, 0.0, 180.0))), 0.0)
    worst = float(quality.min())
    return worst if len(corners) == 4 else min(worst, float(np.sin(np.radians(360.0 / len(corners)))))  # round the centre


def _count_options(counts: np.ndarray, is_cut: np.ndarray, free: np.ndarray, most: int) -> tuple[np.ndarray, np.ndarray]:
    """Every allowed set of piece counts (k, p) and its cost (k,), at most about ``most`` of them: the ranges are
    narrowed (runs falling less far, then cuts and runs rising less) where many pieces may move."""
    fewer = counts - np.maximum(1, -(-counts // _RUN_COARSEST))  # a run may fall to a quarter of its natural count
    steps, more = _CUT_STEPS, _RUN_MORE
    while True:
        moves = [(steps if cut else tuple(range(-int(d), more + 1)) if ok else (0,)) for d, cut, ok in zip(fewer, is_cut, free)]
        if np.prod([float(len(m)) for m in moves]) <= most:
            break
        if fewer[free].any():
            fewer = fewer // 2
        elif len(steps) > 1 or more > 0:
            steps, more = steps[:max(1, len(steps) - 1)], max(0, more - 1)
        else:
            break
    delta = np.array(list(itertools.product(*moves)), dtype=np.int64).reshape(-1, len(counts))
    options = counts[None] + delta
    allowed = ((options >= 1) | ~free[None]).all(axis=1) & (options >= 0).all(axis=1)
    cost = np.where(is_cut[None], STEP_COST * delta, np.abs(delta)).sum(axis=1)
    return options[allowed], cost[allowed]


def _fits(sides: np.ndarray, corners: int) -> np.ndarray:
    """Which side counts (k, corners) a template takes: four sides, opposite ones equal; three or five, a polygon
    primitive's (:func:`~quadlayer_cad.core.junctions.spoke_counts`: every spoke one segment or more)."""
    if corners == 4:
        return (sides[:, 0] == sides[:, 2]) & (sides[:, 1] == sides[:, 3]) & (sides > 0).all(axis=1)
    return (spoke_counts(sides) >= 1).all(axis=1)


def choose_corners(angles: np.ndarray, vertex_of: np.ndarray, counts: np.ndarray, is_cut: np.ndarray,
                   free: np.ndarray, points: np.ndarray | None = None, rank: int = 0,
                   along: list | None = None) -> tuple[tuple[int, ...], np.ndarray, float]:
    """The best corners and counts of a junction whose loop has p pieces: ``vertex_of`` (p,) the vertex each piece
    starts at (an empty run starts where the next piece does), ``angles`` (n,) the interior angles of the
    vertices, ``counts`` (p,) the pieces' natural counts (0 for an empty run), ``is_cut`` (p,) and ``free`` (p,)
    (a run of some length) say which may change and how; ``points`` (p, 2): where each piece starts, if the
    templates' shapes are to be rated as well as their angles (:func:`template_quality`; ``along``: its pieces' curves
    where they are not their chords). Returns the corners (the
    pieces that start at them, in loop order), the counts (p,) and the estimated worst scaled Jacobian of the best
    set, or with ``rank`` k of the k-th after it (a template that did not fit after all: the next); ValueError if no
    set fits, IndexError if fewer than k + 1 do."""
    candidates = sorted(((_estimate(angles, corners), corners) for size in (4, 3, 5)
                         for corners in itertools.combinations(range(len(angles)), size)), key=lambda c: -c[0])
    most = max(_FEWEST_OPTIONS, _WORK // max(len(candidates), 1))
    found = []
    for _ in range(2):  # again with wider ranges where the narrowed ones fit no corners (or too few)
        found = _ranked_corners(candidates, vertex_of, len(angles), *_count_options(counts, is_cut, free, most), points, rank, along)
        if len(found) > rank:
            return found[rank]
        most *= 16
    if found:
        raise IndexError(f"only {len(found)} sets of corners of the junction fit its counts")
    raise ValueError("no corners of the junction fit its counts")


def template_quality(points: np.ndarray, counts: np.ndarray, first: list[int], along: list | None = None) -> float:
    """The worst scaled Jacobian of a junction's template as its shape allows, with its boundary nodes spread evenly
    along each piece's chord: ``points`` (p, 2) where the loop's pieces start, ``counts`` (p,) their segments,
    ``first`` the pieces at its corners; ``along[i]``, where given and not None: piece i's points (n, 2) at fractions
    (n,) of the way along it (a round top's part: its nodes on the arc, not the chord). On four corners, the mapped patch's elements (transfinite interpolation
    of its sides, as the patch is made); on three or five, the polygon primitive's patches as whole quads (V_k, M_k, C, M_(k-1)), the
    centre C where it is best (of a grid over the piece). The angles alone do not see a template whose sides are
    very unequal in length (a wide arm's cut beside a narrow one's): its elements may not fit in between."""
    p = len(counts)
    chords = np.roll(points, -1, axis=0) - points
    sides = []
    for k, a in enumerate(first):  # side k's nodes, from corner k to corner k + 1
        b = first[(k + 1) % len(first)]
        pieces = [(a + i) % p for i in range((b - a) % p or p)]
        nodes = [points[a][None]] + [points[i] + (np.arange(1, int(counts[i]) + 1) / counts[i])[:, None] * chords[i]
                                     if along is None or along[i] is None else along[i](np.arange(1, int(counts[i]) + 1) / counts[i])
                                     for i in pieces]
        sides.append(np.concatenate(nodes))
    if len(first) == 4:
        return _mapped_quality(sides)
    n = np.array([len(side) - 1 for side in sides])
    at = np.roll(spoke_counts(n[None])[0], 1)  # M_k is s_(k-1) segments along side k
    corner = np.array([side[0] for side in sides])
    middle = np.array([side[m] for side, m in zip(sides, at)])
    everything = np.concatenate(sides)
    lo, hi = everything.min(axis=0), everything.max(axis=0)
    u = (np.arange(_CENTRES) + 0.5) / _CENTRES
    grid = lo + np.stack(np.meshgrid(u, u), axis=-1).reshape(-1, 2) * (hi - lo)  # (g, 2)
    centres = np.concatenate([np.concatenate([corner, middle]).mean(axis=0)[None], grid])
    g, m = len(centres), len(first)
    nodes = np.concatenate([corner, middle, centres])  # corners 0..m-1, middles m..2m-1, centres 2m..
    k = np.arange(m)
    patch = np.stack([k, m + k, np.zeros(m, np.int64), m + (k - 1) % m], axis=1)  # (m, 4), the centre's slot 0
    quads = np.repeat(patch[None], g, axis=0)
    quads[:, :, 2] = 2 * m + np.arange(g)[:, None]
    quality = scaled_jacobian(nodes, quads.reshape(-1, 4)).reshape(g, m)
    return float(quality.min(axis=1).max())


def _mapped_quality(sides: list[np.ndarray]) -> float:
    """The worst scaled Jacobian of the mapped patch on four sides (node positions (n + 1, 2), (m + 1, 2), (n + 1, 2),
    (m + 1, 2), counter-clockwise from corner 0), its inner nodes as the patch places them (:func:`~quadlayer_cad.core.coons.coons_grid`)."""
    grid = coons_grid(sides[0], sides[1], sides[2][::-1], sides[3][::-1])
    ids = np.arange(grid.shape[0] * grid.shape[1]).reshape(grid.shape[:2])
    return float(scaled_jacobian(grid.reshape(-1, 2), grid_quads(ids)).min())


_CENTRES = 9
"""The grid of centres :func:`template_quality` tries is this many a side."""


def _ranked_corners(candidates: list, vertex_of: np.ndarray, vertices: int, options: np.ndarray, cost: np.ndarray,
                    points: np.ndarray | None = None, rank: int = 0, along: list | None = None) -> list:
    """:func:`choose_corners` over the count sets ``options`` (k, p) costing ``cost`` (k,), the corner sets
    ``candidates`` ((estimate, corners), best first), a template rated by its shape too where the pieces' start
    ``points`` (p, 2) are given: the best ``rank`` + 1 (corners, counts, estimate) that fit, best first (fewer if
    fewer fit)."""
    pieces = options.shape[1]
    starts = [int(np.flatnonzero(vertex_of == v)[0]) for v in range(vertices)]  # a vertex's first piece
    found = []  # (key, (corners, counts, estimate)), best first
    for estimate, corners in candidates:
        if len(found) > rank and -round(estimate / _LEVEL) > found[rank][0][0]:
            break  # the rest are worse
        size = len(corners)
        first = sorted(starts[v] for v in corners)
        side_of = np.searchsorted(first, np.arange(pieces), side="right") - 1  # -1: before the first corner
        side_of[side_of < 0] = size - 1
        sides = options @ np.eye(size, dtype=np.int64)[side_of]  # (k, size): each side's pieces summed
        fits = _fits(sides, size)
        if not fits.any():
            continue
        pick = int(np.flatnonzero(fits)[np.argmin(cost[fits])])
        if points is not None:  # (never above the angles' estimate: the break above still holds)
            estimate = min(estimate, template_quality(points, options[pick], first, along))
        key = (-round(estimate / _LEVEL), int(cost[pick]), size == 3)
        at = next((i for i, (other, _) in enumerate(found) if key < other), len(found))  # after the equal ones: the first found stays first
        found.insert(at, (key, (tuple(first), options[pick], estimate)))
    return [made for _, made in found[:rank + 1]]
