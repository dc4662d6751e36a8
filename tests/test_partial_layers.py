"""Partially multi-layered meshes: width_threshold, transition templates, max_layers (paper §7, Figs. 9-10)."""

import numpy as np
import pytest
from helpers import assert_conforming, cad_edge_distances, load_model, model_size

import quadlayer_cad as ql
from quadlayer_cad import OptionError
from quadlayer_cad.cad.face import face_sides


@pytest.fixture(scope="module")
def widening():
    return load_model("widening")["face"]


def local_width(face, points):
    sides = face_sides(face)
    d1 = np.linalg.norm(sides.gamma1.point(sides.gamma1.locate(points)) - points, axis=1)
    d2 = np.linalg.norm(sides.gamma2.point(sides.gamma2.locate(points)) - points, axis=1)
    return d1 + d2


def check_valid(mesh, face):
    q = mesh.element_quality()["scaled_jacobian"]
    transition = np.zeros(len(q), bool)
    transition[mesh.transition_elements] = True
    assert mesh.quality()["inverted"] == 0
    assert_conforming(mesh)
    boundary = mesh.node_edge >= 0
    assert cad_edge_distances(mesh, face)[boundary].max() <= 1e-9 * model_size(face)
    return q, transition


def test_two_layers_where_wide_one_where_narrow(widening):
    mesh = ql.mesh_face(widening, size=1.0, width_threshold=2.0)
    q, transition = check_valid(mesh, widening)
    assert transition.any()
    assert q[transition].min() >= 0.3 and q[~transition].min() >= 0.5
    centre = mesh.nodes[mesh.quads].mean(axis=1)
    width = local_width(widening, centre)
    on1 = np.isin(mesh.quads, mesh.node_sets["GAMMA1"]).any(axis=1)
    on2 = np.isin(mesh.quads, mesh.node_sets["GAMMA2"]).any(axis=1)
    regular = ~transition
    assert np.all((on1 & on2)[regular & (width < 1.8)])  # one layer: every quad spans the strip
    assert not np.any((on1 & on2)[regular & (width > 2.2)])  # two layers: none does
    assert len(mesh.transition_elements) % 3 == 0


def test_many_layers_keep_elements_near_square(widening):
    mesh = ql.mesh_face(widening, size=1.0, width_threshold=1.2, max_layers=6)
    q, transition = check_valid(mesh, widening)
    assert q[transition].min() >= 0.3 and q[~transition].min() >= 0.5
    assert mesh.element_quality()["aspect_ratio"][~transition].max() < 2.0
    plain = ql.mesh_face(widening, size=1.0)
    assert plain.element_quality()["aspect_ratio"].max() > 3.0  # a single layer: 1 x 6 elements, Verdict 3.5


def test_threshold_wider_than_the_strip_gives_one_layer(widening):
    a = ql.mesh_face(widening, size=1.0, width_threshold=100.0)
    b = ql.mesh_face(widening, size=1.0)
    np.testing.assert_array_equal(a.quads, b.quads)
    assert len(a.transition_elements) == 0 and a.layers == 1


def test_layer_counts_change_by_one_at_a_time():
    from quadlayer_cad.core.layers import layer_counts

    counts = layer_counts(np.array([1, 1, 9, 9, 1, 1.0]), 1.0, 1, 9)
    assert np.all(np.abs(np.diff(counts)) <= 1) and np.all(counts >= [1, 1, 9, 9, 1, 1])


@pytest.mark.parametrize("threshold", [0.0, float("nan"), "wide"])
def test_bad_width_threshold(widening, threshold):
    with pytest.raises(OptionError, match="width_threshold must be a positive length"):
        ql.mesh_face(widening, size=1.0, width_threshold=threshold)


def test_bad_max_layers(widening):
    with pytest.raises(OptionError, match="layers must be a whole number"):
        ql.mesh_face(widening, size=1.0, width_threshold=2.0, max_layers=0)


def test_tire_partially_double_layered():
    face = load_model("tire")["face"]
    mesh = ql.mesh_face(face, size=6.0, width_threshold=10.0)
    q, transition = check_valid(mesh, face)
    assert transition.any() and q[~transition].min() >= 0.5 and q[transition].min() >= 0.3


