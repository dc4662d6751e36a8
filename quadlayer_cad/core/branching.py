"""A branching face meshed piece by piece: arms by the strip pipeline, junctions by templates, one mesh.

:func:`mesh_branching` reads the axis graph of the face's boundary, cuts it at the branch points
(:mod:`quadlayer_cad.core.decomposition`), decides the node counts on every cut at once (each cut
belongs to one junction; an arm steps between the counts at its two ends, so the junctions' small
integer problems are independent: :func:`~quadlayer_cad.core.junctions.y_counts`), meshes each arm
as a strip of its own (its cuts its straight ends, bends and caps as in any strip) and each junction
by its template (:mod:`quadlayer_cad.core.junctions`), puts them together, smooths the inner nodes
(never lowering the worst element) and hands the result to the guard. Every element is in the
element set of its piece: ``<face>_ARM_k``, ``<face>_JUNCTION_j``.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from ..errors import NotNarrowError
from .assembly import Assembly, Rim
from .axis_graph import loops_graph
from .bends import find_bends, side_piece
from .boundary import FaceBoundary
from .curve import Curve, CurveChain, PolylineCurve
from .decomposition import Crossing, Decomposition, Run, crotch_point, decompose, with_cuts
from .guard import check_mesh
from .junctions import T_DEGREES, arm_direction, is_t, t_block, y_block, y_counts
from .layers import layer_counts
from .mesh import QuadMesh
from .node_search import neighbourhood, raise_worst
from .options import MeshOptions
from .patch import quad_patch
from .pieces import mesh_pieces
from .planar import norms
from .sides import StripSides, find_ends, loop_is_counter_clockwise, sides_from_loop
from .sizing import SizeField, SizeLike, Stations, as_size_field
from .smoothing import smooth_interior, smoothing_quality
from .strip import check_not_inverted, lengths_at
from .wires import Wires

__all__ = ["mesh_branching", "face_decomposition", "loop_decomposition"]

_SAMPLES_PER_WIDTH = 3  #: boundary samples across the narrowest arm, for the axis graph
_SEARCHED = 40  #: a piece of more elements than this (a wide patch) has the search run round ...
_WORST = 8  #: ... its this many worst elements only



def _polygon(curves: list[Curve], spacing: float) -> np.ndarray:
    """The loop sampled about ``spacing`` apart (n, 2), every vertex a sample, the first not repeated."""
    return np.concatenate([c.point(np.linspace(0.0, 1.0, max(2, int(np.ceil(c.length / spacing))) + 1))[:-1] for c in curves])


def loop_decomposition(curves: list[Curve]) -> Decomposition:
    """:func:`face_decomposition` of a face with no hole, bounded by the loop ``curves``."""
    return face_decomposition([curves])


def _oriented(loops: list[list[Curve]]) -> list[list[Curve]]:
    """The loops with the face on the left of each: the outer one counter-clockwise, the holes clockwise."""
    return [curves if loop_is_counter_clockwise(curves) == (k == 0) else [c.reversed() for c in curves[::-1]]
            for k, curves in enumerate(loops)]


def face_decomposition(loops: list[list[Curve]]) -> Decomposition:
    """The decomposition at its branch points of the face bounded by ``loops`` (the outer wire's curves, then each
    hole's; in loop order, either way round): sampled coarsely first, then again at a third of the narrowest width
    the first triangulation shows (its shortest edges across); wide pieces are wide against the arms' width (its
    median edge across). NotNarrowError where the cuts do not split it into arms."""
    loops = _oriented(loops)
    wires = Wires([CurveChain(curves) for curves in loops])
    spacing = wires.length / 200.0
    polygons = [_polygon(curves, spacing) for curves in loops]
    graph, vertices, triangles = loops_graph(polygons)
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
        graph, vertices, triangles = loops_graph([_polygon(curves, narrowest / _SAMPLES_PER_WIDTH) for curves in loops])
    return decompose(wires, graph, vertices, triangles, typical)


def _run_members(decomposition: Decomposition, edges, run: Run) -> tuple[list[Curve], list[int]]:
    """The curves along one run of a wire and their edge indices (none for an empty run); ``edges[w]``: the edge
    indices of wire w's members."""
    if abs(run.end - run.start) < 1e-12:
        return [], []
    chain, w, a = decomposition.wires.chain(run.start)
    b = run.end - w
    parts = [(a, b)] if b > a else [(a, 1.0), (0.0, b)]
    curves, ids = [], []
    for lo, hi in parts:
        if hi - lo <= 1e-12:
            continue
        piece, kept = side_piece(chain, edges[w], lo, hi)
        curves += list(piece.curves) if isinstance(piece, CurveChain) else [piece]
        ids += list(kept)
    return curves, ids


