"""3D meshes grown from a section: extrusion and revolution into hexahedra (and wedges on the axis), sets and
surfaces carried over, written to .inp and .vtu and read back."""

import build123d as bd
import meshio
import numpy as np
import pytest
from helpers import load_model, mesh_area, opened_in_gmsh
from inp_reader import read_inp

import quadlayer_cad as ql
from quadlayer_cad.core.solid_mesh import HEX_FACES, WEDGE_FACES, hex_corner_jacobians, hex_volumes, wedge_volumes


@pytest.fixture(scope="module")
def tire():
    model = load_model("tire")
    return ql.mesh_face(model["face"], size=model["SIZE"], layers=2)


def _outward(solid: ql.SolidMesh, name: str) -> bool:
    """Whether every face of surface ``name`` points away from its element's centre (its corners counter-clockwise
    seen from outside)."""
    elements, faces = solid.surfaces[name]
    ok = []
    for m, f in zip(elements.tolist(), faces.tolist()):
        corners = solid.hexes[m] if m < len(solid.hexes) else solid.wedges[m - len(solid.hexes)]
        face = (HEX_FACES if m < len(solid.hexes) else WEDGE_FACES)[f]
        p = solid.nodes[corners[list(face)]]
        normal = np.cross(p[1] - p[0], p[2] - p[0]) + (np.cross(p[2] - p[0], p[3] - p[0]) if len(p) == 4 else 0.0)
        ok.append(normal @ (p.mean(axis=0) - solid.nodes[corners].mean(axis=0)) > 0)
    return all(ok)


def test_an_extruded_section_is_its_hexes_with_sets_and_surfaces_carried(tire, tmp_path):
    solid = tire.extrude(25.0, 4)
    assert len(solid.hexes) == 4 * len(tire.quads) and len(solid.wedges) == 0
    assert (hex_corner_jacobians(solid.nodes, solid.hexes) > 0).all()
    assert hex_volumes(solid.nodes, solid.hexes).sum() == pytest.approx(25.0 * mesh_area(tire), rel=1e-12)
    for name, ids in tire.node_sets.items():
        assert len(solid.node_sets[name]) == 5 * len(ids)
    np.testing.assert_array_equal(np.sort(solid.element_sets["FACE"]), np.arange(len(solid.hexes)))
    for name, (elements, _) in tire.surfaces.items():
        assert len(solid.surfaces[name][0]) == 4 * len(elements) and _outward(solid, name)
    assert _outward(solid, "START") and _outward(solid, "END")
    np.testing.assert_allclose(solid.nodes[solid.node_sets["PI1"], 2].max(), 25.0)
    solid.write(tmp_path / "tire3d.inp", reduced=True, hybrid=True)
    inp = read_inp(tmp_path / "tire3d.inp")
    assert inp.element_type == "C3D8RH"
    np.testing.assert_array_equal(inp.elements, solid.hexes)
    assert {n.removeprefix("SURF_") for n in inp.surfaces} == set(solid.surfaces)
    for name, (elements, faces) in solid.surfaces.items():
        np.testing.assert_array_equal(inp.surfaces[f"SURF_{name}"][0], elements)
        np.testing.assert_array_equal(inp.surfaces[f"SURF_{name}"][1], faces)


def test_the_tire_revolved_is_section_times_segments_hexes_all_positive(tire, tmp_path):
    axis = ((0.0, -300.0), (1.0, -300.0))  # the wheel's axis 300 below the section's origin, along x
    solid = tire.revolve(360.0, 48, axis=axis)
    assert len(solid.hexes) == 48 * len(tire.quads) and len(solid.wedges) == 0
    assert len(solid.nodes) == 48 * len(tire.nodes)  # a full turn closes: no seam of doubled nodes
    assert (hex_corner_jacobians(solid.nodes, solid.hexes) > 0).all()
    centroid_radius = tire.nodes[tire.quads, 1].mean(axis=1) + 300.0
    pappus = 2 * np.pi * float(centroid_radius @ _areas(tire))  # the volume of the exact solid of revolution, about
    assert hex_volumes(solid.nodes, solid.hexes).sum() == pytest.approx(pappus, rel=3e-3)  # 48 chords round the turn
    for name in tire.node_sets:
        assert len(solid.node_sets[name]) == 48 * len(tire.node_sets[name])
    for name in tire.surfaces:
        assert _outward(solid, name)
    solid.write(tmp_path / "tire.vtu")
    back = meshio.read(tmp_path / "tire.vtu")
    assert len(back.cells_dict["hexahedron"]) == len(solid.hexes)
    np.testing.assert_array_equal(np.flatnonzero(back.point_data["set_GAMMA1"]), np.sort(solid.node_sets["GAMMA1"]))