def test_every_element_knows_its_column_and_layer_and_its_length(widening):
    mesh = ql.mesh_face(widening, size=1.0, width_threshold=2.0, max_layers=3)
    assert len(mesh.transition_elements) and mesh.layers == 3  # the most any column has
    column, layer = mesh.element_column, mesh.element_layer
    assert column.min() == 0 and column.max() == mesh.node_column.max() - 1
    counts = np.bincount(mesh.node_column[mesh.node_column >= 0]) - 1  # layers of each column
    left, right = counts[:-1], counts[1:]
    expected = np.where(left == right, left, np.minimum(left, right) - 1 + 3)  # a template: k - 1 bands and 3 quads
    np.testing.assert_array_equal(np.bincount(column), expected)
    assert layer.min() == 0 and layer.max() == 2
    assert (layer < np.maximum(left, right)[column]).all()
    lengths = mesh.element_lengths()
    assert np.isfinite(lengths).all() and (lengths > 0).all()
    spacing = np.linalg.norm(np.diff(mesh.stations, axis=0), axis=1)  # the axis stations, one per column
    assert np.allclose(np.median(lengths), np.median(spacing), rtol=0.2)


def test_node_and_element_sets_are_read_only(widening):
    mesh = ql.mesh_face(widening, size=1.0)
    with pytest.raises(TypeError):
        mesh.node_sets["EDGE_0"] = np.array([0])
    with pytest.raises(TypeError):
        mesh.element_sets["FACE"] = np.array([0])
    with pytest.raises(ValueError):
        mesh.node_sets["EDGE_0"][0] = 5


def _lens():
    """A strip 1 wide at both ends and 4 in the middle (straight bottom, arched top): layers step up and back down."""
    import build123d as bd

    x = np.linspace(0.0, 40.0, 41)
    top = bd.Edge.make_spline([bd.Vector(float(v), 1.0 + 3.0 * np.sin(np.pi * v / 40.0)) for v in x[::-1]])
    bottom = bd.Edge.make_line((0.0, 0.0), (40.0, 0.0))
    return bd.Face(bd.Wire([bottom, bd.Edge.make_line((40.0, 0.0), (40.0, 1.0)), top, bd.Edge.make_line((0.0, 1.0), (0.0, 0.0))]))


def _taper():
    import build123d as bd

    return bd.Face(bd.Wire.make_polygon([(0.0, 0.0), (40.0, 0.0), (40.0, 6.0), (0.0, 1.0)], close=True))


@pytest.mark.parametrize("make, size, threshold, max_layers", [(_taper, 1.0, 2.0, 4), (_taper, 1.0, 1.5, 5), (_lens, 1.0, 1.5, 3),
                                                               (lambda: load_model("widening")["face"], 1.0, 1.2, 6),
                                                               (lambda: load_model("tire")["face"], 3.0, 5.5, 6)])
def test_a_transition_is_as_good_as_its_valence_allows_straight_or_bent_up_or_down(make, size, threshold, max_layers):
    face = make()
    mesh = ql.mesh_face(face, size=size, width_threshold=threshold, max_layers=max_layers)
    q, transition = check_valid(mesh, face)
    counts = np.bincount(mesh.element_column)  # elements per column gap: the layers change along the strip
    assert transition.any() and len(np.unique(counts)) >= 3
    assert q[transition].min() >= 0.85  # a template's valence-3 node allows sin 120 = 0.866; as first placed: 0.45 to 0.65
    assert q.min() >= 0.85
    if make is _lens:  # up and back down: templates on both sides of the middle
        centres = mesh.nodes[mesh.quads[mesh.transition_elements]].mean(axis=1)
        assert (centres[:, 0] < 15.0).any() and (centres[:, 0] > 25.0).any()


def test_a_rings_transitions_are_placed_as_a_strips():
    face = load_model("tube")["eccentric"]
    mesh = ql.mesh_face(face, size=0.5, width_threshold=1.2, max_layers=4)
    q = mesh.element_quality()["scaled_jacobian"]
    assert len(mesh.transition_elements) and q[mesh.transition_elements].min() >= 0.85
    assert cad_edge_distances(mesh, face)[mesh.node_edge >= 0].max() <= 1e-9 * model_size(face)


