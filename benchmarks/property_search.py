"""The random-strip property tests over many more strips than the suite draws: how many mesh, how many are refused, and
every strip the pipeline meshed wrongly (the guard refused it, or a check of the test failed).

    python benchmarks/property_search.py [--seeds 1 2 3 4] [--count 1000] [--threshold] [--save found.npz]

Each seed draws ``count`` strips from ``tests/strategies.narrow_strips`` (hypothesis, ``@seed``) and runs the body of
``tests/test_property.py``'s test on each, catching what it raises instead of stopping at the first (no shrinking).
``--threshold``: the width-threshold test instead (its extra arguments drawn too). ``--save``: the failing strips'
Γ1, Γ2 and size, as ``tests/data/property_failures.npz`` keeps them. CI's run of the suite once drew strips no run here
did (derandomized, the same hypothesis): this is how the kinds it found were looked for.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests"))


def search(seed: int, count: int, threshold: bool) -> list[tuple]:
    """The (strip, error) of each failing strip of ``count`` drawn with ``seed``."""
    import test_property
    from hypothesis import HealthCheck, given, settings
    from hypothesis import seed as seeded
    from hypothesis import strategies as st
    from strategies import narrow_strips

    failed = []
    extra = (st.floats(0.3, 1.5), st.integers(2, 5)) if threshold else ()
    test = test_property.test_random_strip_with_a_width_threshold if threshold else \
        test_property.test_random_strip_meshes_validly_or_raises_a_quadlayer_error
    body = test.hypothesis.inner_test

    @seeded(seed)
    @settings(deadline=None, database=None, max_examples=count, suppress_health_check=list(HealthCheck))
    @given(st.tuples(narrow_strips(), *extra))
    def run(drawn):
        strip, *more = drawn
        try:
            body(strip, *more)
        except Exception as exc:  # (every failure, not the first)
            failed.append((strip, tuple(more), f"{type(exc).__name__}: {exc}"))

    run()
    return failed


def main(argv=None) -> list[tuple]:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=int, nargs="+", default=[1, 2, 3, 4])
    parser.add_argument("--count", type=int, default=1000)
    parser.add_argument("--threshold", action="store_true", help="the width-threshold test")
    parser.add_argument("--save", type=Path, help="an .npz for the failing strips")
    args = parser.parse_args(argv)
    import test_property

    found, counted = [], dict(test_property.OUTCOMES)
    for seed in args.seeds:
        before = dict(test_property.OUTCOMES)
        failed = search(seed, args.count, args.threshold)
        outcomes = {k: test_property.OUTCOMES[k] - before[k] for k in before}
        print(f"seed {seed}: {args.count} strips, {len(failed)} failed" + ("" if args.threshold else f", {outcomes}"))
        for (gamma1, gamma2, size, what), more, error in failed:
            print(f"  {what}, size {size:.4g}{', ' + str(more) if more else ''}: {error[:200]}")
        found += failed
    test_property.OUTCOMES.update(counted)  # (the test's own count of what it drew stays its own)
    if args.save and found:
        arrays = {}
        for k, ((gamma1, gamma2, size, _), _, _) in enumerate(found):
            arrays[f"found_{k}_gamma1"], arrays[f"found_{k}_gamma2"], arrays[f"found_{k}_size"] = gamma1, gamma2, np.float64(size)
        np.savez_compressed(args.save, **arrays)
        print(f"{len(found)} strips -> {args.save}")
    return found


if __name__ == "__main__":
    main()
