"""``quadlayer mesh MODEL --size D|aspect:R|curvature:MIN:MAX [--size-points CSV] [--layers K] [--ends I J] [--face N] [-o FILE] [--plot PNG]``."""

from __future__ import annotations

import argparse
import math
import sys
import time
from dataclasses import replace
from pathlib import Path

from ..cad.face import mesh_face, mesh_faces, pick_face
from ..cad.load import load_model
from ..core.options import MeshOptions
from ..errors import MeshIOError, OptionError, SizeFieldError
from ..io.element_types import Analysis, ElementType, element_type
from ..io.export import FORMATS, check_format
from ..io.solid_export import FORMATS as SOLID_FORMATS

__all__ = ["add_parser", "add_mesh_options", "mesh_options", "run"]


def parse_size(text: str):
    """``--size`` text -> a size: ``2.0``, ``aspect:RATIO``, ``curvature:MIN:MAX[:DEGREES]``."""
    from ..core.sizing import CurvatureBased, UniformAspect

    kind, _, rest = text.partition(":")
    try:
        numbers = [float(v) for v in rest.split(":")] if rest else []
        if not rest:
            value = float(text)
            if not math.isfinite(value) or value <= 0:
                raise argparse.ArgumentTypeError(f"--size must be positive and finite; got {text}")
            return value
        if kind == "aspect" and len(numbers) == 1:
            return UniformAspect(numbers[0])
        if kind == "curvature" and len(numbers) in (2, 3):
            angle = {"angle": math.radians(numbers[2])} if len(numbers) == 3 else {}  # else CurvatureBased's own default
            return CurvatureBased(numbers[0], numbers[1], **angle)
    except ValueError:
        pass
    except SizeFieldError as exc:
        raise argparse.ArgumentTypeError(f"--size {text}: {exc}") from None
    raise argparse.ArgumentTypeError(
        f"--size must be a number, aspect:RATIO or curvature:MIN:MAX[:DEGREES]; got {text!r}"
    )


def read_size_points(path: str):
    """A FromPoints size from a CSV file of x, y, length rows (a header line is allowed)."""
    import numpy as np

    from ..core.sizing import FromPoints

    try:
        rows = np.genfromtxt(path, delimiter=",", dtype=float, invalid_raise=True)
    except (OSError, ValueError) as exc:
        raise SizeFieldError(f"cannot read --size-points {path}: {exc}") from None
    rows = np.atleast_2d(rows)
    rows = rows[np.all(np.isfinite(rows), axis=1)] if rows.size else rows
    if rows.ndim != 2 or rows.shape[1] != 3 or len(rows) == 0:
        raise SizeFieldError(f"--size-points {path} must hold rows of x, y, length; found none")
    return FromPoints({(x, y): d for x, y, d in rows})


def _default(name: str) -> str:
    """The default of option ``name``, as --help shows it (defined once, in MeshOptions)."""
    return f"{getattr(MeshOptions, name):g}"


def add_parser(commands) -> None:
    p = commands.add_parser("mesh", help="mesh one face of a model script or STEP/BREP file")
    p.add_argument("model", help="a build123d/cadquery script defining `face` or `model()`, or a .step/.brep file")
    add_mesh_options(p)
    p.add_argument("--face", type=int, metavar="N",
                   help="which face of a STEP/BREP file (or of a shape) holding several to mesh, from 0")
    p.add_argument("-o", "--output", help=f"mesh file to write: {', '.join(sorted(FORMATS))} (by extension; 3D: .inp, .vtu)")
    p.add_argument("--plot", help="PNG picture of the mesh to write (the CAD face drawn over it)")
    p.add_argument("--extrude", type=float, nargs=2, metavar=("LENGTH", "LAYERS"),
                   help="write the section extruded LENGTH along its plane's normal in LAYERS steps: hexahedra (C3D8)")
    p.add_argument("--revolve", type=float, nargs=2, metavar=("DEGREES", "SEGMENTS"),
                   help="write the section revolved about --axis (default: its y axis, x the radius): hexahedra, wedges on the axis")
    p.add_argument("--axis", type=float, nargs=4, metavar=("X0", "Y0", "X1", "Y1"), default=(0.0, 0.0, 0.0, 1.0),
                   help="the axis of --revolve: two points in the section's plane")
    p.add_argument("--solver", choices=("abaqus", "calculix"), default="abaqus",
                   help="the .inp's FE code (the same file; calculix has no hybrid elements)")
    p.set_defaults(run=run)


