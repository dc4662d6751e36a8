"""build123d helpers that make narrow profile faces: the shapes of models/.

- :func:`offset_strip`: a strip of varying thickness around a smooth centerline
  (tire sections, seals, coatings); the long sides are exact B-spline edges.
- :func:`bent_strip`: a sheet of constant thickness bent along a polyline with
  filleted bends (roll-formed and press-braked profiles, hems); the long sides
  are lines and concentric arcs, so the inner and outer sides of every bend
  have different lengths, as in a real part.
- :func:`bent_polygon`: the same sheet with sharp bends, drawn as a polygon (both
  sides turn at once at every bend, as a sketch or ``Kind.INTERSECTION`` gives it).
"""

from __future__ import annotations

from typing import Callable

import numpy as np

from ..core.tolerance import MODEL_TOLERANCE
from ..errors import GeometryError

__all__ = ["offset_strip", "bent_strip", "bent_polygon"]


def _bd():
    import build123d

    return build123d


def offset_strip(centerline: np.ndarray, thickness: Callable[[np.ndarray], np.ndarray], samples: int = 80):
    """A build123d Face around ``centerline`` (n, 2) with thickness ``thickness(t)``, t in [0, 1].

    The centerline is interpolated by a cubic spline; each side is a build123d
    Spline through ``samples`` points offset by ±thickness/2 along the normal.
    """
    from scipy.interpolate import make_interp_spline

    bd = _bd()
    centerline = np.asarray(centerline, dtype=float)
    chord = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(centerline, axis=0), axis=1))])
    spline = make_interp_spline(chord / chord[-1], centerline, k=3)
    t = np.linspace(0.0, 1.0, samples)
    c, d = spline(t), spline.derivative()(t)
    normal = np.column_stack([-d[:, 1], d[:, 0]]) / np.linalg.norm(d, axis=1)[:, None]
    h = np.asarray(thickness(t), dtype=float) / 2
    left, right = c + h[:, None] * normal, c - h[:, None] * normal
    side1 = bd.Spline(*[tuple(p) for p in left])
    side2 = bd.Spline(*[tuple(p) for p in right])
    end1 = bd.Line(tuple(right[0]), tuple(left[0]))
    end2 = bd.Line(tuple(left[-1]), tuple(right[-1]))
    return _facing_up(bd.Face(bd.Wire([end1, side1, end2, side2])))


def _bent_side(points: np.ndarray, radii: np.ndarray, offset: float) -> list:
    """Edges of the curve at signed distance ``offset`` (left > 0) from a filleted polyline.

    radii[k - 1] is the centerline radius of the bend at points[k].
    """
    bd = _bd()
    edges = []
    start = points[0] + offset * _left(points[1] - points[0])
    heading = None  # the way the side runs after the last bend
    for k in range(1, len(points) - 1):
        radius = radii[k - 1]
        a = _unit(points[k] - points[k - 1])
        b = _unit(points[k + 1] - points[k])
        turn = np.arctan2(a[0] * b[1] - a[1] * b[0], a @ b)
        sign = np.sign(turn)
        cut = radius * np.tan(abs(turn) / 2)
        into, out = points[k] - a * cut, points[k] + b * cut
        centre = into + sign * radius * _left(a)
        r = radius - sign * offset
        sharp = abs(r) <= MODEL_TOLERANCE * max(1.0, radius)  # an inner radius of 0: the inner side turns at once
        if r < 0 and not sharp:
            raise GeometryError(f"bend {k} is tighter than the sheet: radius {radius} with offset {offset}")
        p_in, p_out = into + offset * _left(a), out + offset * _left(b)
        if sharp:
            _add_line(edges, start, centre, k, heading)
            start = centre
        else:
            mid = centre + r * _unit(points[k] - centre)
            _add_line(edges, start, p_in, k, heading)
            edges.append(bd.ThreePointArc(tuple(p_in), tuple(mid), tuple(p_out)))
            start = p_out
        heading = b
    _add_line(edges, start, points[-1] + offset * _left(points[-1] - points[-2]), len(points) - 1, heading)
    return edges


def _add_line(edges: list, start: np.ndarray, end: np.ndarray, k: int, heading: np.ndarray | None) -> None:
    """Append the straight piece before point k, unless two bends meet there tangentially; ``heading``:
    the way the side runs after the bend before (None at the start)."""
    bd = _bd()
    gap = end - start
    if np.linalg.norm(gap) <= MODEL_TOLERANCE * max(1.0, float(np.abs(end).max())):
        return
    if heading is not None and np.dot(gap, heading) < 0:
        raise GeometryError(f"the bends next to point {k} overlap: the straight piece between them is too short")
    edges.append(bd.Line(tuple(start), tuple(end)))


def _unit(v: np.ndarray) -> np.ndarray:
    return v / np.linalg.norm(v)


def _left(v: np.ndarray) -> np.ndarray:
    u = _unit(v)
    return np.array([-u[1], u[0]])


def bent_strip(points: np.ndarray, bend_radius, thickness: float):
    """A build123d Face: a sheet of ``thickness`` bent along polyline ``points`` (n, 2).

    ``bend_radius`` is the radius of the centerline at every bend (one number,
    or one per bend); the inner radius is bend_radius - thickness / 2, and may be
    0 (bend_radius = thickness / 2: a sharp inner corner inside an outer arc of
    radius thickness, as a press brake makes it). Two bends may meet tangentially
    (a U-turn from two 90° bends).
    """
    bd = _bd()
    points = np.asarray(points, dtype=float)
    radii = np.broadcast_to(np.asarray(bend_radius, dtype=float), (len(points) - 2,))
    side1 = _bent_side(points, radii, thickness / 2)
    side2 = _bent_side(points, radii, -thickness / 2)
    end1 = bd.Line(side2[0] @ 0, side1[0] @ 0)
    end2 = bd.Line(side1[-1] @ 1, side2[-1] @ 1)
    return _facing_up(bd.Face(bd.Wire([end1, *side1, end2, *reversed(side2)])))


def bent_polygon(points: np.ndarray, thickness: float):
    """A build123d Face: a sheet of ``thickness`` along polyline ``points`` (n, 2), its sides the
    polyline's segments offset by ±thickness / 2 and cut where they meet (sharp bends), its ends
    straight cuts normal to the first and last segment."""
    bd = _bd()
    points = np.asarray(points, dtype=float)
    if len(points) < 2:
        raise GeometryError(f"a bent polygon needs a polyline of 2 points or more; got {len(points)}")
    normals = np.array([_left(b - a) for a, b in zip(points[:-1], points[1:])])  # (n - 1, 2)
    sides = []
    for offset in (thickness / 2, -thickness / 2):
        corners = [points[0] + offset * normals[0]]
        for k in range(1, len(points) - 1):
            n1, n2 = normals[k - 1], normals[k]
            if 1 + n1 @ n2 <= 1e-9:
                raise GeometryError(f"the polyline turns back on itself at point {k}")
            corners.append(points[k] + offset * (n1 + n2) / (1 + n1 @ n2))  # where the two offset lines meet
        corners.append(points[-1] + offset * normals[-1])
        sides.append(corners)
    outline = sides[0] + sides[1][::-1]
    return _facing_up(bd.Face(bd.Wire.make_polygon([tuple(p) for p in outline])))


def _facing_up(face):
    """The face with its normal +Z (its outer wire counter-clockwise), as build123d's sketches are: a face facing down
    fuses with them into two faces, not one (``panel + bent_strip(...)``)."""
    return face if face.normal_at().Z > 0 else -face
