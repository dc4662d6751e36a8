import numpy as np
import pytest

from quadlayer_cad import BSplineCurve, CurveChain, GeometryError, PolylineCurve


def circle_arc(radius=2.0, n=200):
    t = np.linspace(0.0, np.pi / 2, n)
    return np.column_stack([radius * np.cos(t), radius * np.sin(t)])


def test_polyline_arc_length_and_points():
    c = PolylineCurve([[0, 0], [3, 0], [3, 4]])
    assert c.length == pytest.approx(7.0)
    np.testing.assert_allclose(c.point(np.array([0.0, 3 / 7, 1.0])), [[0, 0], [3, 0], [3, 4]], atol=1e-12)
    np.testing.assert_allclose(c.tangent(np.array([0.2, 0.9])), [[7, 0], [0, 7]], atol=1e-12)


def test_polyline_locate_is_closest_point():
    c = PolylineCurve([[0, 0], [3, 0], [3, 4]])
    s = c.locate(np.array([[1.0, 0.5], [3.5, 2.0]]))
    np.testing.assert_allclose(c.point(s), [[1.0, 0.0], [3.0, 2.0]], atol=1e-12)


def test_bspline_circle_length_and_exact_tangent():
    c = BSplineCurve.interpolate(circle_arc())
    assert c.length == pytest.approx(np.pi, rel=1e-6)
    s = np.linspace(0.05, 0.95, 11)
    h = 1e-6
    finite = (c.point(s + h) - c.point(s - h)) / (2 * h)
    np.testing.assert_allclose(c.tangent(s), finite, rtol=1e-4, atol=1e-6)
    np.testing.assert_allclose(np.linalg.norm(c.tangent(s), axis=1), c.length, rtol=1e-4)


def test_rational_bspline_is_an_exact_circle():
    # quarter circle as a rational quadratic: weights 1, sqrt(2)/2, 1
    w = np.sqrt(0.5)
    c = BSplineCurve([0, 0, 0, 1, 1, 1], [[1, 0], [1, 1], [0, 1]], 2, [1, w, 1])
    r = np.linalg.norm(c.point(np.linspace(0, 1, 101)), axis=1)
    np.testing.assert_allclose(r, 1.0, atol=1e-14)
    assert c.length == pytest.approx(np.pi / 2, rel=1e-10)


def test_bspline_locate_refines_onto_the_curve():
    c = BSplineCurve.interpolate(circle_arc())
    s = np.array([0.1, 0.5, 0.8])
    p = c.point(s) * 1.2
    np.testing.assert_allclose(c.locate(p), s, atol=1e-8)


def test_chain_is_continuous_in_arc_length():
    a = PolylineCurve([[0, 0], [2, 0]])
    b = BSplineCurve.interpolate(np.column_stack([2 + np.sin(np.linspace(0, np.pi, 50)), 1 - np.cos(np.linspace(0, np.pi, 50))]))
    chain = CurveChain([a, b])
    assert chain.length == pytest.approx(2 + np.pi, rel=1e-6)
    k, local = chain.member(np.array([0.1, 0.9]))
    assert list(k) == [0, 1]
    s = np.linspace(0, 1, 300)
    steps = np.linalg.norm(np.diff(chain.point(s), axis=0), axis=1)
    assert steps.max() < 1.01 * chain.length / 299
    t = chain.tangent(np.array([0.2, 0.8]))
    np.testing.assert_allclose(np.linalg.norm(t, axis=1), chain.length, rtol=1e-3)


def test_chain_with_a_gap_is_an_error():
    with pytest.raises(GeometryError, match="open between curves 0 and 1"):
        CurveChain([PolylineCurve([[0, 0], [1, 0]]), PolylineCurve([[1.5, 0], [2, 0]])])


def test_reversed_curve_runs_backwards():
    c = PolylineCurve([[0, 0], [1, 0], [1, 1]])
    r = c.reversed()
    np.testing.assert_allclose(r.point(np.array([0.0, 1.0])), [[1, 1], [0, 0]])
    np.testing.assert_allclose(r.tangent(np.array([0.25])), -c.tangent(np.array([0.75])))
    assert r.reversed() is c


