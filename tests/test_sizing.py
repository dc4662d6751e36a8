"""Every kind of element length distribution d(x), gradation, and validation."""

import numpy as np
import pytest
from helpers import assert_conforming, element_lengths, load_model, straight_strip, widthwise_edge_midpoints

import quadlayer_cad as ql
from quadlayer_cad import SizeFieldError
from quadlayer_cad.core.sizing import Stations, graded


def centres(mesh):
    a, b = widthwise_edge_midpoints(mesh)
    return 0.5 * (a + b)


def widths(mesh):
    """Mean length (M,) of each element's two widthwise edges."""
    side = np.zeros(len(mesh.nodes), int)
    side[mesh.node_sets["GAMMA2"]] = 1
    out = np.zeros(len(mesh.quads))
    for i in range(4):
        a, b = mesh.quads[:, i], mesh.quads[:, (i + 1) % 4]
        across = side[a] != side[b]
        out += np.where(across, 0.5 * np.linalg.norm(mesh.nodes[a] - mesh.nodes[b], axis=1), 0.0)
    return out


def share_within(measured, wanted, tolerance=0.10):
    return float(np.mean(np.abs(measured / wanted - 1) <= tolerance))


def test_uniform_on_the_tire():
    model = load_model("tire")
    mesh = ql.mesh_face(model["face"], size=ql.Uniform(8.0))
    assert share_within(element_lengths(mesh), 8.0) >= 0.95
    assert mesh.quality()["min_scaled_jacobian"] >= 0.6


def test_uniform_aspect_keeps_elements_square_on_the_tire():
    model = load_model("tire")
    mesh = ql.mesh_face(model["face"], size=ql.UniformAspect(1.0))
    ratio = element_lengths(mesh) / widths(mesh)
    assert np.mean((ratio >= 0.8) & (ratio <= 1.25)) >= 0.95
    assert mesh.quality()["min_scaled_jacobian"] >= 0.6
    thin, thick = widths(mesh).min(), widths(mesh).max()
    assert thick > 2 * thin  # the section does swell, and the elements follow it


def test_curvature_based_m_is_finer_in_the_bends_and_coarser_overall():
    model = load_model("letter_m")
    size = ql.CurvatureBased(min_length=0.25, max_length=1.5)
    mesh = ql.mesh_face(model["face"], size=size)
    lengths = element_lengths(mesh)
    c = centres(mesh)
    on_stems = (c[:, 1] > 1.5) & (c[:, 1] < 6.0)  # straight stems, away from every bend
    in_arches = c[:, 1] > 8.5  # the arches are semicircles centred at height 7.5
    assert lengths[on_stems].mean() > 2.0 * lengths[in_arches].mean()
    uniform = ql.mesh_face(model["face"], size=0.25)
    assert len(mesh.quads) < 0.5 * len(uniform.quads)
    assert mesh.quality()["min_scaled_jacobian"] >= 0.6
    assert_conforming(mesh)


def test_curvature_based_follows_its_rule_where_grading_does_not_bind():
    # a ring segment: constant curvature, so d = angle / kappa_inner everywhere
    import build123d as bd

    face = bd.Face(bd.Wire([bd.Line((10, 0), (11, 0)), bd.CenterArc((0, 0), 11, 0, 180), bd.Line((-11, 0), (-10, 0)), bd.CenterArc((0, 0), 10, 180, -180)]))
    size = ql.CurvatureBased(min_length=0.1, max_length=5.0, angle=np.radians(6))
    mesh = ql.mesh_face(face, size=size)
    wanted = np.radians(6) * 10.0  # the inner side (radius 10) curves most
    assert share_within(element_lengths(mesh) * 10.0 / 10.5, wanted) >= 0.95


def test_from_points_interpolates_the_chosen_lengths():
    g1, g2 = straight_strip(30.0, 1.0)
    size = ql.FromPoints({(0.0, 0.5): 0.6, (30.0, 0.5): 1.8})
    mesh = ql.mesh_strip(g1, g2, size=size)
    c = centres(mesh)
    wanted = size.lengths(Stations(c, np.ones(len(c)), np.zeros(len(c))))
    assert share_within(element_lengths(mesh), wanted) >= 0.95
    assert wanted.min() < 0.7 and wanted.max() > 1.7


