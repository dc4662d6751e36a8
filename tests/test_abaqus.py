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
    with pytest.raises(ql.OptionError, match="unknown element type 'CPE6'; expected one of CPS4, CPS4R, CPE4"):
        mesh.write(tmp_path / "b.inp", element_type="CPE6")
    with pytest.raises(ql.OptionError, match=r"the element type CPE8 has 8 nodes; the mesh's quads have 4 \(CPE4\)"):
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


def _solve(inp, analysis: str, young: float, poisson: float, traction: float) -> np.ndarray:
    """Displacements (N, 2) of the section in ``inp`` held at PI1 (along its length, and one node across) and pulled by
    ``traction`` on SURF_PI2, by scikit-fem: plane stress, plane strain or axisymmetric (x the radius, 2 pi r dA)."""
    from skfem import Basis, BilinearForm, ElementQuad1, ElementVector, FacetBasis, LinearForm, MeshQuad1, asm, condense, solve
    from skfem.helpers import grad

    mesh = MeshQuad1(inp.nodes.T.copy(), inp.elements.T.copy())
    element = ElementVector(ElementQuad1())
    basis = Basis(mesh, element)
    lam, mu = young * poisson / ((1 + poisson) * (1 - 2 * poisson)), young / (2 * (1 + poisson))
    if analysis == "plane_stress":
        lam = 2 * lam * mu / (lam + 2 * mu)
    weight = (lambda x: 2 * np.pi * x[0]) if analysis == "axisymmetric" else (lambda x: 1.0 + 0.0 * x[0])

    def strains(u, x):  # xx, yy, hoop (axisymmetric: u_r / r), shear
        du = grad(u)
        hoop = u[0] / x[0] if analysis == "axisymmetric" else 0.0 * u[0]
        return du[0, 0], du[1, 1], hoop, du[0, 1] + du[1, 0]

    @BilinearForm
    def stiffness(u, v, w):
        a, b = strains(u, w.x), strains(v, w.x)
        return (lam * (a[0] + a[1] + a[2]) * (b[0] + b[1] + b[2]) + 2 * mu * (a[0] * b[0] + a[1] * b[1] + a[2] * b[2])
                + mu * a[3] * b[3]) * weight(w.x)

    facet_of = {tuple(f): k for k, f in enumerate(mesh.facets.T.tolist())}
    elements, sides = inp.surfaces["SURF_PI2"]
    a, b = inp.elements[elements, sides], inp.elements[elements, (sides + 1) % 4]
    end = FacetBasis(mesh, element, facets=np.array([facet_of[(min(i, j), max(i, j))] for i, j in zip(a, b)]))

    @LinearForm
    def pull(v, w):
        return traction * (w.n[0] * v[0] + w.n[1] * v[1]) * weight(w.x)

    held = inp.node_sets["PI1"]
    along = "u^2" if analysis == "axisymmetric" else "u^1"  # the length runs along y (the axis) or x
    across = "u^1" if along == "u^2" else "u^2"
    fixed = [basis.get_dofs(nodes=held).nodal[along]]
    if analysis != "axisymmetric":  # a node held across too (axisymmetric: the hoop strain holds it)
        fixed.append(basis.get_dofs(nodes=held[:1]).nodal[across])
    u = solve(*condense(asm(stiffness, basis), asm(pull, end), D=np.concatenate(fixed)))
    return np.column_stack([u[basis.nodal_dofs[0]], u[basis.nodal_dofs[1]]])


@pytest.mark.parametrize("analysis, layers", [("plane_stress", 1), ("plane_strain", 3), ("axisymmetric", 2)])
def test_scikit_fem_solves_a_bar_pulled_by_the_traction_on_its_end_surface(tmp_path, analysis, layers):
    """A bar (a tube's wall, axisymmetric), held at PI1 along its length and pulled by a traction p on SURF_PI2: the
    stress is uniform, which bilinear quads represent exactly, so the end moves by L p / E' (E' = E plane stress,
    E / (1 - nu^2) plane strain, E axisymmetric) and, axisymmetric, the wall thins by nu p r / E."""
    if analysis == "axisymmetric":
        face = bd.Pos(1.5, 5.0) * bd.Rectangle(1.0, 10.0).face()  # r from 1 to 2, z from 0 to 10
    else:
        face = bd.Rectangle(20, 1.5).face()
    mesh = ql.mesh_face(face, size=0.5, layers=layers)
    mesh.write(tmp_path / "bar.inp", analysis=analysis)
    inp = read_inp(tmp_path / "bar.inp")
    young, poisson, p = 1000.0, 0.3, 2.0
    u = _solve(inp, analysis, young, poisson, p)
    along = 1 if analysis == "axisymmetric" else 0
    length = np.ptp(inp.nodes[:, along])
    modulus = young / (1 - poisson**2) if analysis == "plane_strain" else young
    end = inp.node_sets["PI2"]
    stretch = u[end, along] * np.sign(inp.nodes[end, along].mean() - inp.nodes[inp.node_sets["PI1"], along].mean())
    np.testing.assert_allclose(stretch, length * p / modulus, rtol=1e-9)
    if analysis == "axisymmetric":
        np.testing.assert_allclose(u[:, 0], -poisson * p * inp.nodes[:, 0] / young, atol=1e-12)


