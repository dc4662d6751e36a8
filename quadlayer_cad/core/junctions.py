"""All-quad meshes of a branch point's junction piece, between the cuts of its three arms.

Counting first: an all-quad mesh of a disc has Σ_interior (4 − valence) + Σ_boundary (2 − quads at
the node) = 4. A Y (three crotches) is the triangle primitive: its corners V_k in the crotches, three
patches round one valence-3 node C, spoke k from a node M_k on side k to C with s_k = N / 2 − n_k
segments (side k has n_k, all N; N even and every s_k ≥ 1, which :func:`y_counts` arranges). A T,
upright or oblique, picks its corners by its angles (:mod:`quadlayer_cad.core.junction_corners`).

Sides are given as node index arrays of an :class:`~quadlayer_cad.core.assembly.Assembly`, in the
junction's counter-clockwise order.
"""

from __future__ import annotations

import itertools

import numpy as np

from ..errors import NotNarrowError
from .assembly import Assembly
from .planar import units

__all__ = ["T_DEGREES", "arm_direction", "y_counts", "spoke_counts", "y_block"]

_M_ON_BOUNDARY = 4
"""The cost of a spoke's foot M_k on the boundary (three elements share its 180°: at most 0.707) against 3 for
stepping an arm to one more layer at its cut (so that M_k sits inside the cut)."""

T_DEGREES = 150.0
"""Two arms whose directions from the junction are this far apart or more run on into each other (a cross's pairs)."""


def y_counts(cuts: np.ndarray, runs: np.ndarray, runs_free: np.ndarray, corner_at: list) -> tuple[np.ndarray, ...]:
    """The segment counts of a Y's junction: on its cuts (3,) (at least ``cuts``; raising one steps its arm), on the
    crotch runs after each cut (3,) (at least ``runs``; raised only where ``runs_free``: a run of some length), and
    where each run's corner V sits (3,) (segments before it; ``corner_at[k]`` "start" or "end" where the run's
    crotch corner is there, the fraction of the way along it where it is inside (at least one segment either
    side), None: anywhere): the least change (a run's node costs 1, an arm's step 3, a spoke's
    foot on the boundary 4) with N = Σ cuts + Σ runs even and every side under N / 2."""
    cuts, runs = [int(x) for x in cuts], [int(x) for x in runs]
    for most in _CUT_RAISES:  # (arms of unequal width may need their cuts raised further than two)
        best = _y_counts(cuts, runs, runs_free, corner_at, most)
        if best is not None:
            return tuple(np.array(v, dtype=np.int64) for v in best)
    raise NotNarrowError(
        f"the arms meeting at a Y junction are too unequal: their cuts take {cuts[0]}, {cuts[1]} and {cuts[2]} segments, and raising "
        f"each by up to {_CUT_RAISES[-1]} leaves one side of the junction with half its boundary or more; a larger size or "
        "arms nearer each other's width mesh"
    )


_CUT_RAISES = (2, 4, 6)
"""How far a Y's cut counts may be raised, tried in turn: two first (about 5000 candidates), further only where that finds
no even split (a thick arm beside two thin ones)."""


def _y_counts(cuts: list[int], runs: list[int], runs_free, corner_at: list, most: int) -> tuple | None:
    """:func:`y_counts` with each cut raised by at most ``most``, or None where no split is even (in Python integers:
    numpy's overhead on 3-vectors was 5 ms)."""
    best, best_key = None, None
    for dc in itertools.product(range(most + 1), repeat=3):
        for dr in itertools.product(range(2), repeat=3):
            if any(d and not free for d, free in zip(dr, runs_free)):
                continue
            c, r = [a + d for a, d in zip(cuts, dc)], [a + d for a, d in zip(runs, dr)]
            total = sum(c) + sum(r)
            if total % 2:
                continue
            choices = [[0] if at == "start" else [x] if at == "end"
                       else [int(min(max(round(at * x), 1), x - 1))] if isinstance(at, float)
                       else sorted({max(0, min(x, x // 2 + d)) for d in (-1, 0, 1)})
                       for x, at in zip(r, corner_at)]
            for split in itertools.product(*choices):
                sides = [r[k - 1] - split[k - 1] + c[k] + split[k] for k in range(3)]  # side k: after V_{k-1}, cut k, up to V_k
                if max(sides) > total // 2 - 1:
                    continue
                before = [r[k - 1] - split[k - 1] for k in range(3)]  # side k's segments before its cut
                at = [total // 2 - sides[k - 1] for k in range(3)]  # where M_k sits along side k
                on_boundary = sum(a <= b or a >= b + n for a, b, n in zip(at, before, c))  # M_k not inside the cut: a boundary node with three elements
                key = (3 * sum(dc) + sum(dr) + _M_ON_BOUNDARY * on_boundary, float(max(sides) - min(sides)),
                       float(sum(abs(x - 2 * y) for x, y in zip(r, split))))
                if best_key is None or key < best_key:
                    best, best_key = (c, r, split), key
    return best


def spoke_counts(sides: np.ndarray) -> np.ndarray:
    """The spokes' segment counts (k, n) of a polygon primitive whose n sides (n = 3 or 5) have ``sides`` (k, n)
    segments: n patches round one centre node, spoke j to side j, side j as long as spokes j - 1 and j + 1
    together (n_j = s_(j-1) + s_(j+1)); a row with no whole solution gets zeros."""
    n = sides.shape[1]
    a = np.roll(np.eye(n), 1, axis=1) + np.roll(np.eye(n), -1, axis=1)
    spokes = np.linalg.solve(a, sides.T.astype(float)).T
    whole = np.round(spokes)
    return np.where(np.abs(spokes - whole).max(axis=1, keepdims=True) < 1e-9, whole, 0.0).astype(np.int64)


def y_block(assembly: Assembly, sides: list[np.ndarray]) -> np.ndarray:
    """Quads of a polygon primitive (a Y's junction: three sides; five arms' five): ``sides`` the node indices of
    its sides (3 or 5 arrays), counter-clockwise, side k from corner V_k to V_{k+1} (each ending where the next
    begins); a patch round each corner, all round one new centre node (:func:`spoke_counts`)."""
    n = np.array([len(s) - 1 for s in sides])
    spokes = spoke_counts(n[None])[0]  # s_k, from M_k on side k to the centre
    at = np.roll(spokes, 1)  # M_k is s_{k-1} segments along side k
    middles = [side[a] for side, a in zip(sides, at)]
    centre = assembly.add_nodes(assembly.nodes[[s[0] for s in sides] + middles].mean(axis=0)[None])[0]
    spoke = [assembly.spoke(m, centre, int(s)) for m, s in zip(middles, spokes)]
    quads = []
    for k in range(len(sides)):
        before = sides[k - 1]
        quads.append(assembly.patch(sides[k][: at[k] + 1], spoke[k], spoke[k - 1], before[at[k - 1]:][::-1]))
    return np.concatenate(quads)


def arm_direction(cut: np.ndarray) -> np.ndarray:
    """The unit direction (2,) an arm leaves its junction in: square to its cut (2, 2) (from start to end, the
    junction on its left), to the right."""
    (x0, y0), (x1, y1) = cut
    return units(np.array([y1 - y0, x0 - x1]))
