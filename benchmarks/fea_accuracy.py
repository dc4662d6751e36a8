"""FE accuracy: Quad-Layer meshes against the conventional mesh (paper Fig. 2: nodes spread evenly along both long
sides, the same columns and layers) on bent strips under large deformation, each against a converged reference.

    python benchmarks/fea_accuracy.py [--quick] [--markdown FILE]

The solver is felupe (the ``fea`` extra: made for rubber, quads and large strain; total Lagrangian, plane strain,
compressible Neo-Hooke mu = 1, bulk = 10, i.e. nu = 0.45; full 2 x 2 integration): each strip is held at its PI1 end
and its PI2 end is moved (the tire: both beads held, its crown pushed), in steps, Newton's method in each. Per mesh:
the reaction force where it is moved, the strain energy (the work of that force along the path), the RMS von Mises
stress (of the element means, by area), its peak away from the ends (the middle 80 % of the strip's columns, and two
thicknesses from any node held or moved) as a contour plot shows it (the stress projected to the nodes and averaged
there) and as the largest element mean, and the least det F. The reference is our mesh of 8-node quads at 8 times
the columns and 8 layers, checked against 4 times the columns and 6 layers (*ref change %*: the most force, energy,
RMS or nodal peak changes between the two; a bilinear reference is no reference: at 4 times the columns and 6 layers
it is still 10 % too stiff). Errors are relative to the reference; the verdicts say on which measures our error is the
smaller. The peak stress is judged as the nodal value: the largest element mean is not a value the mesh converges to
but the mean over an element beside the surface, lower the thicker that element (the reference's own moves by
*ref change (element peak) %* between its two refinements); it has even layers. Our meshes come five times: as
``mesh_face`` makes them by default (layers thinning toward the inside of each bend), with even layers (``bias=1``),
layers biased towards both surfaces (bias 2, toward both), columns closer where the sides curve (a CurvatureBased size
field, lengths 1/2 to 1, the same number of columns), and 8-node quads (``order=2``: the same elements, midside nodes
on the exact edges; more nodes).
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

import quadlayer_cad as ql  # noqa: E402
from quadlayer_cad.cad.profiles import bent_strip  # noqa: E402

MU, BULK = 1.0, 10.0
STEPS = 8
BIAS = 2.0
"""The biased variant's layers: each twice as thick as its neighbour nearer a surface, the thinnest at both
(``bias=2, toward="both"``): where bending stress peaks, at the outer fibres."""
BEND_DENSE = ql.CurvatureBased(0.5, 1.0)
"""The bend-dense variant's size field: where a side curves, elements down to half as long (at the same column count)."""
AWAY = 2.0
"""The peak stress is read in elements at least this far (twice the thickness) from the nodes held or moved."""


def arch():
    """An inverted U of thickness 1 with two tight bends (inner radius 1), legs 8 long, 8 apart: its feet are squeezed
    together by half the span."""
    face = bent_strip(np.array([[0.0, 0.0], [0.0, 8.0], [8.0, 8.0], [8.0, 0.0]]), 1.5, 1.0)
    return face, np.array([-4.0, 0.0])


def hem():
    """models/hem.py: a sheet folded back on itself (inner radius 0.5): the flap's end is pulled up and back, opening
    the fold."""
    sys.path.insert(0, str(ROOT / "models"))
    from hem import model

    return model(length=12.0, flap=8.0), np.array([-2.0, 4.0])


def hat():
    """A hat channel of thickness 1 (bends of inner radius 1): its flange's end is pulled out by 4."""
    points = np.array([[0.0, 0.0], [5.0, 0.0], [5.0, 6.0], [13.0, 6.0], [13.0, 0.0], [18.0, 0.0]])
    return bent_strip(points, 1.5, 1.0), np.array([4.0, 0.0])


