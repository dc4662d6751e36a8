"""The .inp file: element types by analysis, sets, element-based surfaces; read back by an independent reader
(tests/inp_reader.py) and loaded into scikit-fem, which solves a load case on a surface."""

import build123d as bd
import numpy as np
import pytest
from helpers import ROOT, load_model
from inp_reader import read_inp

import quadlayer_cad as ql
from quadlayer_cad.core.surfaces import outward_normals


@pytest.fixture(scope="module")
def meshes():
    t_joint = load_model("t_joint")
    tube = load_model("tube")
    return {
        "hat": ql.mesh_face(load_model("hat")["face"], size=1.5, layers=2),
        "t_joint": ql.mesh_face(t_joint["face"], size=t_joint["SIZE"]),
        "tube": ql.mesh_face(tube["face"], size=tube["SIZE"]),
    }


@pytest.mark.parametrize("analysis, reduced, hybrid, name", [
    ("plane_stress", False, False, "CPS4"), ("plane_stress", True, False, "CPS4R"),
    ("plane_strain", False, False, "CPE4"), ("plane_strain", True, False, "CPE4R"),
    ("plane_strain", False, True, "CPE4H"), ("plane_strain", True, True, "CPE4RH"),
    ("axisymmetric", False, False, "CAX4"), ("axisymmetric", True, False, "CAX4R"),
    ("axisymmetric", False, True, "CAX4H"), ("axisymmetric", True, True, "CAX4RH"),
])
def test_each_analysis_writes_its_element_type_with_every_set_and_surface(tmp_path, meshes, analysis, reduced, hybrid, name):
    mesh = meshes["hat"]  # at x >= 0: axisymmetric too
    path = tmp_path / "hat.inp"
    mesh.write(path, analysis=analysis, reduced=reduced, hybrid=hybrid)
    inp = read_inp(path)
    assert inp.element_type == name
    on_axis = np.abs(mesh.nodes[:, 0]) <= 1e-9 * 90 if analysis == "axisymmetric" else np.zeros(len(mesh.nodes), bool)
    np.testing.assert_array_equal(inp.nodes, np.where(on_axis[:, None], [0.0, 1.0], 1.0) * mesh.nodes)  # exact; on the axis x = 0
    np.testing.assert_array_equal(inp.elements, mesh.quads)
    assert inp.node_sets.keys() == mesh.node_sets.keys()
    for set_name, ids in mesh.node_sets.items():
        np.testing.assert_array_equal(inp.node_sets[set_name], np.sort(ids))
    assert inp.element_sets.keys() == mesh.element_sets.keys()
    assert {n.removeprefix("SURF_") for n in inp.surfaces} == set(mesh.surfaces)


def test_the_named_element_type_is_taken_and_bad_ones_are_refused(tmp_path, meshes):
    mesh = meshes["hat"]
    mesh.write(tmp_path / "a.inp", element_type="cax4h")
    assert read_inp(tmp_path / "a.inp").element_type == "CAX4H"
    with pytest.raises(ql.OptionError, match="plane stress has no hybrid"):
        mesh.write(tmp_path / "b.inp", analysis="plane_stress", hybrid=True)
    with pytest.raises(ql.OptionError, match="unknown analysis 'plane strian'; expected one of plane_stress"):
        mesh.write(tmp_path / "b.inp", analysis="plane strian")
    with pytest.raises(ql.OptionError, match="unknown element type 'CPE8'; expected one of CPS4, CPS4R, CPE4"):
        mesh.write(tmp_path / "b.inp", element_type="CPE8")
    with pytest.raises(ql.OptionError, match="not both"):
        mesh.write(tmp_path / "b.inp", element_type="CPE4", hybrid=True)
    assert ql.element_type(ql.Analysis.PLANE_STRAIN, hybrid=True).name == "CPE4H"
    assert not (tmp_path / "b.inp").exists()


def test_an_axisymmetric_mesh_with_a_node_at_negative_radius_is_refused_and_nothing_is_written(tmp_path, meshes):
    path = tmp_path / "t.inp"
    path.write_text("earlier")
    with pytest.raises(ql.MeshIOError, match=r"needs every node at x >= 0 \(x is the radius, y the axis of revolution\); node \d+ "
                                             r"is at \(-30, "):
        meshes["t_joint"].write(path, analysis="axisymmetric")
    assert path.read_text() == "earlier"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["t.inp"]


