"""A branching face meshed piece by piece: arms by the strip pipeline, junctions by templates, one mesh.

:func:`mesh_branching` reads the axis graph of the face's wires, cuts it at the branch points
(:mod:`quadlayer_cad.core.decomposition`), decides the node counts on every cut (each cut belongs to
one junction or patch; an arm steps between the counts at its two ends, so the junctions' small
integer problems are independent: :mod:`quadlayer_cad.core.junction_mesh`), meshes each arm as a
strip of its own (its cuts its straight ends, bends and caps as in any strip), each junction by its
template and each wide patch all-quad, puts them together, smooths the inner nodes and places the
nodes round each junction by a max-min search (:mod:`quadlayer_cad.core.node_search`; never lowering
the worst element), and hands the result to the guard. Every element is in the element set of its
piece: ``<face>_ARM_k``, ``<face>_JUNCTION_j``, ``<face>_PATCH_p``.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from ..errors import InvertedElementError, NotNarrowError, OptionError, QuadLayerError, TaperedError
from .assembly import Assembly
from .axis_graph import loops_triangulation
from .bends import find_bends
from .boundary import CORNER_DEGREES, FaceBoundary
from .curve import Curve, CurveChain, PolylineCurve
from .cuts import STEP
from .decomposition import WIDE_RATIO, Crossing, Decomposition, Run, decompose, with_cuts
from .guard import check_mesh
from .junction_mesh import CornersUnfit, junction_as_patch, junction_plan, mesh_junction, mesh_patch, run_members
from .layers import Toward, layer_counts
from .mesh import QuadMesh
from .node_search import neighbourhood, raise_worst_on_edges
from .options import MeshOptions
from .pieces import mesh_pieces
from .planar import norms, turn_degrees
from .quality import scaled_jacobian
from .reflex_corners import split_reflex_corners
from .sides import StripSides, find_ends, loop_is_counter_clockwise, sides_from_loop
from .sizing import SizeLike, as_size_field
from .smoothing import smooth_interior, smoothing_quality
from .strip import check_not_inverted, lengths_at
from .wires import Wires

__all__ = ["mesh_branching", "face_decomposition", "loop_decomposition"]

_SAMPLES_PER_WIDTH = 3  #: boundary samples across the narrowest arm, for the axis graph
_SEARCHED = 40  #: a piece of more elements than this (a wide patch) has the search run round ...
_WORST = 8  #: ... its this many worst elements only, ...
_ROUNDS = 3  #: ... again while that raises its worst element, this many times at most
_ARM_GOOD = 0.9  #: arm elements beside a piece worse than this ...
_CLEARLY = 0.05  #: ... and by this much than the piece's worst are raised after it, the piece's worst kept
_POOR = 0.7  #: the worst element of the mesh, if below this, is searched round last
_PLANS = 8
"""A junction whose plan leaves inverted elements round it, or its worst element (in or beside it) worse than _FAIR,
is meshed again by its next best plan (and the best mesh kept), up to this many plans in all."""
_FAIR = 0.6
_SAME = 1e-3  #: a next plan whose worst element is the last one's to this: the worst is not the plans' to change, stop
_RAISED_CUTS = 4  #: at most this many cuts raised to the counts of the short arms beside them
_CORNER_SLACK = 0.02  #: ... or one this close to what a sharp corner of the face lets its element be
_STEPPED = 2
"""At one layer, a junction still poor as a patch is meshed as one once more with its cuts at this many segments (its
arms stepping to two layers before it): the loop round it is finer (an uneven cross at one layer, 0.25 -> 0.685)."""
STEP_DEGREES = 45.0
"""An edge beside a cut, in line with it to this many degrees and shorter than :data:`~quadlayer_cad.core.cuts.STEP`
times the cut or times the arm's side beyond it, that runs to a corner of the arm is a step (the end of a wider arm
standing out past the narrower ones it meets): it belongs to the arm's end, with the cut."""



def _polygon(curves: list[Curve], spacing: float) -> np.ndarray:
    """The loop sampled about ``spacing`` apart (n, 2), every vertex a sample, the first not repeated."""
    return np.concatenate([c.point(np.linspace(0.0, 1.0, max(2, int(np.ceil(c.length / spacing))) + 1))[:-1] for c in curves])


def loop_decomposition(curves: list[Curve], hub_ratio: float = WIDE_RATIO) -> Decomposition:
    """:func:`face_decomposition` of a face with no hole, bounded by the loop ``curves``."""
    return face_decomposition([curves], hub_ratio)


