"""Faces that branch as users draw them, at random: how many mesh, how many are refused, how good the worst element is.

    python benchmarks/random_branches.py [--seed 1] [--count 12] [--families y cross comb ibeam hub ring_fins ribbed beaded]

Each family draws faces the everyday build123d way (rectangles unioned, fillets on the corners near a web), with
random widths, angles and places; each face is meshed at element length = its narrowest arm's width (one layer), half
of that, and half of that with three layers. A row per face gives the min scaled Jacobian of each (or the error's
class: a refusal), a table per family sums them up. The guard checks every mesh against its face, so a number here is
a mesh that covers its face. (It is the survey that found the uneven Y's and crosses of tests/user_shapes.py.)
"""

from __future__ import annotations

import argparse
from collections.abc import Callable

import build123d as bd
import numpy as np

import quadlayer_cad as ql

SETTINGS = ((1.0, 1), (0.5, 1), (0.5, 3))
"""(element length as a fraction of the narrowest width, layers)."""


def _arms(widths, angles, length: float = 15.0, at: float = 0.0):
    """Rectangles ``length`` long leaving one point (at ``at`` along x) at ``angles`` (degrees), ``widths`` wide."""
    return [bd.Pos(at, 0) * bd.Rot(0, 0, float(a)) * bd.Rectangle(length, float(w), align=(bd.Align.MIN, bd.Align.CENTER))
            for a, w in zip(angles, widths)]


def _union(shapes) -> bd.Face:
    total = shapes[0]
    for shape in shapes[1:]:
        total = total + shape
    return total.face()


def y_of_rectangles(rng) -> tuple[str, float, Callable]:
    w = np.round(rng.uniform(0.8, 3.0, 3), 2)
    a1 = float(np.round(rng.uniform(100, 170)))
    a2 = min(float(np.round(a1 + rng.uniform(70, 150))), 290.0)
    return f"Y widths {w.tolist()} at 0, {a1:g}, {a2:g}°", float(w.min()), lambda: _union(_arms(w, (0.0, a1, a2)))


def cross(rng) -> tuple[str, float, Callable]:
    w = np.round(rng.uniform(0.8, 3.0, 4), 2)
    a = np.round(np.array([0.0, 90.0, 180.0, 270.0]) + np.concatenate([[0.0], rng.uniform(-25, 25, 3)]))
    return f"cross widths {w.tolist()} at {a.tolist()}°", float(w.min()), lambda: _union(_arms(w, a, 14.0))


def comb(rng) -> tuple[str, float, Callable]:
    bar = float(np.round(rng.uniform(0.8, 2.5), 2))
    n = int(rng.integers(2, 4))
    at = np.sort(rng.choice(np.arange(-15, 16, 5), n, replace=False)).astype(float)
    w, a = np.round(rng.uniform(0.8, 2.5, n), 2), np.round(rng.uniform(50, 130, n))
    stems = [_arms([wk], [-ak], 12.0, xk)[0] for xk, wk, ak in zip(at, w, a)]
    return (f"comb: bar {bar:g}, stems {w.tolist()} at x {at.tolist()}, {a.tolist()}° down", float(min(bar, w.min())),
            lambda: _union([bd.Rectangle(40, bar)] + stems))


def ibeam(rng) -> tuple[str, float, Callable]:
    h = float(np.round(rng.uniform(8, 20), 1))
    b = np.round(rng.uniform(5, 14, 2), 1)
    t = np.round(rng.uniform(0.6, 2.0, 3), 2)  # the flanges' thicknesses, the web's
    off = float(np.round(rng.uniform(-0.3, 0.3) * b.min(), 1))
    r = float(np.round(rng.uniform(0.2, 1.2) * t[2], 2)) if rng.random() < 0.5 else 0.0

    def make() -> bd.Face:
        face = _union([bd.Pos(0, h / 2 - t[0] / 2) * bd.Rectangle(float(b[0]), float(t[0])),
                       bd.Pos(0, -h / 2 + t[1] / 2) * bd.Rectangle(float(b[1]), float(t[1])),
                       bd.Pos(off, 0) * bd.Rectangle(float(t[2]), h - 0.5 * float(t[0] + t[1]))])
        if r > 0:
            roots = [v for v in face.vertices() if abs(v.X - off) < t[2] and abs(abs(v.Y) - (h / 2 - t[:2].max())) < 2.1]
            face = face.fillet_2d(r, roots)
        return face

    return f"I-beam h {h:g}, flanges {b.tolist()} x {t[:2].tolist()}, web {t[2]:g} at {off:g}, root r {r:g}", float(t.min()), make


def hub(rng) -> tuple[str, float, Callable]:
    radius = float(np.round(rng.uniform(2.5, 5), 1))
    n = int(rng.integers(2, 5))
    w, a = np.round(rng.uniform(0.8, 1.8, n), 2), np.sort(rng.choice(np.arange(0, 360, 45), n, replace=False)).astype(float)
    arms = [bd.Rot(0, 0, float(ak)) * bd.Pos(radius - 0.5, 0) * bd.Rectangle(9, float(wk), align=(bd.Align.MIN, bd.Align.CENTER))
            for wk, ak in zip(w, a)]
    return f"hub r {radius:g}, arms {w.tolist()} at {a.tolist()}°", float(w.min()), lambda: _union([bd.Circle(radius)] + arms)