@pytest.mark.parametrize("name", ["hat", "t_joint", "tube"])
def test_surfaces_cover_the_boundary_once_per_edge_and_point_outward(tmp_path, meshes, name):
    mesh = meshes[name]
    mesh.write(tmp_path / "m.inp")
    inp = read_inp(tmp_path / "m.inp")
    edges = [f"SURF_{e}" for e in mesh.edge_names]
    corners = mesh.nodes[mesh.quads]
    found = []
    for e in edges:
        elements, side = inp.surfaces[e]
        a, b = inp.elements[elements, side], inp.elements[elements, (side + 1) % 4]
        ids = inp.node_sets[e.removeprefix("SURF_")]
        assert np.isin(a, ids).all()  # from a node of the edge ...
        across = ~np.isin(b, ids)  # ... to one of the edge, or across a smooth vertex where no edge holds both
        assert not any(np.isin([i, j], inp.node_sets[f]).all() for i, j in zip(a[across], b[across]) for f in mesh.edge_names)
        normal = outward_normals(mesh.nodes, mesh.quads, elements, side)
        middle = 0.5 * (mesh.nodes[a] + mesh.nodes[b])
        assert (np.einsum("ij,ij->i", normal, middle - corners[elements].mean(axis=1)) > 0).all()  # away from its element
        found += [tuple(sorted(pair)) for pair in zip(a.tolist(), b.tolist())]
    used = {}
    for q in mesh.quads.tolist():
        for i in range(4):
            key = tuple(sorted((q[i], q[(i + 1) % 4])))
            used[key] = used.get(key, 0) + 1
    assert sorted(found) == sorted(k for k, c in used.items() if c == 1)  # every boundary side, on one CAD edge only


def test_a_face_drawn_on_xz_is_written_in_its_own_plane(tmp_path):
    face = bd.Plane.XZ * bd.Rectangle(20, 1).face()
    mesh = ql.mesh_face(face, size=0.5)
    assert mesh.frame is not None
    mesh.write(tmp_path / "xz.inp", analysis="axisymmetric" if mesh.nodes[:, 0].min() >= 0 else "plane_strain")
    inp = read_inp(tmp_path / "xz.inp")
    assert inp.nodes.shape == (len(mesh.nodes), 2)
    np.testing.assert_array_equal(inp.nodes, mesh.nodes)  # X and Z, not (X, 0)
    np.testing.assert_allclose(mesh.model_points()[:, [0, 2]], mesh.nodes, atol=1e-12)


@pytest.mark.parametrize("layers", [1, 3])
def test_scikit_fem_solves_a_bar_pulled_by_the_traction_on_its_end_surface(tmp_path, layers):
    """A bar in plane strain, held at PI1 (x only, and one node in y), pulled by a traction p on SURF_PI2: the
    stress is uniform, which bilinear quads represent exactly, so its end moves by L (1 - nu^2) p / E."""
    from skfem import Basis, ElementQuad1, ElementVector, FacetBasis, LinearForm, MeshQuad1, asm, condense, solve
    from skfem.models.elasticity import lame_parameters, linear_elasticity

    mesh = ql.mesh_face(bd.Rectangle(20, 1.5).face(), size=0.5, layers=layers)
    mesh.write(tmp_path / "bar.inp", analysis="plane_strain")
    inp = read_inp(tmp_path / "bar.inp")
    fe_mesh = MeshQuad1(inp.nodes.T.copy(), inp.elements.T.copy())
    element = ElementVector(ElementQuad1())
    basis = Basis(fe_mesh, element)
    young, poisson, p = 1000.0, 0.3, 2.0
    stiffness = asm(linear_elasticity(*lame_parameters(young, poisson)), basis)
    facet_of = {tuple(f): k for k, f in enumerate(fe_mesh.facets.T.tolist())}
    elements, sides = inp.surfaces["SURF_PI2"]
    a, b = inp.elements[elements, sides], inp.elements[elements, (sides + 1) % 4]
    end = FacetBasis(fe_mesh, element, facets=np.array([facet_of[(min(i, j), max(i, j))] for i, j in zip(a, b)]))

    @LinearForm
    def traction(v, w):
        return p * (w.n[0] * v[0] + w.n[1] * v[1])

    held = inp.node_sets["PI1"]
    fixed = np.concatenate([basis.get_dofs(nodes=held).nodal["u^1"], basis.get_dofs(nodes=held[:1]).nodal["u^2"]])
    u = solve(*condense(stiffness, asm(traction, end), D=fixed))
    length = np.ptp(inp.nodes[:, 0])
    stretch = u[basis.nodal_dofs[0]][inp.node_sets["PI2"]] * np.sign(inp.nodes[inp.node_sets["PI2"], 0].mean())
    np.testing.assert_allclose(stretch, length * (1 - poisson**2) * p / young, rtol=1e-9)


def test_the_command_line_writes_the_analysis_element_type(tmp_path):
    from quadlayer_cad.cli.main import EXIT_OK, EXIT_USER_ERROR, main

    out, hat = tmp_path / "hat.inp", str(ROOT / "models" / "hat.py")
    assert main(["mesh", hat, "--size", "1.5", "--analysis", "axisymmetric", "--hybrid", "-o", str(out)]) == EXIT_OK
    assert read_inp(out).element_type == "CAX4H" and "SURF_GAMMA1" in read_inp(out).surfaces
    assert main(["mesh", hat, "--size", "1.5", "--analysis", "plane_stress", "--hybrid", "-o", str(tmp_path / "x.inp")]) == EXIT_USER_ERROR
    assert not (tmp_path / "x.inp").exists()
