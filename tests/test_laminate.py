"""Laminates: a stack of plies meshed as one conforming mesh (paper §1)."""

import meshio
import numpy as np
import pytest
from helpers import ROOT, assert_conforming, exact_face_area, load_model

import quadlayer_cad as ql
from quadlayer_cad import GeometryError


@pytest.fixture(scope="module")
def plies():
    return load_model("laminate")["faces"]


@pytest.mark.parametrize("layers", [1, 2])
def test_three_plies_round_trip_with_one_element_set_each(tmp_path, plies, layers):
    names = ["INNER", "CORE", "OUTER"]
    mesh = ql.mesh_faces(plies, size=2.0, names=names, layers=layers)
    assert_conforming(mesh)
    assert mesh.quality()["min_scaled_jacobian"] >= 0.5
    path = tmp_path / "laminate.inp"
    mesh.write(path)
    back = meshio.read(path)
    assert set(back.cell_sets) == set(names)
    quads = back.cells[0].data
    points = back.points[:, :2]
    for name, face in zip(names, plies):
        cells = quads[back.cell_sets[name][0]]
        p = points[cells]
        area = 0.5 * np.sum(p[:, :, 0] * np.roll(p[:, :, 1], -1, axis=1) - np.roll(p[:, :, 0], -1, axis=1) * p[:, :, 1])
        assert area == pytest.approx(exact_face_area(face), rel=0.005), name


def test_interface_nodes_are_shared(plies):
    mesh = ql.mesh_faces(plies, size=2.0, names=["INNER", "CORE", "OUTER"])
    # the inner ply's outer arc (edge 2) is the core ply's inner arc (edge 0)
    inner_outer = set(mesh.node_sets["INNER_EDGE_2"].tolist())
    core_inner = set(mesh.node_sets["CORE_EDGE_0"].tolist())
    assert inner_outer == core_inner and len(inner_outer) > 10
    elements_inner = set(mesh.quads[mesh.element_sets["INNER"]].ravel().tolist())
    elements_core = set(mesh.quads[mesh.element_sets["CORE"]].ravel().tolist())
    assert inner_outer <= elements_inner & elements_core
    rounded = np.round(mesh.nodes, 9)
    assert len(np.unique(rounded, axis=0)) == len(mesh.nodes)  # no duplicated interface nodes


def test_the_order_of_the_faces_does_not_matter(plies):
    a = ql.mesh_faces(plies, size=2.0)
    b = ql.mesh_faces([plies[2], plies[0], plies[1]], size=2.0)
    assert len(a.quads) == len(b.quads)
    np.testing.assert_allclose(np.sort(a.nodes, axis=0), np.sort(b.nodes, axis=0), atol=1e-9)


def test_faces_that_do_not_touch_are_refused(plies):
    import build123d as bd

    apart = bd.Pos(0, 100) * plies[1]
    with pytest.raises(GeometryError, match="do not form one stack"):
        ql.mesh_faces([plies[0], apart], size=2.0)
    with pytest.raises(GeometryError, match="at least two faces"):
        ql.mesh_faces([plies[0]], size=2.0)


def test_laminate_model_runs(tmp_path, monkeypatch):
    import runpy

    monkeypatch.chdir(tmp_path)
    runpy.run_path(str(ROOT / "models" / "laminate.py"), run_name="__main__")
    assert (tmp_path / "laminate_model.png").stat().st_size > 10_000


def test_laminate_on_the_command_line(tmp_path, capsys):
    from quadlayer_cad.cli.main import EXIT_OK, main

    out = tmp_path / "lam.inp"
    assert main(["mesh", str(ROOT / "models" / "laminate.py"), "--size", "2", "--layers", "2", "-o", str(out)]) == EXIT_OK
    assert len(meshio.read(out).cell_sets) == 3


def test_a_stack_with_a_lone_corner_is_refused_saying_where():
    """A ramp's corners are lone corners in one strip (a mitre along the bisector); in a coated ramp that cut would miss
    the interface's own corners, so the stack is refused as before, saying where, not left to the guard."""
    import build123d as bd

    substrate = bd.Polygon((-15, -1), (15, -1), (15, 0.2), (1.4, 0.2), (0, 1), (-15, 1), align=None).face()
    coating = bd.Polygon((-15, 1), (0, 1), (1.4, 0.2), (15, 0.2), (15, 0.5), (1.5, 0.5), (0.1, 1.3), (-15, 1.3), align=None).face()
    assert ql.mesh_face(substrate, size=0.5).quality()["min_scaled_jacobian"] > 0.95
    with pytest.raises(ql.NotNarrowError, match=r"a long side has a sharp corner: it turns by .*° at once at \("):
        ql.mesh_faces([substrate, coating], size=0.5)
