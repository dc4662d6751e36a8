"""The acceptance criteria of the single-layer pipeline, on every model in models/."""

import numpy as np
import pytest
from helpers import (
    MODEL_NAMES,
    assert_conforming,
    assert_counter_clockwise,
    boundary_turns,
    cad_edge_distances,
    edge_use,
    element_lengths,
    exact_face_area,
    load_model,
    mesh_area,
    model_size,
)

import quadlayer_cad as ql
from quadlayer_cad.core.conventional import uniform_node_mesh
from quadlayer_cad.core.quality import quality_summary
from quadlayer_cad.core.sizing import AXIS_TURN


@pytest.fixture(scope="module", params=MODEL_NAMES)
def meshed(request):
    model = load_model(request.param)
    face, d = model["face"], model["MIN_WIDTH"]
    return request.param, face, d, ql.mesh_face(face, size=d)


def test_no_inverted_element_and_good_jacobian(meshed):
    name, _, _, mesh = meshed
    q = mesh.quality()
    assert q["inverted"] == 0
    assert q["min_scaled_jacobian"] >= 0.6, name


def test_boundary_nodes_lie_on_their_cad_edges(meshed):
    _, face, _, mesh = meshed
    edges, uses = edge_use(mesh.quads)
    boundary = np.unique(edges[uses == 1])
    distance = cad_edge_distances(mesh, face)[boundary]
    assert np.all(np.isfinite(distance))
    assert distance.max() <= 1e-9 * model_size(face)


def test_mesh_conforms_and_is_counter_clockwise(meshed):
    _, _, _, mesh = meshed
    assert_conforming(mesh)
    assert_counter_clockwise(mesh)


def test_element_lengths_follow_d(meshed):
    """Within 10 % of d, but where a side turns fast: no column turns by more than AXIS_TURN, so an element whose
    boundary turns by half that or more may be shorter (never longer)."""
    name, face, d, mesh = meshed
    in_columns = (mesh.node_column[mesh.quads] >= 0).all(axis=1)  # not a corner block's, whose size the bend sets
    in_columns[mesh.transition_elements] = True
    junctions = [ids for set_name, ids in mesh.element_sets.items() if "_JUNCTION_" in set_name]
    if junctions:  # nor a junction's or one the search round it reshaped
        from quadlayer_cad.core.node_search import neighbourhood

        in_columns &= ~np.isin(mesh.quads, neighbourhood(mesh.quads, np.concatenate(junctions))).any(axis=1)
    turning = boundary_turns(mesh, face) >= 0.5 * np.degrees(AXIS_TURN)
    lengths = element_lengths(mesh)
    assert np.all(lengths[in_columns & turning] <= 1.1 * d), name
    ratio = lengths[in_columns & ~turning] / d
    share = np.mean(np.abs(ratio - 1) <= 0.10)
    assert share >= 0.95, f"{name}: only {share:.0%} of elements within ±10 % of d"


def test_no_column_of_a_strip_turns_by_more_than_the_axis_turn(meshed):
    """Round a bend whose inner side is tighter than its axis, the columns follow the side: no element of a strip has
    a boundary edge across more than AXIS_TURN of its side (the hem's fold had 63°). Faces that branch are left out (and
    no model here has a round end cap, whose rim edge at one layer spans 90°)."""
    name, face, _, mesh = meshed
    if any("_ARM_" in s for s in mesh.element_sets):
        return
    assert boundary_turns(mesh, face).max() <= np.degrees(AXIS_TURN) + 2.0, name


def test_mesh_area_matches_the_face(meshed):
    _, face, d, mesh = meshed
    # straight element edges cut the sag of curved sides: about 1 % on the wavy strip at d = width, 2.1 % on the
    # hook (a boss of radius 4 and an arm bent at radius 9, at d = 1.6); the guard checks the area exactly after
    # chord correction
    name = meshed[0]
    assert mesh_area(mesh) == pytest.approx(exact_face_area(face), rel=0.03 if name == "hook" else 0.02)


def test_node_parameters_are_cad_edge_parameters(meshed):
    from OCP.BRepAdaptor import BRepAdaptor_Curve

    _, face, _, mesh = meshed
    edges = ql.face_edges(face)
    for k, edge in enumerate(edges):
        ids = np.flatnonzero(mesh.node_edge == k)
        adaptor = BRepAdaptor_Curve(edge)
        for i in ids[:: max(1, len(ids) // 7)]:
            p = adaptor.Value(mesh.node_parameter[i])
            assert np.hypot(p.X() - mesh.nodes[i, 0], p.Y() - mesh.nodes[i, 1]) < 1e-7 * model_size(face)


@pytest.mark.parametrize("name", ["hat", "wavy", "hem"])
def test_better_than_uniform_nodes_where_curvature_changes(name):
    from quadlayer_cad.cad.face import face_sides

    model = load_model(name)
    mesh = ql.mesh_face(model["face"], size=model["MIN_WIDTH"])
    sides = face_sides(model["face"])
    nodes, quads = uniform_node_mesh(sides.gamma1, sides.gamma2, len(mesh.quads))
    ours, theirs = mesh.quality(), quality_summary(nodes, quads)
    assert ours["min_scaled_jacobian"] > theirs["min_scaled_jacobian"] + 0.05
    assert ours["max_skew"] < theirs["max_skew"]


def test_hat_has_twenty_edges_and_long_chains():
    face = load_model("hat")["face"]
    mesh = ql.mesh_face(face, size=1.5)
    assert len(mesh.edge_names) == 20
    assert len(mesh.node_sets["PI1"]) == 2 and len(mesh.node_sets["PI2"]) == 2
