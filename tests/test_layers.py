import numpy as np
import pytest

import quadlayer_cad as ql
from quadlayer_cad import OptionError
from helpers import assert_conforming, assert_counter_clockwise, cad_edge_distances, load_model, model_size, straight_strip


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
