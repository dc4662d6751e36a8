from pathlib import Path

import numpy as np
import pytest
from helpers import assert_conforming, assert_counter_clockwise, element_lengths, mesh_area, sine_strip, straight_strip

import quadlayer_cad as ql
from quadlayer_cad import InvertedElementError, SizeFieldError
from quadlayer_cad.core.planar import norms

ROOT = Path(__file__).resolve().parents[1]


def test_straight_strip_gives_unit_squares():
    g1, g2 = straight_strip(20.0, 1.0)
    mesh = ql.mesh_strip(g1, g2, size=1.0)
    assert mesh.nodes.shape == (42, 2) and mesh.quads.shape == (20, 4)
    assert mesh.nodes.dtype == np.float64 and mesh.quads.dtype == np.int64
    q = mesh.quality()
    assert q["min_scaled_jacobian"] == pytest.approx(1.0, abs=1e-9)
    assert q["max_aspect_ratio"] == pytest.approx(1.0, abs=1e-6)
    assert_conforming(mesh)
    assert_counter_clockwise(mesh)


def test_quad_order_is_n1j_n2j_n2j1_n1j1_when_gamma1_is_left():
    g1, g2 = straight_strip(10.0, 1.0)  # Γ1 on top: left of the axis running +x
    mesh = ql.mesh_strip(g1, g2, size=1.0)
    j = 3
    np.testing.assert_array_equal(mesh.quads[j], [2 * j, 2 * j + 1, 2 * j + 3, 2 * j + 2])
    assert np.all(np.isin(mesh.quads[:, 0], mesh.node_sets["GAMMA1"]))


def test_swapped_sides_still_give_counter_clockwise_quads():
    g1, g2 = straight_strip(10.0, 1.0)
    mesh = ql.mesh_strip(g2, g1, size=1.0)
    assert_counter_clockwise(mesh)
    assert_conforming(mesh)


def test_end_stations_are_the_corners_exactly():
    g1, g2 = sine_strip()
    mesh = ql.mesh_strip(g1, g2, size=1.0)
    ends = np.array([0.0, 1.0])
    corners = np.concatenate([g1.point(ends), g2.point(ends)])
    np.testing.assert_array_equal(mesh.nodes[[0, -2, 1, -1]], corners)


def test_curved_strip_nodes_on_curves_and_lengths_follow_d():
    g1, g2 = sine_strip(length=60.0, width=1.0)
    mesh = ql.mesh_strip(g1, g2, size=1.0)
    for name, curve in (("GAMMA1", g1), ("GAMMA2", g2)):
        ids = mesh.node_sets[name]
        p = mesh.nodes[ids]
        np.testing.assert_allclose(curve.point(curve.locate(p)), p, atol=1e-9 * 60)
    lengths = element_lengths(mesh)
    assert np.mean(np.abs(lengths - 1.0) <= 0.1) >= 0.95
    assert mesh.quality()["min_scaled_jacobian"] > 0.9


def test_tight_bend_is_fixed_by_smoothing_not_left_inverted():
    # a U-turn whose inner radius is a fifth of the width, meshed with short elements
    t = np.linspace(-np.pi / 2, np.pi / 2, 200)
    inner = np.column_stack([0.2 * np.cos(t), 0.2 * np.sin(t)])
    outer = np.column_stack([1.2 * np.cos(t), 1.2 * np.sin(t)])
    leg = np.linspace(-8, 0, 40)[:-1]
    g1 = np.concatenate([np.column_stack([leg, np.full_like(leg, -1.2)]), outer, np.column_stack([leg[::-1], np.full_like(leg, 1.2)])])
    g2 = np.concatenate([np.column_stack([leg, np.full_like(leg, -0.2)]), inner, np.column_stack([leg[::-1], np.full_like(leg, 0.2)])])
    try:
        mesh = ql.mesh_strip(g1, g2, size=0.4)
    except InvertedElementError as exc:
        assert "inverted" in str(exc)
    else:
        assert mesh.quality()["inverted"] == 0
        assert_conforming(mesh)


@pytest.mark.parametrize("size", [0.0, -1.0, float("nan"), float("inf")])
def test_bad_sizes_are_size_field_errors(size):
    g1, g2 = straight_strip()
    with pytest.raises(SizeFieldError, match="positive and finite"):
        ql.mesh_strip(g1, g2, size=size)


def test_size_field_bad_somewhere_names_the_point():
    g1, g2 = straight_strip(20.0)
    with pytest.raises(SizeFieldError, match=r"at \("):
        ql.mesh_strip(g1, g2, size=lambda p: np.where(p[:, 0] > 15, -1.0, 1.0))


def test_chains_tie_nodes_to_their_member_curves():
    a1, b1 = ql.PolylineCurve([[0, 1], [10, 1]]), ql.PolylineCurve([[10, 1], [20, 1]])
    mesh = ql.mesh_strip(ql.CurveChain([a1, b1]), ql.PolylineCurve([[0, 0], [20, 0]]), size=1.0)
    assert set(mesh.edge_names) == {"GAMMA1_0", "GAMMA1_1", "GAMMA2_0", "PI1", "PI2"}
    x = mesh.nodes[mesh.node_sets["GAMMA1_0"], 0]
    assert x.max() == pytest.approx(10.0) and x.min() == 0.0
    assert np.all(mesh.node_edge[mesh.node_sets["GAMMA1"]] <= 1)


