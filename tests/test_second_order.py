"""8-node quads (order=2): midside nodes on the exact CAD edges, checked at the Gauss points, written as CPE8 & co."""

import meshio
import numpy as np
import pytest
from helpers import cad_edge_distances, load_model, model_size, opened_in_gmsh
from inp_reader import read_inp

import quadlayer_cad as ql
from quadlayer_cad.cad.occ import vertex_distance
from quadlayer_cad.core.second_order import check_second_order, gauss_jacobians


def _face_and_mesh(name: str, **options):
    model = load_model(name)
    return model["face"], ql.mesh_face(model["face"], size=model["SIZE"], order=2, **options)


@pytest.mark.parametrize("name, options", [("tire", {}), ("hat", {"layers": 2}), ("tube", {}), ("t_joint", {}), ("y_seal", {}),
                                           ("spiral_wheel", {})])
def test_every_boundary_midside_node_is_on_its_cad_edge(name, options):
    from OCP.BRepAdaptor import BRepAdaptor_Curve

    face, mesh = _face_and_mesh(name, **options)
    assert mesh.order == 2 and mesh.midside.of_element.shape == mesh.quads.shape
    scale = 1e-9 * model_size(face)
    middle = mesh.midside
    boundary = np.flatnonzero(middle.edge >= 0)
    assert len(boundary)
    edges = ql.face_edges(face)
    for k in np.unique(middle.edge[boundary]):
        ids = boundary[middle.edge[boundary] == k]
        assert vertex_distance(edges[k], middle.points[ids]).max() <= scale  # on the CAD edge (by OCC)
        curve = BRepAdaptor_Curve(edges[k])
        at = np.array([[curve.Value(t).X(), curve.Value(t).Y()] for t in middle.parameter[ids]])
        np.testing.assert_allclose(at, middle.points[ids], atol=scale)  # and tied back to it: its parameter is the point's
    assert np.nanmax(cad_edge_distances(mesh, face)) <= scale  # the corners stay where they were
    inside = middle.edge < 0
    sides = np.zeros(len(middle.points), bool)
    sides[middle.of_element.ravel()] = True
    assert sides.all()  # every midside node is some element's
    corners = mesh.nodes[mesh.quads]
    halfway = 0.5 * (corners + corners[:, [1, 2, 3, 0]])
    on_inner = inside[middle.of_element]
    np.testing.assert_allclose(middle.points[middle.of_element][on_inner], halfway[on_inner], atol=1e-12)  # straight inside
    assert (gauss_jacobians(corners, middle.points[middle.of_element]) > 0).all()
    assert 0.0 < mesh.quality()["min_gauss_jacobian_ratio"] <= 1.0


def test_a_midside_node_on_an_arc_is_halfway_along_it():
    face, mesh = _face_and_mesh("tube")  # two circles
    middle = mesh.midside
    for e in range(len(mesh.quads)):
        for i in range(4):
            j = middle.of_element[e, i]
            if middle.edge[j] >= 0:
                a, b = mesh.nodes[mesh.quads[e, i]], mesh.nodes[mesh.quads[e, (i + 1) % 4]]
                assert np.linalg.norm(middle.points[j] - a) == pytest.approx(np.linalg.norm(middle.points[j] - b), rel=1e-9)


def test_an_element_folded_by_its_midside_nodes_is_refused():
    corners = np.array([[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]])
    middles = 0.5 * (corners + corners[:, [1, 2, 3, 0]])
    assert (check_second_order(corners, middles) > 0).all()
    middles[0, 0] = [0.5, 1.5]  # side 0's midside node pulled across the element, past side 2
    with pytest.raises(ql.InvertedElementError, match="fold over at a Gauss point"):
        check_second_order(corners, middles)


