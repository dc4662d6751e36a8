"""Two checkouts of quadlayer_cad side by side on the models: is a change faster?

    git worktree add /tmp/before HEAD~3
    python benchmarks/ab.py /tmp/before . [--models hat hem] [--rounds 10] [--repeat 6]

Each round runs every model once in a fresh process per checkout, alternating
(before, after), and keeps the fastest single-layer mesh of ``--repeat``; the
table shows the best over all rounds. The machine this was written on drifts by
±30 % over tens of seconds, so alternation matters: a difference under about
8 % is within what two identical checkouts show.
The processes run outside both trees with the checkout first on ``PYTHONPATH``
(a ``python -c`` started inside a checkout would import that one instead).
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]

_CHILD = r"""
import json, runpy, sys, time
import quadlayer_cad as ql
models, repeat = sys.argv[2].split(","), int(sys.argv[3])
best = {"file": ql.__file__}
for name in models:
    model = runpy.run_path(f"{sys.argv[1]}/models/{name}.py", run_name="benchmark")
    face, d = model["face"], float(model["MIN_WIDTH"])
    ql.mesh_face(face, size=d)
    fastest = float("inf")
    for _ in range(repeat):
        started = time.perf_counter()
        ql.mesh_face(face, size=d)
        fastest = min(fastest, time.perf_counter() - started)
    best[name] = fastest
print(json.dumps(best))
"""


def _run(checkout: Path, models: list[str], repeat: int) -> dict:
    env = dict(os.environ, PYTHONPATH=str(checkout))
    with tempfile.TemporaryDirectory() as outside:
        result = subprocess.run([sys.executable, "-c", _CHILD, str(ROOT), ",".join(models), str(repeat)],
                                capture_output=True, text=True, cwd=outside, env=env, check=True)
    times = json.loads(result.stdout.strip().splitlines()[-1])
    loaded = Path(times.pop("file")).resolve()
    if checkout.resolve() not in loaded.parents:
        raise RuntimeError(f"the child imported {loaded}, not the checkout {checkout}")
    return times


def main(argv=None) -> dict[str, tuple[float, float]]:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("before", type=Path)
    parser.add_argument("after", type=Path)
    parser.add_argument("--models", nargs="*", default=["tire", "hat", "wavy", "hem", "letter_m", "widening"])
    parser.add_argument("--rounds", type=int, default=10)
    parser.add_argument("--repeat", type=int, default=6)
    args = parser.parse_args(argv)
    best = {"before": {}, "after": {}}
    for _ in range(args.rounds):
        for label in ("before", "after"):
            for name, seconds in _run(getattr(args, label), args.models, args.repeat).items():
                best[label][name] = min(best[label].get(name, float("inf")), seconds)
    rows = {name: (best["before"][name], best["after"][name]) for name in args.models}
    print(f"{'model':10s} {'before ms':>10s} {'after ms':>10s} {'after/before':>13s}")
    for name, (before, after) in rows.items():
        print(f"{name:10s} {before * 1e3:10.2f} {after * 1e3:10.2f} {after / before:13.2f}")
    return rows


if __name__ == "__main__":
    main()
