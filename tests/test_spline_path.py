"""SplinePath: B-spline spans in power form, joined chains and reversed paths agree with scipy and
with member-by-member evaluation."""

import numpy as np
import pytest
from scipy.integrate import quad
from scipy.interpolate import BSpline

from quadlayer_cad import BSplineCurve, CurveChain
from quadlayer_cad.core.spline_path import SplinePath, bezier_coefficients, span_coefficients


def bezier_form_spline(degree, spans, rng):
    """Knots, homogeneous control points (n, 3) and breaks of a random rational spline in Bézier form."""
    breaks = np.sort(rng.uniform(0.0, 3.0, spans + 1))
    knots = np.concatenate([np.repeat(breaks[:1], degree + 1), np.repeat(breaks[1:-1], degree), np.repeat(breaks[-1:], degree + 1)])
    weights = rng.uniform(0.5, 1.5, degree * spans + 1)
    points = rng.uniform(-1.0, 1.0, (degree * spans + 1, 2))
    return knots, np.column_stack([points * weights[:, None], weights]), breaks


@pytest.mark.parametrize("degree", [1, 2, 3, 5])
def test_bezier_shortcut_matches_the_general_conversion_and_scipy(degree):
    rng = np.random.default_rng(degree)
    knots, homogeneous, breaks = bezier_form_spline(degree, 4, rng)
    fast = bezier_coefficients(knots, homogeneous, degree, breaks)
    general = span_coefficients(knots, homogeneous, degree, breaks)
    np.testing.assert_allclose(fast, general, rtol=1e-9, atol=1e-9 * np.abs(general).max())
    path = SplinePath.from_bspline(knots, homogeneous, degree, (breaks[0], breaks[-1]))
    v = np.linspace(breaks[0], breaks[-1], 333)
    h = BSpline(knots, homogeneous, degree)(v)
    np.testing.assert_allclose(path.derivatives_at(v, 0)[0], h[:, :2] / h[:, 2:], atol=1e-12)


def test_a_spline_not_in_bezier_form_takes_the_general_route():
    knots = np.array([0, 0, 0, 0, 0.3, 0.7, 1, 1, 1, 1.0])
    assert bezier_coefficients(knots, np.ones((6, 3)), 3, np.array([0, 0.3, 0.7, 1.0])) is None


def test_reversed_path_runs_backwards_with_opposite_tangent_and_curvature():
    rng = np.random.default_rng(7)
    knots, homogeneous, breaks = bezier_form_spline(3, 5, rng)
    knots[4:7] = knots[4]  # a C0 knot: left and right derivatives differ there
    path = SplinePath.from_bspline(knots, homogeneous, 3, (breaks[0], breaks[-1]))
    back = path.reversed()
    s = np.linspace(0.0, 1.0, 101)
    np.testing.assert_allclose(back.point(1 - s), path.point(s), atol=1e-12)
    np.testing.assert_allclose(back.tangent(1 - s), -path.tangent(s), rtol=1e-9, atol=1e-9)
    np.testing.assert_allclose(back.curvature(1 - s), -path.curvature(s), rtol=1e-7, atol=1e-7)
    assert back.length == path.length


def test_a_chain_of_reversed_splines_of_mixed_degrees_evaluates_as_its_members():
    line = BSplineCurve([0, 0, 1, 1], [[0, 0], [2, 0]], 1)
    w = np.sqrt(0.5)
    arc = BSplineCurve([0, 0, 0, 1, 1, 1], [[2, 0], [3, 0], [3, 1]], 2, [1, w, 1])
    wiggle = BSplineCurve.interpolate(np.column_stack([3 + np.sin(np.linspace(0, 3, 40)), np.linspace(1, 5, 40)]))

    members = [wiggle.reversed(), arc.reversed(), line.reversed()]
    chain = CurveChain(members)
    assert chain.path is not None and chain.path.degree == 3
    s = np.linspace(0.0, 1.0, 501)
    k, local = chain.member(s)
    one_by_one = np.array([members[j].point(np.array([t]))[0] for j, t in zip(k, local)])
    np.testing.assert_allclose(chain.point(s), one_by_one, atol=1e-12)
    scale = 1.0 / np.diff(chain.bounds)
    tangents = np.array([members[j].tangent(np.array([t]))[0] * scale[j] for j, t in zip(k, local)])
    inner = (local > 1e-9) & (local < 1 - 1e-9)  # at a member's end either side's tangent is right
    np.testing.assert_allclose(chain.tangent(s)[inner], tangents[inner], rtol=1e-9, atol=1e-9)
    expected = [members[j].curvature(np.array([t]))[0] for j, t in zip(k[inner], local[inner])]
    np.testing.assert_allclose(chain.curvature(s)[inner], expected, rtol=1e-7, atol=1e-9)