def test_the_command_line_writes_the_analysis_element_type(tmp_path):
    from quadlayer_cad.cli.main import EXIT_OK, EXIT_USER_ERROR, main

    out, hat = tmp_path / "hat.inp", str(ROOT / "models" / "hat.py")
    assert main(["mesh", hat, "--size", "1.5", "--analysis", "axisymmetric", "--hybrid", "-o", str(out)]) == EXIT_OK
    assert read_inp(out).element_type == "CAX4H" and "SURF_GAMMA1" in read_inp(out).surfaces
    assert main(["mesh", hat, "--size", "1.5", "--analysis", "plane_stress", "--hybrid", "-o", str(tmp_path / "x.inp")]) == EXIT_USER_ERROR
    assert not (tmp_path / "x.inp").exists()


def test_two_plies_meet_in_a_pair_of_surfaces_one_on_each(tmp_path):
    model = load_model("laminate")
    mesh = ql.mesh_faces(model["faces"], size=model["SIZE"], layers=2)
    mesh.write(tmp_path / "stack.inp", analysis="plane_strain")
    inp = read_inp(tmp_path / "stack.inp")
    lower, upper = inp.surfaces["SURF_FACE_0_EDGE_2"], inp.surfaces["SURF_FACE_1_EDGE_0"]  # the interface of plies 0 and 1
    assert (mesh.element_face[lower[0]] == 0).all() and (mesh.element_face[upper[0]] == 1).all()

    def pairs(surface):
        elements, sides = surface
        return sorted(tuple(sorted(p)) for p in zip(inp.elements[elements, sides].tolist(), inp.elements[elements, (sides + 1) % 4].tolist()))

    assert pairs(lower) == pairs(upper) and len(pairs(lower)) > 10  # side by side: a tie or contact pair
    n_lower = outward_normals(mesh.nodes, mesh.quads, *lower)
    n_upper = outward_normals(mesh.nodes, mesh.quads, *upper)
    centre = lambda s: 0.5 * (mesh.nodes[mesh.quads[s[0], s[1]]] + mesh.nodes[mesh.quads[s[0], (s[1] + 1) % 4]])  # noqa: E731
    order_l, order_u = np.lexsort(centre(lower).T), np.lexsort(centre(upper).T)
    np.testing.assert_allclose(n_lower[order_l], -n_upper[order_u], atol=1e-9)  # each facing the other ply


def test_calculix_takes_the_same_file_but_no_hybrid_elements(tmp_path, meshes):
    mesh = meshes["hat"]
    mesh.write(tmp_path / "c.inp", analysis="axisymmetric", reduced=True, solver="calculix")
    assert read_inp(tmp_path / "c.inp").element_type == "CAX4R"
    with pytest.raises(ql.OptionError, match=r"CalculiX has no hybrid elements \(CPE4H\)"):
        mesh.write(tmp_path / "h.inp", analysis="plane_strain", hybrid=True, solver="calculix")
    with pytest.raises(ql.OptionError, match="unknown solver 'ansys'; expected one of abaqus, calculix"):
        mesh.write(tmp_path / "h.inp", solver="ansys")
    with pytest.raises(ql.OptionError, match=r"CalculiX has no hybrid elements \(C3D8H\)"):
        mesh.extrude(5.0, 2).write(tmp_path / "h.inp", hybrid=True, solver="calculix")
    assert not (tmp_path / "h.inp").exists()


def test_a_name_an_inp_cannot_hold_is_refused_before_anything_is_written(tmp_path):
    mesh = ql.mesh_face(bd.Rectangle(20, 1).face(), size=0.5, name="my strip")
    with pytest.raises(ql.MeshIOError, match="the set name 'my strip' cannot go into an .inp file; expected a letter, then"):
        mesh.write(tmp_path / "s.inp")
    assert list(tmp_path.iterdir()) == []
    mesh.write(tmp_path / "s.vtu")  # other formats take any name
