"""The max-min node search (quadlayer_cad.core.node_search) and its constraints' derivatives (quadlayer_cad.core.search_constraints)."""

from __future__ import annotations

import numpy as np
from user_shapes import BRANCHES

import quadlayer_cad as ql
from quadlayer_cad import BSplineCurve
from quadlayer_cad.core.node_search import raise_worst
from quadlayer_cad.core.planar import norms
from quadlayer_cad.core.quality import aspect_ratio, edge_terms, scaled_jacobian
from quadlayer_cad.core.search_constraints import SearchConstraints, corner_terms, quality_gradient, term_gradients
from quadlayer_cad.core.smoothing import smoothing_quality


def test_the_quality_gradient_is_the_finite_difference_of_the_smoothing_quality():
    rng = np.random.default_rng(7)
    square = np.array([[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]])
    tapering = np.array([[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.95, 1.0]])  # edge 2 shrinking: the taper guard binds
    quads = np.array([[0, 1, 2, 3]])
    assert smoothing_quality(tapering, quads)[0] < scaled_jacobian(tapering, quads)[0]
    for nodes in [square + 0.2 * rng.standard_normal((4, 2)) for _ in range(50)] + [tapering]:
        analytic = quality_gradient(nodes, quads)[0]
        step = 1e-7
        numeric = np.zeros((4, 2))
        for k in range(4):
            for c in range(2):
                moved = nodes.copy()
                moved[k, c] += step
                numeric[k, c] = (smoothing_quality(moved, quads)[0] - smoothing_quality(nodes, quads)[0]) / step
        assert np.abs(analytic - numeric).max() < 1e-4


def test_each_terms_gradient_is_its_finite_difference_and_the_least_term_is_the_smoothing_quality():
    rng = np.random.default_rng(3)
    square = np.array([[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]])
    quads = np.array([[0, 1, 2, 3]])
    for nodes in [square + 0.2 * rng.standard_normal((4, 2)) for _ in range(30)]:
        terms = corner_terms(*edge_terms(nodes, quads)[1:])[0]  # (6,)
        assert terms.min() == smoothing_quality(nodes, quads)[0]
        analytic = term_gradients(*edge_terms(nodes, quads)[:2], np.zeros(6, np.int64), np.arange(6))  # (6, 4, 2)
        step = 1e-7
        numeric = np.zeros((6, 4, 2))
        for k in range(4):
            for c in range(2):
                moved = nodes.copy()
                moved[k, c] += step
                numeric[:, k, c] = (corner_terms(*edge_terms(moved, quads)[1:])[0] - terms) / step
        assert np.abs(analytic - numeric).max() < 1e-4


def _arc_strip(bulge: float = 0.0):
    """Two rows of quads under a quarter circle of radius 2 (its inner row ends on the x and y axes): nodes (15, 2),
    quads (8, 4), the arc as a curve and which nodes lie on it; ``bulge`` pushes the middle nodes off centre."""
    angles = np.linspace(0.0, np.pi / 2, 5)
    rings = [0.8, 1.4, 2.0]
    nodes = np.array([[r * np.cos(a), r * np.sin(a)] for r in rings for a in angles])
    nodes[5:10] += bulge * np.array([1.0, -0.6])
    quads = np.array([[r * 5 + k, (r + 1) * 5 + k, (r + 1) * 5 + k + 1, r * 5 + k + 1] for r in range(2) for k in range(4)])  # counter-clockwise
    arc = BSplineCurve.interpolate(2.0 * np.column_stack([np.cos(t := np.linspace(0.0, np.pi / 2, 200)), np.sin(t)]))
    return nodes, quads, arc, np.arange(10, 15)


def test_the_search_raises_the_worst_element_and_keeps_sliding_nodes_on_their_curve():
    nodes, quads, arc, on_arc = _arc_strip(bulge=0.25)
    ids = np.arange(5, 15)
    curves = [None] * 5 + [arc] * 5
    before = smoothing_quality(nodes, quads).min()
    moved, s = raise_worst(nodes, quads, ids, curves)
    assert smoothing_quality(moved, quads).min() > before + 0.05
    np.testing.assert_allclose(norms(moved[on_arc]), 2.0, atol=1e-9)  # on the arc, exactly: not on its tangents
    np.testing.assert_allclose(moved[on_arc[[0, -1]]], nodes[on_arc[[0, -1]]], atol=1e-12)  # its end nodes stay
    np.testing.assert_allclose(arc.point(s[5:]), moved[on_arc], atol=1e-9)


def test_the_search_holds_elements_at_their_floors():
    nodes, quads, arc, _ = _arc_strip(bulge=0.25)
    ids = np.arange(5, 15)
    curves = [None] * 5 + [arc] * 5
    held = np.zeros(len(quads), bool)
    held[:4] = True  # the inner row: not raised, only held at its worst while the outer row rises
    worst = smoothing_quality(nodes, quads[held]).min()
    moved, _ = raise_worst(nodes, quads, ids, curves, raised=~held, floor=np.where(held, worst, np.nan))
    assert smoothing_quality(moved, quads[held]).min() >= worst - 1e-12
    assert smoothing_quality(moved, quads[~held]).min() > smoothing_quality(nodes, quads[~held]).min()
    unheld, _ = raise_worst(nodes, quads, ids, curves, raised=~held)  # the floor binds: without it the inner row falls
    assert smoothing_quality(unheld, quads[held]).min() < worst - 1e-3