def tire():
    """models/tire.py at a tenth of its size (20 wide, 12 high, 0.8 to 1.2 thick): both beads held, the crown's outer
    surface pushed down by 2 over its middle 4 (a footprint)."""
    sys.path.insert(0, str(ROOT / "models"))
    from tire import model

    return model(bead=1.2, crown=0.8, width=20.0, height=12.0), np.array([0.0, -2.0])


def _footprint(nodes: np.ndarray, pi1: np.ndarray, pi2: np.ndarray, outer: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The tire's supports: both beads held; moved, the outer surface's nodes within 2 of the crown's middle."""
    crown = outer[np.abs(nodes[outer, 0]) <= 2.0]
    return np.concatenate([pi1, pi2]), crown


def ell():
    """An L of thickness 1, legs 8 long, one bend (inner radius 1): its end is pulled up and back by (-3, 3)."""
    return bent_strip(np.array([[0.0, 8.0], [0.0, 0.0], [8.0, 0.0]]), 1.5, 1.0), np.array([-3.0, 3.0])


def zed():
    """A Z of thickness 1 (two bends of inner radius 1 turning opposite ways, runs 7 long): its end is pulled by (3, 2)."""
    return bent_strip(np.array([[0.0, 0.0], [7.0, 0.0], [7.0, 7.0], [14.0, 7.0]]), 1.5, 1.0), np.array([3.0, 2.0])


def cee():
    """A C of thickness 1 (two bends of inner radius 1 the same way, flanges 8 long): its flanges are squeezed together by 3.5."""
    return bent_strip(np.array([[8.0, 0.0], [0.0, 0.0], [0.0, 8.0], [8.0, 8.0]]), 1.5, 1.0), np.array([0.0, -3.5])


def ess():
    """An S-step of thickness 1 (two soft bends of inner radius 2.5 turning opposite ways): its end is pushed by (2, -2)."""
    return bent_strip(np.array([[0.0, 0.0], [5.0, 0.0], [8.0, 4.0], [13.0, 4.0]]), 3.0, 1.0), np.array([2.0, -2.0])


def omega():
    """A wide omega of thickness 1.5 (four bends of inner radius 1.25, a crown 6 wide): its flange's end is pulled by (3, 1)."""
    points = np.array([[0.0, 0.0], [4.0, 0.0], [4.0, 6.0], [10.0, 6.0], [10.0, 0.0], [14.0, 0.0]])
    return bent_strip(points, 2.0, 1.5), np.array([3.0, 1.0])


SHAPES = {"arch squeezed": arch, "hem opened": hem, "hat pulled": hat, "tire footprint": tire}
HELD_OUT = {"L pulled": ell, "Z pulled": zed, "C squeezed": cee, "S pushed": ess, "omega pulled": omega}
"""Shapes the default's layer grading was not chosen on (``--held-out``): run with the default and the conventional mesh
only, reported apart."""
SUPPORTS = {"tire footprint": _footprint}
"""A shape's supports other than PI1 held and PI2 moved: (nodes, PI1, PI2, outer side's nodes) -> (held, moved)."""


def solve(nodes: np.ndarray, quads: np.ndarray, pi1: np.ndarray, pi2: np.ndarray, outer: np.ndarray, middle: np.ndarray,
          move: np.ndarray, supports=None) -> dict:
    """Plane-strain Neo-Hooke by felupe: PI1 held, PI2 moved by ``move`` (2,) in STEPS steps (or the nodes ``supports(nodes,
    pi1, pi2, outer)`` gives). ``middle`` (M,) bool: the elements away from the ends (for the peak stress). The reaction
    (2,), the energy, RMS and peak von Mises (and where the nodal peak is), least det F."""
    import felupe as fem

    if supports is not None:
        pi1, pi2 = supports(nodes, pi1, pi2, outer)
    centres = nodes[quads[:, :4]].mean(axis=1)  # the peak is read away from where the strip is held or moved (stress concentrates there)
    near = np.min(np.linalg.norm(centres[:, None, :] - nodes[np.concatenate([pi1, pi2])][None], axis=2), axis=1)
    middle = middle & (near > AWAY)

    mesh = fem.Mesh(nodes, quads, "quad" if quads.shape[1] == 4 else "quad8")
    region = fem.RegionQuad(mesh) if quads.shape[1] == 4 else fem.RegionQuadraticQuad(mesh)
    field = fem.FieldContainer([fem.FieldPlaneStrain(region, dim=2)])
    solid = fem.SolidBody(fem.NeoHooke(mu=MU, bulk=BULK), field)
    held = np.zeros(len(nodes), bool)
    held[pi1] = True
    moved = np.zeros(len(nodes), bool)
    moved[pi2] = True
    boundaries = {"held": fem.Boundary(field[0], mask=held), "x": fem.Boundary(field[0], mask=moved, skip=(0, 1)),
                  "y": fem.Boundary(field[0], mask=moved, skip=(1, 0))}
    ramp = {boundaries["x"]: move[0] * np.linspace(0.0, 1.0, STEPS + 1)[1:], boundaries["y"]: move[1] * np.linspace(0.0, 1.0, STEPS + 1)[1:]}
    forces, converged = [np.zeros(2)], []

    def record(context, state):  # after each load step
        forces.append(np.asarray(solid.results.force.toarray()).reshape(-1, 2)[pi2].sum(axis=0))
        converged.append(bool(context.substep.success))

    step = fem.Step(items=[solid], ramp=ramp, boundaries=boundaries)
    fem.Job(steps=[step], plugins=[record]).evaluate(verbose=0, tol=1e-8, maxiter=30)
    forces = np.array(forces)
    work = float((0.5 * (forces[1:] + forces[:-1]) @ (move / STEPS)).sum())
    cauchy = solid.evaluate.cauchy_stress()  # (3, 3, q, cells)
    mises = _mises(cauchy.mean(axis=2))  # each element's mean
    nodal = _mises(np.moveaxis(fem.project(cauchy, region), 0, -1))  # projected to the nodes and averaged there (a contour plot's)
    inside = np.unique(quads[middle])
    area = np.abs(_areas(nodes, quads[:, :4]))
    F = field[0].extract(grad=True, add_identity=True)  # (2, 2, q, cells)
    det = F[0, 0] * F[1, 1] - F[0, 1] * F[1, 0]
    return {"force": float(np.linalg.norm(forces[-1])), "energy": work, "rms": float(np.sqrt((mises**2 * area).sum() / area.sum())),
            "peak": float(nodal[inside].max()), "peak at": nodes[inside[np.argmax(nodal[inside])]],
            "peak (elements)": float(mises[middle].max()), "det": float(det.min()),
            "converged": all(converged)}


def _mises(s: np.ndarray) -> np.ndarray:
    """Von Mises stress (...) of stress tensors (3, 3, ...)."""
    deviator = s - np.trace(s)[None, None] / 3.0 * np.eye(3).reshape(3, 3, *([1] * (s.ndim - 2)))
    return np.sqrt(1.5 * np.einsum("ij...,ij...->...", deviator, deviator))


def _areas(nodes: np.ndarray, quads: np.ndarray) -> np.ndarray:
    p = nodes[quads]
    return 0.5 * (p[..., 0] * np.roll(p[..., 1], -1, axis=1) - np.roll(p[..., 0], -1, axis=1) * p[..., 1]).sum(axis=1)


def ours(face, columns: int, layers: int, size=1.0, **options) -> tuple:
    """Our mesh: nodes, quads (8-node ones with ``order=2``), PI1's and PI2's nodes, the outer side's (or Γ2's) nodes,
    the elements away from the ends."""
    mesh = ql.mesh_face(face, size=size, columns=columns, layers=layers, **options)
    column = mesh.element_column
    middle = (column >= 0.1 * columns) & (column < 0.9 * columns)
    nodes, quads, sets = mesh.element_nodes()
    return nodes, quads, sets["PI1"], sets["PI2"], sets.get("OUTER", sets["GAMMA2"]), middle


def conventional(face, columns: int, layers: int) -> tuple:
    """The conventional mesh, as :func:`ours` gives it."""
    from quadlayer_cad.core.bend_sense import inner_side

    sides = ql.face_sides(face)
    nodes, quads = ql.uniform_node_mesh(sides.gamma1, sides.gamma2, columns, layers)
    k = layers + 1
    column = np.repeat(np.arange(columns), layers)  # the quads run column by column
    middle = (column >= 0.1 * columns) & (column < 0.9 * columns)
    outer_row = 0 if inner_side(sides) == 2 else layers  # node j k + i is column j's i-th from Γ1
    outer = np.arange(columns + 1) * k + outer_row
    return nodes, quads, np.arange(k), np.arange(columns * k, (columns + 1) * k), outer, middle


MEASURES = ("force", "energy", "rms", "peak", "peak (elements)")
CONVERGED = ("force", "energy", "rms", "peak")
"""The measures a refined mesh converges to (the largest element mean does not: see the module's docstring)."""
VARIANTS = ("quad-layer", "quad-layer even", "quad-layer biased", "quad-layer bend-dense", "quad-layer 8-node")


def rows_for(name: str, layer_counts, column_counts, bias: float = BIAS, toward: str = "both", variants=VARIANTS) -> list[dict]:
    """The reference's row and, for each layer count and column count, a row for each of ``variants`` and the conventional mesh."""
    face, move = {**SHAPES, **HELD_OUT}[name]()
    supports = SUPPORTS.get(name)
    length = ql.face_sides(face).gamma1.length
    base = int(round(length))  # about one element per unit of length (the thickness) along
    started = time.perf_counter()
    reference = solve(*ours(face, 8 * base, 8, order=2, bias=1.0), move=move, supports=supports)  # (even layers: a reference of its own)
    coarser = solve(*ours(face, 4 * base, 6, order=2, bias=1.0), move=move, supports=supports)
    rows = [{"shape": name, "mesh": "reference (8-node, 8x columns, 8 layers)", **reference,
             "ref change %": 100.0 * max(abs(coarser[k] / reference[k] - 1.0) for k in CONVERGED),
             "ref change (element peak) %": 100.0 * abs(coarser["peak (elements)"] / reference["peak (elements)"] - 1.0)}]
    for layers in layer_counts:
        for factor in column_counts:
            columns = max(4, int(round(factor * base)))
            makers = (("quad-layer", ours), ("quad-layer even", lambda f, c, k: ours(f, c, k, bias=1.0)),
                      ("quad-layer biased", lambda f, c, k: ours(f, c, k, bias=bias, toward=toward)),
                      ("quad-layer bend-dense", lambda f, c, k: ours(f, c, k, size=BEND_DENSE)),
                      ("quad-layer 8-node", lambda f, c, k: ours(f, c, k, order=2)), ("conventional", conventional))
            for label, maker in (m for m in makers if m[0] in (*variants, "conventional")):
                result = solve(*maker(face, columns, layers), move=move, supports=supports)
                errors = {f"{k} err %": 100.0 * (result[k] / reference[k] - 1.0) for k in MEASURES}
                rows.append({"shape": name, "mesh": f"{label}, {columns} x {layers}", **result, **errors})
    print(f"{name}: {time.perf_counter() - started:.1f} s", file=sys.stderr)
    return rows


COLUMNS = ("shape", "mesh", "force", "energy", "rms", "peak", "peak (elements)", "det", "converged", *(f"{k} err %" for k in MEASURES),
           "ref change %", "ref change (element peak) %")


def table(rows: list[dict], markdown: bool = False) -> str:
    def cell(v):
        if v is None or v == "":
            return ""
        return f"{v:.4g}" if isinstance(v, float) else str(v)

    body = [[cell(r.get(c)) for c in COLUMNS] for r in rows]
    if markdown:
        return "\n".join(["| " + " | ".join(COLUMNS) + " |", "|" + "---|" * len(COLUMNS)] + ["| " + " | ".join(b) + " |" for b in body])
    widths = [max(len(c), *(len(b[i]) for b in body)) for i, c in enumerate(COLUMNS)]
    return "\n".join(["  ".join(c.ljust(w) for c, w in zip(COLUMNS, widths))] + ["  ".join(v.ljust(w) for v, w in zip(b, widths)) for b in body])


def summary_table(rows: list[dict]) -> str:
    """Markdown: per mesh kind, the median |error| (%) on each measure over all cases, and the cases it is closer than
    the conventional mesh on the nodal peak."""
    kinds = [*VARIANTS, "conventional"]
    lines = ["| mesh | " + " | ".join(f"median {k} err %" for k in MEASURES) + " | closer on the peak |", "|---|" + "---|" * (len(MEASURES) + 1)]
    for label in kinds:
        mine = [r for r in rows if r["mesh"].split(", ")[0] == label]
        if not mine:
            continue
        others = [next(o for o in rows if o["shape"] == r["shape"] and o["mesh"] == "conventional, " + r["mesh"].split(", ")[1]) for r in mine]
        closer = "" if label == "conventional" else f"{sum(abs(r['peak err %']) < abs(o['peak err %']) for r, o in zip(mine, others))} of {len(mine)}"
        lines.append(f"| {label} | " + " | ".join(f"{np.median([abs(r[f'{k} err %']) for r in mine]):.1f}" for k in MEASURES) + f" | {closer} |")
    return "\n".join(lines)


def case_verdicts(rows: list[dict]) -> list[str]:
    """Per shape and mesh size, on which measures ours has the smaller error."""
    lines = []
    for r in (r for r in rows if r["mesh"].startswith("quad-layer")):
        label, size = r["mesh"].split(", ")
        other = next(o for o in rows if o["shape"] == r["shape"] and o["mesh"] == f"conventional, {size}")
        better = [k for k in MEASURES if abs(r[f"{k} err %"]) < abs(other[f"{k} err %"])]
        lines.append(f"- {r['shape']}, {size}, {label}: closer than the conventional mesh on {len(better)} of {len(MEASURES)} "
                     f"({', '.join(better) or 'none'}); peak error {r['peak err %']:+.1f} % against {other['peak err %']:+.1f} % "
                     f"(element means: {r['peak (elements) err %']:+.1f} % against {other['peak (elements) err %']:+.1f} %)")
    return lines


def summaries(rows: list[dict]) -> list[str]:
    """Per variant, on how many cases it is closer than the conventional mesh on each measure, and its median errors."""
    summary = []
    for label in VARIANTS:
        mine = [r for r in rows if r["mesh"].split(", ")[0] == label]
        if not mine:
            continue
        others = [next(o for o in rows if o["shape"] == r["shape"] and o["mesh"] == "conventional, " + r["mesh"].split(", ")[1]) for r in mine]
        counts = {k: sum(abs(r[f"{k} err %"]) < abs(o[f"{k} err %"]) for r, o in zip(mine, others)) for k in MEASURES}
        at_4 = [abs(r["peak err %"]) for r in mine if r["mesh"].endswith(" x 4")]
        by_layers = {}
        for r, o in zip(mine, others):
            layers = r["mesh"].split(" x ")[-1]
            won, cases = by_layers.get(layers, (0, 0))
            by_layers[layers] = (won + (abs(r["peak err %"]) < abs(o["peak err %"])), cases + 1)
        layered = ", ".join(f"{k} layers {w} of {n}" for k, (w, n) in by_layers.items())

        def median(which, key):
            return np.median([abs(r[f"{key} err %"]) for r in which])

        summary.append(f"- **{label}**: closer than the conventional mesh in {len(mine)} cases on force {counts['force']}, energy "
                       f"{counts['energy']}, RMS stress {counts['rms']}, peak stress {counts['peak']} (nodal; at {layered}; "
                       f"{counts['peak (elements)']} by element means); median |force error| {median(mine, 'force'):.1f} % "
                       f"(conventional {median(others, 'force'):.1f} %), median |peak error| {median(mine, 'peak'):.1f} % "
                       f"(conventional {median(others, 'peak'):.1f} %)" + (f", at 4 layers at most {max(at_4):.1f} %" if at_4 else ""))
    return summary


def main(argv=None) -> list[dict]:
    parser = argparse.ArgumentParser(description="FE accuracy of Quad-Layer meshes against the conventional mesh")
    parser.add_argument("--quick", action="store_true", help="one shape, 2 layers, one element length (a test)")
    parser.add_argument("--shapes", nargs="*", default=list(SHAPES))
    parser.add_argument("--held-out", action="store_true", help="also the shapes the default was not chosen on (HELD_OUT), "
                        "with the default and the conventional mesh only")
    parser.add_argument("--markdown", help="also write the table as Markdown to this file")
    parser.add_argument("--bias", type=float, default=BIAS, help=f"the biased variant's layer growth ratio (default {BIAS:g})")
    parser.add_argument("--toward", default="both", help="the side the biased variant's layers thin toward: both (default), inner "
                        "(refused for a strip whose bends turn both ways, as the hat's), outer, gamma1, gamma2")
    args = parser.parse_args(argv)
    shapes = args.shapes[:1] if args.quick else args.shapes
    layers, columns = ((2,), (1.0,)) if args.quick else ((2, 3, 4), (1.0, 2.0))
    rows = []
    for name in shapes:
        rows += rows_for(name, layers, columns, args.bias, args.toward)
    for name in (list(HELD_OUT)[:1] if args.quick else list(HELD_OUT)) if args.held_out else ():
        rows += rows_for(name, layers, columns, variants=VARIANTS[:1])
    print(table(rows))
    tuned, held = ([r for r in rows if r["shape"] in shapes] for shapes in (SHAPES, HELD_OUT))
    print("\n".join(case_verdicts(rows) + summaries(tuned) + ([f"held out: {line}" for line in summaries(held)] if held else [])))
    if args.markdown:
        Path(args.markdown).write_text(page(rows))
    return rows


VERDICT = (
    "Both 4-node meshes are far too stiff in bending (full-integration bilinear quads lock: the force "
    "errors of tens of per cent), ours less so in every case. The peak stress they show is part locking artefact: "
    "refining the columns at fixed layers moves it *away* from the reference for both. With even layers (*quad-layer "
    "even*) ours loses on the peak to the conventional mesh, whose larger parasitic stresses lift its peak nearer the "
    "true one: closer in 5 of 24, up to 18 % off at 4 layers. The default (*quad-layer*) thins the layers toward the "
    "inside of each bend (`toward=\"bends\"`, each layer 1.75 times as thick as its neighbour nearer that side, the "
    "thickest of a column at most 3.4 times its thinnest: 1.5 a layer at 4 layers): closer than the conventional mesh on "
    "the peak in 16 of 24 (4 of 8 at 2 layers, 5 at 3, 7 at 4), at most 5.1 % off at 4 layers, and on force and energy in "
    "every case. Where the hat's bends turn opposite ways the thin side moves from one to the other along the wall "
    "between. Layers thin at both surfaces (*biased*, bias 2) do less (11 of 24: at 2 layers a symmetric bias changes "
    "nothing); a per-layer ratio of 2 toward each bend wins 16 too but loses 3 of 24 on force at 3 and 4 layers, 1.5 keeps "
    "every force win but wins 13, which is why the default spreads a column's layers by at most 3.4. Columns closer where "
    "the sides curve do not help. The element helps most: 8-node quads with their midside nodes on the exact edges "
    "(`order=2`: the same elements, more nodes) are within 6 % on force and energy in every case and closer than the "
    "conventional mesh on the peak in 20 of 24, within 5 % at 4 layers: the recommendation for stress at bends where a "
    "solver takes them (measured 2026-12-25). Strips meshed in pieces (sharp bends, round caps), rings and faces that "
    "branch keep even layers by default; none of the four shapes here is one."
)
"""The plain verdict of the last run (docs/fe_accuracy.md and docs/benchmarks.md say it)."""
HELD_OUT_VERDICT = (
    "Force and energy carry over: ours is closer than the conventional mesh in all 30 cases. The peak does not: closer in "
    "14 of 30 (2 of 10 at 2 layers, 5 at 3, 7 at 4), short of the two thirds reached on the four shapes above, and at 4 "
    "layers up to 11.8 % off (the Z at its coarser columns, over the peak where the conventional mesh is 27.5 % over). "
    "At 2 layers ours reads the peak 6 to 29 % low (on the L, at the inside of its bend). It is not the columns: on the L, ours "
    "with even layers reads 0.64, 0.62 and 0.62 of a reference 0.94 at 32, 64 and 128 columns, columns 1.5 times "
    "as far apart at the bend move it by 1 %, and layers thinner at the inside than the default's (a ratio of 3.4 or 5 at 2 "
    "layers) reach only 0.82 to 0.83 while the force error grows past the conventional mesh's; 4-node meshes of both "
    "kinds approach the reference only slowly in the layers (ours 0.62, 0.79, 0.88 at 2, 4, 8 even layers and 128 "
    "columns; the conventional mesh's 0.85, 0.89, 0.91: its columns, skewed along the straight runs, read the bend's peak "
    "higher at every refinement, for reasons we have not pinned down). "
    "For stress at bends at 2 layers, use 8-node quads (`order=2`) or more layers (measured 2026-12-25)."
)
"""The plain verdict on the held-out shapes (docs/fe_accuracy.md and docs/benchmarks.md say it)."""


def page(rows: list[dict]) -> str:
    """docs/fe_accuracy.md: what was run, the table, the verdicts (and those on the held-out shapes, if run)."""
    intro = __doc__.split("\n\n", 2)[2].replace("\n", " ").replace("  ", " ").strip()
    tuned, held = ([r for r in rows if r["shape"] in shapes] for shapes in (SHAPES, HELD_OUT))
    held_out = [] if not held else [
        "## Shapes the default was not chosen on", "",
        "The default's layer grading (and everything else) was tuned on the four shapes above. These five, with the default "
        "and the conventional mesh only (`--held-out`), show how far that carries: "
        + "; ".join(f"*{name}*: {' '.join(maker.__doc__.split())}" for name, maker in HELD_OUT.items()), "",
        summary_table(held), "", *summaries(held), "", "Case by case:", "", *case_verdicts(held), "", "**What this says.** " + HELD_OUT_VERDICT, ""]
    return "\n".join([
        "# FE accuracy: Quad-Layer against the conventional mesh (`benchmarks/fea_accuracy.py`)", "",
        "Bent strips under large deformation, each meshed by us and by the conventional method (paper Fig. 2: nodes spread "
        "evenly along both long sides) with the same columns and layers, solved alike and compared with a reference.", "",
        intro, "", "Shapes: " + "; ".join(f"*{name}*: {' '.join(maker.__doc__.split())}" for name, maker in SHAPES.items()), "",
        table(rows, markdown=True), "", "## Verdict", "", summary_table(tuned), "", *summaries(tuned), "", "Case by case:", "",
        *case_verdicts(tuned), "",
        "**What this says.** " + VERDICT, "", *held_out,
        "Regenerate: `python benchmarks/fea_accuracy.py --held-out --markdown docs/fe_accuracy.md` (a few minutes; the `fea` extra).", ""])


if __name__ == "__main__":
    main()
