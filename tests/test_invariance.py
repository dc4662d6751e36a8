"""Scale invariance, determinism, and the extremes of issue 3."""

import numpy as np
import pytest
from helpers import assert_conforming, load_model, sine_strip

import quadlayer_cad as ql
from quadlayer_cad.cad.profiles import bent_strip


@pytest.mark.parametrize("scale", [1e-3, 1e4])
def test_scaled_strip_gives_the_scaled_mesh(scale):
    g1, g2 = sine_strip(length=30.0, width=1.0)
    p1, p2 = g1.point(np.linspace(0, 1, 500)), g2.point(np.linspace(0, 1, 500))
    reference = ql.mesh_strip(p1, p2, size=1.0)
    scaled = ql.mesh_strip(p1 * scale, p2 * scale, size=scale)
    np.testing.assert_array_equal(scaled.quads, reference.quads)
    np.testing.assert_allclose(scaled.nodes / scale, reference.nodes, rtol=0, atol=1e-9 * 30)


@pytest.mark.parametrize("scale", [1e-3, 1e4])
def test_scaled_cad_face_gives_the_scaled_mesh(scale):
    points = np.array([[0.0, 0.0], [20.0, 0.0], [30.0, 25.0], [60.0, 25.0]])
    reference = ql.mesh_face(bent_strip(points, 4.0, 1.5), size=1.5)
    scaled = ql.mesh_face(bent_strip(points * scale, 4.0 * scale, 1.5 * scale), size=1.5 * scale)
    assert len(scaled.quads) == len(reference.quads)
    np.testing.assert_allclose(scaled.nodes / scale, reference.nodes, rtol=0, atol=1e-7 * 60)


def test_same_input_twice_gives_bit_identical_arrays():
    face = load_model("hat")["face"]
    a, b = ql.mesh_face(face, size=1.5), ql.mesh_face(face, size=1.5)
    for name in ("nodes", "quads", "node_edge", "node_parameter", "element_face"):
        assert np.array_equal(getattr(a, name), getattr(b, name), equal_nan=True), name


def test_hem_with_inner_radius_half_the_thickness():
    mesh = ql.mesh_face(load_model("hem")["face"], size=0.5)
    assert mesh.quality()["inverted"] == 0
    assert_conforming(mesh)


def test_strip_ten_thousand_times_longer_than_wide():
    x = np.linspace(0.0, 10_000.0, 2001)
    g1 = np.column_stack([x, 1.0 + 0.0 * x])
    g2 = np.column_stack([x, 0.0 * x])
    mesh = ql.mesh_strip(g1, g2, size=1.0)
    assert len(mesh.quads) == 10_000
    assert mesh.quality()["min_scaled_jacobian"] == pytest.approx(1.0, abs=1e-6)


def test_cusp_like_bend_meshes_validly_or_says_why():
    # a V whose inner side turns through 160 degrees with a tiny radius
    points = np.array([[0.0, 0.0], [10.0, 0.0], [0.5, 3.5]])
    face = bent_strip(points, 0.55, 1.0)
    try:
        mesh = ql.mesh_face(face, size=1.0)
    except ql.QuadLayerError as error:
        assert str(error)
    else:
        assert mesh.quality()["inverted"] == 0
        assert_conforming(mesh)
