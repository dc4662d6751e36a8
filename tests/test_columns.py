"""What a fair FE comparison and a convergence study need: an exact number of columns, the conventional mesh
with layers, a face's long sides."""

import numpy as np
import pytest
from helpers import edge_use, load_model

import quadlayer_cad as ql


@pytest.mark.parametrize("columns", [7, 30, 66, 131])
def test_a_strip_gets_exactly_the_columns_asked_for(columns):
    tire = load_model("tire")
    mesh = ql.mesh_face(tire["face"], size=tire["SIZE"], columns=columns, layers=2)
    assert int(mesh.element_column.max()) + 1 == columns and len(mesh.quads) == 2 * columns
    assert mesh.quality()["inverted"] == 0


@pytest.mark.parametrize("layers", [1, 3])
def test_a_strip_with_round_ends_gets_the_columns_asked_for_between_its_caps(layers):
    """The caps are meshed on their own beyond the end columns (a trapezoid at one layer, blocks with more)."""
    import build123d as bd

    slot = bd.SlotCenterToCenter(30, 2).face()
    mesh = ql.mesh_face(slot, size=1.0, columns=20, layers=layers)
    assert len(mesh.quads) == 20 * layers + 2 * {1: 1, 3: 4}[layers]  # the columns, and each cap's quads
    assert mesh.quality()["min_scaled_jacobian"] > 0.85


def test_the_columns_are_spread_as_the_size_field_asks():
    wavy = load_model("wavy")
    field = ql.CurvatureBased(0.3, 2.0)
    free = ql.mesh_face(wavy["face"], size=field)
    counted = ql.mesh_face(wavy["face"], size=field, columns=2 * len(free.quads))
    assert len(counted.quads) == 2 * len(free.quads)
    lengths, free_lengths = counted.element_lengths(), free.element_lengths()
    resampled = np.interp(np.linspace(0, 1, len(free_lengths)), np.linspace(0, 1, len(lengths)), lengths)
    assert np.corrcoef(resampled, free_lengths)[0, 1] > 0.8  # short where the free mesh is short: the same spread, halved
    assert lengths.max() / lengths.min() > 2.0  # graded as the field asks, not even


def test_columns_are_refused_where_a_face_is_meshed_piece_by_piece():
    for name, match in (("bracket", "meshed piece by piece"), ("tube", "a ring's are as the size asks"), ("t_joint", "several arms")):
        model = load_model(name)
        with pytest.raises(ql.OptionError, match=match):
            ql.mesh_face(model["face"], size=model["SIZE"], columns=10)
    with pytest.raises(ql.OptionError, match="columns must be a whole number >= 1; got 0"):
        ql.mesh_face(load_model("tire")["face"], size=6.0, columns=0)


def test_the_conventional_mesh_has_the_same_columns_and_layers():
    tire = load_model("tire")
    sides = ql.face_sides(tire["face"])
    ours = ql.mesh_face(tire["face"], size=tire["SIZE"], columns=40, layers=3)
    nodes, quads = ql.uniform_node_mesh(sides.gamma1, sides.gamma2, 40, layers=3)
    assert quads.shape == ours.quads.shape == (120, 4) and nodes.shape == (41 * 4, 2)
    _, counts = edge_use(quads)
    assert counts.max() == 2 and len(np.unique(quads)) == len(nodes)  # conforming, every node used
    p = nodes[quads]
    area = 0.5 * (p[..., 0] * np.roll(p[..., 1], -1, axis=1) - np.roll(p[..., 0], -1, axis=1) * p[..., 1]).sum(axis=1)
    assert (area > 0).all()  # counter-clockwise