def test_the_fast_evaluator_gives_what_ppoly_gives():
    from scipy.interpolate import PPoly

    from quadlayer_cad.core import spline_path

    assert spline_path._evaluate is not None, "scipy's PPoly kernel moved: the fast path is off"
    curve = BSplineCurve.interpolate(np.column_stack([np.linspace(0, 5, 30), np.cos(np.linspace(0, 5, 30))]))
    path = curve.path
    v = np.linspace(path.breaks[0], path.breaks[-1], 77)
    fast = path._homogeneous(v, 2)
    reference = PPoly(path.coefficients, path.breaks)
    assert path.polynomial and fast.shape == (3, 77, 2)  # w = 1 on a polynomial path: (X, Y) alone
    for nu in range(3):
        np.testing.assert_array_equal(fast[nu], reference(v, nu=nu)[:, :2])
    np.testing.assert_array_equal(path._homogeneous(v, 2, lowest=1), fast[1:])  # the lower orders skipped, the rest as they were
    np.testing.assert_array_equal(path.tangent(np.linspace(0, 1, 9)), path.point_and_tangent(np.linspace(0, 1, 9))[1])


def test_ends_come_from_the_end_spans_and_match_evaluation():
    rng = np.random.default_rng(11)
    knots, homogeneous, breaks = bezier_form_spline(3, 4, rng)
    path = SplinePath.from_bspline(knots, homogeneous, 3, (breaks[0], breaks[-1]))
    for p in (path, path.reversed()):
        points, tangents = p.ends()
        s = np.array([0.0, 1.0])
        np.testing.assert_allclose(points, p.point(s), atol=1e-12)
        np.testing.assert_allclose(tangents, p.tangent(s), rtol=1e-9, atol=1e-9)


def test_non_positive_weights_are_refused():
    from quadlayer_cad import GeometryError

    with pytest.raises(GeometryError, match="weights must be positive"):
        BSplineCurve([0, 0, 0, 1, 1, 1], [[1, 0], [1, 1], [0, 1]], 2, [1, -0.5, 1])


def test_splines_converted_together_match_each_converted_alone():
    """The batch (one-span Bézier edges per degree, one integration, all ends at once) changes nothing."""
    rng = np.random.default_rng(5)
    splines = []
    for degree, spans in ((1, 1), (2, 1), (3, 6), (2, 1), (1, 3), (5, 1)):
        knots, homogeneous, breaks = bezier_form_spline(degree, spans, rng)
        splines.append((knots, homogeneous, degree, (breaks[0], breaks[-1])))
    together = SplinePath.from_bsplines(splines)
    for spline, path in zip(splines, together):
        alone = SplinePath.from_bsplines([spline])[0]
        np.testing.assert_allclose(path.coefficients, alone.coefficients, rtol=1e-12, atol=1e-12)
        np.testing.assert_array_equal(path.breaks, alone.breaks)
        np.testing.assert_allclose(path.s_table, alone.s_table, rtol=1e-12, atol=1e-14)
        np.testing.assert_allclose(path.v_table, alone.v_table, rtol=1e-12, atol=1e-14)
        assert path.v_table[-1] == spline[3][1] and path.v_table[0] == spline[3][0]
        assert abs(path.length - alone.length) <= 1e-12 * alone.length
        s = np.array([0.0, 1.0])
        points, tangents = path.ends()
        np.testing.assert_allclose(points, path.point(s), atol=1e-12)
        np.testing.assert_allclose(tangents, path.tangent(s), rtol=1e-9, atol=1e-9)


def test_swept_area_of_a_circle_of_arcs_is_its_area_and_changes_sign_backwards():
    """½∮(x dy − y dx) on four rational quarter arcs about (3, -2): π r², whatever the origin; a
    chain of the arcs reversed (joined as flipped spans) gives −π r²."""
    r, centre, w = 1.5, np.array([3.0, -2.0]), np.sqrt(0.5)
    arcs = []
    for quarter in range(4):
        a = quarter * np.pi / 2
        corners = np.array([[np.cos(a), np.sin(a)], [np.cos(a) - np.sin(a), np.sin(a) + np.cos(a)],
                            [np.cos(a + np.pi / 2), np.sin(a + np.pi / 2)]])
        arcs.append(BSplineCurve([0, 0, 0, 1, 1, 1], centre + r * corners, 2, [1, w, 1]))
    assert sum(a.swept_area() for a in arcs) == pytest.approx(np.pi * r**2, rel=1e-9)
    backwards = CurveChain([a.reversed() for a in arcs[::-1]])
    assert backwards.path.swept_area == pytest.approx(-np.pi * r**2, rel=1e-9)
    assert backwards.swept_area() == pytest.approx(-np.pi * r**2, rel=1e-9)
    assert backwards.path.reversed().swept_area == pytest.approx(np.pi * r**2, rel=1e-9)


