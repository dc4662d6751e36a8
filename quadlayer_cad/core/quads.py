"""Columns from axis stations (paper §7): where the line normal to the axis meets Γ1 and Γ2.

At each station x_j on the chordal axis, the line through x_j normal to the
axis meets Γ1 at N1j and Γ2 at N2j. Quad j joins stations j and j+1 and is
stored counter-clockwise (the quads themselves are numbered in
:mod:`quadlayer_cad.core.layers`)::

    Γ1 left of the axis (axis runs left to right)

    N1j ------- N1j+1        quad j = (N1j, N2j, N2j+1, N1j+1)
     |            |
    N2j ------- N2j+1        with Γ1 on the right the order is mirrored:
                             (N1j, N1j+1, N2j+1, N2j)

The end stations are the four corners exactly. Near each end the station lines turn smoothly from the axis normal to
the direction of Π itself, so an oblique end cut still gives straight columns.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .curve import Curve
from .intersect import intersect_lines
from .planar import norms, units

__all__ = ["Columns", "SingleLayer", "station_columns", "column_widths", "station_directions", "gamma1_is_left"]


@dataclass(frozen=True)
class SingleLayer:
    """The single-layer columns: parameters u1 (n,) on Γ1 and u2 (n,) on Γ2, and the column ends
    there, row1 = Γ1.point(u1) (n, 2) and row2 = Γ2.point(u2) (n, 2), exactly."""

    u1: np.ndarray
    u2: np.ndarray
    row1: np.ndarray
    row2: np.ndarray


@dataclass(frozen=True)
class Columns:
    """Node parameters on each side per station: u1 (n,) on Γ1, u2 (n,) on Γ2."""

    u1: np.ndarray
    u2: np.ndarray


def station_directions(axis: Curve, gamma1: Curve, gamma2: Curve, s: np.ndarray) -> np.ndarray:
    """Unit directions (n, 2) of the station lines: the axis normal, turned towards Π near the ends."""
    rotate = np.array([[0.0, 1.0], [-1.0, 0.0]])
    normal = units(axis.tangent(s) @ rotate)
    end_normal = units(axis.ends()[1] @ rotate)
    across = gamma1.ends()[0] - gamma2.ends()[0]  # Π1, Π2 from Γ2 to Γ1
    pi, pi_length = units(across), norms(across)
    along = s * axis.length
    for k, distance in enumerate((along, axis.length - along)):
        e = pi[k] * (1.0 if end_normal[k] @ pi[k] >= 0 else -1.0)
        weight = (1.0 - distance / pi_length[k]).clip(0.0, 1.0)[:, None]
        normal = units((1.0 - weight) * normal + weight * e)
    return normal


def station_columns(
    axis: Curve, gamma1: Curve, gamma2: Curve, stations: np.ndarray, guess1: np.ndarray, guess2: np.ndarray
) -> Columns:
    """Parameters of N1j on Γ1 and N2j on Γ2 for axis stations (n,), ascending.

    guess1, guess2 (n,): nearby parameters on Γ1, Γ2 (from the chords) to start
    Newton's method from. Stations at s = 0 and s = 1 get the corners exactly.
    """
    x = axis.point(stations)
    direction = station_directions(axis, gamma1, gamma2, stations)
    columns = []
    for gamma, guess in ((gamma1, guess1), (gamma2, guess2)):
        u, ok = intersect_lines(gamma, x, direction, guess)
        reach = norms(gamma.point(u) - x)
        near = norms(gamma.point(guess) - x)
        ok &= reach <= 3.0 * near + 1e-12 * gamma.length
        u = np.where(ok, u, guess)
        u[stations <= 0.0], u[stations >= 1.0] = 0.0, 1.0
        columns.append(u)
    return Columns(*columns)


def column_widths(gamma1: Curve, gamma2: Curve, columns: Columns) -> np.ndarray:
    """Length (n,) of each column's widthwise line N1j N2j: the local width of the strip."""
    return norms(gamma1.point(columns.u1) - gamma2.point(columns.u2))


def gamma1_is_left(gamma1: Curve, gamma2: Curve) -> bool:
    """Whether Γ1 lies to the left of the direction Π1 -> Π2 (the loop Γ1, Π2, Γ2⁻¹, Π1 is clockwise).

    The loop's area is the sum of its pieces' swept areas ½∫(x dy − y dx), Π1 and Π2 taken as
    the straight segments between the corners."""
    (a1, b1), (a2, b2) = gamma1.ends()[0], gamma2.ends()[0]
    segments = 0.5 * ((b1[0] * b2[1] - b2[0] * b1[1]) + (a2[0] * a1[1] - a1[0] * a2[1]))  # Π2: b1 -> b2, Π1: a2 -> a1
    return bool(gamma1.swept_area() - gamma2.swept_area() + segments < 0)