def test_closed_curve_is_detected():
    t = np.linspace(0, 2 * np.pi, 100)
    assert PolylineCurve(np.column_stack([np.cos(t), np.sin(t)])).closed
    assert not PolylineCurve(circle_arc()).closed


@pytest.mark.parametrize("bad", [np.zeros((1, 2)), np.zeros((5, 2)), np.array([[0, 0], [np.nan, 1]])])
def test_bad_polylines_are_geometry_errors(bad):
    with pytest.raises(GeometryError):
        PolylineCurve(bad)


def test_polyline_locate_is_exact_where_the_polyline_comes_back_on_itself():
    # a hairpin: the way back runs 0.01 from the way out, with vertices much closer together
    out = np.column_stack([np.linspace(0, 10, 11), np.zeros(11)])
    back = np.column_stack([np.linspace(10, 0, 2001), np.full(2001, 0.01)])
    c = PolylineCurve(np.concatenate([out, back]))
    rng = np.random.default_rng(3)
    on_the_way_out = np.column_stack([rng.uniform(0.2, 9.8, 200), np.zeros(200)])
    s = c.locate(on_the_way_out)
    np.testing.assert_allclose(c.point(s), on_the_way_out, atol=1e-12)


def test_arc_length_map_of_a_wide_rational_arc_is_close_to_arc_length():
    half = np.radians(67.5)  # a 135° arc in one rational quadratic span: its speed varies most
    w = np.cos(half)
    ends = np.array([[np.cos(-half), np.sin(-half)], [np.cos(half), np.sin(half)]])
    c = BSplineCurve([0, 0, 0, 1, 1, 1], [ends[0], [1 / w, 0.0], ends[1]], 2, [1, w, 1])
    assert c.length == pytest.approx(2 * half, rel=1e-12)
    speed = np.linalg.norm(c.tangent(np.linspace(0, 1, 2001)), axis=1)
    assert np.abs(speed / c.length - 1).max() < 0.012  # 64 pieces; 16 gave 3.8 %


def test_point_and_tangent_in_one_pass_match_the_separate_calls():
    arc = BSplineCurve.interpolate(circle_arc())
    line = PolylineCurve([[0, 2], [-1, 2]])
    s = np.linspace(0, 1, 37)
    for c in (arc, arc.reversed(), CurveChain([arc, line]), line):
        p, t = c.point_and_tangent(s)
        np.testing.assert_allclose(p, c.point(s), atol=1e-12)
        np.testing.assert_allclose(t, c.tangent(s), rtol=1e-12, atol=1e-12)


def test_swept_areas_of_a_loop_of_polylines_add_up_to_its_signed_area():
    """A 3 x 2 rectangle as four polylines (one of them reversed twice): +6 counter-clockwise, -6 the other way."""
    from quadlayer_cad.core.sides import loop_is_counter_clockwise

    bottom = PolylineCurve([[0, 0], [1.5, 0], [3, 0]])
    right = PolylineCurve([[3, 0], [3, 2]])
    top = PolylineCurve([[0, 2], [3, 2]]).reversed()
    left = PolylineCurve([[0, 0], [0, 2]]).reversed().reversed().reversed()
    loop = [bottom, right, top, left]
    assert sum(c.swept_area() for c in loop) == pytest.approx(6.0, rel=1e-12)
    assert CurveChain(loop).swept_area() == pytest.approx(6.0, rel=1e-12)
    assert loop_is_counter_clockwise(loop) and not loop_is_counter_clockwise([c.reversed() for c in loop[::-1]])


def test_a_chain_with_a_gap_names_the_curves_on_either_side():
    pieces = [PolylineCurve([[0, 0], [1, 0]]), PolylineCurve([[1, 0], [2, 0]]), PolylineCurve([[2.5, 0], [3, 0]])]
    with pytest.raises(GeometryError, match=r"open between curves 1 and 2: their ends are 0\.5 apart"):
        CurveChain(pieces)
