"""Which long side of a bent strip is its inner side: the one on the inside of its bends, taken together.

The strip's net turn is how far Γ1's direction turns from Π1 to Π2 (its polyline's direction, unwrapped): a
U-shaped tire section turns by about 180°, a roll-formed C by 270°, a hat channel or an S by about 0°. Where
it turns by BENT_DEGREES or more, the side on the inside of that turn is INNER, the other OUTER (node sets,
and ``toward="inner"`` for layer bias); a strip that turns less has no inner side.
"""

from __future__ import annotations

import numpy as np

from ..errors import OptionError
from .layers import Toward
from .quads import gamma1_is_left
from .sides import StripSides

__all__ = ["BENT_DEGREES", "net_turn_degrees", "inner_side", "resolved_toward", "bend_sides"]

BENT_DEGREES = 30.0
"""A strip whose direction turns by at least this much from end to end has an inner and an outer side."""


_SAMPLES = 513  #: Γ1's points the turn is read from: a chord between two of them turns by less than 180° but at a hairpin


def net_turn_degrees(sides: StripSides) -> float:
    """How far the strip's direction turns from Π1 to Π2 (degrees, > 0 turning left), along Γ1 (the chords between
    _SAMPLES points evenly spaced along it)."""
    points = sides.gamma1.point(np.linspace(0.0, 1.0, _SAMPLES))
    step = np.diff(points, axis=0)
    step = step[np.hypot(step[:, 0], step[:, 1]) > 0.0]
    angle = np.unwrap(np.arctan2(step[:, 1], step[:, 0]))
    return float(np.degrees(angle[-1] - angle[0])) if len(angle) else 0.0


def inner_side(sides: StripSides) -> int | None:
    """1 if Γ1 is the strip's inner side, 2 if Γ2 is, None if it turns by less than BENT_DEGREES."""
    turn = net_turn_degrees(sides)
    if abs(turn) < BENT_DEGREES:
        return None
    left = gamma1_is_left(sides.gamma1, sides.gamma2)
    return 1 if (turn > 0) == left else 2


def resolved_toward(sides: StripSides, toward: Toward) -> Toward:
    """``toward`` with INNER and OUTER put as GAMMA1 or GAMMA2 for this strip; OptionError where it has no inner side."""
    if toward not in (Toward.INNER, Toward.OUTER):
        return toward
    inner = inner_side(sides)
    if inner is None:
        raise OptionError(f"toward={toward.value!r} names a bent strip's {toward.value} side; this strip turns by only "
                          f"{net_turn_degrees(sides):.0f}° from end to end (at least {BENT_DEGREES:g}° makes one side the inner): "
                          "use toward='gamma1' or 'gamma2'")
    side = inner if toward is Toward.INNER else 3 - inner
    return Toward.GAMMA1 if side == 1 else Toward.GAMMA2


BEND_WINDOW = 1.5
"""A column is at a bend where the strip's middle line turns by BEND_TURN degrees or more within this many of its widths
either side of it."""
BEND_TURN = 20.0


def bend_sides(row1: np.ndarray, row2: np.ndarray, gamma1_left: bool) -> np.ndarray:
    """Which side each column's layers thin toward for ``toward="bends"`` (n,): -1 toward Γ1, 1 toward Γ2, 0 even. Columns
    run from ``row1`` (n, 2) on Γ1 to ``row2`` (n, 2) on Γ2. At a bend (the middle line turns by BEND_TURN or more within
    BEND_WINDOW widths of the column) the side on its inside; between two bends turning the same way that side still,
    between two turning opposite ways from one to the other along the strip (a hat's walls), past the last bend its
    side; a strip with no bend has even layers. A strip that turns one way is biased as ``toward="inner"`` biases it."""
    middle = 0.5 * (row1 + row2)
    width = np.hypot(*(row2 - row1).T)
    step = np.diff(middle, axis=0)
    gap = np.hypot(*step.T)
    along = np.concatenate([[0.0], np.cumsum(gap)])
    kept = gap > 0.0  # (a gap of no length has no direction)
    if not kept.any():
        return np.zeros(len(row1))
    angle = np.unwrap(np.arctan2(step[kept, 1], step[kept, 0]))  # each gap's direction, at its middle
    at = 0.5 * (along[:-1] + along[1:])[kept]
    reach = BEND_WINDOW * width
    turn = np.degrees(np.interp(along + reach, at, angle) - np.interp(along - reach, at, angle))  # > 0: turning left
    bent = np.abs(turn) >= BEND_TURN
    if not bent.any():
        return np.zeros(len(row1))
    side = np.where((turn > 0) == gamma1_left, -1.0, 1.0)
    return np.interp(along, along[bent], side[bent])
