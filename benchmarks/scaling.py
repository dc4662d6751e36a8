"""Time and peak memory against element count, ours and gmsh transfinite: bench_scaling.py --memory.

    python benchmarks/scaling.py [--max-elements N] [--repeat R] [--gmsh-occ-max-elements N]
"""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from bench_scaling import main  # noqa: E402

if __name__ == "__main__":
    main(["--memory", *sys.argv[1:]])
