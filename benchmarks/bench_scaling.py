"""Mesh time (and peak memory) against element count on a long curvy strip, 1e2 to 1e5 elements.

    python benchmarks/bench_scaling.py [--max-elements N] [--repeat R] [--memory]

Side by side, in one run, on the same B-spline strip (width 1, d = 1):
quadlayer_cad's mesh_strip (curves in, quads out), the naive uniform-node
method of paper Fig. 2 with the same element count, and gmsh 4 transfinite +
recombine (if the `bench` extra is installed). Target: 100× the elements in at
most 130× the time, and 1e5 elements in under 3 s end to end. ``--memory``
adds the growth of peak resident memory of each mesher, measured in a fresh
process per run.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from strips import best_time, curvy_strip, gmsh_strip, gmsh_transfinite, peak_memory_mb, quadlayer_strip  # noqa: E402

import quadlayer_cad as ql  # noqa: E402
from quadlayer_cad.core.quality import quality_summary  # noqa: E402


def main(argv=None) -> list[dict]:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--max-elements", type=int, default=100_000)
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--gmsh-max-elements", type=int, default=10_000,
                        help="largest count also meshed with gmsh (gmsh's spline import takes minutes at 1e5)")
    parser.add_argument("--memory", action="store_true", help="also measure peak memory (a fresh process per run)")
    args = parser.parse_args(argv)
    try:
        import gmsh  # noqa: F401

        have_gmsh = True
    except ImportError:
        have_gmsh = False
    counts = [c for c in (100, 1_000, 10_000, 100_000) if c <= args.max_elements]
    rows = []
    header = f"{'target':>8} {'elements':>9} {'ours s':>8} {'min SJ':>7} {'naive s':>8} {'naive SJ':>8}"
    header += f" {'gmsh s':>8} {'gmsh SJ':>8}" if have_gmsh else "   (gmsh not installed: pip install '.[bench]')"
    header += f" {'ours MB':>8} {'gmsh MB':>8}" if args.memory else ""
    print(header)
    for target in counts:
        g1, g2 = curvy_strip(target)
        seconds, mesh = best_time(lambda: ql.mesh_strip(g1, g2, size=1.0), args.repeat)
        n = len(mesh.quads)
        naive_seconds, naive = best_time(lambda: ql.uniform_node_mesh(g1, g2, n), args.repeat)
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
        if have_gmsh and target <= args.gmsh_max_elements:
            gmsh_seconds, (nodes, quads) = best_time(lambda: gmsh_transfinite(g1, g2, n, samples=max(2000, target // 5)), args.repeat)
            row["gmsh_seconds"] = gmsh_seconds
            row["gmsh_min_sj"] = quality_summary(nodes, quads)["min_scaled_jacobian"]
            line += f" {gmsh_seconds:>8.3f} {row['gmsh_min_sj']:>8.3f}"
        elif have_gmsh:
            line += f" {'skipped':>8} {'':>8}"
        if args.memory:
            row["memory_mb"] = peak_memory_mb(quadlayer_strip, target)
            line += f" {row['memory_mb']:>8.1f}"
            if have_gmsh and target <= args.gmsh_max_elements:
                row["gmsh_memory_mb"] = peak_memory_mb(gmsh_strip, target)
                line += f" {row['gmsh_memory_mb']:>8.1f}"
        print(line, flush=True)
        rows.append(row)
    if len(rows) >= 2:
        first, last = rows[0], rows[-1]
        growth = last["elements"] / first["elements"]
        cost = last["seconds"] / first["seconds"]
        exponent = np.polyfit(np.log([r["elements"] for r in rows]), np.log([r["seconds"] for r in rows]), 1)[0]
        print(f"\n{growth:.0f}x the elements took {cost:.0f}x the time (target <= {1.3 * growth:.0f}x); "
              f"fitted exponent {exponent:.2f}")
        large = [r for r in rows if r["elements"] >= 900]
        if len(large) >= 2:
            exponent = np.polyfit(np.log([r["elements"] for r in large]), np.log([r["seconds"] for r in large]), 1)[0]
            print(f"fitted exponent from 1e3 elements up: {exponent:.2f} (goal <= 1.1)")
    return rows


if __name__ == "__main__":
    main()
