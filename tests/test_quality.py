import numpy as np
import pytest

from quadlayer_cad.core.quality import angles, aspect_ratio, quality_summary, scaled_jacobian, signed_area, skew

SQUARE = np.array([[0, 0], [1, 0], [1, 1], [0, 1]], float)
RHOMBUS = np.array([[0, 0], [1, 0], [1.5, np.sqrt(3) / 2], [0.5, np.sqrt(3) / 2]])
BOWTIE = np.array([[0, 0], [1, 1], [1, 0], [0, 1]], float)
RECTANGLE = np.array([[0, 0], [2, 0], [2, 1], [0, 1]], float)
ONE = np.array([[0, 1, 2, 3]])


def test_scaled_jacobian_of_known_quads():
    assert scaled_jacobian(SQUARE, ONE)[0] == pytest.approx(1.0)
    assert scaled_jacobian(RHOMBUS, ONE)[0] == pytest.approx(np.sqrt(3) / 2)
    assert scaled_jacobian(BOWTIE, ONE)[0] < 0
    assert scaled_jacobian(SQUARE[::-1], ONE)[0] == pytest.approx(-1.0)


def test_aspect_ratio_skew_and_angles():
    assert aspect_ratio(SQUARE, ONE)[0] == pytest.approx(1.0)
    assert aspect_ratio(RECTANGLE, ONE)[0] == pytest.approx(1.5)
    assert skew(SQUARE, ONE)[0] == pytest.approx(0.0)
    assert skew(RHOMBUS, ONE)[0] == pytest.approx(0.5)
    lo, hi = angles(RHOMBUS, ONE)
    assert lo[0] == pytest.approx(60.0) and hi[0] == pytest.approx(120.0)


def test_degenerate_quad_scores_zero():
    collapsed = np.array([[0, 0], [1, 0], [1, 0], [0, 1]], float)
    assert scaled_jacobian(collapsed, ONE)[0] == 0.0


def test_summary_counts_inverted_elements():
    nodes = np.concatenate([SQUARE, BOWTIE + 3])
    summary = quality_summary(nodes, np.array([[0, 1, 2, 3], [4, 5, 6, 7]]))
    assert summary["inverted"] == 1 and summary["elements"] == 2
    assert signed_area(SQUARE, ONE)[0] == pytest.approx(1.0)


def test_a_quad_collapsed_to_a_triangle_scores_zero():
    from quadlayer_cad.core.quality import opposite_edge_ratio

    nodes = np.array([[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [1.0 - 1e-12, 1.0]])
    quad = np.array([[0, 1, 2, 3]])
    assert scaled_jacobian(nodes, quad)[0] == 0.0
    assert opposite_edge_ratio(nodes, quad)[0] < 1e-11
    thin = np.array([[0.0, 0.0], [20.0, 0.0], [20.0, 1.0], [0.0, 1.0]])  # thin but even: not tapering
    assert opposite_edge_ratio(thin, quad)[0] == 1.0
