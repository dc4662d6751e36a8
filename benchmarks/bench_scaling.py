"""Mesh time (and peak memory) against element count on a long curvy strip, 1e2 to 1e6 elements.

    python benchmarks/bench_scaling.py [--max-elements N] [--repeat R] [--memory] [--gmsh-occ-max-elements N]

Counts 1e2, 1e3, 1e4, 1e5 and, with ``--max-elements 1000000``, 1e6 (run once: it takes about a minute).

Side by side, in one run, on the same B-spline strip (width 1, d = 1):
quadlayer_cad's mesh_strip (curves in, quads out), the naive uniform-node
method of paper Fig. 2 with the same element count, and gmsh 4 transfinite +
recombine (if the `bench` extra is installed) with the sides as splines through
one point every 5 elements, in gmsh's built-in kernel (all counts) and in its
OCC kernel (up to ``--gmsh-occ-max-elements``). Goal: time growing at most as
(elements)^1.05 from 1e3 to 1e5, and 1e5 elements in at most 1.5 s in no more memory than gmsh. ``--memory``
adds the growth of peak resident memory of each mesher, measured in a fresh
process per run.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from strips import best_time, curvy_strip, gmsh_samples, gmsh_strip, gmsh_transfinite, peak_memory_mb, quadlayer_strip  # noqa: E402

import quadlayer_cad as ql  # noqa: E402
from quadlayer_cad.core.quality import quality_summary  # noqa: E402

KERNELS = (("geo", "gmsh geo"), ("occ", "gmsh occ"))
"""gmsh transfinite with the sides as splines of its built-in kernel, and of its OCC kernel."""


COUNTS = (100, 1_000, 10_000, 100_000, 1_000_000)
"""The element counts run (up to ``--max-elements``)."""
FITTED_UP_TO = 200_000
"""The exponent is fitted from 1e3 to 1e5 elements (the goal's range); 1e6 is reported, not fitted."""
LARGE = 100_000
"""Counts above this are run once (a 1e6 mesh takes about a minute)."""


def fitted_exponent(rows: list[dict], key: str) -> tuple[float, dict, dict] | None:
    """(exponent of rows[key] against element count, first row, last row), fitted from 1e3 elements up to 1e5
    (from the smallest count when fewer than two runs reach 1e3); None with fewer than two runs."""
    timed = [r for r in rows if key in r and r["elements"] <= FITTED_UP_TO]
    large = [r for r in timed if r["elements"] >= 900]
    timed = large if len(large) >= 2 else timed
    if len(timed) < 2:
        return None
    exponent = np.polyfit(np.log([r["elements"] for r in timed]), np.log([r[key] for r in timed]), 1)[0]
    return float(exponent), timed[0], timed[-1]


def main(argv=None) -> list[dict]:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--max-elements", type=int, default=100_000)
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--gmsh-occ-max-elements", type=int, default=10_000,
                        help="largest count also meshed through gmsh's OCC kernel (its spline of the 1e5 strip "
                             "takes minutes); the built-in kernel runs at every count")
    parser.add_argument("--memory", action="store_true", help="also measure peak memory (a fresh process per run)")
    args = parser.parse_args(argv)
    try:
        import gmsh  # noqa: F401

        kernels = KERNELS
    except ImportError:
        kernels = ()
    limit = {"geo": args.max_elements, "occ": args.gmsh_occ_max_elements}
    counts = [c for c in COUNTS if c <= args.max_elements]
    rows = []
    header = f"{'target':>8} {'elements':>9} {'ours s':>8} {'min SJ':>7} {'naive s':>8} {'naive SJ':>8}"
    header += "".join(f" {label + ' s':>11} {'SJ':>6}" for _, label in kernels)
    header += "" if kernels else "   (gmsh not installed: pip install '.[bench]')"
    if args.memory:
        header += f" {'ours MB':>8}" + "".join(f" {label + ' MB':>12}" for _, label in kernels)
    print(header)
    for target in counts:
        g1, g2 = curvy_strip(target)
        repeat = args.repeat if target <= LARGE else 1
        seconds, mesh = best_time(lambda: ql.mesh_strip(g1, g2, size=1.0), repeat)
        n = len(mesh.quads)
        naive_seconds, naive = best_time(lambda: ql.uniform_node_mesh(g1, g2, n), repeat)
        row = {
            "target": target,
            "elements": n,
            "seconds": seconds,
            "min_sj": mesh.quality()["min_scaled_jacobian"],
            "naive_seconds": naive_seconds,
            "naive_min_sj": quality_summary(*naive)["min_scaled_jacobian"],
        }
        line = (f"{target:>8} {n:>9} {seconds:>8.3f} {row['min_sj']:>7.3f} "
                f"{naive_seconds:>8.4f} {row['naive_min_sj']:>8.3f}")
        for kernel, _ in kernels:
            if target > limit[kernel]:
                line += f" {'not run':>11} {'':>6}"
                continue
            t, (nodes, quads) = best_time(lambda: gmsh_transfinite(g1, g2, n, gmsh_samples(target), kernel), repeat)
            row[f"gmsh_{kernel}_seconds"] = t
            row[f"gmsh_{kernel}_min_sj"] = quality_summary(nodes, quads)["min_scaled_jacobian"]
            line += f" {t:>11.3f} {row[f'gmsh_{kernel}_min_sj']:>6.3f}"
        if args.memory:
            row["memory_mb"] = peak_memory_mb(quadlayer_strip, target)
            line += f" {row['memory_mb']:>8.1f}"
            for kernel, _ in kernels:
                if target <= limit[kernel]:
                    row[f"gmsh_{kernel}_memory_mb"] = peak_memory_mb(gmsh_strip, target, kernel)
                    line += f" {row[f'gmsh_{kernel}_memory_mb']:>12.1f}"
                else:
                    line += f" {'':>12}"
        print(line, flush=True)
        rows.append(row)
    if len(rows) >= 2:
        print()
        for key, label in (("seconds", "ours"), *((f"gmsh_{k}_seconds", label) for k, label in kernels)):
            fit = fitted_exponent(rows, key)
            if fit is None:
                continue
            exponent, first, last = fit
            print(f"{label:>9}: {last['elements'] / first['elements']:.0f}x the elements took "
                  f"{last[key] / first[key]:.0f}x the time; fitted exponent from {first['elements']} elements up: "
                  f"{exponent:.2f}" + (" (goal <= 1.05)" if label == "ours" else ""))
    return rows


if __name__ == "__main__":
    main()
