"""Sheet profiles as users draw them in build123d, every corner but the ends' filleted at one radius: do they mesh?

    python benchmarks/drawn_profiles.py [--quick]

Hat, Z, U, L and lipped-channel polylines offset sharp (``offset_2d``-style ``offset(..., kind=Kind.INTERSECTION)``)
to sheets 0.8, 1.2 and 2.0 thick, every corner filleted at 0.2, 0.4 or 0.8 (the same radius inside and outside, as
``fillet_2d`` of all vertices gives: each bend's outer side a small fillet between straight runs), meshed at the
sheet's thickness in 1 to 4 layers. Prints the worst scaled Jacobian of each mesh (or the error's class) and how
many meshed. ``--quick``: the hat alone, sheet 1.2 (a test).
"""

from __future__ import annotations

import argparse

import build123d as bd
import numpy as np

import quadlayer_cad as ql

PROFILES = {
    "hat": [(-12, 0), (-6, 0), (-6, 6), (6, 6), (6, 0), (12, 0)],
    "z": [(0, 0), (10, 0), (10, 8), (20, 8)],
    "u": [(0, 8), (0, 0), (10, 0), (10, 8)],
    "l": [(0, 10), (0, 0), (15, 0)],
    "lipped channel": [(3, 8), (0, 8), (0, 0), (10, 0), (10, 8), (7, 8)],
}
"""The polylines (the sheet's middle line), their ends free."""
SHEETS = (0.8, 1.2, 2.0)
RADII = (0.2, 0.4, 0.8)
LAYERS = (1, 2, 3, 4)


def profile_face(points: list[tuple[float, float]], sheet: float, radius: float) -> bd.Face:
    """The polyline offset to a sheet ``sheet`` thick with sharp corners, every corner but those at its ends filleted
    at ``radius``."""
    face = bd.make_face(bd.offset(bd.Polyline(*points), sheet / 2, kind=bd.Kind.INTERSECTION)).faces()[0]
    ends = np.array([points[0], points[-1]], float)
    bends = [v for v in face.vertices() if np.hypot(v.X - ends[:, 0], v.Y - ends[:, 1]).min() > sheet]
    return face.fillet_2d(radius, bends)


def survey(names: list[str], sheets=SHEETS, radii=RADII) -> list[tuple]:
    """(profile, sheet, radius, [worst scaled Jacobian or the error's class name per layer count]) of each face."""
    rows = []
    for name in names:
        for sheet in sheets:
            for radius in radii:
                face = profile_face(PROFILES[name], sheet, radius)
                cells = []
                for layers in LAYERS:
                    try:
                        cells.append(float(ql.mesh_face(face, size=sheet, layers=layers).quality()["min_scaled_jacobian"]))
                    except ql.QuadLayerError as exc:
                        cells.append(type(exc).__name__)
                rows.append((name, sheet, radius, cells))
                print(f"{name}, sheet {sheet:g}, fillets {radius:g}: " + " | ".join(
                    c if isinstance(c, str) else f"{c:.3f}" for c in cells), flush=True)
    return rows


def main(argv=None) -> list[tuple]:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="the hat alone, sheet 1.2 (a test)")
    args = parser.parse_args(argv)
    rows = survey(["hat"], (1.2,)) if args.quick else survey(list(PROFILES))
    cells = [c for *_, row in rows for c in row]
    worst = min((c for c in cells if not isinstance(c, str)), default=float("nan"))
    print(f"{sum(not isinstance(c, str) for c in cells)} of {len(cells)} meshes made (layers {', '.join(map(str, LAYERS))}); "
          f"the worst element of all {worst:.3f}")
    return rows


if __name__ == "__main__":
    main()
