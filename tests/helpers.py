"""Checks shared by the tests: conformity, nodes on CAD edges, element lengths, model loading."""

from __future__ import annotations

import runpy
from contextlib import contextmanager
from functools import lru_cache
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
MODEL_NAMES = ("tire", "hat", "wavy", "hem", "letter_m", "widening", "bracket", "purlin", "tube", "seal_bulb", "t_joint", "stiffened_panel",
               "y_seal", "hook", "weatherstrip", "spiral_wheel")


@lru_cache(maxsize=None)
def load_model(name: str) -> dict:
    """The namespace of models/<name>.py (face, MIN_WIDTH, SIZE, model)."""
    return runpy.run_path(str(ROOT / "models" / f"{name}.py"), run_name="model_under_test")


def edge_use(quads: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Unique undirected edges (E, 2) of quads (M, 4) and how many quads use each (E,)."""
    edges = np.concatenate([quads[:, [i, (i + 1) % 4]] for i in range(4)])
    unique, counts = np.unique(np.sort(edges, axis=1), axis=0, return_counts=True)
    return unique, counts


def assert_conforming(mesh) -> None:
    """Each interior edge in exactly two quads; boundary edges form closed loops of boundary nodes (for a strip or
    ring, each along one side; the edges of a branching face are checked by :func:`coverage_problems`)."""
    edges, counts = edge_use(mesh.quads)
    assert counts.max() <= 2, "an edge is shared by more than two quads"
    boundary = edges[counts == 1]
    assert np.all(mesh.node_edge[boundary] >= 0), "a boundary edge has a node that is not on the boundary"
    common = np.zeros(len(boundary), bool)  # both ends of a boundary edge lie on one side of the face
    sides = [side for side in ("GAMMA1", "GAMMA2", "PI1", "PI2") if side in mesh.node_sets]  # a ring has no ends
    if not sides:  # a branching face
        common[:] = True
    for name in sides:
        members = np.zeros(len(mesh.nodes), bool)
        members[mesh.node_sets[name]] = True
        common |= members[boundary[:, 0]] & members[boundary[:, 1]]
    assert np.all(common), "a boundary edge of the mesh does not run along one side of the face"
    degree = np.bincount(boundary.ravel(), minlength=len(mesh.nodes))
    on_loop = degree > 0
    assert np.all(degree[on_loop] == 2), "the boundary edges do not form a simple loop"
    used = np.unique(mesh.quads)
    assert len(used) == len(mesh.nodes), "some nodes belong to no quad"
    rounded = np.round(mesh.nodes / (np.ptp(mesh.nodes) + 1e-300), 12)
    assert len(np.unique(rounded, axis=0)) == len(mesh.nodes), "two nodes coincide"


def assert_counter_clockwise(mesh) -> None:
    from quadlayer_cad.core.quality import signed_area

    assert np.all(signed_area(mesh.nodes, mesh.quads) > 0)


def widthwise_edge_midpoints(mesh) -> tuple[np.ndarray, np.ndarray]:
    """For each quad, the midpoints (M, 2) of its two edges that join Γ1 to Γ2."""
    return mesh.widthwise_midpoints()


def element_lengths(mesh) -> np.ndarray:
    """Element length along the axis (M,): distance between the midpoints of the widthwise edges."""
    return mesh.element_lengths()


def cad_edge_distances(mesh, face) -> np.ndarray:
    """Distance (N,) from every boundary node to the CAD edge it is tagged with, by OCC."""
    import quadlayer_cad as ql
    from quadlayer_cad.cad.occ import vertex_distance

    edges = ql.face_edges(face)
    out = np.full(len(mesh.nodes), np.nan)
    for k, edge in enumerate(edges):
        ids = np.flatnonzero(mesh.node_edge == k)
        if len(ids):
            out[ids] = vertex_distance(edge, mesh.nodes[ids], _face_z(face))
    for k, edge in enumerate(edges):  # corners: also on the end edges
        name = mesh.edge_names[k]
        ids = mesh.node_sets[name]
        d = vertex_distance(edge, mesh.nodes[ids], _face_z(face))
        out[ids] = np.fmax(np.nan_to_num(out[ids], nan=0.0), d)
    return out


def _face_z(face) -> float:
    from OCP.BRepAdaptor import BRepAdaptor_Surface

    from quadlayer_cad.cad.face import to_topods_face

    return BRepAdaptor_Surface(to_topods_face(face)).Plane().Location().Z()


def model_size(face) -> float:
    """The diagonal of the face's bounding box."""
    from OCP.Bnd import Bnd_Box
    from OCP.BRepBndLib import BRepBndLib

    from quadlayer_cad.cad.face import to_topods_face

    box = Bnd_Box()
    BRepBndLib.Add_s(to_topods_face(face), box)
    x0, y0, z0, x1, y1, z1 = box.Get()
    return float(np.hypot(x1 - x0, y1 - y0))


def exact_face_area(face) -> float:
    """Face area by BRepGProp with a precision target (build123d's Face.area can be off on B-splines)."""
    from OCP.BRepGProp import BRepGProp
    from OCP.GProp import GProp_GProps

    from quadlayer_cad.cad.face import to_topods_face

    props = GProp_GProps()
    BRepGProp.SurfaceProperties_s(to_topods_face(face), props, 1e-9)
    return props.Mass()


def mesh_area(mesh) -> float:
    from quadlayer_cad.core.quality import signed_area

    return float(signed_area(mesh.nodes, mesh.quads).sum())


def straight_strip(length: float = 20.0, width: float = 1.0, n: int = 50) -> tuple[np.ndarray, np.ndarray]:
    """Γ1 (top) and Γ2 (bottom) of a straight strip as polylines (n, 2)."""
    x = np.linspace(0.0, length, n)
    return np.column_stack([x, np.full(n, width)]), np.column_stack([x, np.zeros(n)])


def sine_strip(length: float = 40.0, width: float = 1.0, amplitude: float = 3.0, wavelength: float = 20.0, n: int = 400):
    """Γ1 and Γ2 offset ±width/2 from a sine centerline, as B-spline curves."""
    from quadlayer_cad.core.bspline import BSplineCurve

    x = np.linspace(0.0, length, n)
    c = np.column_stack([x, amplitude * np.sin(2 * np.pi * x / wavelength)])
    d = np.column_stack([np.ones(n), amplitude * 2 * np.pi / wavelength * np.cos(2 * np.pi * x / wavelength)])
    normal = np.column_stack([-d[:, 1], d[:, 0]]) / np.linalg.norm(d, axis=1)[:, None]
    return BSplineCurve.interpolate(c + width / 2 * normal), BSplineCurve.interpolate(c - width / 2 * normal)


def _local_face(face):
    """The face as the mesh sees it: moved into the XY plane by its own plane's frame (a face drawn on
    Plane.XZ is meshed in its sketch coordinates, ``mesh.frame`` takes them back)."""
    from quadlayer_cad.cad.face import face_in_plane

    return face_in_plane(face)[0]


def _wire_samples(face, edges, samples: int, total_length: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """One wire of the face (its ``edges`` in order) sampled by OCC: points (K, 2), the index (m,) of each CAD
    vertex among them, and the turn in degrees (m,) there, from OCC's own tangents."""
    from OCP.BRepAdaptor import BRepAdaptor_Curve
    from OCP.GCPnts import GCPnts_AbscissaPoint
    from OCP.gp import gp_Pnt, gp_Vec
    from OCP.TopAbs import TopAbs_REVERSED

    pieces, vertex, tangents = [], [], []
    for edge in edges:
        curve = BRepAdaptor_Curve(edge)
        length = GCPnts_AbscissaPoint.Length_s(curve)
        t = np.linspace(curve.FirstParameter(), curve.LastParameter(), max(20, int(samples * length / total_length)))
        sign = -1.0 if edge.Orientation() == TopAbs_REVERSED else 1.0
        if sign < 0:
            t = t[::-1]
        vertex.append(sum(len(p) for p in pieces))
        pieces.append(np.array([curve.Value(x).Coord()[:2] for x in t])[:-1])
        ends = []
        for x in (t[0], t[-1]):
            point, d = gp_Pnt(), gp_Vec()
            curve.D1(x, point, d)
            ends.append(sign * np.array(d.Coord()[:2]))
        tangents.append(ends)
    tangents = np.array(tangents)  # (m, 2, 2): each edge's tangent at its start and end, along the wire
    into, out = np.roll(tangents[:, 1], 1, axis=0), tangents[:, 0]
    turn = np.degrees(np.abs(np.arctan2(into[:, 0] * out[:, 1] - into[:, 1] * out[:, 0], np.einsum("ij,ij->i", into, out))))
    return np.concatenate(pieces), np.array(vertex), turn


def _dense_wires(face, samples: int = 4_000) -> list[tuple[np.ndarray, np.ndarray, np.ndarray]]:
    """Each wire of the face (the outer one first, then the holes) as :func:`_wire_samples` gives it, about
    ``samples`` points in all, shared out by length (20 at least an edge: the sagittas stay far below the
    area tolerance), running with the face on its left: the outer wire counter-clockwise, a hole clockwise."""
    from OCP.BRepAdaptor import BRepAdaptor_Curve
    from OCP.GCPnts import GCPnts_AbscissaPoint

    from quadlayer_cad.cad.occ import wire_edges_of

    topods = _local_face(face)
    wires = wire_edges_of(topods)
    total = sum(GCPnts_AbscissaPoint.Length_s(BRepAdaptor_Curve(e)) for w in wires for e in w)
    out = []
    for k, edges in enumerate(wires):
        points, vertex, turn = _wire_samples(face, edges, samples, total)
        if (_polygon_area(points) < 0) == (k == 0):
            points, vertex = points[::-1].copy(), (len(points) - 1 - vertex) % len(points)
        out.append((points, vertex, turn))
    return out


def _polygon_area(p: np.ndarray) -> float:
    return 0.5 * float(np.sum(p[:, 0] * np.roll(p[:, 1], -1) - np.roll(p[:, 0], -1) * p[:, 1]))


def _wire_distances(face, points: np.ndarray) -> np.ndarray:
    """Distances (n,) from points (n, 2) to the face's boundary (all its wires), by OCC (in the face's plane)."""
    from OCP.BRepAdaptor import BRepAdaptor_Surface
    from OCP.BRepBuilderAPI import BRepBuilderAPI_MakeVertex
    from OCP.BRepExtrema import BRepExtrema_DistShapeShape
    from OCP.gp import gp_Pnt
    from OCP.TopAbs import TopAbs_WIRE

    from quadlayer_cad.cad.occ import sub_shapes

    local = _local_face(face)
    wires, z = sub_shapes(local, TopAbs_WIRE), BRepAdaptor_Surface(local).Plane().Location().Z()
    vertex = [BRepBuilderAPI_MakeVertex(gp_Pnt(x, y, z)).Vertex() for x, y in points]
    return np.array([min(BRepExtrema_DistShapeShape(v, w).Value() for w in wires) for v in vertex])


def coverage_problems(mesh, face, corner_degrees: float = 5.0, samples: int = 4_000) -> list[str]:
    """What is wrong with ``mesh`` as a mesh of ``face``, judged without the library's tie-back:
    the boundary sampled by OCC (every wire, holes too; about ``samples`` points), every free element
    edge joining neighbours along its wire, the mesh's area plus the areas between the free edges and
    the boundary equal to the sampled boundary's to 1e-6, every vertex turning by ``corner_degrees`` or
    more a node, no element below 0.05. [] if none. The sampled boundary's sagittas stay far below the
    area tolerance on most faces; where many small arcs make them reach it, the area is judged again on
    a boundary sampled eight times as finely before it counts as a problem."""
    problems = _coverage_problems(mesh, face, corner_degrees, samples)
    if problems and all(p.startswith("mesh area") for p in problems) and samples < 32_000:
        return coverage_problems(mesh, face, corner_degrees, 8 * samples)
    return problems


def _coverage_problems(mesh, face, corner_degrees: float, samples: int) -> list[str]:
    from quadlayer_cad.core.quality import scaled_jacobian, signed_area

    wires = _dense_wires(face, samples)
    problems = []
    edges, counts = edge_use(mesh.quads)
    if counts.max() > 2:
        problems.append("an edge is shared by more than two quads")
    directed = np.concatenate([mesh.quads[:, [i, (i + 1) % 4]] for i in range(4)])
    n = len(mesh.nodes)
    key = np.sort(directed, axis=1) @ np.array([n, 1])
    free = directed[np.isin(key, edges[counts == 1] @ np.array([n, 1]))]
    ids = np.unique(free)
    scale = float(np.ptp(wires[0][0], axis=0).max())
    off = _wire_distances(face, mesh.nodes[ids])
    if off.max() > 1e-9 * scale:
        problems.append(f"a boundary node is {off.max():.3g} off the boundary")
    placed = [_on_wire(mesh.nodes[ids], loop) for loop, _, _ in wires]  # (gap, arc position) of each node on each wire
    wire_of = np.argmin(np.array([gap for gap, _ in placed]), axis=0)
    following = dict(free.tolist())
    chords = 0.0
    for w, (loop, vertex, turn) in enumerate(wires):
        arc = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.roll(loop, -1, axis=0) - loop, axis=1))])
        mine = wire_of == w
        sigma = dict(zip(ids[mine].tolist(), placed[w][1][mine].tolist()))
        order = sorted(sigma, key=sigma.get)
        if not order:
            problems.append(f"no element edge lies on wire {w} of the face")
            continue
        for k, i in enumerate(order):
            if following.get(i) != order[(k + 1) % len(order)]:
                problems.append(f"no element edge covers the boundary after {mesh.nodes[i]}")
                break
        for i in order:
            j = following.get(i)
            if j is None or j not in sigma:
                continue
            s0, s1 = sigma[i], sigma[j] if sigma[j] > sigma[i] else sigma[j] + arc[-1]
            between = [loop[m % len(loop)] for m in range(2 * len(loop)) if s0 < arc[m % len(loop)] + arc[-1] * (m >= len(loop)) < s1]
            chords += _polygon_area(np.array([mesh.nodes[i], *between, mesh.nodes[j]]))
        for p in loop[vertex[turn >= corner_degrees]]:
            if np.linalg.norm(mesh.nodes - p, axis=1).min() > 1e-7 * scale:
                problems.append(f"the corner at {p} is not a node")
                break
    total = float(signed_area(mesh.nodes, mesh.quads).sum()) + chords
    area = sum(_polygon_area(loop) for loop, _, _ in wires)
    if abs(total - area) > 1e-6 * abs(area):
        problems.append(f"mesh area + chord areas {total:.9g}, boundary area {area:.9g}")
    if scaled_jacobian(mesh.nodes, mesh.quads).min() < 0.05:
        problems.append(f"an element has scaled Jacobian {scaled_jacobian(mesh.nodes, mesh.quads).min():.3g}")
    return problems


