import numpy as np
import pytest
from helpers import sine_strip, straight_strip

import quadlayer_cad as ql
from quadlayer_cad import GeometryError, NotNarrowError, PolylineCurve
from quadlayer_cad.core.cdt import triangulate_strip
from quadlayer_cad.core.chordal import chordal_axis


def test_axis_of_a_straight_strip_is_its_midline():
    g1, g2 = straight_strip(20.0, 1.0)
    axis = chordal_axis(PolylineCurve(g1), PolylineCurve(g2))
    p = axis.curve.point(np.linspace(0, 1, 50))
    np.testing.assert_allclose(p[:, 1], 0.5, atol=1e-9)
    np.testing.assert_allclose(axis.curve.point(np.array([0.0, 1.0])), [[0, 0.5], [20, 0.5]], atol=1e-9)


def test_axis_includes_the_end_pieces_and_chords_are_ordered():
    g1, g2 = straight_strip(10.0, 1.0)
    axis = chordal_axis(PolylineCurve(g1), PolylineCurve(g2))
    n1 = len(axis.boundary1.s)
    first, last = axis.chords[0], axis.chords[-1]
    assert list(first) == [0, n1] and list(last) == [n1 - 1, len(axis.vertices) - 1]
    assert np.all(np.diff(axis.chords[:, 0]) >= 0) and np.all(np.diff(axis.chords[:, 1]) >= 0)


def test_triangulation_adds_no_steiner_points():
    g1, g2 = straight_strip(10.0, 1.0, n=30)
    vertices, triangles, edges = triangulate_strip(g1, g2)
    assert len(vertices) == 60 and triangles.max() < 60
    assert len(triangles) == 58  # a polygon of n vertices has n - 2 triangles


def test_stage_one_bubbles_follow_the_local_width():
    x = np.linspace(0, 40, 100)
    width = 1.0 + 3.0 * x / 40  # 1 -> 4
    g1 = PolylineCurve(np.column_stack([x, width / 2]))
    g2 = PolylineCurve(np.column_stack([x, -width / 2]))
    axis = chordal_axis(g1, g2, fraction=0.25)
    gaps = np.diff(axis.boundary1.points[:, 0])
    assert gaps[:3].mean() == pytest.approx(0.25, rel=0.15)
    assert gaps[-3:].mean() == pytest.approx(1.0, rel=0.15)


def test_self_intersecting_profile_is_a_geometry_error():
    g1 = np.array([[0, 0.5], [5, 0.5], [10, -2.0], [15, 0.5]])
    g2 = np.array([[0, 0.0], [15, 0.0]])
    with pytest.raises(GeometryError, match="intersects itself"):
        chordal_axis(PolylineCurve(g1), PolylineCurve(g2))


def test_square_is_not_narrow():
    with pytest.raises(NotNarrowError, match="not a narrow strip"):
        chordal_axis(PolylineCurve([[0, 1], [1, 1]]), PolylineCurve([[0, 0], [1, 0]]))


def test_fraction_outside_the_papers_range_is_refused():
    g1, g2 = straight_strip()
    with pytest.raises(ql.OptionError, match="1/10 and 1/3"):
        chordal_axis(PolylineCurve(g1), PolylineCurve(g2), fraction=0.5)
    with pytest.raises(ql.OptionError, match="1/10 and 1/3"):
        ql.mesh_strip(g1, g2, size=1.0, fraction=0.5)


def test_chunked_triangulation_equals_the_global_one():
    from helpers import sine_strip

    g1, g2 = sine_strip(length=400.0, width=1.0)
    p1, p2 = g1.point(np.linspace(0, 1, 3000)), g2.point(np.linspace(0, 1, 2900))
    _, t_all, e_all = triangulate_strip(p1, p2, chunk=10**9)
    _, t_chunks, e_chunks = triangulate_strip(p1, p2, chunk=500)
    as_set = lambda rows: {tuple(r) for r in np.sort(rows, axis=1)}
    assert as_set(e_chunks) == as_set(e_all)
    assert as_set(t_chunks) == as_set(t_all)
    assert len(e_chunks) == len(e_all) and len(t_chunks) == len(t_all)