def _run_curve(decomposition: Decomposition, edges, run: Run) -> tuple[Curve, tuple[int, ...]] | None:
    curves, ids = _run_members(decomposition, edges, run)
    if not curves:
        return None
    return (CurveChain(curves) if len(curves) > 1 else curves[0]), tuple(ids)


def _arm_sides(decomposition: Decomposition, boundary, edges, names: tuple[str, ...], real: int,
               face_name: str) -> tuple[StripSides, list[int | None]]:
    """An arm as a strip: its cuts (one or two) are its ends. Returns the sides and the cut at Π1 and at Π2 (None: a tip)."""
    curves, ids, cut_at = [], [], []
    for part in boundary:
        if isinstance(part, Run):
            members, member_ids = _run_members(decomposition, edges, part)
            curves += members
            ids += member_ids
        else:
            start, end = decomposition.cut_points(part.cut)
            cut_at.append((len(curves), part.cut))
            curves.append(PolylineCurve(np.array([end, start])))
            ids.append(real + part.cut)
    if len(cut_at) > 2:
        raise NotNarrowError(f"a piece of the face lies between {len(cut_at)} branch points' cuts; expected arms between at most two")
    if len(cut_at) == 2:
        ends = (cut_at[0][0], cut_at[1][0])
    else:
        found = find_ends(curves, fixed=cut_at[0][0])
        ends = tuple(tuple((first + i) % len(curves) for i in range(count)) for first, count in found)
    sides = sides_from_loop(curves, ids, names, ends, face_name)
    which = []
    for end_edges in (sides.pi1_edges, sides.pi2_edges):
        cut = [e - real for e in end_edges if e >= real]
        which.append(cut[0] if len(end_edges) == 1 and cut else None)
    return sides, which


def _narrow_arm(decomposition: Decomposition, boundary, edges, names, real: int, face_name: str):
    """:func:`_arm_sides` of an arm; NotNarrowError saying where if the piece is not a strip."""
    try:
        return _arm_sides(decomposition, boundary, edges, names, real, face_name)
    except NotNarrowError as exc:
        cut = next(part.cut for part in boundary if isinstance(part, Crossing))
        (x0, y0), (x1, y1) = decomposition.cut_points(cut)
        raise NotNarrowError(f"the piece of the face beyond the cut from ({x0:.6g}, {y0:.6g}) to ({x1:.6g}, {y1:.6g}) is not a "
                             f"narrow strip ({exc}); faces whose pieces between branch points are strips, or wide pieces "
                             "(a hub) with strips leaving them, are meshed") from None


def _mesh_patch(assembly: Assembly, decomposition: Decomposition, patch, cut_nodes: dict, edges, names, field: SizeField) -> np.ndarray:
    """Quads of a wide patch (:func:`~quadlayer_cad.core.patch.quad_patch`): its boundary the narrow arms' cuts and the
    loop between them at the element length, one more segment on the longest run where the count is odd."""
    runs = [Run(decomposition.cuts[k].end, decomposition.cuts[nxt].start) for k, nxt in zip(patch.cuts, patch.cuts[1:] + patch.cuts[:1])]
    counts = [_run_count(decomposition, edges, r, field) for r in runs]
    total = sum(len(cut_nodes[k]) - 1 for k in patch.cuts) + sum(counts)
    if total % 2:
        lengths = [0.0 if (made := _run_curve(decomposition, edges, r)) is None else made[0].length for r in runs]
        if max(lengths) == 0.0:
            raise NotNarrowError("a wide piece between arms has an odd number of nodes round it and no free side to even it")
        counts[int(np.argmax(lengths))] += 1
    loop = []
    for k, nxt, run, n in zip(patch.cuts, patch.cuts[1:] + patch.cuts[:1], runs, counts):
        nodes = _run_nodes(assembly, decomposition, run, n, cut_nodes[k][-1], cut_nodes[nxt][0], edges, names)
        loop += [assembly.alias[cut_nodes[k][:-1]], assembly.alias[nodes[:-1]]]
    loop = np.concatenate(loop)
    middle = assembly.nodes[loop].mean(axis=0)[None]
    length = float(field.checked_lengths(Stations(middle, np.array([1.0]), np.zeros(1)))[0])
    return quad_patch(assembly, loop, length)