def test_a_floor_above_an_elements_quality_holds_it_at_its_own():
    nodes, quads, arc, _ = _arc_strip(bulge=0.25)
    ids = np.arange(5, 15)
    curves = [None] * 5 + [arc] * 5
    own = smoothing_quality(nodes, quads)
    moved, _ = raise_worst(nodes, quads, ids, curves, floor=np.full(len(quads), 1.0))  # out of reach: each held at its own
    assert (smoothing_quality(moved, quads) >= own - 1e-12).all()


def test_the_search_constraints_jacobian_is_their_finite_difference():
    """Every row of the search's constraints (each term held to t or to a floor, then each element's thinness held to
    its floor): its derivatives with respect to the inner nodes' coordinates, a sliding node's distance along its
    osculating circle and t, against finite differences of the rows themselves; with each row's term fixed (a small
    search) and chosen as its element's worst where it is evaluated (a large one)."""
    rng = np.random.default_rng(3)
    nodes = np.array([[0.0, 0.0], [1.0, 0.0], [2.0, 0.0], [0.0, 0.3], [1.0, 0.3], [2.0, 0.3]]) + 0.03 * rng.standard_normal((6, 2))
    local = np.array([[0, 1, 4, 3], [1, 2, 5, 4]])
    column = np.full((2, 4), -1)
    column[0, 2] = column[1, 3] = 0  # node 4 moves freely: variables 0, 1
    column[0, 1] = column[1, 0] = 2  # node 1 slides along a circle: variable 2 (n = 2)
    tangent, bend = np.array([[0.8, 0.6]]), np.array([[-0.3, 0.4]])  # its tangent, and κ times its left normal
    fixed = (np.array([0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 1, 1]), np.tile(np.arange(6), 2))
    worst = (np.array([0, 1]), np.array([-1, -1]))
    for element, term in (fixed, worst):
        aim = np.where(np.arange(len(term)) < len(term) // 2, 0.0, 0.3)  # the first half held to t, the rest to 0.3
        constraints = SearchConstraints(nodes, local, column, 2, tangent, bend, element, term, aim, len(term) // 2, 10.0)
        z = np.array([nodes[4, 0] + 0.05, nodes[4, 1] - 0.03, 0.02, 0.4])
        analytic = constraints.jacobian(z)
        numeric = np.zeros_like(analytic)
        for k in range(len(z)):
            step = np.zeros(len(z))
            step[k] = 1e-7
            numeric[:, k] = (constraints.values(z + step) - constraints.values(z)) / 1e-7
        assert analytic.shape == (len(term) + 2, 4)
        np.testing.assert_allclose(analytic, numeric, atol=1e-5)
        moved = nodes.copy()
        moved[4] = z[:2]
        moved[1] = nodes[1] + z[2] * tangent[0] + 0.5 * z[2] ** 2 * bend[0]
        assert np.array_equal(constraints.quality(z), smoothing_quality(moved, local))  # the same numbers, to the bit


def test_no_search_leaves_a_sliver_where_arms_step_up_beside_a_step():
    """Where an arm steps several layers up at its end (a thick foot under two lips, a lip four times as thick as the
    others), the searches along its layer steps left elements 48 and 202 times as long as wide (their scaled
    Jacobians 0.84 and 0.71, blind to it); each search now keeps every element's shortest edge at least a tenth of
    its longest, or as it was."""
    for name in ("y_thick_foot", "y_one_thick_lip", "stepped_t"):
        mesh = ql.mesh_face(BRANCHES[name](), size=0.75)
        assert aspect_ratio(mesh.nodes, mesh.quads).max() < 10.0
        assert mesh.quality()["min_scaled_jacobian"] > 0.65


def _grid(nx: int, ny: int) -> tuple[np.ndarray, np.ndarray]:
    """A grid of unit squares, nx by ny: nodes ((nx + 1) (ny + 1), 2), node i * (ny + 1) + j at (i, j), quads (nx ny, 4)."""
    x, y = np.meshgrid(np.arange(nx + 1.0), np.arange(ny + 1.0), indexing="ij")
    at = (lambda i, j: i * (ny + 1) + j)
    quads = np.array([[at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)] for i in range(nx) for j in range(ny)])
    return np.column_stack([x.ravel(), y.ravel()]), quads


def _search_runs(monkeypatch) -> list:
    """The iterations of each SLSQP run the searches make from here on (a list that fills as they run)."""
    import scipy.optimize

    runs, minimize = [], scipy.optimize.minimize

    def counted(*args, **kwargs):
        result = minimize(*args, **kwargs)
        runs.append(int(result.nit))
        return result

    monkeypatch.setattr(scipy.optimize, "minimize", counted)
    return runs


def test_a_search_stops_once_its_worst_element_reaches_what_a_fixed_corner_allows(monkeypatch):
    nodes, quads = _grid(6, 3)
    nodes[1] = [0.75, 1.0]  # the first element's corner at (0, 0) is 53°, and none of its nodes moves: 0.8 at most
    nodes[9] += [0.45, 0.4]  # (2, 1)
    inner = np.array([i * 4 + j for i in range(1, 6) for j in (1, 2) if (i, j) != (1, 1)])
    runs = _search_runs(monkeypatch)
    moved, _ = raise_worst(nodes, quads, inner, [None] * len(inner))
    assert smoothing_quality(nodes, quads).min() < 0.3
    assert 0.8 - 5e-4 <= smoothing_quality(moved, quads).min() <= 0.8 + 1e-12
    assert len(runs) == 1  # at the bound it stops: no run again from its best