def _oriented(loops: list[list[Curve]]) -> list[list[Curve]]:
    """The loops with the face on the left of each: the outer one counter-clockwise, the holes clockwise."""
    return [curves if loop_is_counter_clockwise(curves) == (k == 0) else [c.reversed() for c in curves[::-1]]
            for k, curves in enumerate(loops)]


def face_decomposition(loops: list[list[Curve]], hub_ratio: float = WIDE_RATIO) -> Decomposition:
    """The decomposition at its branch points of the face bounded by ``loops`` (the outer wire's curves, then each
    hole's; in loop order, either way round): sampled coarsely first, then again at a third of the narrowest width
    the first triangulation shows (its shortest edges across); wide pieces are wide against the arms' width (its
    median edge across) times ``hub_ratio``. NotNarrowError where the cuts do not split it into arms."""
    loops = _oriented(loops)
    wires = Wires([CurveChain(curves) for curves in loops])
    spacing = wires.length / 200.0
    polygons = [_polygon(curves, spacing) for curves in loops]
    vertices, triangles = loops_triangulation(polygons)
    starts = np.concatenate([[0], np.cumsum([len(p) for p in polygons])])
    wire_of = np.repeat(np.arange(len(polygons)), np.diff(starts))
    edges = np.concatenate([triangles[:, [0, 1]], triangles[:, [1, 2]], triangles[:, [2, 0]]])
    size = np.diff(starts)[wire_of[edges[:, 0]]]
    apart = np.abs(edges[:, 0] - edges[:, 1])
    across = (wire_of[edges[:, 0]] != wire_of[edges[:, 1]]) | (np.minimum(apart, size - apart) > 1)  # not a boundary segment
    lengths = norms(vertices[edges[:, 0]] - vertices[edges[:, 1]])[across]
    narrowest = float(np.percentile(lengths, 5)) if len(lengths) else spacing
    typical = float(np.median(lengths)) if len(lengths) else spacing  # most edges across span an arm
    if narrowest / _SAMPLES_PER_WIDTH < spacing:
        vertices, triangles = loops_triangulation([_polygon(curves, narrowest / _SAMPLES_PER_WIDTH) for curves in loops])
    return decompose(wires, vertices, triangles, typical, hub_ratio)


def _arm_sides(decomposition: Decomposition, boundary, edges, names: tuple[str, ...], real: int,
               face_name: str) -> tuple[StripSides, list[int | None]]:
    """An arm as a strip: its cuts (one or two) are its ends. Returns the sides and the cut at Π1 and at Π2 (None: a tip)."""
    curves, ids, cut_at = [], [], []
    for part in boundary:
        if isinstance(part, Run):
            members, member_ids = run_members(decomposition, edges, part)
            curves += members
            ids += member_ids
        else:
            start, end = decomposition.cut_points(part.cut)
            cut_at.append((len(curves), part.cut))
            curves.append(PolylineCurve(np.array([end, start])))
            ids.append(real + part.cut)
    if len(cut_at) > 2:
        raise NotNarrowError(f"a piece of the face lies between {len(cut_at)} branch points' cuts; expected arms between at most two")
    cut_ends = [_with_steps(curves, k, decomposition.cut_points(cut)) for k, cut in cut_at]
    if len(cut_at) == 2:
        ends = tuple(cut_ends)
    else:
        found = find_ends(curves, fixed=cut_at[0][0])
        ends = tuple(cut_ends[0] if cut_at[0][0] in run else run
                     for run in (tuple((first + i) % len(curves) for i in range(count)) for first, count in found))
    sides = sides_from_loop(curves, ids, names, ends, face_name)
    if _steps_at_gamma2_only(sides):  # the loop from its other end (Π1 is the end first in it): Γ1 and Γ2 change places
        r, m = min(ends[1]), len(curves)
        sides = sides_from_loop(curves[r:] + curves[:r], ids[r:] + ids[:r], names, tuple(tuple((p - r) % m for p in end) for end in ends),
                                face_name)
    which = []
    for end_edges in (sides.pi1_edges, sides.pi2_edges):
        cut = [e - real for e in end_edges if e >= real]
        which.append(cut[0] if cut else None)
    return sides, which


def _steps_at_gamma2_only(sides: StripSides) -> bool:
    """Whether the arm's ends have steps beside their cuts (:func:`_with_steps`) at their Γ2 corners and none at their
    Γ1 corners. The layer transition an end column with a step needs is drawn in the band at Γ2 of the column before
    it (:mod:`~quadlayer_cad.core.layers`), which a step at Γ2 squeezes (a sliver or a 0.75 element where the other
    way round gives 0.87)."""
    at = set()
    for end in (1, 2):
        _, edges = sides.end_members(end)
        cut = sides.is_cut(edges)
        if cut.any() and not cut.all():
            at |= ({1} if not cut[0] else set()) | ({2} if not cut[-1] else set())
    return at == {2}