def _natural_count(length: float, options: MeshOptions) -> int:
    """The layers a column of this width gets from the options."""
    return int(layer_counts(np.array([length]), options.width_threshold, options.layers, max(options.max_layers, options.layers))[0])


def _run_count(decomposition: Decomposition, edges, run: Run, field: SizeField) -> int:
    """Segments on a crotch run: its length over the element length asked for at its middle, at least one."""
    made = _run_curve(decomposition, edges, run)
    if made is None:
        return 0
    curve = made[0]
    middle = curve.point(np.array([0.5]))
    length = float(field.checked_lengths(Stations(middle, np.array([curve.length]), np.zeros(1)))[0])
    return max(1, int(round(curve.length / length)))


def mesh_branching(loops: list[list[Curve]], loop_edges: list, edge_names: tuple[str, ...], size: SizeLike,
                   options: MeshOptions = MeshOptions(), face_name: str = "FACE",
                   decomposition: Decomposition | None = None) -> QuadMesh:
    """The all-quad mesh of the face bounded by ``loops`` (the outer wire's curves, then each hole's, in loop order,
    each running along its loop; ``loop_edges[w][k]`` is curve k of loop w's index into ``edge_names``), which
    branches; checked against the face (the guard). ``decomposition``: :func:`face_decomposition` of the loops, if
    already made."""
    field = as_size_field(size)
    loop_edges = [list(ids) for ids in loop_edges]
    boundary = FaceBoundary.from_loop(loops[0], loop_edges[0])
    holes = [FaceBoundary.from_loop(curves, ids, hole=True) for curves, ids in zip(loops[1:], loop_edges[1:])]
    oriented = _oriented(loops)
    loop_edges = [ids if curves is original else ids[::-1] for curves, original, ids in zip(oriented, loops, loop_edges)]
    curves, edge_ids = [c for loop in oriented for c in loop], [e for ids in loop_edges for e in ids]
    edges = tuple(tuple(ids) for ids in loop_edges)
    decomposition = with_cuts(face_decomposition(loops) if decomposition is None else decomposition, options.cuts)
    if not decomposition.junctions and not decomposition.patches:
        raise NotNarrowError("the face does not branch; it is meshed as a strip or a ring")
    real = len(edge_names)
    cuts = decomposition.cuts
    names = edge_names + tuple(f"CUT_B{k}" for k in range(len(cuts)))
    arms = [_narrow_arm(decomposition, b, edges, names, real, face_name) for b in decomposition.arms]
    patches = decomposition.patches
    count = {k: _natural_count(float(norms(np.subtract(*decomposition.cut_points(k)))), options) for k in range(len(cuts))}
    plans = {j: _junction_plan(decomposition, j, edges, count, field) for j in range(len(decomposition.junctions))}
    meshes, narrow = [], list(range(len(arms)))
    for a in narrow:
        sides, (first, last) = arms[a]
        counts = (None if first is None else count[first], None if last is None else count[last])
        meshes.append(mesh_pieces(sides, find_bends(sides, lengths_at(sides, field)), field, options, counts))
    assembly = Assembly(meshes)
    cut_nodes = {}
    for k, (a, mesh) in enumerate(zip(narrow, meshes)):
        for cut, end_set in zip(arms[a][1], ("PI1", "PI2")):
            if cut is not None:
                ids = mesh.node_sets[end_set] + assembly.offsets[k]
                start = decomposition.cut_points(cut)[0]
                cut_nodes[cut] = ids[np.argsort(norms(assembly.nodes[ids] - start))]
    first_quad = np.concatenate([[0], np.cumsum([len(m.quads) for m in meshes])])
    pieces = {f"{face_name}_ARM_{a}": np.arange(first_quad[k], first_quad[k + 1]) for k, a in enumerate(narrow)}
    for j, plan in plans.items():
        before = sum(len(q) for q in assembly.quads)
        quads = _mesh_junction(assembly, decomposition, j, plan, cut_nodes, edges, names)
        assembly.add_quads(quads, 0, np.zeros(len(quads), np.int64))
        pieces[f"{face_name}_JUNCTION_{j}"] = before + np.arange(len(quads))
    for p, patch in enumerate(patches):
        before = sum(len(q) for q in assembly.quads)
        quads = _mesh_patch(assembly, decomposition, patch, cut_nodes, edges, names, field)
        assembly.add_quads(quads, 0, np.zeros(len(quads), np.int64))
        pieces[f"{face_name}_PATCH_{p}"] = before + np.arange(len(quads))
    mesh = assembly.mesh(meshes, edge_names, (face_name,), False, "")
    nodes, parameters = mesh.nodes, mesh.node_parameter
    if options.smooth:
        junctions = [ids for name, ids in pieces.items() if "_JUNCTION_" in name or "_PATCH_" in name]
        nodes, parameters = _smoothed(mesh, junctions, dict(zip(edge_ids, curves)))
    check_not_inverted(nodes, mesh.quads, "the junction's elements do not fit: use a smaller size or fewer layers")
    mesh = replace(mesh, nodes=nodes, node_parameter=parameters, node_sets=_edge_sets(nodes, mesh.node_edge, edge_ids, curves, edge_names),
                   piece_sets=pieces, axis=None, stations=None)
    check_mesh(mesh.nodes, mesh.quads, mesh.node_edge, mesh.node_parameter, boundary, edge_names, holes)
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