def boundary_turns(mesh, face, samples: int = 4_000) -> np.ndarray:
    """How far the face's boundary turns, in degrees (M,), between the two nodes of each element's free edge (the most
    of its free edges; 0 for an element with none): the boundary sampled by OCC, its headings summed between the nodes'
    places on it, not at them (signed: a wiggle that ends as it began counts as none)."""
    edges, counts = edge_use(mesh.quads)
    n = len(mesh.nodes)
    free_key = edges[counts == 1] @ np.array([n, 1])
    turns = np.zeros(len(mesh.quads))
    for loop, _, _ in _dense_wires(face, samples):
        step = np.roll(loop, -1, axis=0) - loop
        heading = np.arctan2(step[:, 1], step[:, 0])
        turn_at = np.angle(np.exp(1j * (heading - np.roll(heading, 1))))  # the turn at each sample, into its segment
        arc = np.concatenate([[0.0], np.cumsum(np.linalg.norm(step, axis=1))])
        total = np.concatenate([[0.0], np.cumsum(turn_at)])  # turned before sample m: total[m]
        twice_arc, twice_total = np.concatenate([arc, arc[1:] + arc[-1]]), np.concatenate([total, total[-1] + total[1:]])  # (round it twice)
        for i in range(4):
            a, b = mesh.quads[:, i], mesh.quads[:, (i + 1) % 4]
            free = np.isin(np.sort(np.stack([a, b], 1), axis=1) @ np.array([n, 1]), free_key)
            gap_a, s_a = _on_wire(mesh.nodes[a[free]], loop)
            gap_b, s_b = _on_wire(mesh.nodes[b[free]], loop)
            on = (gap_a < 1e-6 * arc[-1]) & (gap_b < 1e-6 * arc[-1])
            lo, hi = np.minimum(s_a, s_b), np.maximum(s_a, s_b)
            lo, hi = np.where(hi - lo > 0.5 * arc[-1], hi, lo), np.where(hi - lo > 0.5 * arc[-1], lo + arc[-1], hi)
            lo, hi = lo + 1e-9 * arc[-1], hi - 1e-9 * arc[-1]  # (the turns at the nodes themselves, a face corner, not)
            k_lo = np.searchsorted(arc, lo, side="right")
            k_hi = np.searchsorted(twice_arc, hi, side="left")
            turned = np.abs(twice_total[np.minimum(k_hi, len(twice_total) - 1)] - twice_total[k_lo])
            ids = np.flatnonzero(free)[on]
            turns[ids] = np.maximum(turns[ids], np.degrees(turned[on]))
    return turns


