import numpy as np
import pytest
from helpers import assert_conforming, assert_counter_clockwise, cad_edge_distances, load_model, model_size, straight_strip

import quadlayer_cad as ql
from quadlayer_cad import OptionError


def test_straight_strip_in_four_layers():
    g1, g2 = straight_strip(10.0, 1.0)
    mesh = ql.mesh_strip(g1, g2, size=1.0, layers=4)
    assert mesh.quads.shape == (40, 4) and len(mesh.nodes) == 11 * 5
    from quadlayer_cad.core.quality import signed_area

    np.testing.assert_allclose(signed_area(mesh.nodes, mesh.quads), 0.25)
    assert mesh.quality()["max_aspect_ratio"] == pytest.approx(2.5)  # Verdict, for a 1 x 0.25 rectangle
    assert_conforming(mesh)
    assert_counter_clockwise(mesh)
    assert np.sum(mesh.node_edge == -1) == 9 * 3  # interior nodes carry no edge


@pytest.mark.parametrize("name", ["tire", "hat"])
def test_cad_model_in_four_layers(name):
    model = load_model(name)
    single = ql.mesh_face(model["face"], size=model["MIN_WIDTH"])
    layered = ql.mesh_face(model["face"], size=model["MIN_WIDTH"], layers=4)
    assert len(layered.quads) == 4 * len(single.quads)
    assert layered.quality()["min_scaled_jacobian"] >= 0.5
    assert_conforming(layered)
    distance = cad_edge_distances(layered, model["face"])
    boundary = layered.node_edge >= 0
    assert distance[boundary].max() <= 1e-9 * model_size(model["face"])
    assert len(layered.node_sets["PI1"]) == 5 and len(layered.node_sets["PI2"]) == 5


def test_curved_end_nodes_lie_on_the_arc():
    import build123d as bd

    face = bd.Face(bd.Wire([bd.CenterArc((0, 0), 1.0, -90, 180), bd.Line((0, 1), (-20, 1)),
                            bd.CenterArc((-20, 0), 1.0, 90, 180), bd.Line((-20, -1), (0, -1))]))
    mesh = ql.mesh_face(face, size=1.0, layers=3, ends=(0, 2))
    distance = cad_edge_distances(mesh, face)
    assert distance[mesh.node_edge >= 0].max() <= 1e-9 * 22
    assert mesh.quality()["inverted"] == 0


@pytest.mark.parametrize("layers", [0, -1, 1.5, "2", True])
def test_layers_below_one_or_not_whole_is_an_option_error(layers):
    g1, g2 = straight_strip()
    with pytest.raises(OptionError, match="layers must be a whole number >= 1"):
        ql.mesh_strip(g1, g2, size=1.0, layers=layers)


@pytest.mark.parametrize("toward", [ql.Toward.GAMMA1, ql.Toward.GAMMA2, ql.Toward.BOTH, "gamma2"])
def test_biased_layers_are_thinnest_at_the_chosen_side(toward):
    g1, g2 = straight_strip(10.0, 1.0)  # Γ1 at y = 1, Γ2 at y = 0
    mesh = ql.mesh_strip(g1, g2, size=1.0, layers=4, bias=2.0, toward=toward)
    ys = np.sort(np.unique(np.round(mesh.nodes[:, 1], 12)))[::-1]  # from Γ1 down to Γ2
    thickness = -np.diff(ys)
    side = ql.Toward(toward) if isinstance(toward, str) else toward
    if side is ql.Toward.GAMMA1:
        np.testing.assert_allclose(thickness, np.array([1, 2, 4, 8]) / 15)
    elif side is ql.Toward.GAMMA2:
        np.testing.assert_allclose(thickness, np.array([8, 4, 2, 1]) / 15)
    else:
        assert thickness[0] == pytest.approx(thickness[-1]) and thickness[1] > thickness[0]
    assert_conforming(mesh)


@pytest.mark.parametrize("bias, toward, message", [(0.5, "gamma1", "growth ratio >= 1"), (2.0, "middle", "toward must be one of")])
def test_bad_bias(bias, toward, message):
    g1, g2 = straight_strip()
    with pytest.raises(OptionError, match=message):
        ql.mesh_strip(g1, g2, size=1.0, layers=3, bias=bias, toward=toward)


def test_laplacian_smoothing_evens_a_jittered_grid_and_never_lowers_its_worst_element():
    from quadlayer_cad.core.coons import grid_quads
    from quadlayer_cad.core.quality import scaled_jacobian
    from quadlayer_cad.core.smoothing import smooth_interior

    ids = np.arange(49).reshape(7, 7)
    x, y = np.meshgrid(np.arange(7.0), np.arange(7.0), indexing="ij")
    even = np.column_stack([x.ravel(), y.ravel()])
    quads = grid_quads(ids)
    inner = np.zeros(49, bool)
    inner[ids[1:-1, 1:-1].ravel()] = True
    jittered = even.copy()
    jittered[inner] += np.random.default_rng(6).uniform(-0.3, 0.3, (int(inner.sum()), 2))
    smoothed = smooth_interior(jittered, quads, inner, sweeps=50)
    assert np.array_equal(smoothed[~inner], jittered[~inner])  # the boundary stays
    assert scaled_jacobian(smoothed, quads).min() > scaled_jacobian(jittered, quads).min()
    assert np.abs(smoothed - even).max() < 0.2 * np.abs(jittered - even).max()  # towards the even grid
