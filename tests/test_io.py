import meshio
import numpy as np
import pytest
from helpers import load_model, opened_in_gmsh, straight_strip

import quadlayer_cad as ql
from quadlayer_cad import MeshIOError
from quadlayer_cad.io import export


@pytest.fixture(scope="module")
def hat_mesh():
    return ql.mesh_face(load_model("hat")["face"], size=1.5)


def test_abaqus_round_trip_keeps_sets(tmp_path, hat_mesh):
    path = tmp_path / "hat.inp"
    hat_mesh.write(path)
    back = meshio.read(path)
    np.testing.assert_allclose(back.points[:, :2], hat_mesh.nodes)
    np.testing.assert_array_equal(back.cells[0].data, hat_mesh.quads)
    for name in hat_mesh.edge_names:
        np.testing.assert_array_equal(np.sort(back.point_sets[name]), np.sort(hat_mesh.node_sets[name]))
    assert set(back.cell_sets) == {"FACE"}
    assert "TYPE=CPS4" in path.read_text()


def test_abaqus_element_type_can_be_chosen(tmp_path, hat_mesh):
    hat_mesh.write(tmp_path / "hat.inp", element_type="CAX4")
    assert "TYPE=CAX4" in (tmp_path / "hat.inp").read_text()


@pytest.mark.parametrize("suffix", [".msh", ".vtu"])
def test_gmsh_and_vtu_round_trip(tmp_path, hat_mesh, suffix):
    path = tmp_path / f"hat{suffix}"
    hat_mesh.write(path)
    back = meshio.read(path)
    np.testing.assert_allclose(back.points[:, :2], hat_mesh.nodes)
    np.testing.assert_array_equal(back.cells_dict["quad"], hat_mesh.quads)


def test_unknown_format_is_a_mesh_io_error(tmp_path, hat_mesh):
    with pytest.raises(MeshIOError, match="unknown mesh format '.xyz'"):
        hat_mesh.write(tmp_path / "hat.xyz")


def test_failed_write_keeps_the_earlier_file_and_leaves_no_part(tmp_path, hat_mesh, monkeypatch):
    path = tmp_path / "hat.inp"
    path.write_text("earlier result")

    def broken(mesh, target, points, element, nine):
        target.write_text("half a mesh")
        raise RuntimeError("disk full")

    monkeypatch.setitem(export.FORMATS, ".inp", broken)
    with pytest.raises(RuntimeError, match="disk full"):
        hat_mesh.write(path)
    assert path.read_text() == "earlier result"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["hat.inp"]


def test_plot_writes_a_png(tmp_path, hat_mesh):
    path = tmp_path / "hat.png"
    hat_mesh.plot(path, bubbles=True)
    data = path.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 10_000


def test_strip_mesh_sets_name_the_sides(tmp_path):
    g1, g2 = straight_strip()
    mesh = ql.mesh_strip(g1, g2, size=1.0)
    mesh.write(tmp_path / "s.inp")
    back = meshio.read(tmp_path / "s.inp")
    assert {"GAMMA1", "GAMMA2", "PI1", "PI2"} <= set(back.point_sets)


def test_written_files_get_ordinary_permissions(tmp_path, hat_mesh):
    import os
    import stat

    path = tmp_path / "hat.inp"
    hat_mesh.write(path)
    umask = os.umask(0)
    os.umask(umask)
    assert stat.S_IMODE(path.stat().st_mode) == 0o666 & ~umask
    os.chmod(path, 0o640)
    hat_mesh.write(path)
    assert stat.S_IMODE(path.stat().st_mode) == 0o640


@pytest.mark.parametrize("name", ["hat", "t_joint", "tube"])
def test_gmsh_reads_our_msh_with_a_named_physical_group_for_every_edge_side_face_and_piece(tmp_path, name):
    model = load_model(name)
    mesh = ql.mesh_face(model["face"], size=model["SIZE"])
    mesh.write(tmp_path / "m.msh")
    with opened_in_gmsh(tmp_path / "m.msh") as (gmsh, groups):
        tags, coordinates, _ = gmsh.model.mesh.getNodes()
        points = np.empty((len(tags), 3))
        points[tags.astype(int) - 1] = coordinates.reshape(-1, 3)

        def elements(group: str) -> np.ndarray:  # the group's elements' nodes (0-based), sorted within each
            dim, tag = groups[group]
            found = [gmsh.model.mesh.getElements(dim, e)[2][0] for e in gmsh.model.getEntitiesForPhysicalGroup(dim, tag)]
            return np.concatenate(found).astype(int).reshape(-1, 2 if dim == 1 else 4) - 1

        np.testing.assert_allclose(points, mesh.model_points(), atol=0)
        surfaces = mesh.surfaces
        assert set(groups) == set(surfaces) | set(mesh.element_sets)
        for set_name, (e, s) in surfaces.items():  # each edge and side: its boundary sides, as line elements
            sides = np.sort(np.column_stack([mesh.quads[e, s], mesh.quads[e, (s + 1) % 4]]), axis=1)
            got = np.sort(elements(set_name), axis=1)
            assert sorted(map(tuple, got.tolist())) == sorted(map(tuple, sides.tolist()))
        for set_name, ids in mesh.element_sets.items():  # each face and piece: its quads, corners in order
            np.testing.assert_array_equal(np.sort(elements(set_name), axis=0), np.sort(mesh.quads[ids], axis=0))