def test_a_chains_native_parameters_come_from_its_joined_path_as_from_its_members():
    """Spline parameters of members, some reversed, read off the joined path (member_shifts) agree with
    asking each member."""
    line = BSplineCurve([0, 0, 1, 1], [[0, 0], [2, 0]], 1, u_range=(0.0, 1.0))
    w = np.sqrt(0.5)
    arc = BSplineCurve([0, 0, 0, 1, 1, 1], [[2, 0], [3, 0], [3, 1]], 2, [1, w, 1])
    wiggle = BSplineCurve.interpolate(np.column_stack([3 + np.sin(np.linspace(0, 3, 40)), np.linspace(1, 5, 40)]))
    members = [wiggle.reversed(), arc.reversed(), line.reversed()]
    chain = CurveChain(members)
    s = np.linspace(0.0, 1.0, 301)
    k, local = chain.member(s)
    one_by_one = np.array([members[j].native_parameter(np.array([t]))[0] for j, t in zip(k, local)])
    np.testing.assert_allclose(chain.native_parameter(s), one_by_one, rtol=1e-12, atol=1e-12)


def test_polynomial_paths_skip_the_division_by_w_and_give_the_same_numbers():
    rng = np.random.default_rng(11)
    t = np.linspace(0.0, 3.0, 40)
    axis = BSplineCurve.interpolate(np.column_stack([t, np.sin(t)]))  # not in Bézier form: the span route
    path = axis.path
    assert path.polynomial and np.array_equal(path.coefficients[:-1, :, 2], np.zeros_like(path.coefficients[:-1, :, 2]))
    assert np.array_equal(path.coefficients[-1, :, 2], np.ones(path.coefficients.shape[1]))
    general = SplinePath(path.breaks, path.coefficients, path.s_table, path.v_table, path.length, path.swept_area)
    assert not general.polynomial
    v = rng.uniform(path.breaks[0], path.breaks[-1], 200)
    for fast, slow in zip(path.derivatives_at(v, 2), general.derivatives_at(v, 2)):
        np.testing.assert_array_equal(fast, slow)
    # the arc-length table: integrated as a polynomial alone, and along with a rational spline (quotients taken)
    cubic = (np.array([0, 0, 0, 0, 1, 2, 2, 2, 2.0]), np.column_stack([rng.uniform(-1, 1, (5, 2)), np.ones(5)]), 3, (0.0, 2.0))
    knots, homogeneous, breaks = bezier_form_spline(2, 1, rng)
    alone = SplinePath.from_bsplines([cubic])[0]
    mixed = SplinePath.from_bsplines([cubic, (knots, homogeneous, 2, (breaks[0], breaks[-1]))])
    assert alone.polynomial and mixed[0].polynomial and not mixed[1].polynomial
    np.testing.assert_array_equal(alone.s_table, mixed[0].s_table)
    assert alone.length == mixed[0].length and alone.swept_area == mixed[0].swept_area
    assert not SplinePath.join([mixed[0], mixed[1]]).polynomial and SplinePath.join([alone, alone], [False, True]).polynomial


@pytest.mark.parametrize("start, end", [(0.0, 1.0), (0.13, 0.87), (0.4, 0.41), (0.0, 0.5), (0.6, 1.0)])
def test_a_trimmed_path_is_the_piece_of_the_path_and_joins_a_chain_as_its_members_evaluate(start, end):
    from quadlayer_cad.core.curve import TrimmedCurve

    rng = np.random.default_rng(11)
    knots, homogeneous, breaks = bezier_form_spline(3, 5, rng)
    curve = BSplineCurve(knots, homogeneous[:, :2] / homogeneous[:, 2:], 3, homogeneous[:, 2])
    piece = curve.path.trimmed(start, end)
    s = np.linspace(0.0, 1.0, 201)
    outer = start + s * (end - start)
    np.testing.assert_allclose(piece.point(s), curve.point(outer), atol=1e-12)
    np.testing.assert_allclose(piece.tangent(s), curve.tangent(outer) * (end - start), rtol=1e-9, atol=1e-12)
    np.testing.assert_allclose(piece.curvature(s), curve.curvature(outer), rtol=1e-9, atol=1e-9)
    np.testing.assert_allclose(piece.length, curve.length * (end - start), rtol=1e-12)
    v0, v1 = curve.path.parameter(np.array([start, end]))
    spline = BSpline(knots, homogeneous, 3)

    def integrand(v):  # x y' - y x' of the spline itself
        h, dh = spline(v), spline(v, nu=1)
        c = h[:2] / h[2]
        d = (dh[:2] - c * dh[2]) / h[2]
        return c[0] * d[1] - c[1] * d[0]

    cuts = np.concatenate([[v0], breaks[(breaks > v0) & (breaks < v1)], [v1]])  # span by span (the spline is C0 at its knots)
    area = sum(0.5 * quad(integrand, a, b)[0] for a, b in zip(cuts[:-1], cuts[1:]))
    np.testing.assert_allclose(piece.swept_area, area, rtol=1e-9, atol=1e-12)
    chain = CurveChain([TrimmedCurve(curve, 0.0, start), TrimmedCurve(curve, start, end)] if start > 0 else [TrimmedCurve(curve, start, end)])
    assert chain.path is not None
    np.testing.assert_allclose(chain.point(s), chain._each_member(s, lambda j, t: chain.curves[j].point(t)), atol=1e-12)
