"""``quadlayer mesh MODEL --size D [--layers K] [-o FILE] [--plot PNG]``."""

from __future__ import annotations

import argparse
import math
import sys
import time

from ..cad.face import mesh_face
from ..cad.load import load_model
from ..errors import SizeFieldError

__all__ = ["add_parser", "run"]


def _positive_size(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"--size must be a number; got {text!r}") from None
    if not math.isfinite(value) or value <= 0:
        raise argparse.ArgumentTypeError(f"--size must be positive and finite; got {text}")
    return value


def add_parser(commands) -> None:
    p = commands.add_parser("mesh", help="mesh one face of a model script or STEP/BREP file")
    p.add_argument("model", help="a build123d/cadquery script defining `face` or `model()`, or a .step/.brep file")
    p.add_argument("--size", type=_positive_size, help="element length d; default: the script's SIZE")
    p.add_argument("--layers", type=int, default=1, help="elements across the strip (default 1)")
    p.add_argument("-o", "--output", help="mesh file to write: .inp (Abaqus), .msh (Gmsh 2.2), .vtu")
    p.add_argument("--plot", help="PNG picture of the mesh to write")
    p.add_argument("--element-type", default=None, help="Abaqus element type for .inp (default CPS4)")
    p.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    started = time.perf_counter()
    face, namespace = load_model(args.model)
    size = args.size if args.size is not None else namespace.get("SIZE")
    if size is None:
        raise SizeFieldError(f"no element length: give --size (the model {args.model} defines no SIZE)")
    mesh = mesh_face(face, size, layers=args.layers)
    if args.output:
        mesh.write(args.output, element_type=args.element_type)
    if args.plot:
        mesh.plot(args.plot)
    q = mesh.quality()
    print(
        f"{args.model}: {q['elements']} quads, {len(mesh.nodes)} nodes, "
        f"min scaled Jacobian {q['min_scaled_jacobian']:.3f}, max aspect ratio {q['max_aspect_ratio']:.2f} "
        f"({time.perf_counter() - started:.2f} s)"
        + (f" -> {args.output}" if args.output else "")
        + (f", {args.plot}" if args.plot else ""),
        file=sys.stdout,
    )
    return 0