def add_mesh_options(p: argparse.ArgumentParser) -> None:
    """The meshing options ``quadlayer mesh`` and ``quadlayer sweep`` share."""
    p.add_argument("--size", type=parse_size,
                   help="element length: a number, aspect:RATIO or curvature:MIN:MAX[:DEGREES]; default: the script's SIZE")
    p.add_argument("--size-points", metavar="CSV", help="element lengths at points: rows of x, y, length (interpolated)")
    p.add_argument("--grading", type=float, help=f"largest ratio of neighbouring element lengths (default {_default('grading')})")
    p.add_argument("--layers", type=int, help=f"elements across the strip (default {_default('layers')})")
    p.add_argument("--width-threshold", type=float,
                   help="columns wider than this get more layers, with transition templates (paper §7)")
    p.add_argument("--max-layers", type=int, help=f"most layers a column gets with --width-threshold (default {_default('max_layers')})")
    p.add_argument("--bias", metavar="RATIO[:bends|gamma1|gamma2|both|inner|outer]",
                   help="grow layer thickness by RATIO away from the named side (inner, outer: a bent strip's; bends, the default: "
                        "the inside of each bend); by default layers thin toward each bend's inside, 1.75 a layer, "
                        "even where a strip has no bends; 1: even layers")
    p.add_argument("--ends", type=int, nargs=2, metavar=("I", "J"),
                   help="the two short ends, as edge indices (EDGE_I, EDGE_J: the numbering of the mesh's node sets), "
                        "when the ones found are not the strip's")
    p.add_argument("--hub-ratio", type=float,
                   help=f"where a face branches, a piece this many times as wide as its arms is one patch (default {_default('hub_ratio')})")
    p.add_argument("--cut", type=float, nargs=4, action="append", metavar=("X0", "Y0", "X1", "Y1"),
                   help="where a face that branches is cut across an arm: two points on its boundary (repeat for more cuts)")
    p.add_argument("--analysis", choices=[a.value for a in Analysis], default=None,
                   help="the .inp's element type by analysis (default plane_stress: CPS4); axisymmetric: x is the radius")
    p.add_argument("--reduced", action="store_true", help="reduced integration (CPE4R, ...)")
    p.add_argument("--hybrid", action="store_true", help="hybrid elements for incompressible rubber (CPE4H, CAX4H)")
    p.add_argument("--element-type", default=None, help="the .inp's Abaqus element type by name (CPE4RH, ...), instead of --analysis")
    p.add_argument("--order", type=int, choices=(1, 2), help="2: 8-node quads, their midside nodes on the exact CAD edges (default 1)")
    p.add_argument("--columns", type=int, help="exactly this many columns along a strip, spread as the size asks (convergence studies)")


def element_name(args: argparse.Namespace) -> str | None:
    """The .inp element type the command line asks for, by name (--element-type, or --analysis with --reduced and
    --hybrid), or None (CPS4)."""
    if args.element_type is not None:
        if args.analysis is not None or args.reduced or args.hybrid:
            raise OptionError("give --element-type or --analysis (with --reduced, --hybrid), not both")
        return ElementType.from_name(args.element_type).name
    if args.analysis is None and not (args.reduced or args.hybrid) and args.order != 2:
        return None
    chosen = element_type(args.analysis or Analysis.PLANE_STRESS, reduced=args.reduced, hybrid=args.hybrid)
    return replace(chosen, order=args.order or 1).name


def _whole(value: float, option: str) -> int:
    """A count given on the command line as a whole number, or OptionError."""
    if value != int(value) or value < 1:
        raise OptionError(f"{option} must be a whole number >= 1; got {value:g}")
    return int(value)


def mesh_options(args: argparse.Namespace) -> dict:
    """The meshing options given on the command line (the others keep MeshOptions' defaults)."""
    given = {name: getattr(args, name) for name in ("layers", "width_threshold", "max_layers", "grading", "hub_ratio", "order", "columns")}
    if args.cut:
        given["cuts"] = [((x0, y0), (x1, y1)) for x0, y0, x1, y1 in args.cut]
    if args.bias is not None:
        ratio, _, toward = args.bias.partition(":")
        given["bias"] = ratio
        if toward:
            given["toward"] = toward
    return {name: value for name, value in given.items() if value is not None}


def run(args: argparse.Namespace) -> int:
    started = time.perf_counter()
    if args.output:
        check_format(args.output)  # before any meshing: a typo costs nothing
        if (args.extrude or args.revolve) and Path(args.output).suffix.lower() not in SOLID_FORMATS:
            raise MeshIOError(f"a 3D mesh is written as {' or '.join(sorted(SOLID_FORMATS))}; got {args.output!r}")
    element = element_name(args) if not (args.extrude or args.revolve) else None  # 3D: --reduced, --hybrid name the hexahedra
    if args.plot and Path(args.plot).suffix.lower() != ".png":
        raise MeshIOError(f"--plot writes a PNG picture; got {args.plot!r} (expected a name ending in .png)")
    face, namespace = load_model(args.model)
    if args.size_points:
        size = read_size_points(args.size_points)
    else:
        size = args.size if args.size is not None else namespace.get("SIZE")
    if size is None:
        raise SizeFieldError(f"no element length: give --size (the model {args.model} defines no SIZE)")
    options = mesh_options(args)
    if isinstance(face, list):  # a stack of plies
        if args.ends is not None or args.face is not None:
            raise OptionError(f"--{'ends' if args.ends is not None else 'face'} picks from one face; {args.model} is a stack of plies")
        mesh = mesh_faces(face, size, **options)
    else:
        mesh = mesh_face(pick_face(face, args.face), size, ends=args.ends, **options)
    if args.extrude and args.revolve:
        raise OptionError("give --extrude or --revolve, not both")
    solid = None
    if args.extrude:
        length, layers = args.extrude
        solid = mesh.extrude(length, _whole(layers, "--extrude LAYERS"))
    elif args.revolve:
        angle, segments = args.revolve
        x0, y0, x1, y1 = args.axis
        solid = mesh.revolve(angle, _whole(segments, "--revolve SEGMENTS"), axis=((x0, y0), (x1, y1)))
    if args.output and solid is not None:
        solid.write(args.output, reduced=args.reduced, hybrid=args.hybrid, solver=args.solver)
    elif args.output:
        mesh.write(args.output, element_type=element, solver=args.solver)
    if args.plot:
        mesh.plot(args.plot, outline=None if isinstance(face, list) else pick_face(face, args.face))
    q = mesh.quality()
    print(
        f"{args.model}: {q['elements']} quads, {len(mesh.nodes)} nodes, "
        f"min scaled Jacobian {q['min_scaled_jacobian']:.3f}, max aspect ratio {q['max_aspect_ratio']:.2f} "
        f"({time.perf_counter() - started:.2f} s)"
        + (f"; 3D: {solid.element_count} elements" if solid is not None else "")
        + (f" -> {args.output}" if args.output else "")
        + (f", {args.plot}" if args.plot else ""),
        file=sys.stdout,
    )
    return 0