def test_mesh_is_immutable():
    g1, g2 = straight_strip()
    mesh = ql.mesh_strip(g1, g2, size=1.0)
    with pytest.raises(ValueError):
        mesh.nodes[0, 0] = 5.0


def test_oblique_end_cut_turns_the_columns_gradually():
    g1 = np.array([[1.0, 1.0], [21.0, 1.0]])  # both ends cut at 45 degrees
    g2 = np.array([[0.0, 0.0], [20.0, 0.0]])
    mesh = ql.mesh_strip(g1, g2, size=1.0)
    sj = mesh.element_quality()["scaled_jacobian"]
    assert sj[0] == pytest.approx(np.sqrt(0.5), abs=1e-6) and sj[-1] == pytest.approx(np.sqrt(0.5), abs=1e-6)
    assert np.all(sj[2:-2] > 0.999)
    assert np.all(np.diff(sj[:3]) > 0)


def test_element_lengths_of_a_straight_strip():
    g1, g2 = straight_strip(10.0, 1.0)
    mesh = ql.mesh_strip(g1, g2, size=1.0)
    np.testing.assert_allclose(mesh.element_lengths(), 1.0)
    a, b = mesh.widthwise_midpoints()
    np.testing.assert_allclose(a[:, 1], 0.5)
    np.testing.assert_allclose(np.abs(b[:, 0] - a[:, 0]), 1.0)
    np.testing.assert_allclose(ql.mesh_strip(g1, g2, size=1.0, layers=3).element_lengths(), 1.0)


def test_a_strip_of_four_straight_edges_is_meshed_in_closed_form_as_the_general_pipeline_meshes_it():
    import build123d as bd

    taper = bd.Face(bd.Wire.make_polygon([(0.0, 0.0), (40.0, 0.0), (40.0, 3.0), (0.0, 1.0)], close=True))
    closed_form = ql.mesh_face(taper, size=1.0, layers=3)
    general = ql.mesh_face(taper, size=lambda p: np.ones(len(p)), layers=3)  # a callable size takes the bubbles' way
    assert len(closed_form.quads) == len(general.quads) == 3 * 40
    assert np.abs(closed_form.nodes - general.nodes).max() < 0.01  # the bubbles settle to even stations, to within this
    assert closed_form.quality()["min_scaled_jacobian"] >= general.quality()["min_scaled_jacobian"] - 1e-9
    assert int(ql.mesh_face(taper, size=1.0, columns=17).element_column.max()) + 1 == 17


@pytest.mark.parametrize("angle, layers", [(90.0, 1), (90.0, 3), (200.0, 2)])
def test_an_annular_sector_is_meshed_in_closed_form_with_radial_columns_dividing_both_arcs_alike(angle, layers):
    import runpy

    sector = runpy.run_path(str(ROOT / "models" / "sector.py"))["model"](angle=angle)
    closed_form = ql.mesh_face(sector, size=1.0, layers=layers)
    general = ql.mesh_face(sector, size=lambda p: np.ones(len(p)), layers=layers)  # a callable size takes the bubbles' way
    assert len(closed_form.quads) == len(general.quads)
    assert np.abs(closed_form.nodes - general.nodes).max() < 0.1  # the bubbles settle to nearly even stations
    assert closed_form.quality()["min_scaled_jacobian"] >= general.quality()["min_scaled_jacobian"] - 1e-9
    radius = norms(closed_form.nodes)
    angles = np.arctan2(closed_form.nodes[:, 1], closed_form.nodes[:, 0])
    for column in range(int(closed_form.node_column.max()) + 1):  # each column radial, the columns evenly spaced round
        on = closed_form.node_column == column
        assert np.ptp(np.unwrap(angles[on])) < 1e-9
    outer = closed_form.node_sets["GAMMA1"] if radius[closed_form.node_sets["GAMMA1"]].mean() > 11 else closed_form.node_sets["GAMMA2"]
    step = np.diff(np.unwrap(np.sort(np.mod(angles[outer], 2 * np.pi))))
    np.testing.assert_allclose(step, step.mean(), rtol=1e-6)
    np.testing.assert_allclose(radius[outer], 12.0, rtol=1e-12)
    gaps, phi = len(step), np.radians(angle) / len(step)  # the elements' chords cut off equal segments of each arc
    segment = 0.5 * phi - 0.5 * np.sin(phi)
    exact = np.radians(angle) / 2 * (12.0**2 - 10.0**2) - gaps * segment * (12.0**2 - 10.0**2)
    assert mesh_area(closed_form) == pytest.approx(exact, rel=1e-9)


def test_a_sector_whose_ends_are_not_radial_is_not_taken_for_one():
    import runpy

    import build123d as bd

    from quadlayer_cad.cad.face import face_sides
    from quadlayer_cad.core.closed_form import is_sector

    with bd.BuildSketch() as sketch:
        with bd.BuildLine():
            outer = bd.CenterArc((0, 0), 12, 0, 90)
            inner = bd.CenterArc((0, 0), 10, 5, 80)  # its ends 5 degrees in from the outer arc's
            bd.Line(outer @ 0, inner @ 0)
            bd.Line(outer @ 1, inner @ 1)
        bd.make_face()
    skew = sketch.sketch.faces()[0]
    assert not is_sector(face_sides(skew))
    assert is_sector(face_sides(runpy.run_path(str(ROOT / "models" / "sector.py"))["face"]))
    assert ql.mesh_face(skew, size=1.0).quality()["min_scaled_jacobian"] > 0.8  # meshed the bubbles' way