@pytest.mark.parametrize("mirrored", [False, True])
@pytest.mark.parametrize("at_gamma1", [False, True])
def test_a_one_to_two_template_on_a_straight_strip_is_placed_at_its_bound_with_no_search(monkeypatch, mirrored, at_gamma1):
    """The node search started from the template as built (0.68 to 0.70) and took 4 to 13 SLSQP steps to its bound
    (sin 120° = 0.866); placed at the straight strip's optimum first (every angle 60° or 120°, the small column tilted
    30°), it has nothing left to do. Γ1 above or below (the quads mirrored), the template in the band at Γ2 or at Γ1,
    the side nodes on their sides."""
    from scipy import optimize

    from quadlayer_cad.core.curve import PolylineCurve
    from quadlayer_cad.core.layers import build_layers
    from quadlayer_cad.core.quality import scaled_jacobian
    from quadlayer_cad.core.transitions import raised_transitions

    x = np.arange(7.0)
    row1, row2 = np.column_stack([x, np.zeros(7)]), np.column_stack([x, np.full(7, 1.2)])
    if mirrored:
        row1, row2 = row2, row1
    counts = np.array([1, 1, 1, 2, 2, 2, 2])
    side = row1 if at_gamma1 else row2
    built = build_layers(row1, row2, counts, 0.5 * (side[:-1] + side[1:]), gamma1_left=mirrored, templates_at_gamma1=at_gamma1)  # (Γ1 below: on the right)
    nodes, quads = built.nodes, built.quads
    node_edge = np.full(len(nodes), -1)
    gamma1 = np.flatnonzero(built.layer == 0)
    gamma2 = np.flatnonzero((built.layer == counts[built.column]) & (built.layer > 0))
    if at_gamma1:
        gamma1 = np.concatenate([gamma1, built.e_nodes])
    else:
        gamma2 = np.concatenate([gamma2, built.e_nodes])
    node_edge[gamma1], node_edge[gamma2] = 0, 1
    node_edge[(built.column == 0) | (built.column == 6)] = 2  # the end columns stay
    lines = [PolylineCurve(np.array([row[0] - [1.0, 0.0], row[-1] + [1.0, 0.0]])) for row in (row1, row2)]
    sides = [(line, ids, line.locate(nodes[ids])) for line, ids in zip(lines, (gamma1, gamma2))]
    searched = []
    monkeypatch.setattr(optimize, "minimize", lambda *a, **k: searched.append(1) or optimize.OptimizeResult(x=a[1], nit=0, success=False))
    placed = raised_transitions(nodes, quads, built.templates, node_edge, np.zeros(len(nodes)), sides)
    q = scaled_jacobian(placed, quads)
    assert not searched
    assert q[built.templates].min() >= np.sin(np.radians(120.0)) - 1e-9
    assert q.min() >= np.sin(np.radians(120.0)) - 1e-9  # the column before the template too
    on_sides = np.concatenate([gamma1, gamma2])
    assert np.allclose(placed[on_sides, 1], nodes[on_sides, 1], atol=1e-12)  # (they slid along them)


@pytest.mark.parametrize("gamma1_left", [True, False])
@pytest.mark.parametrize("counts", [[1, 1, 2, 2, 1], [2, 3, 3, 2, 2], [1, 2, 3, 3]])
def test_templates_in_the_band_at_gamma1_keep_the_layout_of_those_at_gamma2(counts, gamma1_left):
    """build_layers(templates_at_gamma1=True): node offset_j + l is still layer line l from Γ1, at the same place; each
    template's E is on Γ1 and its quads fill layer 0; every quad is counter-clockwise; a gap's quads are as many."""
    from quadlayer_cad.core.layers import build_layers
    from quadlayer_cad.core.planar import cross

    counts = np.array(counts)
    x = np.arange(float(len(counts)))
    row1, row2 = np.column_stack([x, np.zeros(len(x))]), np.column_stack([x + 0.1, np.full(len(x), 1.5)])
    if gamma1_left:  # (Γ1 above: on the left of +x)
        row1, row2 = row2, row1
    middle = lambda row: 0.5 * (row[:-1] + row[1:])  # noqa: E731
    at2 = build_layers(row1, row2, counts, middle(row2), gamma1_left)
    at1 = build_layers(row1, row2, counts, middle(row1), gamma1_left, templates_at_gamma1=True)
    columns = at2.column >= 0
    np.testing.assert_array_equal(at1.column, at2.column)
    np.testing.assert_array_equal(at1.layer, at2.layer)
    np.testing.assert_allclose(at1.nodes[columns], at2.nodes[columns], atol=1e-12)
    np.testing.assert_allclose(at1.nodes[at1.e_nodes], middle(row1)[at1.e_elements], atol=1e-12)
    np.testing.assert_array_equal(at1.element_layer[at1.templates], 0)
    np.testing.assert_array_equal(np.bincount(at1.element_column), np.bincount(at2.element_column))
    for built in (at1, at2):
        e = built.nodes[built.quads]
        area = 0.5 * (cross(e[:, 0], e[:, 1]) + cross(e[:, 1], e[:, 2]) + cross(e[:, 2], e[:, 3]) + cross(e[:, 3], e[:, 0]))
        assert (area > 0).all()
    small = np.minimum(counts[:-1], counts[1:])[at1.element_column]
    assert (at1.element_layer >= 0).all() and (at1.element_layer < small).all()