def _end_count(sides: StripSides, end: int, cut_count: int) -> int:
    """The segments of an arm's end column (end 1 or 2) whose cut takes ``cut_count``: as many, and on each step
    beside the cut (:func:`_with_steps`) as many as its length takes at the cut's spacing, at least one (a step of
    two edges joined smoothly, a fillet's rest and a shoulder, is one: only corners need nodes)."""
    members, edges = sides.end_members(end)
    lengths = np.array([c.length for c in members])
    cut = sides.is_cut(edges)
    tangents = np.array([c.ends()[1] for c in members])  # (k, 2, 2)
    corner = np.abs(turn_degrees(tangents[:-1, 1], tangents[1:, 0])) >= CORNER_DEGREES
    piece = np.concatenate([[0], np.cumsum(corner | cut[:-1] | cut[1:])])  # members between corners and cuts: one piece
    steps = np.bincount(piece[~cut], weights=lengths[~cut], minlength=piece[-1] + 1)[np.unique(piece[~cut])]
    spacing = lengths[cut].sum() / cut_count
    return cut_count + int(np.maximum(np.round(steps / spacing), 1).sum())


def _beside_steps(sides: StripSides, end: int, natural: int) -> int:
    """The count of an arm's cut at its end (1 or 2) that gives the end column, with the steps beside the cut
    (:func:`_end_count`), just the ``natural`` count the layers ask for: where the end has a step, the arm's layers then
    run on to it with no transition (a fin drawn as a rectangle standing on a bar's side, its base corner poking out:
    0.964 at four layers, 0.866 with the template the cut's natural count needed). ``natural`` where the end has no
    step, or where no count gives the end column just that many (a long step: a crack 7° wide beside a Y's thin arm,
    whose cut at one segment left its end column two for three layers, 0.865 -> 0.805)."""
    for count in range(natural, 0, -1):
        if _end_count(sides, end, count) == natural:
            return count
    return natural


