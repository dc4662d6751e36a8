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

from .junctions import spoke_counts

__all__ = ["STEP_COST", "vertex_angles", "choose_corners"]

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
                   free: np.ndarray) -> tuple[tuple[int, ...], np.ndarray, float]:
    """The best corners and counts of a junction whose loop has p pieces: ``vertex_of`` (p,) the vertex each piece
    starts at (an empty run starts where the next piece does), ``angles`` (n,) the interior angles of the
    vertices, ``counts`` (p,) the pieces' natural counts (0 for an empty run), ``is_cut`` (p,) and ``free`` (p,)
    (a run of some length) say which may change and how. Returns the corners (the pieces that start at them,
    in loop order), the counts (p,) and the estimated worst scaled Jacobian; ValueError if no set fits."""
    candidates = sorted(((_estimate(angles, corners), corners) for size in (4, 3, 5)
                         for corners in itertools.combinations(range(len(angles)), size)), key=lambda c: -c[0])
    most = max(_FEWEST_OPTIONS, _WORK // max(len(candidates), 1))
    for _ in range(2):  # again with wider ranges where the narrowed ones fit no corners
        best = _best_corners(candidates, vertex_of, len(angles), *_count_options(counts, is_cut, free, most))
        if best is not None:
            return best
        most *= 16
    raise ValueError("no corners of the junction fit its counts")


def _best_corners(candidates: list, vertex_of: np.ndarray, vertices: int, options: np.ndarray, cost: np.ndarray):
    """:func:`choose_corners` over the count sets ``options`` (k, p) costing ``cost`` (k,), the corner sets
    ``candidates`` ((estimate, corners), best first); None if none fits."""
    pieces = options.shape[1]
    starts = [int(np.flatnonzero(vertex_of == v)[0]) for v in range(vertices)]  # a vertex's first piece
    best, best_key = None, None
    for estimate, corners in candidates:
        if best_key is not None and -round(estimate / _LEVEL) > best_key[0]:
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
        key = (-round(estimate / _LEVEL), int(cost[pick]), size == 3)
        if best_key is None or key < best_key:
            best, best_key = (tuple(first), options[pick], estimate), key
    return best