def test_crossing_check_finds_the_crossing_point():
    from quadlayer_cad.core.crossing import first_crossing

    bowtie = np.array([[0, 0], [20, 1], [20, 0], [0, 1]], float)
    np.testing.assert_allclose(first_crossing(bowtie), [10, 0.5])
    assert first_crossing(np.array([[0, 0], [20, 0], [20, 1], [0, 1]], float)) is None
    sampled = np.array([[0, 0], [10, 0.5], [20, 1], [20, 0], [10, 0.5], [0, 1]], float)  # both crossing edges sampled at their middles
    np.testing.assert_allclose(first_crossing(sampled), [10, 0.5])  # (they meet at a vertex: triangle crashed on it)
    notch = np.array([[0, 0], [20, 0], [20, 1], [10, 1], [10, 0.0], [9, 1], [0, 1]], float)  # a V notch's tip on the far side
    np.testing.assert_allclose(first_crossing(notch), [10, 0])


def test_local_widths_of_a_ring_sector_are_its_radial_width():
    """Concentric arcs of radii 10 and 11 (half a ring): every sample of either side is 1 from the other."""
    from quadlayer_cad import BSplineCurve, CurveChain
    from quadlayer_cad.core.width import local_widths

    def half_ring(r):
        w = np.sqrt(0.5)
        quarter = lambda a: BSplineCurve(  # a quarter circle from angle a, as a rational quadratic
            [0, 0, 0, 1, 1, 1],
            r * np.array([[np.cos(a), np.sin(a)], [np.cos(a) - np.sin(a), np.sin(a) + np.cos(a)], [np.cos(a + np.pi / 2), np.sin(a + np.pi / 2)]]),
            2, [1, w, 1],
        )
        return CurveChain([quarter(0.0), quarter(np.pi / 2)])

    for (grid, width) in local_widths(half_ring(11.0), half_ring(10.0)):
        assert np.all(np.abs(width - 1.0) < 2e-3), float(np.abs(width - 1.0).max())
        assert grid[0] == 0.0 and grid[-1] == 1.0


def test_local_widths_sample_finer_than_the_narrowest_width():
    """A strip 40 long that necks down to 0.02: the samples end up closer together than the neck."""
    from quadlayer_cad.core.width import FIRST_SAMPLES, local_widths

    x = np.linspace(0.0, 40.0, 801)
    neck = 0.02 + 0.98 * np.minimum(np.abs(x - 20.0) / 2.0, 1.0)
    (grid, width), _ = local_widths(PolylineCurve(np.column_stack([x, neck])), PolylineCurve(np.column_stack([x, 0 * x])))
    assert len(grid) > FIRST_SAMPLES
    assert np.diff(grid).max() * 40.0 <= width.min() * (1 + 1e-9)
    assert width.min() == pytest.approx(0.02, rel=0.05)


def test_a_strips_junction_triangles_are_found_from_its_numbering_as_from_its_neighbours():
    """check_not_branching on a strip's triangulation skips the neighbour search where no triangle lacks a boundary edge
    (the 1e5-element strip's took 0.26 s of its 2.5)."""
    from quadlayer_cad.core.axis_graph import strip_has_junctions, triangle_neighbours
    from quadlayer_cad.core.chordal import triangulate_boundary

    g1, g2 = sine_strip()
    triangulation = triangulate_boundary(g1, g2)
    triangles, n1 = triangulation.triangles, len(triangulation.boundary1.points)
    by_neighbours = bool((triangle_neighbours(triangles) >= 0).all(axis=1).any())
    assert strip_has_junctions(triangles, n1, len(triangulation.vertices)) == by_neighbours
    # a hexagon Γ1 = 0, 1, 2 and Γ2 = 3, 4, 5 with three ears round the triangle (0, 2, 4), which has no boundary edge
    hexagon = np.array([[0, 1, 2], [2, 5, 4], [4, 3, 0], [0, 2, 4]])
    assert strip_has_junctions(hexagon, 3, 6) and (triangle_neighbours(hexagon) >= 0).all(axis=1).sum() == 1
    assert not strip_has_junctions(hexagon[:3], 3, 6)
