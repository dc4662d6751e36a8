import build123d as bd
import cadquery as cq
import numpy as np
import pytest

import quadlayer_cad as ql
from quadlayer_cad import GeometryError
from helpers import assert_conforming, assert_counter_clockwise


def arc_strip():
    return bd.Face(bd.Wire([bd.Line((10, 0), (12, 0)), bd.CenterArc((0, 0), 12, 0, 90), bd.Line((0, 12), (0, 10)), bd.CenterArc((0, 0), 10, 90, -90)]))


def test_build123d_face_sketch_and_wire_give_the_same_mesh():
    face = arc_strip()
    a = ql.mesh_face(face, size=1.0)
    b = ql.mesh_face(bd.Sketch() + face, size=1.0)
    c = ql.mesh_face(face.outer_wire(), size=1.0)
    np.testing.assert_allclose(a.nodes, b.nodes)
    np.testing.assert_allclose(a.nodes, c.nodes)
    assert_conforming(a)
    assert a.quality()["min_scaled_jacobian"] > 0.95


def test_face_with_normal_down_gives_counter_clockwise_quads():
    face = bd.Face(bd.Wire.make_polygon([(0, 0), (0, 1), (20, 1), (20, 0)]))
    assert face.normal_at().Z < 0
    mesh = ql.mesh_face(face, size=1.0)
    assert_counter_clockwise(mesh)


def test_cadquery_face_workplane_and_sketch():
    wp = cq.Workplane("XY").rect(30, 2)
    face = cq.Face.makeFromWires(wp.val())
    a = ql.mesh_face(face, size=1.0)
    b = ql.mesh_face(cq.Workplane("XY").add(face), size=1.0)
    c = ql.mesh_face(cq.Sketch().rect(30, 2), size=1.0)
    assert len(a.quads) == len(b.quads) == len(c.quads) == 30
    np.testing.assert_allclose(a.nodes, b.nodes)


def test_face_not_in_xy_is_refused():
    face = bd.Plane.XZ * bd.Face(bd.Wire.make_polygon([(0, 0), (20, 0), (20, 1), (0, 1)]))
    with pytest.raises(GeometryError, match="parallel to the XY plane"):
        ql.mesh_face(face, size=1.0)


def test_face_in_a_raised_xy_plane_is_fine():
    face = bd.Pos(0, 0, 5) * bd.Face(bd.Wire.make_polygon([(0, 0), (20, 0), (20, 1), (0, 1)]))
    assert len(ql.mesh_face(face, size=1.0).quads) == 20


def test_explicit_ends_by_edge_and_by_index():
    face = arc_strip()
    edges = ql.face_edges(face)
    auto = ql.mesh_face(face, size=1.0)
    by_index = ql.mesh_face(face, size=1.0, ends=(0, 2))
    assert len(auto.quads) == len(by_index.quads)
    from build123d import Edge

    by_edge = ql.mesh_face(face, size=1.0, ends=(Edge(edges[0]), Edge(edges[2])))
    np.testing.assert_allclose(by_edge.nodes, by_index.nodes)
    with pytest.raises(GeometryError, match="do not touch"):
        ql.mesh_face(face, size=1.0, ends=(0, 1))


def test_unsupported_object_names_its_type():
    with pytest.raises(GeometryError, match="type int"):
        ql.mesh_face(5, size=1.0)