def test_vtu_carries_every_node_set_and_element_set(tmp_path, hat_mesh):
    hat_mesh.write(tmp_path / "hat.vtu")
    back = meshio.read(tmp_path / "hat.vtu")
    for name, ids in hat_mesh.node_sets.items():
        np.testing.assert_array_equal(np.flatnonzero(back.point_data[f"set_{name}"]), np.sort(ids))
    for name, ids in hat_mesh.element_sets.items():
        np.testing.assert_array_equal(np.flatnonzero(back.cell_data[f"set_{name}"][0]), np.sort(ids))


def test_a_picture_can_show_the_cad_outline_any_metric_and_close_ups(tmp_path):
    import build123d as bd

    roof = bd.Rectangle(600, 0.7).face()  # 850 times as long as wide: close-ups of the worst elements by default
    mesh = ql.mesh_face(roof, size=0.7)
    for metric in ("scaled_jacobian", "aspect_ratio", "skew", "min_angle", "max_angle"):
        path = tmp_path / f"roof_{metric}.png"
        mesh.plot(path, outline=roof, colour_by=metric)
        assert path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    plain, zoomed = tmp_path / "plain.png", tmp_path / "zoomed.png"
    mesh.plot(plain, insets=0)
    mesh.plot(zoomed, insets=2)
    from matplotlib.image import imread

    assert imread(zoomed).shape[0] > 2 * imread(plain).shape[0]  # the close-ups take room below the strip
    with pytest.raises(MeshIOError, match="colour_by must be one of scaled_jacobian, aspect_ratio"):
        mesh.plot(tmp_path / "x.png", colour_by="jacobian")
    assert not (tmp_path / "x.png").exists()


def test_a_mesh_shows_in_build123d_as_one_face_per_element(hat_mesh):
    compound = hat_mesh.to_build123d()
    faces = compound.faces()
    assert len(faces) == len(hat_mesh.quads)
    p = hat_mesh.nodes[hat_mesh.quads]
    area = 0.5 * np.abs((p[..., 0] * np.roll(p[..., 1], -1, axis=1) - np.roll(p[..., 0], -1, axis=1) * p[..., 1]).sum(axis=1)).sum()
    assert sum(f.area for f in faces) == pytest.approx(area, rel=1e-9)
    assert "FACE" in compound.label


@pytest.mark.parametrize("name, order", [("hat", 1), ("t_joint", 2)])
def test_med_holds_every_set_as_a_group(tmp_path, name, order):
    model = load_model(name)
    mesh = ql.mesh_face(model["face"], size=model["SIZE"], order=order)
    mesh.write(tmp_path / "m.med")
    back = meshio.read(tmp_path / "m.med")
    points, elements, node_sets = mesh.element_nodes()
    np.testing.assert_allclose(back.points[:, :2], points, atol=0)
    node_family = back.point_data["point_tags"]
    for set_name, ids in node_sets.items():
        families = [f for f, groups in back.point_tags.items() if set_name in groups]
        np.testing.assert_array_equal(np.flatnonzero(np.isin(node_family, families)), np.unique(ids))
    blocks = {c.type: (c.data, tags) for c, tags in zip(back.cells, back.cell_data["cell_tags"])}
    quads, quad_family = blocks["quad" if order == 1 else "quad8"]
    np.testing.assert_array_equal(quads, elements)
    for set_name, ids in mesh.element_sets.items():
        families = [f for f, groups in back.cell_tags.items() if set_name in groups]
        np.testing.assert_array_equal(np.flatnonzero(np.isin(quad_family, families)), np.sort(ids))
    lines, line_family = blocks["line" if order == 1 else "line3"]
    for set_name, (e, s) in mesh.surfaces.items():  # each edge and side: its boundary sides, as line elements
        families = [f for f, groups in back.cell_tags.items() if set_name in groups]
        got = np.sort(lines[np.isin(line_family, families), :2], axis=1)
        want = np.sort(np.column_stack([mesh.quads[e, s], mesh.quads[e, (s + 1) % 4]]), axis=1)
        assert sorted(map(tuple, got.tolist())) == sorted(map(tuple, want.tolist()))
