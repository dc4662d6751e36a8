"""Quad-Layer against the conventional uniform-node mesh (paper Fig. 2) on every model.

    python benchmarks/compare_conventional.py

For each model in models/, at element length = its minimum width: our
single-layer mesh, and the conventional one with the same number of elements
(n + 1 nodes spread uniformly by length on each of Γ1 and Γ2, joined straight).
"""

from __future__ import annotations

import runpy
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(Path(__file__).resolve().parent))
from strips import best_time  # noqa: E402

import quadlayer_cad as ql  # noqa: E402
from quadlayer_cad.cad.face import face_sides  # noqa: E402
from quadlayer_cad.core.quality import quality_summary  # noqa: E402

MODELS = ("tire", "hat", "wavy", "hem")


def main() -> list[dict]:
    print(f"{'model':<6} {'method':<13} {'quads':>6} {'min SJ':>7} {'mean SJ':>8} {'<0.5':>5} {'max AR':>7} {'max skew':>9} {'time s':>7}")
    rows = []
    for name in MODELS:
        model = runpy.run_path(str(ROOT / "models" / f"{name}.py"), run_name="benchmark")
        face, d = model["face"], model["MIN_WIDTH"]
        seconds, mesh = best_time(lambda: ql.mesh_face(face, size=d))
        sides = face_sides(face)
        naive_seconds, (nodes, quads) = best_time(lambda: ql.uniform_node_mesh(sides.gamma1, sides.gamma2, len(mesh.quads)))
        for method, q, t in (("quad-layer", mesh.quality(), seconds), ("uniform nodes", quality_summary(nodes, quads), naive_seconds)):
            print(f"{name:<6} {method:<13} {q['elements']:>6} {q['min_scaled_jacobian']:>7.3f} {q['mean_scaled_jacobian']:>8.3f} "
                  f"{q['below_0.5']:>5} {q['max_aspect_ratio']:>7.2f} {q['max_skew']:>9.3f} {t:>7.3f}")
            rows.append({"model": name, "method": method, **q, "seconds": t})
    return rows


if __name__ == "__main__":
    main()