def ring_fins(rng) -> tuple[str, float, Callable]:
    radius, wall = float(np.round(rng.uniform(4, 8), 1)), float(np.round(rng.uniform(0.8, 2.0), 2))
    n = int(rng.integers(1, 4))
    w, a = np.round(rng.uniform(0.8, 2.0, n), 2), np.sort(rng.choice(np.arange(0, 360, 40), n, replace=False)).astype(float)
    fins = [bd.Rot(0, 0, float(ak)) * bd.Pos(radius - wall / 2, 0) * bd.Rectangle(8, float(wk), align=(bd.Align.MIN, bd.Align.CENTER))
            for wk, ak in zip(w, a)]
    return (f"ring r {radius:g} wall {wall:g}, fins {w.tolist()} at {a.tolist()}°", float(min(wall, w.min())),
            lambda: _union([bd.Circle(radius) - bd.Circle(radius - wall)] + fins))


def ribbed(rng) -> tuple[str, float, Callable]:
    """A strip with ribs and grooves (rectangles added to or cut from its sides) and perhaps a step in its thickness."""
    t = float(np.round(rng.uniform(1.0, 2.5), 2))
    features = []
    for x in np.sort(rng.choice(np.arange(-12.0, 13.0, 3.0), int(rng.integers(1, 4)), replace=False)):
        kind, side = str(rng.choice(["rib", "groove"])), float(rng.choice([-1.0, 1.0]))
        w, h = float(np.round(rng.uniform(0.5, 2.0), 2)), float(np.round(rng.uniform(0.2, 0.45) * t, 2))
        features.append((kind, float(x), side, w, h))
    step = float(np.round(rng.uniform(0.2, 0.4) * t, 2)) if rng.random() < 0.4 else 0.0

    def make() -> bd.Face:
        face = bd.Rectangle(30, t) + (bd.Pos(7.5, t / 2 + step / 2 - 0.01) * bd.Rectangle(15, step + 0.02) if step else bd.Rectangle(30, t))
        for kind, x, side, w, h in features:
            if kind == "rib":
                face = face + bd.Pos(x, side * (t / 2 + h / 2 - 0.01)) * bd.Rectangle(w, h + 0.02)
            else:  # (into the step's top where it stands on it)
                top = t / 2 + (step if side > 0 and x - w / 2 > 0 else 0.0)
                face = face - bd.Pos(x, side * (top - h / 2 + 0.01)) * bd.Rectangle(w, h + 0.02)
        return face.face()

    label = f"ribbed strip {t:g} thick" + (f", a step of {step:g}" if step else "") + ": " + ", ".join(
        f"{kind} {w:g} x {h:g} at {x:g} {'up' if side > 0 else 'down'}" for kind, x, side, w, h in features)
    return label, t, make


def beaded(rng) -> tuple[str, float, Callable]:
    """A strip with round beads on its sides (circles centred on a side, unioned), 1 to 3 of them."""
    t = float(np.round(rng.uniform(1.0, 2.5), 2))
    beads = [(float(x), float(rng.choice([-1.0, 1.0])), float(np.round(rng.uniform(0.25, 0.6) * t, 2)))
             for x in np.sort(rng.choice(np.arange(-12.0, 13.0, 3.0), int(rng.integers(1, 4)), replace=False))]

    def make() -> bd.Face:
        return _union([bd.Rectangle(30, t)] + [bd.Pos(x, side * t / 2) * bd.Circle(r) for x, side, r in beads])

    label = f"beaded strip {t:g} thick: " + ", ".join(f"bead r {r:g} at {x:g} {'up' if side > 0 else 'down'}" for x, side, r in beads)
    return label, t, make


FAMILIES = {"y": y_of_rectangles, "cross": cross, "comb": comb, "ibeam": ibeam, "hub": hub, "ring_fins": ring_fins, "ribbed": ribbed,
            "beaded": beaded}


def survey(families: list[str], count: int, seed: int) -> dict[str, list]:
    """For each family, ``count`` faces: (label, [min scaled Jacobian or the error's class name, per SETTINGS])."""
    rng = np.random.default_rng(seed)
    results: dict[str, list] = {}
    for family in families:
        for _ in range(count):
            label, width, make = FAMILIES[family](rng)
            try:
                face = make()
            except Exception as exc:  # (build123d could not draw it: a fillet too big for its corner)
                print(f"{label}: not drawn ({type(exc).__name__})", flush=True)
                continue
            cells = []
            for fraction, layers in SETTINGS:
                try:
                    cells.append(float(ql.mesh_face(face, width * fraction, layers=layers).quality()["min_scaled_jacobian"]))
                except ql.QuadLayerError as exc:
                    cells.append(type(exc).__name__)
            results.setdefault(family, []).append((label, cells))
            print(f"{label}: " + " | ".join(c if isinstance(c, str) else f"{c:.3f}" for c in cells), flush=True)
    return results


def summary(results: dict[str, list]) -> str:
    """A table: per family, the meshes made and refused, and their worst elements' median and least."""
    lines = ["| family | meshes | refused | median min SJ | least min SJ |", "|---|---|---|---|---|"]
    for family, rows in results.items():
        made = [c for _, cells in rows for c in cells if not isinstance(c, str)]
        refused = sum(isinstance(c, str) for _, cells in rows for c in cells)
        median, least = (f"{np.median(made):.3f}", f"{min(made):.3f}") if made else ("-", "-")
        lines.append(f"| {family} | {len(made)} | {refused} | {median} | {least} |")
    return "\n".join(lines)


def main(argv=None) -> dict[str, list]:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--count", type=int, default=12)
    parser.add_argument("--families", nargs="*", default=list(FAMILIES), choices=list(FAMILIES))
    args = parser.parse_args(argv)
    results = survey(args.families, args.count, args.seed)
    print(summary(results))
    return results


if __name__ == "__main__":
    main()
