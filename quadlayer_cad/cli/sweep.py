"""``quadlayer sweep MODEL --param NAME=START:STOP:COUNT|V1,V2,... [...] [--samples N [--seed S]] [mesh options] --out DIR``."""

from __future__ import annotations

import argparse
import sys
import time

from ..errors import OptionError
from ..io.export import FORMATS
from .mesh import add_mesh_options, element_name, mesh_options, read_size_points

__all__ = ["add_parser", "run"]


def add_parser(commands) -> None:
    p = commands.add_parser("sweep", help="mesh a model for every case of a grid of its parameters (a parametric study, on dask)")
    p.add_argument("model", help="a build123d/cadquery script whose model(**parameters) makes the face")
    p.add_argument("--param", action="append", default=[], metavar="NAME=VALUES",
                   help="a parameter of model(): START:STOP:COUNT (evenly spaced), V1,V2,... or one value; repeat for each")
    p.add_argument("--samples", type=int, help="instead of the full grid, this many Latin-hypercube samples of the ranges")
    p.add_argument("--seed", type=int, default=0, help="the Latin hypercube's seed (default 0: a rerun makes the same cases)")
    p.add_argument("--out", required=True, help="the result directory (a rerun skips the cases done there)")
    p.add_argument("--format", default="inp", choices=sorted(f.lstrip(".") for f in FORMATS), help="mesh file format (default inp)")
    p.add_argument("--scheduler", metavar="ADDRESS", help="a running dask scheduler to use (default: a local cluster)")
    p.add_argument("--workers", type=int, help="worker processes of the local cluster (default: one per core)")
    p.add_argument("--no-plots", action="store_true", help="do not draw sweep.png")
    add_mesh_options(p)
    p.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    from ..parametric import full_grid, latin_hypercube, parse_parameter, sweep

    started = time.perf_counter()
    if not args.param:
        raise OptionError("give the parameters to vary: --param NAME=START:STOP:COUNT or --param NAME=V1,V2,...")
    if args.workers is not None and args.workers < 1:
        raise OptionError(f"--workers must be at least 1; got {args.workers}")
    parameters = [parse_parameter(text) for text in args.param]
    cases = latin_hypercube(parameters, args.samples, args.seed) if args.samples is not None else full_grid(parameters)
    options = mesh_options(args)
    if args.size_points:
        options["size"] = read_size_points(args.size_points)
    elif args.size is not None:
        options["size"] = args.size
    if args.ends is not None:
        options["ends"] = tuple(args.ends)
    result = sweep(args.model, cases, args.out, scheduler=args.scheduler, workers=args.workers, file_format=args.format,
                   element_type=element_name(args), plots=not args.no_plots, **options)
    failed = [r for r in result if r.get("error")]
    print(f"{args.model}: {len(result)} cases: {result.ran} run now, {result.skipped} done before, {len(failed)} failed "
          f"({time.perf_counter() - started:.1f} s) -> {', '.join(str(f) for f in result.files)}", file=sys.stdout)
    for record in failed[:5]:
        error = record["error"]
        print(f"  failed {record['parameters']}: {error['type']}: {error['message'][:200]}", file=sys.stdout)
    if len(failed) > 5:
        print(f"  ... and {len(failed) - 5} more (see the table)", file=sys.stdout)
    return 0
