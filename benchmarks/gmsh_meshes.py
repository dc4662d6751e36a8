"""gmsh meshes of a CAD face, made the way a build123d user would: export_brep, then occ.importShapes.

- :func:`gmsh_face_transfinite`: transfinite + recombine, ``across`` elements across, both long
  sides divided into the same number of elements spread over their edges by length;
- :func:`gmsh_face_unstructured`: Mesh.Algorithm = 8 with blossom recombination (``full_quad``
  for the full-quad variant);
- :func:`gmsh_face_quasi_structured`: Mesh.Algorithm = 11, gmsh's quasi-structured quads;
- :func:`gmsh_ring_transfinite`: a ring split into four transfinite patches.

Both return (nodes (N, 2), quads (M, 4) counter-clockwise, triangles left over (int)).
"""

from __future__ import annotations

import os
import tempfile

import numpy as np
from strips import counter_clockwise


def _import_face(face):
    """Start gmsh and import ``face`` through a BREP file; returns the surface tag."""
    import build123d as bd
    import gmsh

    handle, path = tempfile.mkstemp(suffix=".brep")
    os.close(handle)
    try:
        bd.export_brep(face, path)
        gmsh.initialize()
        gmsh.option.setNumber("General.Terminal", 0)
        entities = gmsh.model.occ.importShapes(path)
        gmsh.model.occ.synchronize()
    finally:
        os.unlink(path)
    surfaces = [tag for dim, tag in entities if dim == 2]
    return surfaces[0]


def _mesh_arrays():
    import gmsh

    tags, coords, _ = gmsh.model.mesh.getNodes()
    types, _, connectivity = gmsh.model.mesh.getElements(2)
    index = np.empty(int(tags.max()) + 1, dtype=np.int64)
    index[tags.astype(np.int64)] = np.arange(len(tags))
    nodes = np.asarray(coords).reshape(-1, 3)[:, :2]
    quads = np.zeros((0, 4), np.int64)
    triangles = 0
    for kind, nodes_of in zip(types, connectivity):
        if kind == 3:
            quads = index[np.asarray(nodes_of, dtype=np.int64).reshape(-1, 4)]
        elif kind == 2:
            triangles += len(nodes_of) // 3
    return nodes, counter_clockwise(nodes, quads), triangles


def _curve_sides(sides, curve_tags):
    """Which of Γ1, Γ2, Π1, Π2 (0..3) each gmsh curve lies on, by its midpoint."""
    import gmsh

    curves = [sides.gamma1, sides.gamma2, sides.pi1, sides.pi2]
    where = {}
    for tag in curve_tags:
        lo, hi = gmsh.model.getParametrizationBounds(1, tag)
        x, y, _ = gmsh.model.getValue(1, tag, [0.5 * (lo[0] + hi[0])])
        p = np.array([[x, y]])
        distance = [np.linalg.norm(c.point(c.locate(p)) - p) for c in curves]
        where[tag] = int(np.argmin(distance))
    return where


def gmsh_face_transfinite(face, sides, elements: int, across: int = 1):
    """gmsh transfinite + recombine of ``face`` (whose Γ1, Γ2 are ``sides``) with ``elements`` along."""
    import gmsh

    surface = _import_face(face)
    try:
        curve_tags = [tag for _, tag in gmsh.model.getBoundary([(2, surface)], oriented=False)]
        where = _curve_sides(sides, curve_tags)
        for side in (0, 1):
            tags = [t for t in curve_tags if where[t] == side]
            lengths = np.array([gmsh.model.occ.getMass(1, t) for t in tags])
            share = np.maximum(1, np.round(elements * lengths / lengths.sum()).astype(int))
            share[np.argmax(share)] += elements - share.sum()  # the same total on both sides
            for tag, count in zip(tags, share):
                gmsh.model.mesh.setTransfiniteCurve(tag, int(count) + 1)
        for tag in curve_tags:
            if where[tag] >= 2:
                gmsh.model.mesh.setTransfiniteCurve(tag, across + 1)
        corners = []
        for tag in curve_tags:
            if where[tag] >= 2:
                corners += [abs(t) for _, t in gmsh.model.getBoundary([(1, tag)], oriented=False)]
        gmsh.model.mesh.setTransfiniteSurface(surface, "Left", sorted(set(corners)))
        gmsh.model.mesh.setRecombine(2, surface)
        gmsh.model.mesh.generate(2)
        return _mesh_arrays()
    finally:
        gmsh.finalize()


def _sized(face, size: float, options: dict):
    """gmsh's mesh of ``face`` at element length ``size`` with the ``options`` (name: value), recombined into quads."""
    import gmsh

    _import_face(face)
    try:
        for name, value in {**options, "Mesh.RecombineAll": 1, "Mesh.MeshSizeMin": size, "Mesh.MeshSizeMax": size}.items():
            gmsh.option.setNumber(name, value)
        gmsh.model.mesh.generate(2)
        return _mesh_arrays()
    finally:
        gmsh.finalize()