def _smoothed(mesh: QuadMesh, junctions: list[np.ndarray], edge_curve: dict) -> tuple[np.ndarray, np.ndarray]:
    """The inner nodes smoothed (guarded Laplacian), then the nodes round each junction's elements (a list of
    index arrays) placed by a search that raises the worst element there, those on the boundary sliding along
    their edges: nodes (N, 2) and their edge parameters (N,)."""
    nodes = smooth_interior(mesh.nodes, mesh.quads, mesh.node_edge < 0)
    parameters = mesh.node_parameter.copy()
    for elements in junctions:
        if len(elements) > _SEARCHED:  # a wide patch: round its worst elements only
            elements = elements[np.argsort(smoothing_quality(nodes, mesh.quads[elements]))[:_WORST]]
        ids = neighbourhood(mesh.quads, elements)
        curves = [None if mesh.node_edge[i] < 0 else edge_curve[int(mesh.node_edge[i])] for i in ids]
        nodes, s = raise_worst(nodes, mesh.quads, ids, curves)
        for i, curve, u in zip(ids, curves, s):
            if curve is not None:
                parameters[i] = float(curve.native_parameter(np.array([u]))[0])
    return nodes, parameters


def _junction_plan(decomposition: Decomposition, j: int, edges, count: dict, field: SizeField) -> dict:
    """The template of junction j and its counts: the cuts' (in ``count``, raised in place where the template needs
    it) and its crotch runs'."""
    junction = decomposition.junctions[j]
    cuts = list(junction.cuts)
    m = len(cuts)
    runs = [Run(decomposition.cuts[cuts[k]].end, decomposition.cuts[cuts[(k + 1) % m]].start) for k in range(m)]
    directions = np.array([arm_direction(decomposition.cut_points(c)) for c in cuts])
    if m == 4:
        return _cross_plan(decomposition, junction, runs, directions, edges, count, field)
    if m != 3:
        x, y = junction.centre
        raise NotNarrowError(f"{m} arms meet near ({x:.6g}, {y:.6g}); junctions of three arms, and of four as a cross, are meshed")
    stem = is_t(directions)
    if stem is not None:
        a, b = cuts[(stem + 1) % 3], cuts[(stem + 2) % 3]
        count[a] = count[b] = max(count[a], count[b])
        return {"kind": "T", "stem": stem, "runs": runs,
                "run_counts": [_run_count(decomposition, edges, r, field) for r in runs]}
    natural = np.array([_run_count(decomposition, edges, r, field) for r in runs])
    free = np.array([_run_curve(decomposition, edges, r) is not None for r in runs])
    corners = [None if crotch is None else crotch_point(crotch) for crotch in junction.crotches[1:] + junction.crotches[:1]]
    corner_at = ["start" if c is not None and abs(r.start - c) < 1e-12 else "end" if c is not None and abs(r.end - c) < 1e-12 else None
                 for r, c in zip(runs, corners)]
    c, r, split = y_counts(np.array([count[k] for k in cuts]), natural, free, corner_at)
    for k, value in zip(cuts, c):
        count[k] = int(value)
    return {"kind": "Y", "runs": runs, "run_counts": [int(x) for x in r], "split": [int(x) for x in split]}