def test_from_field_maps_an_indicator_to_lengths():
    g1, g2 = straight_strip(30.0, 1.0)
    rng = np.random.default_rng(0)
    points = rng.uniform([0, 0], [30, 1], size=(200, 2))
    indicator = np.exp(-((points[:, 0] - 15.0) / 5.0) ** 2)  # a hot spot at x = 15
    size = ql.FromField(points, indicator, min_length=0.4, max_length=1.5)
    mesh = ql.mesh_strip(g1, g2, size=size)
    c = centres(mesh)
    wanted = size.lengths(Stations(c, np.ones(len(c)), np.zeros(len(c))))
    assert share_within(element_lengths(mesh), wanted) >= 0.95
    lengths = element_lengths(mesh)
    assert lengths[np.abs(c[:, 0] - 15) < 1].mean() < 0.6 and lengths[c[:, 0] < 2].mean() > 1.2


def test_from_field_with_a_mapping_function():
    size = ql.FromField([[0, 0], [1, 0], [0, 1]], [1.0, 2.0, 3.0], to_length=lambda v: 1.0 / v)
    at = Stations(np.array([[0.0, 0.0], [0.2, 5.0]]), np.ones(2), np.zeros(2))
    np.testing.assert_allclose(size.lengths(at), [1.0, 1.0 / 3.0])  # outside the hull: nearest value


def test_callable_size():
    g1, g2 = straight_strip(30.0, 1.0)
    mesh = ql.mesh_strip(g1, g2, size=lambda p: 0.5 + p[:, 0] / 30.0)
    c = centres(mesh)
    assert share_within(element_lengths(mesh), 0.5 + c[:, 0] / 30.0) >= 0.95


def test_gradation_limits_neighbouring_lengths():
    g1, g2 = straight_strip(40.0, 1.0)
    jump = lambda p: np.where(p[:, 0] < 10.0, 0.25, 3.0)  # noqa: E731
    mesh = ql.mesh_strip(g1, g2, size=jump)
    lengths = element_lengths(mesh)
    ratio = np.maximum(lengths[1:] / lengths[:-1], lengths[:-1] / lengths[1:])
    assert ratio.max() <= 1.3 * 1.05
    loose = ql.mesh_strip(g1, g2, size=jump, grading=2.0)
    assert len(loose.quads) < len(mesh.quads)


def test_graded_is_the_lipschitz_envelope():
    arc = np.linspace(0, 10, 101)
    lengths = np.where(arc < 5, 0.1, 5.0)
    out = graded(arc, lengths, 1.5)
    assert np.all(out <= lengths + 1e-12)
    assert np.all(np.abs(np.diff(out)) <= 0.5 * 0.1 + 1e-12)
    assert out[0] == pytest.approx(0.1) and out[-1] == pytest.approx(0.1 + 0.5 * (10.0 - 4.9))  # grows from the last 0.1


@pytest.mark.parametrize(
    "make, message",
    [
        (lambda: ql.UniformAspect(0.0), "ratio must be positive"),
        (lambda: ql.CurvatureBased(2.0, 1.0), "max_length 1.0 is below min_length 2.0"),
        (lambda: ql.CurvatureBased(-1.0, 1.0), "min_length must be positive"),
        (lambda: ql.FromPoints({(0, 0): -1.0}), r"length at \(0, 0\) must be positive"),
        (lambda: ql.FromPoints({}), "at least one"),
        (lambda: ql.FromField([[0, 0]], [np.nan], min_length=1, max_length=2), "finite"),
        (lambda: ql.FromField([[0, 0], [1, 1]], [1.0, 2.0]), "needs to_length"),
    ],
)
def test_bad_size_fields_are_refused_when_made(make, message):
    with pytest.raises(SizeFieldError, match=message):
        make()