def test_second_order_files_hold_8_node_elements_with_the_midside_nodes_in_the_sets(tmp_path):
    _, mesh = _face_and_mesh("hat", layers=2)
    mesh.write(tmp_path / "hat.inp", analysis="axisymmetric", reduced=True)
    inp = read_inp(tmp_path / "hat.inp")
    assert inp.element_type == "CAX8R" and inp.elements.shape == (len(mesh.quads), 8)
    n = len(mesh.nodes)
    np.testing.assert_array_equal(inp.elements[:, 4:], n + mesh.midside.of_element)
    np.testing.assert_allclose(inp.nodes[n:], mesh.midside.points, atol=1e-9 * 90)
    for name, (elements, sides) in mesh.surfaces.items():
        ids = inp.node_sets[name]
        assert np.isin(n + mesh.midside.of_element[elements, sides], ids).all()  # the set's sides' midside nodes ...
        assert np.isin(mesh.node_sets[name], ids).all() and len(ids) == len(mesh.node_sets[name]) + len(np.unique(
            mesh.midside.of_element[elements, sides]))  # ... and no other
    with pytest.raises(ql.OptionError, match="the element type CPE4 has 4 nodes; the mesh's quads have 8 .CPE8."):
        mesh.write(tmp_path / "x.inp", element_type="CPE4")
    mesh.write(tmp_path / "hat.vtu")
    assert meshio.read(tmp_path / "hat.vtu").cells[0].type == "quad8"
    mesh.write(tmp_path / "hat.msh")
    with opened_in_gmsh(tmp_path / "hat.msh") as (gmsh, _):
        assert sorted(gmsh.model.mesh.getElementTypes()) == [8, 16]  # 3-node lines on the edges, 8-node quads


def test_order_is_checked_and_not_taken_by_a_stack():
    with pytest.raises(ql.OptionError, match=r"order must be 1 \(4-node quads\) or 2 \(8-node quads\); got 3"):
        ql.mesh_face(load_model("hat")["face"], size=1.5, order=3)
    plies = load_model("laminate")
    with pytest.raises(ql.OptionError, match="cannot use the option 'order'"):
        ql.mesh_faces(plies["faces"], size=plies["SIZE"], order=2)


def test_nine_node_quads_for_the_formats_that_have_them(tmp_path):
    from skfem import MeshQuad2

    _, mesh = _face_and_mesh("tube")
    points, elements, _ = mesh.element_nodes(nine=True)
    assert elements.shape == (len(mesh.quads), 9)
    corners, middles = mesh.nodes[mesh.quads], mesh.midside.points[mesh.midside.of_element]
    np.testing.assert_allclose(points[elements[:, 8]], 0.5 * middles.sum(axis=1) - 0.25 * corners.sum(axis=1))
    mesh.write(tmp_path / "t.vtu", nine_nodes=True)
    assert meshio.read(tmp_path / "t.vtu").cells[0].type == "quad9"
    mesh.write(tmp_path / "t.med", nine_nodes=True)
    assert {c.type for c in meshio.read(tmp_path / "t.med").cells} == {"quad9", "line3"}
    mesh.write(tmp_path / "t.msh", nine_nodes=True)
    with opened_in_gmsh(tmp_path / "t.msh") as (gmsh, _):
        types, tags, _ = gmsh.model.mesh.getElements(2)
        assert list(types) == [10]
        assert (gmsh.model.mesh.getElementQualities(np.concatenate(tags).astype(np.uint64), "minSJ") > 0).all()
    # scikit-fem's second-order quad mesh takes them: its area is the face's (an annulus) to the curved sides' accuracy
    fe = MeshQuad2(np.ascontiguousarray(points[: elements.max() + 1].T), np.ascontiguousarray(elements.T))
    from skfem import Basis, ElementQuad2, Functional, asm

    area = asm(Functional(lambda w: 1.0 + 0.0 * w.x[0]), Basis(fe, ElementQuad2()))
    outer, inner = np.linalg.norm(mesh.nodes, axis=1).max(), np.linalg.norm(mesh.nodes, axis=1).min()
    assert area == pytest.approx(np.pi * (outer**2 - inner**2), rel=1e-4)
    with pytest.raises(ql.OptionError, match="Abaqus and CalculiX have no 9-node plane elements"):
        mesh.write(tmp_path / "t.inp", nine_nodes=True)
    with pytest.raises(ql.OptionError, match="this mesh has 4-node quads"):
        ql.mesh_face(load_model("tube")["face"], size=load_model("tube")["SIZE"]).write(tmp_path / "t4.vtu", nine_nodes=True)