def _on_wire(nodes: np.ndarray, loop: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Distance (n,) from each of nodes (n, 2) to the closed polygon loop (K, 2), and its arc-length position
    there (the closest point on the two segments at the nearest vertex)."""
    from scipy.spatial import cKDTree

    k = len(loop)
    arc = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.roll(loop, -1, axis=0) - loop, axis=1))])
    _, near = cKDTree(loop).query(nodes, k=min(4, k))
    segments = np.concatenate([near, (near - 1) % k], axis=1)  # (n, 8): the segments next to the nearest vertices
    a, b = loop[segments], loop[(segments + 1) % k]
    ab = b - a
    t = np.clip(np.einsum("nkj,nkj->nk", nodes[:, None] - a, ab) / np.einsum("nkj,nkj->nk", ab, ab), 0, 1)
    gap = np.linalg.norm(a + t[..., None] * ab - nodes[:, None], axis=2)
    best = gap.argmin(axis=1)
    rows = np.arange(len(nodes))
    seg = segments[rows, best]
    return gap[rows, best], arc[seg] + t[rows, best] * np.linalg.norm(ab[rows, best], axis=1)


@contextmanager
def opened_in_gmsh(path):
    """gmsh with the mesh file ``path`` open, and its named physical groups (name -> (dim, tag)); finalized after."""
    import gmsh

    gmsh.initialize(["-noenv"])
    try:
        gmsh.option.setNumber("General.Terminal", 0)
        gmsh.open(str(path))
        yield gmsh, {gmsh.model.getPhysicalName(d, t): (d, t) for d, t in gmsh.model.getPhysicalGroups()}
    finally:
        gmsh.finalize()