@pytest.mark.parametrize("grading", [0.9, -1, "steep"])
def test_bad_grading(grading):
    g1, g2 = straight_strip()
    with pytest.raises(SizeFieldError, match="grading must be a number >= 1"):
        ql.mesh_strip(g1, g2, size=1.0, grading=grading)


def _strain_field():
    """An 'earlier analysis': 400 scattered points over the wavy strip, a value rising along x."""
    points = np.random.default_rng(2).uniform([-5, -8], [65, 8], (400, 2))
    return ql.FromField(points, points[:, 0] / 60.0, min_length=1.0, max_length=2.5)


def test_from_field_with_collinear_points_falls_back_to_nearest():
    size = ql.FromField([[0, 0], [1, 0], [2, 0]], [1.0, 2.0, 3.0], to_length=lambda v: v)
    at = Stations(np.array([[0.1, 1.0], [1.9, -1.0]]), np.ones(2), np.zeros(2))
    np.testing.assert_allclose(size.lengths(at), [1.0, 3.0])


KINDS_ON_MODELS = [
    ("hat", lambda: ql.Uniform(1.2)),
    ("tire", lambda: ql.UniformAspect(1.5)),
    ("hat", lambda: ql.FromPoints({(0.0, 0.0): 0.8, (90.0, 0.0): 2.5})),
    ("wavy", lambda: _strain_field()),
    ("tire", lambda: (lambda p: 4.0 + 4.0 * (p[:, 1] / 120.0))),
]


@pytest.mark.parametrize("name, make", KINDS_ON_MODELS, ids=["uniform", "aspect", "points", "field", "callable"])
def test_each_kind_on_a_model_matches_d_at_element_centres(name, make):
    size = make()
    mesh = ql.mesh_face(load_model(name)["face"], size=size)
    field = ql.core.sizing.as_size_field(size)
    c = centres(mesh)
    wanted = field.lengths(Stations(c, widths(mesh), np.zeros(len(c))))
    assert share_within(element_lengths(mesh), wanted) >= 0.95
    assert mesh.quality()["min_scaled_jacobian"] >= 0.6
    assert mesh.quality()["inverted"] == 0


def test_curvature_based_on_the_m_matches_its_rule_away_from_grading():
    from quadlayer_cad.cad.face import face_sides

    model = load_model("letter_m")
    size = ql.CurvatureBased(min_length=0.25, max_length=1.5)
    mesh = ql.mesh_face(model["face"], size=size)
    sides = face_sides(model["face"])
    a, b = mesh.widthwise_midpoints()
    c = 0.5 * (a + b)
    kappa = np.maximum(np.abs(sides.gamma1.curvature(sides.gamma1.locate(c))), np.abs(sides.gamma2.curvature(sides.gamma2.locate(c))))
    wanted = size.lengths(Stations(c, widths(mesh), kappa))
    lengths = element_lengths(mesh)
    arc = np.cumsum(lengths) - 0.5 * lengths
    free = np.abs(graded(arc, wanted, 1.3) / wanted - 1) < 0.01  # where gradation did not bind
    assert free.sum() >= 0.5 * len(lengths)
    assert share_within(lengths[free], wanted[free]) >= 0.95


def test_width_and_curvature_are_measured_only_for_fields_that_use_them():
    class Recording(ql.SizeField):
        def __init__(self, uses_geometry):
            self.uses_geometry, self.seen = uses_geometry, []

        def lengths(self, at):
            self.seen.append(at)
            return np.full(len(at.points), 0.5)

    face = load_model("wavy")["face"]
    measuring, skipping = Recording(True), Recording(False)
    a, b = ql.mesh_face(face, size=measuring), ql.mesh_face(face, size=skipping)
    assert np.all(np.isfinite(measuring.seen[0].width)) and np.all(measuring.seen[0].width > 0)
    assert np.all(np.isnan(skipping.seen[0].width)) and np.all(np.isnan(skipping.seen[0].curvature))
    np.testing.assert_array_equal(a.nodes, b.nodes)  # the same lengths give the same mesh either way
    assert not ql.Uniform(1.0).uses_geometry and ql.UniformAspect(1.0).uses_geometry and ql.CurvatureBased(0.1, 1).uses_geometry
