import build123d as bd
import cadquery as cq
import numpy as np
import pytest
from helpers import assert_conforming, assert_counter_clockwise, load_model

import quadlayer_cad as ql
from quadlayer_cad import GeometryError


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


def _distances_to(face, points: np.ndarray) -> np.ndarray:
    """Distances (n,) from 3D points (n, 3) to a CAD face, by OCC."""
    from OCP.BRepBuilderAPI import BRepBuilderAPI_MakeVertex
    from OCP.BRepExtrema import BRepExtrema_DistShapeShape
    from OCP.gp import gp_Pnt

    from quadlayer_cad.cad.face import to_topods_face

    topods = to_topods_face(face)
    return np.array([BRepExtrema_DistShapeShape(BRepBuilderAPI_MakeVertex(gp_Pnt(*p)).Vertex(), topods).Value() for p in points])


@pytest.mark.parametrize("plane", [bd.Plane.XZ, bd.Plane.YZ, bd.Plane.ZY, bd.Plane.XY.offset(5),
                                   bd.Plane(origin=(1, 2, 3), x_dir=(1, 1, 0), z_dir=(0, 0.3, 1))])
def test_a_face_in_any_plane_is_meshed_in_its_own_plane(plane, tmp_path):
    flat = arc_strip()
    face = plane * flat
    mesh = ql.mesh_face(face, size=1.0, layers=2)
    reference = ql.mesh_face(flat, size=1.0, layers=2)
    assert len(mesh.quads) == len(reference.quads)
    assert mesh.quality()["min_scaled_jacobian"] == pytest.approx(reference.quality()["min_scaled_jacobian"], abs=1e-9)
    assert _distances_to(face, mesh.model_points()).max() < 1e-9 * 12  # every node on the face, in model coordinates
    import meshio

    mesh.write(tmp_path / "part.vtu")
    np.testing.assert_allclose(meshio.read(tmp_path / "part.vtu").points, mesh.model_points(), atol=1e-12)
    mesh.write(tmp_path / "local.vtu", local=True)
    np.testing.assert_allclose(meshio.read(tmp_path / "local.vtu").points[:, :2], mesh.nodes, atol=1e-12)


def test_a_face_in_the_xy_plane_keeps_its_2d_mesh_and_files():
    mesh = ql.mesh_face(arc_strip(), size=1.0)
    assert mesh.frame is None
    np.testing.assert_array_equal(mesh.model_points()[:, :2], mesh.nodes)


def test_ends_given_as_edges_of_a_face_in_another_plane():
    face = bd.Plane.XZ * bd.Face(bd.Wire.make_polygon([(0, 0), (20, 0), (20, 1), (0, 1)]))
    edges = ql.face_edges(face)
    by_index = ql.mesh_face(face, size=1.0, ends=(1, 3))
    by_edge = ql.mesh_face(face, size=1.0, ends=(edges[1], edges[3]))
    np.testing.assert_array_equal(by_index.nodes, by_edge.nodes)
    assert len(by_index.quads) == 20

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
    with pytest.raises(ql.OptionError, match="do not touch"):
        ql.mesh_face(face, size=1.0, ends=(0, 1))


def test_unsupported_object_names_its_type():
    with pytest.raises(GeometryError, match="type int"):
        ql.mesh_face(5, size=1.0)


def test_a_stack_with_a_ply_in_another_plane_is_refused():
    faces = load_model("laminate")["faces"]
    with pytest.raises(GeometryError, match="do not lie in one plane"):
        ql.mesh_faces([faces[0], bd.Plane.XZ * faces[1], faces[2]], size=2.0)