def gmsh_face_unstructured(face, size: float, full_quad: bool = False):
    """gmsh Frontal-Delaunay for quads (Mesh.Algorithm = 8) with blossom recombination."""
    return _sized(face, size, {"Mesh.Algorithm": 8, "Mesh.RecombinationAlgorithm": 3 if full_quad else 1})


def gmsh_face_quasi_structured(face, size: float):
    """gmsh's quasi-structured quad mesher (Mesh.Algorithm = 11) at element length ``size``."""
    return _sized(face, size, {"Mesh.Algorithm": 11})


def gmsh_min_sj(face, size: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """gmsh's own "minSJ" quality of its unstructured quad mesh, with the nodes and quads it rates."""
    import gmsh

    _import_face(face)
    try:
        gmsh.option.setNumber("Mesh.Algorithm", 8)
        gmsh.option.setNumber("Mesh.RecombineAll", 1)
        gmsh.option.setNumber("Mesh.RecombinationAlgorithm", 3)
        gmsh.option.setNumber("Mesh.MeshSizeMax", size)
        gmsh.model.mesh.generate(2)
        tags, coords, _ = gmsh.model.mesh.getNodes()
        element_tags, nodes_of = gmsh.model.mesh.getElementsByType(3)
        quality = np.asarray(gmsh.model.mesh.getElementQualities(element_tags, "minSJ"))
        index = np.empty(int(tags.max()) + 1, dtype=np.int64)
        index[tags.astype(np.int64)] = np.arange(len(tags))
        nodes = np.asarray(coords).reshape(-1, 3)[:, :2]
        quads = index[np.asarray(nodes_of, dtype=np.int64).reshape(-1, 4)]
        return nodes, counter_clockwise(nodes, quads), quality
    finally:
        gmsh.finalize()


def gmsh_ring_transfinite(face, cuts: np.ndarray, elements: int, across: int = 1):
    """gmsh transfinite + recombine of a ring (a face with one hole), split into four patches by the
    segments ``cuts`` (4, 2, 2) from the outer wire to the inner one, as a gmsh user must: ``elements``
    along the ring in all (shared by the patches by the length of their outer wall), ``across`` across."""
    import gmsh

    surface = _import_face(face)
    try:
        occ = gmsh.model.occ
        ends = [(occ.addPoint(*a, 0.0), occ.addPoint(*b, 0.0)) for a, b in cuts]
        lines = [occ.addLine(p, q) for p, q in ends]
        pieces, _ = occ.fragment([(2, surface)], [(1, line) for line in lines])
        occ.synchronize()
        patches = [tag for dim, tag in pieces if dim == 2]
        outer_ends = {tuple(np.round(a, 9)) for a, _ in cuts}

        def point_xy(tag):
            return tuple(np.round(gmsh.model.getValue(0, tag, [])[:2], 9))

        cut_points = {tuple(np.round(p, 9)) for pair in cuts for p in pair}
        outer_length = 0.0
        plan = []
        for patch in patches:
            curves = [abs(c) for _, c in gmsh.model.getBoundary([(2, patch)], oriented=False)]
            corners, walls = set(), {"outer": [], "inner": []}
            for curve in curves:
                points = [abs(t) for _, t in gmsh.model.getBoundary([(1, curve)], oriented=False)]
                xy = [point_xy(t) for t in points]
                if all(p in cut_points for p in xy) and (xy[0] in outer_ends) != (xy[1] in outer_ends):
                    gmsh.model.mesh.setTransfiniteCurve(curve, across + 1)  # a cut
                    corners |= set(points)
                else:
                    side = "outer" if any(p in outer_ends for p in xy) else "inner"  # each wall piece has a cut end
                    walls[side].append((curve, occ.getMass(1, curve)))
            outer_length += sum(length for _, length in walls["outer"])
            plan.append((patch, sorted(corners), walls))
        for patch, corners, walls in plan:
            count = max(1, int(round(elements * sum(length for _, length in walls["outer"]) / outer_length)))
            for side in ("outer", "inner"):
                total = sum(length for _, length in walls[side])
                shares = [max(1, int(round(count * length / total))) for _, length in walls[side]]
                shares[int(np.argmax(shares))] += count - sum(shares)
                for (curve, _), share in zip(walls[side], shares):
                    gmsh.model.mesh.setTransfiniteCurve(curve, share + 1)
            gmsh.model.mesh.setTransfiniteSurface(patch, "Left", corners)
            gmsh.model.mesh.setRecombine(2, patch)
        gmsh.model.mesh.generate(2)
        return _mesh_arrays()
    finally:
        gmsh.finalize()