def _cross_plan(decomposition: Decomposition, junction, runs: list[Run], directions: np.ndarray, edges, count: dict,
                field: SizeField) -> dict:
    """A cross's plan: its four arms in two pairs running on into each other, a mapped patch whose sides are the
    cuts (each with the crotch run after it); opposite sides made equal by stepping the arm with fewer."""
    cuts = list(junction.cuts)
    opposite = [float(np.degrees(np.arccos(np.clip(directions[k] @ directions[k + 2], -1.0, 1.0)))) for k in (0, 1)]
    if min(opposite) < T_DEGREES:
        x, y = junction.centre
        raise NotNarrowError(f"four arms meet near ({x:.6g}, {y:.6g}) but not as a cross (two pairs running on into each other, "
                             f"within {180 - T_DEGREES:g}° of straight); their directions are {_degrees(directions)}°")
    run_counts = [_run_count(decomposition, edges, r, field) for r in runs]
    for k in (0, 1):
        a, b = cuts[k], cuts[k + 2]
        total = max(count[a] + run_counts[k], count[b] + run_counts[k + 2])
        count[a], count[b] = total - run_counts[k], total - run_counts[k + 2]
    return {"kind": "X", "runs": runs, "run_counts": run_counts}


def _degrees(directions: np.ndarray) -> list[float]:
    """The directions (k, 2) as angles in degrees from the x axis, for messages."""
    return np.round(np.degrees(np.arctan2(directions[:, 1], directions[:, 0])), 1).tolist()


def _run_nodes(assembly: Assembly, decomposition: Decomposition, run: Run, segments: int, first: int, last: int,
               edges, names, u: np.ndarray | None = None) -> np.ndarray:
    """Node indices along a crotch or bar run from node ``first`` to node ``last``: ``segments`` even segments (or at
    parameters ``u``), the inner nodes new and tied back; for an empty run, ``first`` aliased to ``last``'s node."""
    made = _run_curve(decomposition, edges, run)
    if made is None:
        assembly.alias[assembly.alias == first] = assembly.alias[last]
        return np.array([last])
    curve, ids = made
    u = np.linspace(0.0, 1.0, segments + 1) if u is None else u
    inner = assembly.rim_nodes(Rim(curve, ids, names, "JUNCTION_RIM"), u[1:-1])
    return np.concatenate([[first], inner, [last]])


def _mesh_junction(assembly: Assembly, decomposition: Decomposition, j: int, plan: dict, cut_nodes: dict, edges, names) -> np.ndarray:
    """Quads of junction j by its plan's template."""
    cuts = list(decomposition.junctions[j].cuts)
    runs = plan["runs"]
    along = [cut_nodes[k] for k in cuts]  # each from the cut's start to its end
    if plan["kind"] == "T":
        s = plan["stem"]
        a, b = (s + 1) % 3, (s + 2) % 3
        before = _run_nodes(assembly, decomposition, runs[b], plan["run_counts"][b], along[b][-1], along[s][0], edges, names)
        after = _run_nodes(assembly, decomposition, runs[s], plan["run_counts"][s], along[s][-1], along[a][0], edges, names)
        stem_side = np.concatenate([before, along[s][1:-1], after])
        stem_side = assembly.alias[stem_side]
        curve = _run_curve(decomposition, edges, runs[a])[0]
        u = curve.locate(assembly.nodes[stem_side[::-1]])
        u[0], u[-1] = 0.0, 1.0
        u = np.maximum.accumulate(u)
        if (np.diff(u) <= 1e-9).any():
            u = np.linspace(0.0, 1.0, len(u))
        bottom = _run_nodes(assembly, decomposition, runs[a], len(u) - 1, along[a][-1], along[b][0], edges, names, u)
        return t_block(assembly, stem_side, assembly.alias[along[a]], bottom, assembly.alias[along[b]])
    if plan["kind"] == "X":
        sides = []
        for k in range(4):
            run = _run_nodes(assembly, decomposition, runs[k], plan["run_counts"][k], along[k][-1], along[(k + 1) % 4][0], edges, names)
            sides.append(np.concatenate([along[k][:-1], run]))
        sides = [assembly.alias[side] for side in sides]
        return assembly.patch(sides[0], sides[1], sides[2][::-1], sides[3][::-1])
    sides = []
    corner_runs = []
    for k in range(3):
        segments, split = plan["run_counts"][k], plan["split"][k]
        nodes = _run_nodes(assembly, decomposition, runs[k], segments, along[k][-1], along[(k + 1) % 3][0], edges, names)
        corner_runs.append((assembly.alias[nodes], split if len(nodes) > 1 else 0))
    for k in range(3):
        run_in, split_in = corner_runs[k - 1]
        run_out, split_out = corner_runs[k]
        side = np.concatenate([run_in[split_in:], assembly.alias[along[k][1:-1]], run_out[: split_out + 1]])
        sides.append(assembly.alias[side])
    return y_block(assembly, sides)
