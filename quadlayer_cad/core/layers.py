"""Columns split into layers: uniform (``layers=k``) and varying (``width_threshold=w``) (paper §7).

Column j (the line N1j N2j) is split evenly into c_j layers. Nodes are numbered
column by column: node offset_j + l is layer line l of column j, l = 0 on Γ1
... l = c_j on Γ2 (with every c_j = 1 this is 2j = N1j, 2j+1 = N2j).

Between columns with equal counts the bands pair up one to one. Neighbouring
counts differ by at most one (:func:`layer_counts` sees to it); between k and
k + 1 layers the k - 1 bands next to Γ1 pair up and the band at Γ2 gets the
transition template below (or, with ``templates_at_gamma1``, the band at Γ1 gets it, mirrored, and the
k - 1 bands next to Γ2 pair up). Parity forbids doing it with quads alone inside the
element (its boundary has an odd number of edges: 2k + 3), so the template adds
one node E on Γ2 itself (Γ1), halfway between the columns, and one interior node P::

        small side              big side
    A = S(k-1) ------------------ D = B(k-1)
        |  \\                       |
        |    \\        (A, P, M, D) |
        |      P ---------------- M = B(k)
        |  (A, Bp, E, P) |          |
        |                | (P, E, C, M)
    Bp = S(k) --------- E --------- C = B(k+1)        (Γ2)

Every quad is stored counter-clockwise; interior nodes are then smoothed with
a guard (see :func:`quadlayer_cad.core.smoothing.smooth_interior`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from enum import Enum

import numpy as np

from ..errors import OptionError
from .checks import positive_number, whole_number

__all__ = ["Toward", "check_layers", "check_width_threshold", "check_bias", "layer_ratio", "DEFAULT_BIAS", "MOST_SPREAD", "layer_counts",
           "stepped_counts", "layer_fractions",
           "LayeredColumns", "build_layers"]


class Toward(Enum):
    """Which side gets the thinnest layers when layers are biased: Γ1, Γ2, both, a bent strip's inner side (on
    the inside of its bends, taken together) or outer side (a ring's: its hole's wire and its outer wire), or the inside of
    each bend, column by column (BENDS, the default: a strip without bends keeps even layers)."""

    GAMMA1 = "gamma1"
    GAMMA2 = "gamma2"
    BOTH = "both"
    INNER = "inner"
    OUTER = "outer"
    BENDS = "bends"


def check_layers(layers) -> int:
    """``layers`` as an int >= 1, or OptionError naming the bad value."""
    return whole_number(layers, "layers")


def check_width_threshold(width_threshold) -> float | None:
    """``width_threshold`` as a positive float (None: no threshold), or OptionError."""
    if width_threshold is None:
        return None
    return positive_number(width_threshold, "width_threshold must be a positive length; got {value!r}")


DEFAULT_BIAS = 1.75
"""``bias=None`` (the default): each layer this many times as thick as its neighbour nearer the thin side ..."""
MOST_SPREAD = 3.4
"""... at most: so that the thickest layer of a column is at most this many times its thinnest (at four layers or more a
ratio of 1.75 would spread them further: 1.5 at four, 1.28 at six)."""


def layer_ratio(bias: float | None, layers: int) -> float:
    """The growth ratio of a column of ``layers`` layers: ``bias`` itself, or for None (the default)
    :data:`DEFAULT_BIAS` held to a spread of :data:`MOST_SPREAD` from its thinnest layer to its thickest."""
    if bias is not None:
        return bias
    return 1.0 if layers < 2 else min(DEFAULT_BIAS, MOST_SPREAD ** (1.0 / (layers - 1)))


def check_bias(bias, toward) -> tuple[float | None, Toward]:
    """``bias`` (growth ratio of neighbouring layer thicknesses, >= 1, or None: :func:`layer_ratio`'s default) and ``toward``
    checked."""
    if bias is None:
        return None, _side(toward)
    try:
        ratio = float(bias)
    except (TypeError, ValueError):
        raise OptionError(f"bias must be a growth ratio >= 1; got {bias!r}") from None
    if not math.isfinite(ratio) or ratio < 1.0:
        raise OptionError(f"bias must be a growth ratio >= 1 (1: even layers); got {bias!r}")
    return ratio, _side(toward)


def _side(toward) -> Toward:
    try:
        return toward if isinstance(toward, Toward) else Toward(str(toward).lower())
    except ValueError:
        raise OptionError(f"toward must be one of {', '.join(t.value for t in Toward)}; got {toward!r}") from None


def layer_fractions(layers: int, ratio: float = 1.0, toward: Toward = Toward.GAMMA1) -> np.ndarray:
    """Positions (layers + 1,) of the layer lines across a column, 0 at Γ1 and 1 at Γ2.

    Each layer is ``ratio`` times as thick as its neighbour nearer the ``toward`` side.
    """
    if toward in (Toward.INNER, Toward.OUTER):
        raise OptionError(f"toward={toward.value!r} must be resolved to gamma1 or gamma2 for the strip first (see sides.inner_side)")
    if toward is Toward.BOTH:
        half = np.arange(layers) - (layers - 1) / 2.0
        thickness = ratio ** (np.abs(half).max() - np.abs(half))
    else:
        thickness = ratio ** np.arange(layers, dtype=float)
        if toward is Toward.GAMMA2:
            thickness = thickness[::-1]
    return np.concatenate([[0.0], np.cumsum(thickness) / thickness.sum()])


def layer_counts(widths: np.ndarray, threshold: float | None, minimum: int, maximum: int) -> np.ndarray:
    """Layers per column (n,): ceil(width / threshold) in [minimum, maximum], neighbours differing by <= 1.

    Where neighbouring columns would differ by more, the thinner side gets more
    layers (never fewer than the width asks for).
    """
    n = len(widths)
    if threshold is None:
        return np.full(n, minimum, dtype=np.int64)
    counts = np.clip(np.ceil(widths / threshold - 1e-9), minimum, maximum).astype(np.int64)
    return np.clip(stepped_counts(counts), minimum, maximum)


def stepped_counts(counts: np.ndarray) -> np.ndarray:
    """The least counts (n,) >= ``counts`` (n,) whose neighbours differ by at most one."""
    index = np.arange(len(counts))
    forward = np.maximum.accumulate(counts + index) - index  # max over j' <= j of counts[j'] - (j - j')
    backward = np.maximum.accumulate((counts - index)[::-1])[::-1] + index  # ... over j' >= j
    return np.maximum(counts, np.maximum(forward, backward))


@dataclass(frozen=True)
class LayeredColumns:
    """nodes (N, 2); quads (M, 4) counter-clockwise; column (N,) column of each node, -1 for template nodes;
    layer (N,) layer line of each column node (-1 for template nodes);
    e_nodes (T,) the template nodes on Γ2 (on Γ1 where templates_at_gamma1) and e_elements (T,) the element (column gap)
    each sits in; templates (3T,) the indices of the template quads; element_column (M,): the gap j (between
    columns j and j + 1) each quad lies in; element_layer (M,): its layer there, 0 at Γ1 (a
    template's three quads: the layer of the band it fills, at Γ2 (or Γ1) of the side with fewer layers)."""

    nodes: np.ndarray
    quads: np.ndarray
    column: np.ndarray
    layer: np.ndarray
    e_nodes: np.ndarray
    e_elements: np.ndarray
    templates: np.ndarray
    element_column: np.ndarray
    element_layer: np.ndarray


def build_layers(row1: np.ndarray, row2: np.ndarray, counts: np.ndarray, side_mid: np.ndarray | None, gamma1_left: bool,
                 ratio: float | None = 1.0, toward: Toward | np.ndarray = Toward.GAMMA1, templates_at_gamma1: bool = False
                 ) -> LayeredColumns:
    """Nodes and quads of columns row1[j] (Γ1) -> row2[j] (Γ2) split into counts[j] layers.

    row1, row2 (n, 2); counts (n,) with |counts[j+1] - counts[j]| <= 1;
    side_mid (n - 1, 2): the point of Γ2 (of Γ1 where ``templates_at_gamma1``) halfway between columns j and j+1
    (used only where a transition template needs its node E; None where counts never
    change); ``templates_at_gamma1``: each transition template in the band at Γ1, not at Γ2; gamma1_left:
    whether Γ1 lies left of the direction of increasing j. The orientation
    comes from that, never from each quad's own area, so a quad that the
    geometry turns inside out stays visibly inverted. ``ratio`` (None: :func:`layer_ratio`'s default for each
    count) and ``toward`` grade the layer thicknesses (:func:`layer_fractions`); ``toward`` (n,) instead of a side: each
    column's own, -1 thinnest at Γ1, 0 even, 1 at Γ2, in between a blend (:func:`~quadlayer_cad.core.bend_sense.bend_sides`).
    """
    if templates_at_gamma1:
        return _templates_at_gamma1(row1, row2, counts, side_mid, gamma1_left, ratio, toward)
    n = len(counts)
    per_column = counts + 1
    offset = np.concatenate([[0], per_column.cumsum()[:-1]])
    total = int(per_column.sum())
    column = np.arange(n).repeat(per_column)
    layer = np.arange(total) - offset[column]
    top = int(counts.max())
    if isinstance(toward, np.ndarray):  # a side for each column: -1 thinnest at Γ1 ... 0 even ... 1 at Γ2
        tables = [np.zeros((top + 1, top + 1)) for _ in range(3)]
        for c in np.bincount(counts).nonzero()[0]:
            for table, side, r in zip(tables, (Toward.GAMMA1, Toward.GAMMA1, Toward.GAMMA2), (1.0, ratio, ratio)):
                table[c, : c + 1] = layer_fractions(int(c), layer_ratio(r, int(c)), side)
        even, to1, to2 = (table[counts[column], layer] for table in tables)
        w = toward[column]
        t = even + np.maximum(-w, 0.0) * (to1 - even) + np.maximum(w, 0.0) * (to2 - even)
    else:
        table = np.zeros((top + 1, top + 1))
        for c in np.bincount(counts).nonzero()[0]:  # the counts present: a handful
            table[c, : c + 1] = layer_fractions(int(c), layer_ratio(ratio, int(c)), toward)
        t = table[counts[column], layer]
    nodes = (1.0 - t)[:, None] * row1[column] + t[:, None] * row2[column]  # exact at both ends

    left, right = counts[:-1], counts[1:]
    same = left == right
    bands = np.where(same, left, np.minimum(left, right) - 1)
    element = np.arange(n - 1).repeat(bands)
    band_of = np.arange(int(bands.sum())) - (bands.cumsum() - bands).repeat(bands)  # each regular quad's layer
    a, b = offset[element] + band_of, offset[element + 1] + band_of
    regular = np.column_stack([a, a + 1, b + 1, b])

    transition = (~same).nonzero()[0]
    T = len(transition)
    # quads are drawn for Γ1 left and the small side left; each mirror reverses the order
    if T:
        if side_mid is None:
            raise ValueError("the layer counts change between columns, so side_mid (n - 1, 2) is needed")
        templates, e_points, p_points, small_is_left = _transition_templates(nodes, offset, left, right, transition, side_mid, total)
        nodes = np.concatenate([nodes, e_points, p_points])
        quads = np.concatenate([regular, templates])
        mirrored = np.concatenate([np.zeros(len(regular), bool), np.tile(~small_is_left, 3)]) ^ (not gamma1_left)
        quads[mirrored] = quads[mirrored][:, [0, 3, 2, 1]]
    else:  # regular quads only
        quads = regular if gamma1_left else regular[:, [0, 3, 2, 1]]
    band = np.minimum(left, right)[transition] - 1  # the template fills the band at Γ2 of the smaller side
    return LayeredColumns(
        nodes=nodes,
        quads=quads,
        column=np.concatenate([column, np.full(2 * T, -1)]),
        layer=np.concatenate([layer, np.full(2 * T, -1)]),
        e_nodes=total + np.arange(T),
        e_elements=transition,
        templates=len(regular) + np.arange(3 * T),
        element_column=np.concatenate([element, np.tile(transition, 3)]),
        element_layer=np.concatenate([band_of, np.tile(band, 3)]),
    )


def _templates_at_gamma1(row1, row2, counts, gamma1_mid, gamma1_left, ratio, toward) -> LayeredColumns:
    """:func:`build_layers` with the templates in the band at Γ1: the layers built from Γ2 to Γ1 (every template at
    the far side, Γ1), then each column's nodes numbered back from Γ1, so that node offset_j + l is layer line l from
    Γ1 again and every index array means what it does in build_layers' own layout."""
    flipped = -toward if isinstance(toward, np.ndarray) else {Toward.GAMMA1: Toward.GAMMA2, Toward.GAMMA2: Toward.GAMMA1}.get(toward, toward)
    built = build_layers(row2, row1, counts, gamma1_mid, not gamma1_left, ratio, flipped)
    total = int((counts + 1).sum())
    offset = np.concatenate([[0], (counts + 1).cumsum()[:-1]])
    column = built.column[:total]
    renumbered = np.arange(len(built.nodes))
    renumbered[:total] = offset[column] + counts[column] - built.layer[:total]
    nodes = np.empty_like(built.nodes)
    nodes[renumbered] = built.nodes
    bands = np.minimum(counts[:-1], counts[1:])[built.element_column]  # (a gap's regular bands and template count from the far side)
    return replace(built, nodes=nodes, quads=renumbered[built.quads], element_layer=bands - 1 - built.element_layer)


def _transition_templates(nodes, offset, left, right, transition, side_mid, total):
    """The three quads of each transition template (3T, 4) (drawn for Γ1 left and the small side
    left), its nodes E (T, 2) on Γ2 and P (T, 2) inside, numbered total + [0, T) and total + [T, 2T),
    and whether the small side is on the left (T,)."""
    k = np.minimum(left, right)[transition]
    small_is_left = left[transition] < right[transition]
    s_off = np.where(small_is_left, offset[transition], offset[transition + 1])
    b_off = np.where(small_is_left, offset[transition + 1], offset[transition])
    A, Bp = s_off + k - 1, s_off + k
    D, M, C = b_off + k - 1, b_off + k, b_off + k + 1
    T = len(transition)
    E = total + np.arange(T)
    P = total + T + np.arange(T)
    e_points = side_mid[transition]
    p_points = (nodes[A] + nodes[Bp] + nodes[C] + nodes[M] + nodes[D] + e_points) / 6.0
    templates = np.concatenate(
        [np.column_stack([A, Bp, E, P]), np.column_stack([P, E, C, M]), np.column_stack([A, P, M, D])]
    )
    return templates, e_points, p_points, small_is_left