def _areas(mesh) -> np.ndarray:
    p = mesh.nodes[mesh.quads]
    x, y = p[..., 0], p[..., 1]
    return 0.5 * (x * np.roll(y, -1, axis=1) - np.roll(x, -1, axis=1) * y).sum(axis=1)


def test_a_section_with_a_side_on_the_axis_sweeps_wedges_there(tmp_path):
    section = ql.mesh_face(bd.Pos(1.0, 5.0) * bd.Rectangle(2.0, 10.0).face(), size=1.0, layers=2)  # x in [0, 2]: a side on x = 0
    part = section.revolve(90.0, 6)
    on_axis = np.isclose(section.nodes[:, 0], 0.0).sum()
    assert len(part.nodes) == 7 * len(section.nodes) - 6 * on_axis  # an axis node is one node for every angle
    assert len(part.wedges) == 6 * 10 and len(part.hexes) == 6 * (len(section.quads) - 10)
    assert (wedge_volumes(part.nodes, part.wedges) > 0).all() and (hex_corner_jacobians(part.nodes, part.hexes) > 0).all()
    total = hex_volumes(part.nodes, part.hexes).sum() + wedge_volumes(part.nodes, part.wedges).sum()
    assert total == pytest.approx(10.0 * 6 * 0.5 * 2.0**2 * np.sin(np.radians(15.0)), rel=1e-12)  # the 6 chords' polygon times the height
    for name in [*part.surfaces]:
        assert _outward(part, name), name
    assert "START" in part.surfaces and "END" in part.surfaces
    part.write(tmp_path / "disc.inp")
    inp = read_inp(tmp_path / "disc.inp")
    assert [kind for kind, _ in inp.blocks] == ["C3D8", "C3D6"]
    np.testing.assert_array_equal(inp.blocks[1][1], part.wedges)


def test_revolving_across_the_axis_or_with_a_bad_angle_is_refused(tire):
    with pytest.raises(ql.GeometryError, match="lies on both sides of the axis of revolution"):
        tire.revolve(360.0, 12)  # the tire section spans x from -102 to 102: across its own y axis
    with pytest.raises(ql.OptionError, match=r"angle must be a number of degrees in \(0, 360\]; got 400"):
        tire.revolve(400.0, 12, axis=((0, -300), (1, -300)))
    with pytest.raises(ql.OptionError, match="segments must be a whole number >= 1; got 0"):
        tire.revolve(90.0, 0, axis=((0, -300), (1, -300)))
    with pytest.raises(ql.OptionError, match="length must be a number > 0; got -1"):
        tire.extrude(-1.0, 3)
    tilted = ql.mesh_face(bd.Rotation(0, 0, 30) * bd.Rectangle(10.0, 1.0).face(), size=0.5)
    left = float(tilted.nodes[:, 0].min())  # a corner of the strip: the axis through it touches one quad at one corner
    with pytest.raises(ql.GeometryError, match="touches the axis of revolution at .* with 1 corner"):
        tilted.revolve(90.0, 4, axis=((left, 0.0), (left, 1.0)))


def test_the_command_line_writes_a_revolved_or_extruded_section(tmp_path):
    from helpers import ROOT

    from quadlayer_cad.cli.main import EXIT_OK, EXIT_USER_ERROR, main

    tire = str(ROOT / "models" / "tire.py")
    out = tmp_path / "tire3d.inp"
    assert main(["mesh", tire, "--size", "6", "--revolve", "90", "6", "--axis", "0", "-300", "1", "-300", "--hybrid", "-o", str(out)]) == EXIT_OK
    inp = read_inp(out)
    assert inp.element_type == "C3D8H" and len(inp.elements) == 6 * 66 and {"SURF_START", "SURF_END", "SURF_INNER"} <= set(inp.surfaces)
    assert main(["mesh", tire, "--size", "6", "--extrude", "10", "2", "-o", str(tmp_path / "tire3d.med")]) == EXIT_USER_ERROR
    assert main(["mesh", tire, "--size", "6", "--order", "2", "--analysis", "axisymmetric", "-o", str(tmp_path / "t8.inp")]) == EXIT_USER_ERROR
    assert not (tmp_path / "t8.inp").exists()  # the tire section spans x < 0: refused, nothing written
    assert main(["mesh", tire, "--size", "6", "--order", "2", "--analysis", "plane_strain", "-o", str(tmp_path / "t8.inp")]) == EXIT_OK
    assert read_inp(tmp_path / "t8.inp").element_type == "CPE8"


