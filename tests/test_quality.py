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


def _random_quads(seed: int = 3, count: int = 300) -> tuple[np.ndarray, np.ndarray]:
    """Jittered unit squares (some inverted, one with a collapsed edge, one collapsed to a point): nodes, quads."""
    rng = np.random.default_rng(seed)
    nodes = (SQUARE[None] + rng.normal(0.0, 0.3, (count, 4, 2))).reshape(-1, 2)
    nodes[5] = nodes[4]  # quad 1: a collapsed edge
    nodes[8:12] = nodes[8]  # quad 2: a point
    return nodes, np.arange(4 * count).reshape(count, 4)[rng.permutation(count)]


def test_corner_rows_are_the_corner_jacobians_worked_out_row_by_row():
    from quadlayer_cad.core.planar import norms
    from quadlayer_cad.core.quality import _edges, corner_jacobians, corner_rows

    nodes, quads = _random_quads()
    length, corners = corner_rows(nodes, quads)
    assert np.array_equal(corners, corner_jacobians(nodes, quads).T)  # the same numbers, to the bit
    assert np.array_equal(length, norms(_edges(nodes, quads)[1]).T)
    assert np.array_equal(scaled_jacobian(nodes, quads), np.clip(corner_jacobians(nodes, quads).min(axis=1), -1.0, 1.0))
    edge, point = (int(np.flatnonzero((quads == i).any(axis=1))[0]) for i in (5, 8))
    assert (scaled_jacobian(nodes, quads) < 0).any()  # some inverted
    assert (corners[:, edge] == 0.0).sum() >= 2 and (corners[:, point] == 0.0).all()  # a collapsed edge's corners score 0


def test_smoothing_quality_is_the_least_of_the_corners_and_the_taper_terms():
    from quadlayer_cad.core.quality import edge_terms
    from quadlayer_cad.core.search_constraints import corner_terms
    from quadlayer_cad.core.smoothing import smoothing_quality

    nodes, quads = _random_quads(seed=4)
    _, length, corners = edge_terms(nodes, quads)
    assert np.array_equal(smoothing_quality(nodes, quads), corner_terms(length, corners).min(axis=1))


def test_row_helpers_match_numpys_reductions_and_rolls():
    from quadlayer_cad.core.planar import next_rows, previous_rows, row_max, row_min

    a = np.random.default_rng(5).normal(size=(50, 6))
    a[3, 2] = np.nan  # a NaN wins, as in numpy's min and max
    assert np.array_equal(row_min(a), a.min(axis=1), equal_nan=True) and np.array_equal(row_max(a), a.max(axis=1), equal_nan=True)
    assert np.array_equal(next_rows(a), np.roll(a, -1, axis=0), equal_nan=True)
    assert np.array_equal(previous_rows(a), np.roll(a, 1, axis=0), equal_nan=True)