def _on_segment(points: np.ndarray, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Which of ``points`` (n, 2) lie on the segment from a to b (to 1e-9 of its length): (n,) bool."""
    d = b - a
    f = np.clip((points - a) @ d / (d @ d), 0.0, 1.0)
    return norms(points - (a + f[:, None] * d)) <= 1e-9 * float(norms(d))


def _with_steps(curves: list[Curve], k: int, cut: np.ndarray) -> tuple[int, ...]:
    """The loop positions of the arm's end at the cut at loop position k (its ends ``cut`` (2, 2)): the cut, and a
    step either side of it if there is one: an edge in line with the cut, ending in the arm's corner, short beside the
    cut or beside the arm's side beyond that corner (a thick foot's shoulders under two thin lips); or, where the cut
    starts in a fillet's middle, the rest of the fillet and the edge it runs smoothly into, in line with the cut from
    there to the corner (those shoulders under filleted crotches)."""
    m, length = len(curves), float(norms(cut[1] - cut[0]))

    def turn(a: int, b: int) -> float:  # at the vertex where the curve at loop position a runs into the next, b
        return abs(float(turn_degrees(curves[a % m].ends()[1][1][None], curves[b % m].ends()[1][0][None])[0]))

    def short(pieces: list[int], beyond: int) -> bool:  # (beside the whole end, or the side beyond the corner)
        step_length = sum(curves[i % m].length for i in pieces)
        return step_length < STEP * max(length + step_length, curves[beyond % m].length)

    def step(side: int) -> list[int]:  # the curves of the step before the cut (side -1) or after it (+1), nearest first
        first, second = k + side, k + 2 * side
        joint = lambda i: turn(i, i + 1) if side > 0 else turn(i - 1, i)  # noqa: E731  (the vertex beyond curve i)
        inside = turn(k, first) if side > 0 else turn(first, k)
        if joint(first) >= CORNER_DEGREES:
            return [first] if short([first], first + side) and inside <= STEP_DEGREES else []
        if joint(second) < CORNER_DEGREES or not short([first, second], second + side):
            return []
        end = 1 if side > 0 else 0  # the cut's end beside the step
        cut_vertex, along = curves[k % m].ends()[0][end], curves[k % m].ends()[1][end]  # the fillet's middle, the cut's tangent there
        corner = curves[second % m].ends()[0][end]
        chord = (corner - cut_vertex) * side  # from the step's far corner to the cut, or on from the cut to it, as the loop runs
        return [first, second] if abs(float(turn_degrees(chord[None], along[None])[0])) <= STEP_DEGREES else []

    end = [k]
    for side in (-1, 1):
        pieces = step(side)
        if pieces and m - len(end) - len(pieces) >= 3:  # (the rest must still be two sides and an end)
            end = [k + side * j for j in range(len(pieces), 0, -1)] + end if side < 0 else end + pieces
    return tuple(i % m for i in end)


def _narrow_arm(decomposition: Decomposition, boundary, edges, names, real: int, face_name: str):
    """:func:`_arm_sides` of an arm; NotNarrowError saying where if the piece is not a strip."""
    try:
        return _arm_sides(decomposition, boundary, edges, names, real, face_name)
    except (NotNarrowError, OptionError) as exc:
        cut = next(part.cut for part in boundary if isinstance(part, Crossing))
        (x0, y0), (x1, y1) = decomposition.cut_points(cut)
        why = "its two cuts touch: no strip runs between them" if isinstance(exc, OptionError) else str(exc)
        kind = TaperedError if isinstance(exc, TaperedError) else NotNarrowError  # (a barb that tapers to a point: told so)
        raise kind(f"the piece of the face beyond the cut from ({x0:.6g}, {y0:.6g}) to ({x1:.6g}, {y1:.6g}) is not a "
                   f"narrow strip ({why}); faces whose pieces between branch points are strips, or wide pieces "
                   "(a hub) with strips leaving them, are meshed") from None


def _natural_count(length: float, options: MeshOptions) -> int:
    """The layers a column of this width gets from the options."""
    return int(layer_counts(np.array([length]), options.width_threshold, options.layers, max(options.max_layers, options.layers))[0])


def mesh_branching(loops: list[list[Curve]], loop_edges: list, edge_names: tuple[str, ...], size: SizeLike,
                   options: MeshOptions = MeshOptions(), face_name: str = "FACE",
                   decomposition: Decomposition | None = None) -> QuadMesh:
    """The all-quad mesh of the face bounded by ``loops`` (the outer wire's curves, then each hole's, in loop order,
    each running along its loop; ``loop_edges[w][k]`` is curve k of loop w's index into ``edge_names``), which
    branches; checked against the face (the guard). ``decomposition``: :func:`face_decomposition` of the loops, if
    already made."""
    field = as_size_field(size)
    if options.columns is not None:
        raise OptionError(f"columns={options.columns} counts the columns along one strip; a face that branches has several arms: give size= alone")
    if options.toward in (Toward.INNER, Toward.OUTER):
        raise OptionError(f"toward={options.toward.value!r} names a bent strip's {options.toward.value} side; a face that branches has none: "
                          "use toward='gamma1', 'gamma2' or 'both'")
    loop_edges = [list(ids) for ids in loop_edges]
    boundary = FaceBoundary.from_loop(loops[0], loop_edges[0])
    holes = [FaceBoundary.from_loop(curves, ids, hole=True) for curves, ids in zip(loops[1:], loop_edges[1:])]
    oriented = _oriented(loops)
    loop_edges = [ids if curves is original else ids[::-1] for curves, original, ids in zip(oriented, loops, loop_edges)]
    curves, edge_ids = [c for loop in oriented for c in loop], [e for ids in loop_edges for e in ids]
    edges = tuple(tuple(ids) for ids in loop_edges)
    decomposition = with_cuts(face_decomposition(loops, options.hub_ratio) if decomposition is None else decomposition, options.cuts)
    if not decomposition.junctions and not decomposition.patches:
        raise NotNarrowError("the face does not branch; it is meshed as a strip or a ring")
    real = len(edge_names)
    names = edge_names + tuple(f"CUT_B{k}" for k in range(len(decomposition.cuts)))
    arms = [_narrow_arm(decomposition, b, edges, names, real, face_name) for b in decomposition.arms]
    if not arms:
        raise NotNarrowError("the face is wide everywhere: no narrow arm leaves its wide pieces (hub_ratio says how wide a "
                             "piece must be to be one); expected a face whose parts are narrow")
    ranks = [0] * len(decomposition.junctions)  # which plan of each junction: the best, or the next where it did not fit
    best, best_worst, first = None, -np.inf, None  # the best mesh made, its worst element; the best plans' error
    made = {}  # each arm's mesh by its end counts, for the next plans
    junctions: list[int] = []  # the junctions whose next plans are tried
    floors: dict[int, int] = {}  # counts cuts were raised to, where a short arm could not step to its junction's

    def assembled(as_patches: frozenset = frozenset(), even_corners: bool = False) -> QuadMesh:
        while True:
            try:
                return _assembled(decomposition, arms, ranks, field, options, face_name, edge_names, names, edges, edge_ids, curves,
                                  made, as_patches, floors, even_corners)
            except _Short as short:  # the arm's count at the cut taken for the junction's, and the plans made again
                if floors.get(short.cut, 0) >= short.count or len(floors) >= _RAISED_CUTS:
                    raise
                floors[short.cut] = short.count

    for _ in range(_PLANS):
        try:
            mesh = assembled()
        except _Unfit as unfit:
            first, junctions = first or unfit.error, unfit.junctions
        except IndexError:  # (a junction with no next plan: what was made stands)
            if best is None and first is None:
                raise
            break
        except CornersUnfit as unfit:  # no corners of a junction fit its counts: as a patch (below), if nothing was made
            if best is None and first is None:
                first = unfit
                junctions = [j for j, junction in enumerate(decomposition.junctions) if np.array_equal(junction.centre, unfit.centre)]
                break
        except QuadLayerError:  # a next plan that does not mesh (a corner no node of it takes): the one after it
            if best is None and first is None:
                raise
        else:
            quality = scaled_jacobian(mesh.nodes, mesh.quads)
            worst = float(quality.min())
            if best is not None and abs(worst - best_worst) <= _SAME:
                break  # (a next plan that leaves the worst element as it was: it is not the plans' to change)
            if worst > best_worst:
                best, best_worst = mesh, worst
            if best_worst >= _FAIR or _corner_bound(mesh, quality <= worst, [boundary] + holes) <= worst + _CORNER_SLACK:
                break  # (good, or as good as a sharp corner of the face lets its element be: no plan does better)
            junctions = _junctions_at(mesh, decomposition, face_name, quality <= worst)
        if not junctions:
            break
        ranks = [r + (j in junctions) for j, r in enumerate(ranks)]
    if best is not None and best_worst < _FAIR:  # the junctions at the best mesh's worst elements, if poor (not by a sharp corner) ...
        worst_ones = scaled_jacobian(best.nodes, best.quads) <= best_worst
        cornered = _corner_bound(best, worst_ones, [boundary] + holes) <= best_worst + _CORNER_SLACK
        junctions = [] if cornered else _junctions_at(best, decomposition, face_name, worst_ones)
    checked = False
    if junctions and (best is None or best_worst < _FAIR):  # ... or last unfit, each as a patch, where no plan fits them
        tries = [{}] + ([{k: _STEPPED for j in junctions for k in decomposition.junctions[j].cuts}] if options.layers == 1 else [])
        for raised in tries:  # (then, at one layer and still poor, with the arms stepping to two before them: a finer loop)
            if raised and best is not None and best_worst >= _FAIR:
                continue
            saved = dict(floors)
            floors.update({k: max(v, floors.get(k, 0)) for k, v in raised.items()})
            try:
                mesh = assembled(frozenset(junctions))
                worst = float(scaled_jacobian(mesh.nodes, mesh.quads).min())
                if best is None or worst > best_worst:
                    check_mesh(mesh.nodes, mesh.quads, mesh.node_edge, mesh.node_parameter, boundary, edge_names, holes)
                    best, best_worst, checked = mesh, worst, True  # (checked: kept only where it passes)
            except (_Unfit, QuadLayerError, ValueError):
                pass  # (the plans' mesh stands, or their error; ValueError: a loop triangle cannot take as a polygon)
            finally:
                floors.clear()
                floors.update(saved)
    if decomposition.patches and not decomposition.junctions and (best is None or best_worst < _FAIR):
        try:  # a wide patch's sharp corners in its triangles' sides' middles (a lip leaving a block at a slant past a short flat)
            mesh = assembled(even_corners=True)
            worst = float(scaled_jacobian(mesh.nodes, mesh.quads).min())
            if best is None or worst > best_worst:
                check_mesh(mesh.nodes, mesh.quads, mesh.node_edge, mesh.node_parameter, boundary, edge_names, holes)
                best, best_worst, checked = mesh, worst, True
        except (_Unfit, QuadLayerError, ValueError):
            pass
    if best is None:
        raise first
    if not checked:
        check_mesh(best.nodes, best.quads, best.node_edge, best.node_parameter, boundary, edge_names, holes)
    split = _with_reflex_corners_split(best, dict(zip(edge_ids, curves))) if options.smooth else None
    if split is not None:
        try:
            check_mesh(split.nodes, split.quads, split.node_edge, split.node_parameter, boundary, edge_names, holes)
            return split
        except QuadLayerError:
            pass  # (the mesh without the split stands)
    return best


def _with_reflex_corners_split(mesh: QuadMesh, edge_curve: dict) -> QuadMesh | None:
    """``mesh`` with the tips of crack-like notches given three elements (:func:`~quadlayer_cad.core.reflex_corners.split_reflex_corners`),
    those and their neighbours searched (boundary nodes sliding on ``edge_curve[edge]``), if that raises its worst
    element; else None. (Done once, on the best of the plans' meshes: the plans are chosen as they were.)"""
    split, pieces, touched = split_reflex_corners(mesh, dict(mesh.piece_sets))
    if not len(touched):
        return None
    nodes, parameters = raise_worst_on_edges(split.nodes, split.quads, neighbourhood(split.quads, touched), split.node_edge,
                                             split.node_parameter, edge_curve)
    if scaled_jacobian(nodes, split.quads).min() <= scaled_jacobian(mesh.nodes, mesh.quads).min():
        return None
    return replace(split, nodes=nodes, node_parameter=parameters, piece_sets=pieces)


def _corner_bound(mesh: QuadMesh, elements: np.ndarray, boundaries: list[FaceBoundary]) -> float:
    """The best scaled Jacobian the face's own convex corners let ``elements`` (M,) bool have: sin of the interior
    angle of the sharpest corner a node of theirs sits on (1 where none does)."""
    points = np.concatenate([b.corner_points.reshape(-1, 2) for b in boundaries])
    angles = 180.0 - np.concatenate([b.turns for b in boundaries])  # interior angles; > 180 at a re-entrant corner
    nodes = mesh.nodes[np.unique(mesh.quads[elements])]
    scale = 1e-9 * float(np.ptp(mesh.nodes, axis=0).max())
    at = (norms(points[:, None] - nodes[None]) <= scale).any(axis=1) & (angles < 90.0)
    return float(np.sin(np.radians(angles[at])).min(initial=1.0))


def _junctions_at(mesh: QuadMesh, decomposition: Decomposition, face_name: str, elements: np.ndarray) -> list[int]:
    """The junctions (indices) whose pieces hold or touch any of ``elements`` (M,) bool; where none does, the one whose
    centre is nearest them (an arm's step to the counts it asks for)."""
    touching = np.unique(mesh.quads[elements])
    near = [j for j in range(len(decomposition.junctions))
            if np.isin(mesh.quads[mesh.piece_sets[f"{face_name}_JUNCTION_{j}"]], touching).any()]
    if near or not decomposition.junctions:
        return near
    centres = np.array([junction.centre for junction in decomposition.junctions])
    return [int(np.argmin(norms(centres - mesh.nodes[touching].mean(axis=0))))]


class _Short(NotNarrowError):
    """An arm too short to step from the count at cut ``cut`` it has (``count``) to the one its junction asks for."""

    def __init__(self, message: str, cut: int, count: int):
        super().__init__(message)
        self.cut, self.count = cut, count


class _Unfit(Exception):
    """The plans of ``junctions`` (indices) left inverted elements round them; ``error`` says where."""

    def __init__(self, junctions: list[int], error: InvertedElementError):
        super().__init__(str(error))
        self.junctions, self.error = junctions, error


def _assembled(decomposition: Decomposition, arms: list, ranks: list[int], field, options: MeshOptions, face_name: str,
               edge_names: tuple[str, ...], names: tuple[str, ...], edges, edge_ids: list[int], curves: list[Curve],
               made: dict, as_patches: frozenset = frozenset(), floors: dict | None = None, even_corners: bool = False) -> QuadMesh:
    """The arms meshed with the counts the junctions' plans (the ``ranks[j]``-th best of junction j) ask for at their
    cuts (or taken from ``made``, by arm and end counts, and kept there), the junctions and patches meshed between
    them (the junctions in ``as_patches`` as patches, :func:`~quadlayer_cad.core.junction_mesh.junction_as_patch`),
    assembled and smoothed: the face's mesh before the guard. Each cut's count is at least ``floors[k]`` where given; with
    ``even_corners`` the wide patches' sharp corners are evened (:func:`~quadlayer_cad.core.junction_mesh.patch_between`).
    _Unfit, naming the junctions at them, where elements are inverted; _Short where an arm ends at a cut with more
    segments than its junction asks for (too short to step down to them)."""
    cuts = decomposition.cuts
    patches = decomposition.patches
    floors = floors or {}
    count = {k: _natural_count(float(norms(np.subtract(*decomposition.cut_points(k)))), options) for k in range(len(cuts))}
    for sides, cuts_at in arms:  # (a cut with a step beside it: the arm's end column as many as the cut alone would have)
        for end, cut in zip((1, 2), cuts_at):
            if cut is not None:
                count[cut] = _beside_steps(sides, end, count[cut])
    count = {k: max(c, floors.get(k, 0)) for k, c in count.items()}
    plans = {j: junction_plan(decomposition, j, edges, count, field, ranks[j]) for j in range(len(decomposition.junctions))
             if j not in as_patches}
    meshes, narrow = [], list(range(len(arms)))
    for a in narrow:
        sides, cuts_at = arms[a]
        counts = tuple(None if cut is None else _end_count(sides, end, count[cut]) for end, cut in zip((1, 2), cuts_at))
        if (a, counts) not in made:
            made[a, counts] = mesh_pieces(sides, find_bends(sides, lengths_at(sides, field)), field, options, counts)
        meshes.append(made[a, counts])
    assembly = Assembly(meshes)
    cut_nodes = {}
    for k, (a, mesh) in enumerate(zip(narrow, meshes)):
        for cut, end_set in zip(arms[a][1], ("PI1", "PI2")):
            if cut is not None:
                ids = mesh.node_sets[end_set] + assembly.offsets[k]
                start, end = decomposition.cut_points(cut)
                ids = ids[_on_segment(assembly.nodes[ids], start, end)]  # (an end with steps has nodes beside the cut)
                cut_nodes[cut] = ids[np.argsort(norms(assembly.nodes[ids] - start))]
    for k, ids in cut_nodes.items():  # an arm too short to step to what its junctions need
        if len(ids) != count[k] + 1:
            (x0, y0), (x1, y1) = decomposition.cut_points(k)
            where = f"the arm beyond the cut from ({x0:.6g}, {y0:.6g}) to ({x1:.6g}, {y1:.6g})"
            if len(ids) - 1 > 2 * count[k] + 2:  # (far more: the arm's end there is not the cut, but a side along it)
                raise NotNarrowError(f"{where} does not end at the cut: {len(ids) - 1} of its elements lie along it where its junction "
                                     f"needs {count[k]} across; the cuts there do not split the face into strips (branches crossing, "
                                     "or a branch ending inside another?)")
            message = (f"{where} is too short to step to the {count[k]} layers its junction needs there (it has {len(ids) - 1}); "
                       "use fewer layers or a smaller size")
            if len(ids) - 1 > count[k]:
                raise _Short(message, k, len(ids) - 1)
            raise NotNarrowError(message)
    first_quad = np.concatenate([[0], np.cumsum([len(m.quads) for m in meshes])])
    pieces = {f"{face_name}_ARM_{a}": np.arange(first_quad[k], first_quad[k + 1]) for k, a in enumerate(narrow)}
    for j in range(len(decomposition.junctions)):
        before = sum(len(q) for q in assembly.quads)
        quads = (junction_as_patch(assembly, decomposition, j, cut_nodes, edges, names, field) if j in as_patches
                 else mesh_junction(assembly, decomposition, j, plans[j], cut_nodes, edges, names))
        assembly.add_quads(quads, 0, np.zeros(len(quads), np.int64))
        pieces[f"{face_name}_JUNCTION_{j}"] = before + np.arange(len(quads))
    for p, patch in enumerate(patches):
        before = sum(len(q) for q in assembly.quads)
        quads = mesh_patch(assembly, decomposition, patch, cut_nodes, edges, names, field, even_corners)
        assembly.add_quads(quads, 0, np.zeros(len(quads), np.int64))
        pieces[f"{face_name}_PATCH_{p}"] = before + np.arange(len(quads))
    mesh = assembly.mesh(meshes, edge_names, (face_name,), False, None)
    nodes, parameters = mesh.nodes, mesh.node_parameter
    if options.smooth:
        junctions = [ids for name, ids in pieces.items() if "_JUNCTION_" in name or "_PATCH_" in name]
        patch_like = {f"{face_name}_JUNCTION_{j}" for j in as_patches}  # (searched as hubs are)
        hubs = ["_PATCH_" in name or name in patch_like for name in pieces if "_JUNCTION_" in name or "_PATCH_" in name]
        nodes, parameters = _smoothed(mesh, junctions, hubs, dict(zip(edge_ids, curves)))
    mesh = replace(mesh, nodes=nodes, node_parameter=parameters, node_sets=_edge_sets(nodes, mesh.node_edge, edge_ids, curves, edge_names),
                   piece_sets=pieces, axis=None, stations=None)
    try:
        check_not_inverted(nodes, mesh.quads, "the elements round a junction do not fit: use a smaller size or fewer layers, "
                                              "or move the cut there (cuts=)")
    except InvertedElementError as exc:
        raise _Unfit(_junctions_at(mesh, decomposition, face_name, scaled_jacobian(nodes, mesh.quads) <= 0), exc) from None
    return mesh


def _edge_sets(nodes: np.ndarray, node_edge: np.ndarray, edge_ids: list[int], curves: list[Curve], edge_names) -> dict:
    """Each edge's node set: the nodes tied back to it and those at its two ends."""
    sets = {}
    scale = 1e-9 * float(np.ptp(nodes, axis=0).max())
    for k, curve in zip(edge_ids, curves):
        ends = curve.ends()[0]
        at_end = (norms(nodes[:, None, :] - ends[None]) <= scale).any(axis=1)
        sets[edge_names[k]] = np.flatnonzero((node_edge == k) | at_end)
    return sets


def _smoothed(mesh: QuadMesh, junctions: list[np.ndarray], hubs: list[bool], edge_curve: dict) -> tuple[np.ndarray, np.ndarray]:
    """The inner nodes smoothed (guarded Laplacian), then the nodes round each junction's elements (a list of
    index arrays) placed by a search that raises the worst element there, those on the boundary sliding along
    their edges (round a wide patch, ``hubs[k]``, the arms' elements held at _ARM_GOOD: a hub's elements are
    allowed to be worse than its arms'); then the arm elements beside a junction that are clearly worse than it raised with its worst
    kept (and, if that moved them, the junction searched once more); last, the mesh's worst element searched
    round if it is poor: nodes (N, 2) and their edge parameters (N,)."""
    nodes = smooth_interior(mesh.nodes, mesh.quads, mesh.node_edge < 0)
    parameters = mesh.node_parameter.copy()

    def search(ids: np.ndarray, raised: np.ndarray | None = None, floor: np.ndarray | None = None) -> None:
        nonlocal nodes, parameters
        nodes, parameters = raise_worst_on_edges(nodes, mesh.quads, ids, mesh.node_edge, parameters, edge_curve, raised, floor)

    def raise_piece(piece: np.ndarray, hub: bool) -> None:
        rounds = 1 if len(piece) <= _SEARCHED else _ROUNDS
        for _ in range(rounds):  # a wide patch: round its worst elements, again while that raises its worst
            elements = piece if rounds == 1 else piece[np.argsort(smoothing_quality(nodes, mesh.quads[piece]))[:_WORST]]
            before = smoothing_quality(nodes, mesh.quads[piece]).min()
            search(neighbourhood(mesh.quads, elements), floor=arm_floor if hub else None)
            if smoothing_quality(nodes, mesh.quads[piece]).min() <= before + 1e-6:
                break

    pieces = np.zeros(len(mesh.quads), bool)
    pieces[np.concatenate(junctions)] = True
    arm_floor = np.where(pieces, np.nan, _ARM_GOOD)  # the arms' elements held at _ARM_GOOD (or their own) while a piece rises
    for piece, hub in zip(junctions, hubs):
        raise_piece(piece, hub)
    for piece, hub in zip(junctions, hubs):  # the arms' elements beside each piece clearly worse than it (a layer step into it), its worst kept
        beside = np.flatnonzero(np.isin(mesh.quads, mesh.quads[piece]).any(axis=1) & ~pieces)
        held = float(smoothing_quality(nodes, mesh.quads[piece]).min())
        poor = beside[smoothing_quality(nodes, mesh.quads[beside]) < min(_ARM_GOOD, held - _CLEARLY)]
        if len(poor):
            settled = nodes
            search(neighbourhood(mesh.quads, poor, rings=1), raised=~pieces, floor=np.where(pieces, held, np.nan))
            if not np.array_equal(nodes, settled):  # the arm moved: the piece may now rise further
                raise_piece(piece, hub)
    quality = smoothing_quality(nodes, mesh.quads)
    worst = int(np.argmin(quality))
    if quality[worst] < _POOR:  # the worst element anywhere (a layer step in an arm), if poor
        search(neighbourhood(mesh.quads, np.array([worst])))
    return nodes, parameters