def _edges(elements: np.ndarray, table: np.ndarray) -> np.ndarray:
    """Each element edge's two corners and its midside node (e * edges, 3): the midside nodes follow the corners (8 or 6)."""
    corners = elements.shape[1] - len(table)
    return np.stack([elements[:, table[:, 0]], elements[:, table[:, 1]], elements[:, corners:]], axis=-1).reshape(-1, 3)


def test_a_second_order_section_grows_20_node_hexahedra_and_15_node_wedges(tmp_path):
    from quadlayer_cad.core.quadratic_solid import HEX_EDGES, WEDGE_EDGES

    section = ql.mesh_face(bd.Pos(1.0, 5.0) * bd.Rectangle(2.0, 10.0).face(), size=1.0, layers=2, order=2)
    for solid, circle in ((section.extrude(4.0, 3), False), (section.revolve(90.0, 6), True)):
        assert solid.order == 2 and solid.hexes.shape[1] == 20 and (not len(solid.wedges) or solid.wedges.shape[1] == 15)
        assert (hex_corner_jacobians(solid.nodes, solid.hexes) > 0).all()
        edges = np.concatenate([_edges(solid.hexes, HEX_EDGES)] + ([_edges(solid.wedges, WEDGE_EDGES)] if len(solid.wedges) else []))
        corners = np.sort(edges[:, :2], axis=1)
        unique_edges = np.unique(corners, axis=0)
        assert len(np.unique(edges[:, 2])) == len(unique_edges)  # one midside node per edge, shared by the elements round it
        a, b, m = (solid.nodes[edges[:, k]] for k in range(3))
        np.testing.assert_allclose(np.linalg.norm(m - a, axis=1), np.linalg.norm(m - b, axis=1), rtol=1e-9, atol=1e-12)  # halfway
        if circle:  # about the y axis: a midside node is as far from it as its corners (on their circle, or on the section)
            radius = lambda p: np.hypot(p[:, 0], p[:, 2])  # noqa: E731
            swept = np.isclose(a[:, 1], b[:, 1]) & np.isclose(radius(a), radius(b)) & (radius(a) > 0)
            np.testing.assert_allclose(radius(m[swept]), radius(a[swept]), rtol=1e-12)
        ids = solid.node_sets["GAMMA2"]  # a set holds the midside nodes of its edges
        inside = np.isin(edges[:, 0], ids) & np.isin(edges[:, 1], ids)
        assert np.isin(edges[inside, 2], ids).all()
    part = section.revolve(90.0, 6)
    part.write(tmp_path / "part.inp", reduced=True)
    inp = read_inp(tmp_path / "part.inp")
    assert [(kind, c.shape[1]) for kind, c in inp.blocks] == [("C3D20R", 20), ("C3D15", 15)]
    part.write(tmp_path / "part.vtu")
    assert {c.type for c in meshio.read(tmp_path / "part.vtu").cells} == {"hexahedron20", "wedge15"}


@pytest.mark.parametrize("order", [1, 2])
def test_gmsh_reads_a_solid_with_every_set_and_surface_and_finds_it_positive(tmp_path, order):
    section = ql.mesh_face(bd.Pos(1.0, 5.0) * bd.Rectangle(2.0, 10.0).face(), size=1.0, layers=2, order=order)
    solid = section.revolve(90.0, 6)  # hexahedra and, on the axis, wedges (prisms)
    solid.write(tmp_path / "part.msh")
    with opened_in_gmsh(tmp_path / "part.msh") as (gmsh, groups):
        assert set(groups) == set(solid.element_sets) | set(solid.surfaces)
        types, tags, _ = gmsh.model.mesh.getElements(3)
        assert sorted(types) == ([5, 6] if order == 1 else [17, 18]) and sum(len(t) for t in tags) == solid.element_count
        quality = gmsh.model.mesh.getElementQualities(np.concatenate(tags).astype(np.uint64), "minSJ")
        assert (quality > 0).all()  # gmsh's own scaled Jacobian: every element positively oriented, none folded
        for name, (elements, _) in solid.surfaces.items():
            dim, tag = groups[name]
            found = sum(len(t) for e in gmsh.model.getEntitiesForPhysicalGroup(dim, tag) for t in gmsh.model.mesh.getElements(dim, e)[1])
            assert dim == 2 and found == len(elements)
