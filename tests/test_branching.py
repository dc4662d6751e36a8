"""Branching faces (a T, a Y, an I-beam, a stiffened panel) meshed piece by piece into one all-quad mesh."""

from __future__ import annotations

import re

import build123d as bd
import numpy as np
import pytest
from helpers import assert_conforming, assert_counter_clockwise, coverage_problems, load_model
from user_shapes import (
    BRANCHES,
    bead_near_the_end,
    bead_on_strip,
    beads_facing_each_other,
    bulb_flat,
    cross,
    cross_of_rectangles,
    cross_welded,
    disc_with_arms,
    disc_with_arms_filleted,
    i_beam,
    i_beam_stubby_head,
    sharp_v_grooved_strip,
    stems_crossing_below_a_bar,
    stiffened_panel,
    t_joint,
    t_joint_welded,
    v_ring_seal,
    y_joint,
    y_joint_filleted,
)

import quadlayer_cad as ql


def _valences(mesh) -> np.ndarray:
    """Quads round each node (N,)."""
    return np.bincount(mesh.quads.ravel(), minlength=len(mesh.nodes))


@pytest.mark.parametrize("name, layers", [(name, layers) for layers in (1, 3) for name in sorted(BRANCHES)])
def test_branching_faces_mesh_covering_the_face_all_quad_and_conforming(name, layers):
    face = BRANCHES[name]()
    mesh = ql.mesh_face(face, size=1.0 if layers == 1 else 0.5, layers=layers)
    assert coverage_problems(mesh, face) == []
    assert_conforming(mesh)
    assert_counter_clockwise(mesh)
    pieces = [ids for set_name, ids in mesh.element_sets.items() if set_name != "FACE"]
    assert np.array_equal(np.sort(np.concatenate(pieces)), np.arange(len(mesh.quads)))  # each element in one piece


@pytest.mark.parametrize("make, size, arms, junctions", [(t_joint, 2.0, 3, 1), (i_beam, 1.0, 5, 2), (stiffened_panel, 2.0, 7, 3), (cross, 1.5, 4, 1)])
def test_right_angled_t_junctions_are_mapped_with_no_singular_node_and_square_elements(make, size, arms, junctions):
    mesh = ql.mesh_face(make(), size=size)
    names = set(mesh.element_sets)
    assert {f"FACE_ARM_{k}" for k in range(arms)} | {f"FACE_JUNCTION_{j}" for j in range(junctions)} | {"FACE"} == names
    assert mesh.quality()["min_scaled_jacobian"] >= 0.95
    inner = np.ones(len(mesh.nodes), bool)
    inner[np.unique(np.concatenate(list(mesh.node_sets.values())))] = False
    assert np.all(_valences(mesh)[inner] == 4)


@pytest.mark.parametrize("name, arms, junctions", [("window_frame", 3, 2), ("ring_with_bar", 3, 2), ("ladder", 6, 4), ("cell_grid", 8, 5)])
def test_faces_with_several_holes_whose_walls_are_narrow_are_networks_of_arms(name, arms, junctions):
    face = BRANCHES[name]()
    mesh = ql.mesh_face(face, size=1.0)
    pieces = [n for n in mesh.element_sets if n != "FACE"]
    assert sum("_ARM_" in n for n in pieces) == arms and sum("_JUNCTION_" in n for n in pieces) == junctions
    assert coverage_problems(mesh, face) == [] and mesh.quality()["min_scaled_jacobian"] > 0.99
    assert len(ql.face_edges(face)) == len([n for n in mesh.node_sets if n.startswith("EDGE_")])  # every wire's edges


def test_a_symmetric_y_has_one_valence_3_node_in_its_junction_and_good_kites():
    mesh = ql.mesh_face(y_joint(), size=1.5)
    junction = mesh.element_sets["FACE_JUNCTION_0"]
    nodes = np.unique(mesh.quads[junction])
    centre = nodes[(np.bincount(mesh.quads[junction].ravel(), minlength=len(mesh.nodes))[nodes] == 3)]
    assert len(centre) == 1 and np.linalg.norm(mesh.nodes[centre[0]]) < 0.5
    assert len(junction) == 3
    assert mesh.quality()["min_scaled_jacobian"] >= 0.85  # a valence-3 node bounds it by sin 120° = 0.866


def test_the_y_seals_lips_at_one_layer_are_mirror_images_with_their_templates_at_the_bound():
    """Each lip steps to two layers before the junction (a 1 -> 2 template). Its band at Γ2 is on the outside of one
    lip's curl and the inside of the other's; on one of them the template placed at a straight strip's optimum was
    short of the bound (the next column at 0.84), so that lip alone was searched and came out 0.9 off the other's
    mirror image. Now that lip's template is in its band at Γ1."""
    from scipy.spatial import cKDTree

    mesh = ql.mesh_face(load_model("y_seal")["face"], size=1.5)
    mirrored = mesh.nodes * [-1.0, 1.0]
    distance, _ = cKDTree(mesh.nodes).query(mirrored)
    lips = mesh.nodes[:, 1] > 1.5  # (above the junction: the stem's template has its E on one side)
    assert lips.sum() > 20 and distance[lips].max() <= 1e-9
    q = mesh.element_quality()["scaled_jacobian"]
    assert q[mesh.transition_elements].min() >= np.sin(np.radians(120.0)) - 1e-4  # (the junction's search moves them a little)


def test_filleted_crotches_are_cut_from_the_fillets_middles_as_sharp_ones_from_their_corners():
    from quadlayer_cad.cad.face import face_in_plane, to_topods_face
    from quadlayer_cad.cad.occ import edge_loop, outer_edges
    from quadlayer_cad.core.branching import loop_decomposition

    decomposition = loop_decomposition(edge_loop(outer_edges(face_in_plane(to_topods_face(t_joint_welded()))[0])))
    ends = np.concatenate([decomposition.cut_points(k) for k in range(len(decomposition.cuts))])
    middle = np.array([-2.0, -2.0]) + np.sqrt(0.5) * np.array([1.0, 1.0])  # the left fillet's middle (centre (-2, -2), r = 1)
    assert np.linalg.norm(ends - middle, axis=1).min() < 1e-9
    assert ql.mesh_face(t_joint_welded(), size=2.0).quality()["min_scaled_jacobian"] > 0.95
    assert ql.mesh_face(y_joint_filleted(), size=1.5).quality()["min_scaled_jacobian"] >= 0.85
    welded_cross = ql.mesh_face(cross_welded(), size=1.5)  # two branch points side by side, one junction of four arms
    assert len(welded_cross.element_sets) == 6 and welded_cross.quality()["min_scaled_jacobian"] > 0.95


def test_the_piece_sets_are_written_with_the_mesh(tmp_path):
    mesh = ql.mesh_face(t_joint(), size=2.0)
    path = tmp_path / "t.inp"
    mesh.write(path)
    text = path.read_text().upper()
    for name in ("FACE_ARM_0", "FACE_ARM_2", "FACE_JUNCTION_0"):
        assert f"ELSET={name}" in text.replace(" ", "")


def test_boundary_nodes_of_a_branching_face_are_tied_back_to_their_edges():
    from helpers import cad_edge_distances, model_size

    face = stiffened_panel()
    mesh = ql.mesh_face(face, size=2.0)
    assert cad_edge_distances(mesh, face).max() < 1e-9 * model_size(face)


def test_hub_ratio_says_how_wide_a_piece_must_be_to_be_a_patch():
    try:  # wider than the arms, but not 20 times: no patch (meshed as a junction at 0.866 on 2026-12-25; refused at the arm's root before)
        mesh = ql.mesh_face(disc_with_arms(), size=1.2, hub_ratio=20)
    except ql.NotNarrowError as refused:
        assert "(4.96387, -0.6)" in str(refused)
    else:
        assert set(mesh.element_sets) == {"FACE", "FACE_ARM_0", "FACE_ARM_1", "FACE_JUNCTION_0"}
        assert mesh.quality()["min_scaled_jacobian"] > 0.8
    with pytest.raises(ql.OptionError, match="hub_ratio must be a number above 1"):
        ql.mesh_face(disc_with_arms(), size=1.2, hub_ratio=0.5)


def test_a_hub_is_a_wide_patch_of_quads_with_its_arms_strips_beside_it():
    from quadlayer_cad.core.quality import scaled_jacobian

    mesh = ql.mesh_face(disc_with_arms(), size=1.2)
    assert set(mesh.element_sets) == {"FACE", "FACE_ARM_0", "FACE_ARM_1", "FACE_PATCH_0"}
    sj = scaled_jacobian(mesh.nodes, mesh.quads)
    assert sj[mesh.element_sets["FACE_PATCH_0"]].min() >= 0.6
    arms = np.concatenate([mesh.element_sets["FACE_ARM_0"], mesh.element_sets["FACE_ARM_1"]])
    assert sj[arms].min() >= 0.9
    core = mesh.nodes[np.unique(mesh.quads[mesh.element_sets["FACE_PATCH_0"]])]
    assert np.linalg.norm(core, axis=1).max() < 5.0 + 1e-9  # the patch is the disc, the arms start at its rim
    hook = load_model("hook")
    layered = ql.mesh_face(hook["face"], size=hook["SIZE"] / 4, layers=4)  # a patch of hundreds of quads: searched round by round
    assert scaled_jacobian(layered.nodes, layered.quads[layered.element_sets["FACE_PATCH_0"]]).min() >= 0.69


@pytest.mark.parametrize(("radius", "widths", "angles"), [(4.5, (1.52, 1.3), (45.0, 225.0)), (4.6, (1.36, 1.41), (0.0, 180.0)),
                                                        (4.1, (1.37, 1.13), (135.0, 270.0))])
def test_a_hub_a_few_arm_widths_across_has_no_node_of_ten_quads(radius, widths, angles):
    """At one layer of the arms' width, the hub's coarsest triangulation was one point joined to every corner: ten or
    eleven quads round one node, 0.588 or 0.541 at best. A finer one is taken where the valences do not let 0.6."""
    from user_shapes import hub_with_arms

    from quadlayer_cad.core.quality import scaled_jacobian

    face = hub_with_arms(radius, widths, angles)
    mesh = ql.mesh_face(face, size=min(widths))
    sj = scaled_jacobian(mesh.nodes, mesh.quads)
    assert sj[mesh.element_sets["FACE_PATCH_0"]].min() >= 0.75
    assert min(sj[ids].min() for name, ids in mesh.element_sets.items() if "_ARM_" in name) >= 0.9
    valence = np.bincount(mesh.quads.ravel())
    assert valence.max() <= 7 and coverage_problems(mesh, face) == []


def test_a_patchs_valence_and_corner_bounds():
    from quadlayer_cad.core.patch import corner_bound, valence_bound

    fan = np.array([[10, k, (k + 1) % 10] for k in range(10)])  # the loop 0..9, vertex 10 inside: ten triangles round it
    assert valence_bound(fan, 10) == pytest.approx(np.sin(np.radians(36.0)))
    assert valence_bound(fan, 11) == pytest.approx(np.sin(np.radians(120.0)))  # none inside: a centre's three quads bound it
    four = np.array([[4, k, (k + 1) % 4] for k in range(4)])  # four round the one inside: 90°, but still a centre's 120°
    assert valence_bound(four, 4) == pytest.approx(np.sin(np.radians(120.0)))
    assert corner_bound(np.array([180.0, 90.0, 270.0])) == pytest.approx(1.0)  # two quads, one, three: 90° each
    assert corner_bound(np.array([180.0, 40.0])) == pytest.approx(np.sin(np.radians(40.0)))


def test_a_strip_mesh_with_elements_tapered_into_triangles_is_not_returned_the_face_is_meshed_as_branching():
    """Fine and in 4 layers, the filleted disc between two arms meshed as one strip had quads whose edges were 1e-6
    of the edge opposite (all their corner Jacobians fine: the guard let it through); now its hub is a patch."""
    from quadlayer_cad.core.quality import aspect_ratio, opposite_edge_ratio

    mesh = ql.mesh_face(disc_with_arms_filleted(), size=0.3, layers=4)
    assert "FACE_PATCH_0" in mesh.element_sets
    assert opposite_edge_ratio(mesh.nodes, mesh.quads).min() > 0.2
    assert aspect_ratio(mesh.nodes, mesh.quads).max() < 5
    assert mesh.quality()["min_scaled_jacobian"] > 0.55


@pytest.mark.parametrize(("size", "layers"), [(1.0, 1), (0.5, 3), (1.5, 1)])
def test_a_strip_whose_columns_pinch_to_slivers_across_a_disc_is_meshed_as_branching(size, layers):
    """Coarse, the filleted disc between two arms meshed as one strip had columns fanning across the disc that met at
    both ends: a sliver 1e-4 wide and 8.6 long (scaled Jacobian 1: only its shape, not its size, is measured); the strip
    path refuses pinched columns now, and the disc is a patch."""
    from quadlayer_cad.core.strip import mesh_sides

    with pytest.raises(ql.NotNarrowError, match="come within .* of each other at both ends"):
        mesh_sides(ql.face_sides(disc_with_arms_filleted()), size, ql.MeshOptions(layers=layers))
    mesh = ql.mesh_face(disc_with_arms_filleted(), size=size, layers=layers)
    edges = np.linalg.norm(mesh.nodes[np.roll(mesh.quads, -1, axis=1)] - mesh.nodes[mesh.quads], axis=2)
    assert "FACE_PATCH_0" in mesh.element_sets
    assert (edges.min(axis=1) / edges.max(axis=1)).min() > 0.05
    assert mesh.quality()["min_scaled_jacobian"] > 0.65


@pytest.mark.parametrize("name", ["hook", "spiral_wheel"])
def test_a_models_hub_is_at_least_0_6_and_its_arms_at_least_0_9(name):
    from quadlayer_cad.core.quality import scaled_jacobian

    model = load_model(name)
    mesh = ql.mesh_face(model["face"], size=model["SIZE"])  # one layer, elements as long as the arms are wide
    sj = scaled_jacobian(mesh.nodes, mesh.quads)
    hubs = [ids for set_name, ids in mesh.element_sets.items() if "_PATCH_" in set_name]
    arms = [ids for set_name, ids in mesh.element_sets.items() if "_ARM_" in set_name]
    assert hubs and arms
    assert min(sj[ids].min() for ids in hubs) >= 0.6
    assert min(sj[ids].min() for ids in arms) >= 0.9  # a hub's search may not spoil the arm elements beside it


def test_a_nub_in_a_y_junction_takes_its_corners():
    face = BRANCHES["arrow_head"]()  # the bar's end stands past the barbs: two convex corners inside a crotch run
    mesh = ql.mesh_face(face, size=1.5)
    assert coverage_problems(mesh, face) == [] and mesh.quality()["min_scaled_jacobian"] > 0.9


def test_a_thick_stem_on_a_thin_bar_is_an_arm_not_a_hub():
    face = BRANCHES["t_thick_stem"]()
    mesh = ql.mesh_face(face, size=1.0)
    assert not [n for n in mesh.element_sets if "_PATCH_" in n]
    assert sum("_ARM_" in n for n in mesh.element_sets) == 3 and mesh.quality()["min_scaled_jacobian"] > 0.95
    layered = ql.mesh_face(face, size=0.25, layers=4)  # the junction's far side takes the stem's 4 segments, not its 16
    assert layered.quality()["min_scaled_jacobian"] > 0.95


def test_a_cut_given_moves_the_cut_of_the_arm_it_crosses_and_bad_ones_are_refused():
    mesh = ql.mesh_face(t_joint(), size=2.0, cuts=[((-3.0, -1.0), (-3.0, 1.0))])
    junction = mesh.nodes[np.unique(mesh.quads[mesh.element_sets["FACE_JUNCTION_0"]])]
    assert junction[:, 0].min() == pytest.approx(-3.0) and mesh.quality()["min_scaled_jacobian"] >= 0.95
    with pytest.raises(ql.OptionError, match=r"\(-3, -0.5\) is 0.5 off the face's boundary"):
        ql.mesh_face(t_joint(), size=2.0, cuts=[((-3.0, -0.5), (-3.0, 1.0))])
    with pytest.raises(ql.OptionError, match="one strip"):
        ql.mesh_face(_plain_strip(), size=2.0, cuts=[((0, 0), (0, 2))])


def test_the_command_line_takes_cuts(tmp_path, capsys):
    import build123d as bd

    from quadlayer_cad.cli.main import main

    step, out = tmp_path / "t.step", tmp_path / "t.inp"
    bd.export_step(t_joint(), str(step))
    assert main(["mesh", str(step), "--size", "2", "--cut", "-3", "-1", "-3", "1", "-o", str(out)]) == 0
    assert out.exists() and "FACE_JUNCTION_0" in out.read_text()


def _plain_strip():
    import build123d as bd

    return bd.Rectangle(30, 2)


@pytest.mark.parametrize("layers", [1, 2])
def test_a_ring_with_branches_is_cut_across_its_wall_where_the_neck_meets_it(layers):
    import runpy

    from helpers import ROOT

    face = runpy.run_path(str(ROOT / "models" / "weatherstrip.py"), run_name="test")["face"]
    mesh = ql.mesh_face(face, size=1.2 / layers, layers=layers)
    assert coverage_problems(mesh, face) == []
    assert_conforming(mesh)
    assert len([name for name in mesh.element_sets if "_JUNCTION_" in name]) == 4  # two fins, the neck at the base and at the bulb
    assert mesh.quality()["min_scaled_jacobian"] >= 0.95


@pytest.mark.parametrize("options", [dict(width_threshold=0.9, max_layers=3), dict(layers=2, bias=1.4), dict(grading=1.15)])
def test_layer_options_and_size_fields_work_across_a_branching_face(options):
    face = stiffened_panel()
    size = ql.FromPoints({(-60.0, 0.0): 0.8, (60.0, 0.0): 3.0}) if "grading" in options else 1.0
    mesh = ql.mesh_face(face, size=size, **options)
    assert coverage_problems(mesh, face) == []
    assert_conforming(mesh)
    assert mesh.quality()["min_scaled_jacobian"] > 0.6
    if "width_threshold" in options:
        assert mesh.layers == 3


@pytest.mark.parametrize("make, size, at_least", [("i_beam_rolled", 1.0, 0.95), ("y_thick_arm", 1.5, 0.84), ("bracket_with_stiffener", 2.0, 0.9),
                                                  ("staggered_stems", 2.0, 0.99), ("y_arc_lips", 1.4, 0.8), ("y_thick_arm", 1.0, 0.7),
                                                  ("y_unequal_widths", 1.0, 0.75), ("ply_split", 1.0, 0.85)])
def test_held_out_kinds_of_branching_face_mesh_well(make, size, at_least):
    mesh = ql.mesh_face(BRANCHES[make](), size=size)
    assert mesh.quality()["min_scaled_jacobian"] >= at_least


@pytest.mark.parametrize("angle", [30, 45, 60, 65, 75, 90])
def test_an_oblique_stem_takes_the_corners_its_angles_suit(angle):
    """A stem at 30° to 65° is a triangle on the bar's far corners and the stem's (a valence-3 node: 0.866);
    steeper, the mapped patch; the crotches are never its corners where they would be too sharp or too flat."""
    face = bd.Rectangle(40, 2) + bd.Rot(0, 0, angle) * bd.Pos(8, 0) * bd.Rectangle(16, 2)
    for size, layers in ((1.0, 1), (0.75, 3)):
        mesh = ql.mesh_face(face, size=size, layers=layers)
        assert coverage_problems(mesh, face) == []
        assert mesh.quality()["min_scaled_jacobian"] >= (0.86 if angle <= 65 else np.sin(np.radians(angle)) - 1e-9)


@pytest.mark.parametrize("angle", [60, 75, 105, 120])
def test_a_fin_standing_on_a_bars_side_has_its_poking_corner_in_its_end(angle):
    """A fin drawn as a rectangle standing on the bar's side: its base corner pokes out, a V notch 60° to 15° wide
    beside it. The fin is cut from crotch to crotch, along the bar's side (leaning 15° to 30° from square across the
    fin, but shorter than that cut: the fin's side steps out past the notch's tip), so the poking edge is a step in the
    fin's end, not a spike of the junction (0.51 to 0.83 at one layer); the cut takes as many segments fewer as the
    step has, so the fin's layers run on to its end with no transition (0.94 and 0.80 at four layers)."""
    from user_shapes import fin_standing_on_a_bar

    face = fin_standing_on_a_bar(angle)
    for size, layers, at_least in ((0.5, 1, 0.86), (0.5, 2, 0.86), (0.25, 4, 0.95)):
        mesh = ql.mesh_face(face, size=size, layers=layers)
        assert coverage_problems(mesh, face) == []
        assert mesh.quality()["min_scaled_jacobian"] >= at_least


@pytest.mark.parametrize("radii, apart, thickness", [((1.07, 1.39), 3.0, 2.44), ((1.41, 1.32), 3.0, 2.49)])
def test_two_beads_whose_feet_are_close_are_one_junction(radii, apart, thickness):
    """Two beads on one side whose feet are 0.54 (0.27) apart: each bead's junction of two cuts; the two cuts between
    them are closer than the strip is thick, so the two are one junction. Its corners' cuts to the outer feet were
    each made twice (two corners in the crotch of each), and the walk round the arms found a cut with no arm
    (BranchingError, 'move them apart'). Once each, the junction is the strip under both beads."""
    from user_shapes import beads_close_together

    face = beads_close_together(radii, apart, thickness)
    for size, layers, at_least in ((thickness, 1, 0.6), (thickness / 2, 1, 0.8), (thickness / 2, 3, 0.65)):
        mesh = ql.mesh_face(face, size=size, layers=layers)
        assert coverage_problems(mesh, face) == []
        assert mesh.quality()["min_scaled_jacobian"] >= at_least
        assert sum("_JUNCTION_" in name for name in mesh.element_sets) == 1


@pytest.mark.parametrize("radius, apart, thickness", [(0.6, 1.5, 1.5), (0.7, 1.6, 1.5), (0.8, 2.0, 2.0)])
def test_three_beads_in_a_row_are_one_junction_meshed_as_a_patch(radius, apart, thickness):
    """Three beads whose feet are closer than the strip is thick are one junction under all three. No choice of its
    corners fits its counts at half the thickness (refused, with the strip's error about a sharp corner), so it is a
    patch; the two valleys between the beads were an odd number of nodes apart, which a patch cannot pair into quads,
    so the middle bead takes one more segment (and a piece outside them another)."""
    from user_shapes import beads_in_a_row

    face = beads_in_a_row(radius, apart, thickness)
    for size, layers, at_least in ((thickness, 1, 0.6), (thickness / 2, 1, 0.55), (thickness / 2, 3, 0.7), (thickness / 4, 2, 0.7)):
        mesh = ql.mesh_face(face, size=size, layers=layers)
        assert coverage_problems(mesh, face) == []
        assert_conforming(mesh)
        assert mesh.quality()["min_scaled_jacobian"] >= at_least


def test_a_patchs_reentrant_corners_are_evened_by_a_free_piece_between_each_two_an_odd_number_apart():
    from quadlayer_cad.core.junction_mesh import _evening_pieces

    pieces = [{"count": c} for c in (1, 3, 2, 2)]
    piece_of = np.array([-1, 0, 1, 1, 1, -1, 2, 2, 3, 3])  # (10 segments: two on cuts, four free pieces)
    assert _evening_pieces(np.array([1, 4]), piece_of, pieces) == [1, 2]  # (gaps 3 and 7: the longest of 0 and 1; of 2 and 3, the first)
    assert _evening_pieces(np.array([1, 5]), piece_of, pieces) == []  # (gaps 4 and 6: even already)
    assert _evening_pieces(np.array([0, 1]), np.array([-1, 0, 0, 0]), [{"count": 3}]) is None  # (the gap 0 - 1 on a cut alone)


@pytest.mark.parametrize("angle", [20.0, 30.0, -30.0, 40.0])
def test_a_slanted_groove_is_cut_square_to_the_strip_past_its_deep_wall(angle):
    """A groove cut by a turned rectangle: its deep wall (0.93 at 30°, 0.53 times the junction triangle's side) was no
    step for the cut's direction, so the arm was cut square to the wall, along the floor's line, and the wall's top
    corner was left in the arm's side (refused at 20° to 30°: 'a long side has a sharp corner')."""
    from user_shapes import slanted_groove

    face = slanted_groove(angle)
    for size, layers in ((1.0, 1), (0.5, 1), (0.5, 3)):
        mesh = ql.mesh_face(face, size=size, layers=layers)
        assert coverage_problems(mesh, face) == [] and mesh.quality()["min_scaled_jacobian"] >= 0.7


def test_a_hat_whose_top_carries_a_fin_bends_at_its_walls_and_branches_at_the_fin():
    """A hat's slanted wall from the flange up to the top looked like a step 5 high (the flange and the top are
    parallel, the wall leans 22° from square), and the top running into the fin's crotch like a rib beside it, so the
    wall's bend was cut off as a step block and its outer corner left in an arm's side (refused: 'a long side has a
    sharp corner'). A step's side across runs on straight under the thick part; past a bend's inner corner it turns
    up at the outer one at once."""
    face = BRANCHES["hat_with_a_fin"]()
    for size, layers, at_least in ((0.6, 1, 0.9), (0.3, 3, 0.86)):
        mesh = ql.mesh_face(face, size=size, layers=layers)
        assert coverage_problems(mesh, face) == [] and mesh.quality()["min_scaled_jacobian"] >= at_least
        assert sum("_JUNCTION_" in name for name in mesh.element_sets) == 1


def test_a_narrow_v_between_two_lips_takes_three_layers():
    face = BRANCHES["y_arc_lips"]()
    mesh = ql.mesh_face(face, size=0.5, layers=3)
    assert coverage_problems(mesh, face) == []
    from quadlayer_cad.core.quality import scaled_jacobian

    junction = mesh.element_sets["FACE_JUNCTION_0"]
    assert scaled_jacobian(mesh.nodes, mesh.quads[junction]).min() >= 0.85


def test_five_arms_meet_round_one_valence_5_node_and_a_k_is_one_junction_of_four():
    from quadlayer_cad.core.quality import scaled_jacobian

    star = ql.mesh_face(BRANCHES["star_of_five"](), size=1.5)
    junction = star.quads[star.element_sets["FACE_JUNCTION_0"]]
    valence = np.bincount(junction.ravel(), minlength=len(star.nodes))
    assert len(junction) == 5 and (valence == 5).sum() == 1
    assert scaled_jacobian(star.nodes, junction).min() > 0.9  # sin 72° = 0.951 at best round the centre
    assert star.quality()["min_scaled_jacobian"] >= 0.85
    short_arm = bd.Pos(6, 0) * bd.Rectangle(12, 1.5)  # its branch points' triangles meet only at the crotch, not at a corner
    short_k = bd.Rectangle(2, 20) + bd.Rot(0, 0, 45) * short_arm + bd.Rot(0, 0, -45) * short_arm
    for face, size, good in ((BRANCHES["k_joint"](), 1.5, 0.69), (short_k, 1.5, 0.69), (BRANCHES["k_wide_arms"](), 1.47, 0.9)):
        k = ql.mesh_face(face, size=size)
        assert sum("_JUNCTION_" in n for n in k.element_sets) == 1 and sum("_ARM_" in n for n in k.element_sets) == 4
        assert coverage_problems(k, face) == []
        assert k.quality()["min_scaled_jacobian"] >= good  # a sharp crotch between the arms is a side node of 270°: 0.707 at best


@pytest.mark.parametrize("make, step", [("y_stepped_foot", (0.0, 0.0)), ("ply_split", (15.0, 0.0))])
def test_a_wider_arms_end_standing_out_is_a_step_in_its_end(make, step):
    """Where narrower arms meet a wider one's end, the wider arm's end is its cut with a step either side: a node
    at each of the step's four corners (the wider arm's and where the narrower ones meet it)."""
    face = BRANCHES[make]()
    mesh = ql.mesh_face(face, size=1.0)
    assert coverage_problems(mesh, face) == []
    vertices = np.array([[v.X, v.Y] for v in face.vertices()])
    at_step = vertices[np.linalg.norm(vertices - step, axis=1) < 1.2]
    assert len(at_step) == 4
    assert (np.linalg.norm(mesh.nodes[:, None, :] - at_step[None], axis=2).min(axis=0) < 1e-9).all()
    assert mesh.quality()["min_scaled_jacobian"] > 0.8


@pytest.mark.parametrize("make, size, layers", [("y_thick_foot", 1.0, 1), ("y_thick_foot", 0.5, 2), ("y_thick_foot_filleted", 1.0, 1),
                                                ("y_thick_foot_filleted", 0.5, 2)])
def test_a_thick_foots_shoulders_beside_two_thin_lips_are_steps_in_its_end(make, size, layers):
    """The shoulders of a foot three times as thick as its lips are longer than half the cut between the crotches, yet
    short beside the foot's sides: they are steps in the foot's end (the face was refused for a sharp corner); with
    the crotches filleted, each step is the rest of the fillet and the shoulder it runs into."""
    face = BRANCHES[make]()
    mesh = ql.mesh_face(face, size=size, layers=layers)
    assert coverage_problems(mesh, face) == []
    shoulders = np.array([[-1.5, 0.0], [1.5, 0.0]])
    at = np.linalg.norm(mesh.nodes[:, None, :] - shoulders[None], axis=2).argmin(axis=0)
    assert np.allclose(mesh.nodes[at], shoulders, atol=1e-9)
    foot = next(n for n in mesh.element_sets if "_ARM_" in n and np.isin(at, mesh.quads[mesh.element_sets[n]]).all())
    assert foot and mesh.quality()["min_scaled_jacobian"] > (0.85 if make == "y_thick_foot" else 0.8)


@pytest.mark.parametrize("make, size, layers, good", [("t_chamfered", 1.0, 1, 0.8), ("t_chamfered", 0.5, 3, 0.9),
                                                      ("y_chamfered", 1.0, 1, 0.65), ("y_chamfered", 0.5, 3, 0.85)])
def test_a_chamfered_crotch_is_the_junctions_whole_and_each_arm_is_cut_from_its_own_end_of_it(make, size, layers, good):
    """A crotch cut off by a chamfer (a weld drawn as one) was a sharp crotch at one of its corners, the other a
    corner in an arm's side: the face was refused. Now both of its corners are the junction's, the arms' cuts start
    there, and no arm has a corner in its sides."""
    face = BRANCHES[make]()
    mesh = ql.mesh_face(face, size=size, layers=layers)
    assert coverage_problems(mesh, face) == []
    junction = mesh.quads[mesh.element_sets["FACE_JUNCTION_0"]]
    vertices = np.array([[v.X, v.Y] for v in face.vertices()])
    near = np.linalg.norm(vertices, axis=1) < 2.0  # (the T's: at (±1.5, -1) and (±1, -1.5))
    chamfer_ends = vertices[near]  # the chamfers' corners (two a chamfer)
    assert len(chamfer_ends) == (6 if make == "y_chamfered" else 4)
    at = np.linalg.norm(mesh.nodes[:, None, :] - chamfer_ends[None], axis=2).argmin(axis=0)
    assert np.isin(at, junction).all()
    assert mesh.quality()["min_scaled_jacobian"] >= good


def test_a_short_arms_straight_side_between_two_crotches_is_no_chamfer():
    """The weatherstrip's neck (2 wide, 2.6 high between the base and the bulb): its sides run from crotch to crotch
    but are an arm's, longer than a chamfer can be."""
    from quadlayer_cad.cad.face import face_in_plane, to_topods_face
    from quadlayer_cad.cad.occ import edge_loop, wire_edges_of
    from quadlayer_cad.core.branching import face_decomposition
    from quadlayer_cad.core.cuts import Chamfer

    local, _ = face_in_plane(to_topods_face(load_model("weatherstrip")["face"]))
    decomposition = face_decomposition([edge_loop(edges) for edges in wire_edges_of(local)])
    crotches = [c for j in decomposition.junctions for c in j.crotches if c is not None]
    assert crotches and not any(isinstance(c, Chamfer) for c in crotches)


def test_the_round_end_of_an_arm_is_its_end_not_a_bend_of_its_sides():
    """An arm cut from its crotches' fillet middles meets its sides at 135°: its tip is still found as the end that
    turns by 180° (the flat and its two fillets), not the flat alone with the fillets as bends of the sides."""
    from quadlayer_cad.core.quality import scaled_jacobian

    mesh = ql.mesh_face(BRANCHES["t_all_corners_filleted_xz"](), size=1.0)
    sj = scaled_jacobian(mesh.nodes, mesh.quads)
    y = mesh.nodes[mesh.quads].mean(axis=1)[:, 1]
    tip = y < y.min() + 0.5  # the stem's end: a trapezoid on its rim (0.924)
    assert tip.sum() == 1 and sj[tip].min() > 0.92
    assert sj[~tip].min() > 0.95


@pytest.mark.parametrize("widths, angles", [((2.46, 1.77, 2.09), (0, 145, 235)), ((1.3, 1.07, 1.43), (0, 120, 268)),
                                            ((2.5, 1.5, 1.5), (0, 130, 230))])
def test_a_y_of_rectangles_whose_wider_arm_stands_out_on_one_side(widths, angles):
    """A step on one side of a cut only, or a cut leaning from its step (up to 45°): the step is still the arm's end."""
    from user_shapes import y_of_rectangles

    face = y_of_rectangles(widths, angles)
    for size, layers in ((1.0, 1), (0.5, 3)):
        mesh = ql.mesh_face(face, size=size, layers=layers)
        assert coverage_problems(mesh, face) == []
        assert mesh.quality()["min_scaled_jacobian"] > 0.75


@pytest.mark.parametrize("name, size, layers, floor", [("y_thin_arm_off_a_wide_corner", 0.98, 1, 0.55), ("y_wide_arms_far_apart", 1.05, 1, 0.5),
                                                      ("y_wide_arms_far_apart", 0.525, 3, 0.5), ("cross_of_rectangles", 1.14, 1, 0.8),
                                                      ("cross_with_a_nub", 0.99, 1, 0.2), ("y_one_thick_lip", 0.5, 3, 0.8)])
def test_a_junction_whose_best_plan_does_not_fit_is_meshed_by_the_next(name, size, layers, floor):
    """Arms of very unequal width: the plan the angles rate best left inverted elements (refused) or a poor one (a
    cross's mapped patch at 0.08, a thick lip at 0.48); the next plans are tried and the best mesh kept. (A corner
    inside a cross's crotch run makes it a junction whose corners are chosen: the patch had no node for it.)"""
    face = BRANCHES[name]()
    mesh = ql.mesh_face(face, size=size, layers=layers)
    assert coverage_problems(mesh, face) == []
    assert mesh.quality()["min_scaled_jacobian"] > floor


@pytest.mark.parametrize("name, floor, before", [("cross_with_a_nub", 0.7, 0.3), ("y_thin_arm_off_a_wide_corner", 0.72, 0.6)])
def test_a_junction_no_plan_fits_well_is_meshed_as_a_patch(name, floor, before, monkeypatch):
    """Fine and in three layers, every plan of these junctions left a poor element (0.233 on the cross's nub, 0.581 where
    the thin arm leaves the wide corner): the junction at the worst element is then meshed as a patch (triangles split
    in three, the search round its worst), and that mesh kept where it is better and passes the guard."""
    import quadlayer_cad.core.branching as branching
    import quadlayer_cad.core.cuts as cuts

    face = BRANCHES[name]()
    monkeypatch.setattr(cuts, "STEPPED_SKEW_DEGREES", 0.0)  # (the thin arm's cut square across it, as then: see below)
    mesh = ql.mesh_face(face, size=0.5, layers=3)
    assert coverage_problems(mesh, face) == [] and mesh.quality()["min_scaled_jacobian"] > floor

    def no_patch(*args):
        raise ql.NotNarrowError("no patch")

    monkeypatch.setattr(branching, "junction_as_patch", no_patch)  # the plans' mesh alone: as it was
    monkeypatch.setattr(branching, "_with_reflex_corners_split", lambda mesh, edge_curve: None)  # (a notch's tip split: since)
    assert ql.mesh_face(face, size=0.5, layers=3).quality()["min_scaled_jacobian"] < before


def test_a_thin_arm_off_a_wide_corner_is_cut_from_crotch_to_crotch_and_its_plans_fit():
    """The thin arm's cut square across it ends 0.48 of its length from the other crotch: leaning 28° from it, but
    shorter (the wide arm's side steps out past that crotch). Cut to the crotch, the junction's plans fit (0.842 at three
    layers; cut square across, every plan left 0.581 and the patch 0.725)."""
    face = BRANCHES["y_thin_arm_off_a_wide_corner"]()
    for size, layers, at_least in ((0.5, 3, 0.84), (0.5, 2, 0.84), (0.25, 4, 0.79)):
        mesh = ql.mesh_face(face, size=size, layers=layers)
        assert coverage_problems(mesh, face) == [] and mesh.quality()["min_scaled_jacobian"] >= at_least
        assert not any("_PATCH_" in name for name in mesh.element_sets)


@pytest.mark.parametrize("widths, angles, size, floor, before", [
    ((2.85, 0.99, 2.66, 1.61), (0.0, 85.0, 202.0, 273.0), 0.99, 0.5, 0.24),  # cross_with_a_nub
    ((2.85, 0.99, 2.66, 1.61), (0.0, 85.0, 202.0, 273.0), 0.5, 0.43, 0.24),
    ((2.63, 2.58, 0.9, 2.76), (0.0, 67.0, 186.0, 273.0), 0.9, 0.68, 0.26),  # random_branches seed 41
    ((2.05, 2.21, 1.13, 1.75), (0.0, 78.0, 204.0, 255.0), 1.13, 0.65, 0.32),  # seed 34
])
def test_a_poor_junction_at_one_layer_is_a_patch_with_its_arms_stepping_to_two(widths, angles, size, floor, before, monkeypatch):
    """At one layer a junction's loop may be too coarse for any plan or patch (an arm's end corner standing out
    beside a crotch, in a V of 30°: its node had two elements, at 165° each). Where the mesh is still poor, the
    junction is meshed as a patch once more with its arms stepping to two layers before it."""
    import quadlayer_cad.core.branching as branching

    face = cross_of_rectangles(widths, angles)
    mesh = ql.mesh_face(face, size=size, layers=1)
    assert coverage_problems(mesh, face) == [] and mesh.quality()["min_scaled_jacobian"] > floor
    assert mesh.layers == 2  # (the arms step to two before the junction)
    monkeypatch.setattr(branching, "_STEPPED", 1)  # no step: as it was
    monkeypatch.setattr(branching, "_with_reflex_corners_split", lambda mesh, edge_curve: None)  # (a notch's tip split: since)
    assert ql.mesh_face(face, size=size, layers=1).quality()["min_scaled_jacobian"] < before


def test_a_junction_too_small_for_a_patch_keeps_the_plans_mesh():
    """A Y whose worst element (0.511) is a junction's, where the junction's loop at the element length has too few nodes
    for a patch: triangle's ValueError (fewer than three vertices) escaped mesh_face. The plans' mesh stands."""
    from user_shapes import y_of_rectangles

    face = y_of_rectangles((2.5, 2.57, 0.85), (0.0, 137.0, 242.0))
    for size, layers in ((0.85, 1), (0.425, 1), (0.425, 3)):
        mesh = ql.mesh_face(face, size=size, layers=layers)
        assert coverage_problems(mesh, face) == [] and mesh.quality()["min_scaled_jacobian"] > 0.5


def test_a_short_flanges_stub_past_a_filleted_web_is_no_step():
    """Beyond the fillet, the stub's underside runs to its end's corner: a step's shape, but beyond that corner is the
    stub's short end, not a wider arm's side; its cut is square to the underside, not leaning across the web's."""
    face = BRANCHES["i_beam_short_flange_filleted"]()
    mesh = ql.mesh_face(face, size=1.0)
    assert coverage_problems(mesh, face) == [] and mesh.quality()["min_scaled_jacobian"] > 0.95
    assert sum("_ARM_" in n for n in mesh.element_sets) == 5 and sum("_JUNCTION_" in n for n in mesh.element_sets) == 2


@pytest.mark.parametrize("root", [0.6, 1.0, 1.4])
def test_a_stubby_flange_past_big_root_fillets_keeps_its_stubs_as_arms(root):
    """A rail-like head: the flange's stubs past the root fillets are no longer than they are thick, but each ends in
    two corners, so it is an arm of the T, not a fan along its side (fillets of 1.0 and 1.4 were refused)."""
    face = i_beam_stubby_head(root)
    for size, layers in ((1.34, 1), (0.67, 1), (0.67, 3)):
        mesh = ql.mesh_face(face, size=size, layers=layers)
        assert coverage_problems(mesh, face) == [] and mesh.quality()["min_scaled_jacobian"] > 0.95
        assert sum("_ARM_" in n for n in mesh.element_sets) == 5 and sum("_JUNCTION_" in n for n in mesh.element_sets) == 2


@pytest.mark.parametrize("name", ["t_stem_near_the_end", "comb_stem_near_the_end"])
def test_a_bars_stub_past_a_stem_near_its_end_is_an_arm(name):
    """The piece beyond a cut may be as short as it is wide where its other end turns it round (a strip of its own
    must be twice as long as wide): the stub is an arm of its own, no refusal."""
    face = BRANCHES[name]()
    mesh = ql.mesh_face(face, size=1.0)
    assert coverage_problems(mesh, face) == [] and mesh.quality()["min_scaled_jacobian"] > 0.85
    assert sum("_ARM_" in n for n in mesh.element_sets) == {"t_stem_near_the_end": 3, "comb_stem_near_the_end": 5}[name]


def test_a_next_plan_that_does_not_mesh_leaves_the_mesh_already_made(monkeypatch):
    """A poor first mesh (an uneven cross's mapped patch, 0.08; 0.87 by a next plan) is tried again with the next plan;
    where that plan cannot be meshed (here: made to fail), the first mesh is returned, not the next plan's error."""
    import quadlayer_cad.core.branching as branching

    planned = branching.junction_plan

    def failing_next(decomposition, j, edges, count, field, rank=0):
        if rank:
            raise ql.NotNarrowError("the next plan does not fit")
        return planned(decomposition, j, edges, count, field, rank)

    monkeypatch.setattr(branching, "junction_plan", failing_next)
    monkeypatch.setattr(branching, "_STEPPED", 1)  # (nor the patch with the arms stepping to two: it does better)
    face = BRANCHES["cross_of_rectangles"]()
    mesh = ql.mesh_face(face, size=1.0)
    assert coverage_problems(mesh, face) == [] and 0.05 < mesh.quality()["min_scaled_jacobian"] < 0.1


def test_no_next_plan_is_tried_where_a_sharp_corner_of_the_face_bounds_the_worst_element():
    """An element on a convex corner of 30° is at best sin 30° = 0.5 whatever the plans: the tries stop there."""
    from types import SimpleNamespace

    from quadlayer_cad.core.boundary import FaceBoundary
    from quadlayer_cad.core.branching import _corner_bound
    from quadlayer_cad.core.curve import PolylineCurve

    c, s = np.cos(np.radians(30.0)), np.sin(np.radians(30.0))
    corners = np.array([[0.0, 0.0], [2.0, 0.0], [2.0 + c, s], [c, s]])  # a parallelogram, 30° at the origin
    boundary = FaceBoundary.from_loop([PolylineCurve(corners[[k, (k + 1) % 4]]) for k in range(4)], [0, 1, 2, 3])
    mesh = SimpleNamespace(nodes=corners, quads=np.array([[0, 1, 2, 3]]))
    assert _corner_bound(mesh, np.array([True]), [boundary]) == pytest.approx(0.5)
    inside = SimpleNamespace(nodes=np.array([[0.5, 0.1], [1.0, 0.1], [1.2, 0.3], [0.7, 0.3]]), quads=np.array([[0, 1, 2, 3]]))
    assert _corner_bound(inside, np.array([True]), [boundary]) == 1.0  # no node on a corner: nothing bounds it


def test_a_templates_shape_rates_it_where_its_angles_do_not():
    from quadlayer_cad.core.junction_corners import choose_corners, template_quality

    square = np.array([[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]])
    assert template_quality(square, np.array([2, 2, 2, 2]), [0, 1, 2, 3]) == pytest.approx(1.0)
    triangle = np.array([[0.0, 0.0], [1.0, 0.0], [0.5, np.sqrt(0.75)]])  # three kites round the centroid: 60° at each corner
    assert template_quality(triangle, np.array([2, 2, 2]), [0, 1, 2]) == pytest.approx(np.sin(np.radians(60.0)), abs=1e-6)
    long_side = np.array([[0.0, 0.0], [8.0, 0.0], [8.2, 0.3], [0.0, 0.3]])  # a sliver with all its angles near 90°
    assert template_quality(long_side, np.array([1, 1, 1, 1]), [0, 1, 2, 3]) > template_quality(long_side, np.array([3, 1, 1, 1]), [0, 1, 2])
    angles, vertex_of = np.full(4, 90.0), np.arange(4)
    counts, is_cut, free = np.array([1, 1, 1, 1]), np.array([True, False, True, False]), np.array([False, True, False, True])
    best, second = (choose_corners(angles, vertex_of, counts, is_cut, free, square, rank) for rank in (0, 1))
    assert best[0] == (0, 1, 2, 3) and second[0] != best[0] and second[2] <= best[2]
    with pytest.raises(IndexError):
        choose_corners(angles, vertex_of, counts, is_cut, free, square, 10_000)


def test_a_y_with_one_lip_four_times_as_thick_raises_the_thin_arms_cuts_further():
    """Its cuts take 2, 2 and 8 segments at size 0.5: raising each by two left a side with half the boundary, and
    the search gave up with a ValueError. Now it raises them further where that finds no split."""
    from quadlayer_cad.core.junctions import y_counts

    c, r, split = y_counts(np.array([1, 1, 3]), np.array([0, 2, 2]), [False, True, True], ["start", 0.3, "end"])
    assert (c.sum() + r.sum()) % 2 == 0 and c[:2].sum() > 2
    face = BRANCHES["y_one_thick_lip"]()
    mesh = ql.mesh_face(face, size=0.5)
    assert coverage_problems(mesh, face) == [] and mesh.quality()["min_scaled_jacobian"] > 0.6


def test_a_ys_junction_counts_are_even_and_no_side_takes_half():
    from quadlayer_cad.core.junctions import y_counts

    rng = np.random.default_rng(7)
    kinds = [(0, False, "start"), (1, True, "start"), (2, True, "end"), (3, True, None), (2, True, 0.3), (4, True, 0.6)]
    for _ in range(80):  # each crotch run: none (a sharp crotch), a fillet with its corner at an end, anywhere, or inside
        picked = [kinds[k] for k in rng.integers(0, len(kinds), 3)]
        cuts = rng.integers(1, 4) + rng.integers(0, 2, 3)  # a Y's arms: about as wide as each other
        runs, free, corner_at = np.array([p[0] for p in picked]), np.array([p[1] for p in picked]), [p[2] for p in picked]
        c, r, split = y_counts(cuts, runs, list(free), corner_at)
        total = int(c.sum() + r.sum())
        sides = r[[2, 0, 1]] - split[[2, 0, 1]] + c + split  # side k: after corner k - 1, cut k, up to corner k
        assert total % 2 == 0 and (sides <= total // 2 - 1).all()
        assert (c >= cuts).all() and (r >= runs).all() and (r[~free] == runs[~free]).all()
        for k, at in enumerate(corner_at):
            assert split[k] == {"start": 0, "end": r[k]}.get(at, split[k]) and 0 <= split[k] <= r[k]


@pytest.mark.parametrize("name, junctions, floor", [("rib_on_a_strip", 1, 0.99), ("trapezoid_rib", 1, 0.8), ("t_stem_at_the_end", 1, 0.99),
                                                    ("i_beam_offset_web", 2, 0.95), ("ribs_off_both_sides", 1, 0.7)])
def test_a_stub_lower_than_it_is_wide_is_part_of_its_junction(name, junctions, floor):
    """A rib on a strip, a bar's end just past a stem, a flange standing a little past a web: the stub is too short for
    an arm of its own (refused before), so its junction has two cuts and takes the stub's corners among its own."""
    face = BRANCHES[name]()
    mesh = ql.mesh_face(face, size=1.0)
    assert coverage_problems(mesh, face) == []  # (every corner of the stub a node)
    assert mesh.quality()["min_scaled_jacobian"] > floor
    assert sum("_JUNCTION_" in n for n in mesh.element_sets) == junctions


def test_a_nub_turns_the_boundary_round_at_two_sharp_corners_or_more_or_round_a_round_top():
    """The run between a junction's two arms is a nub's where two or more of its vertices turn by 45° or more, 100° or
    more together: a bar's end (two of 90°) and a trapezoid rib (two of 56°) are, one bend's outer corner (90°) or a
    chamfered one (two of 45°) are not; or where it turns by 100° or more, and by as much with the run across it: a
    bead's half circle is, half of it is not."""
    from quadlayer_cad.core.curve import CurveChain, PolylineCurve
    from quadlayer_cad.core.decomposition import _is_nub
    from quadlayer_cad.core.wires import Wires

    def wires(points):
        points = np.array(points, float)
        return Wires([CurveChain([PolylineCurve(np.array([a, b])) for a, b in zip(points, np.roll(points, -1, axis=0))])])

    def position(w, point):
        return float(w.located(np.array([point], float))[0])

    def nub(w, a, b, across_a, across_b):  # the run from a to b, the run across from across_a to across_b
        return _is_nub(w, position(w, a), position(w, b), (position(w, across_a), position(w, across_b)))

    bar = wires([(0, 0), (10, 0), (10, 1), (0, 1)])  # counter-clockwise: its right end turns twice by 90°
    assert nub(bar, (9, 0), (9, 1), (8, 1), (8, 0))
    assert not nub(bar, (9, 0), (10, 0.5), (9, 1), (8, 0))  # one corner only
    trapezoid = wires([(0, 0), (10, 0), (10, 1), (6, 1), (5.6, 1.6), (4.4, 1.6), (4, 1), (0, 1)])
    assert nub(trapezoid, (7, 1), (3, 1), (3, 0), (7, 0))
    chamfered = wires([(0, 0), (10, 0), (10, 9.5), (9.5, 10), (0, 10)])  # an outer corner chamfered: two of 45°
    assert not nub(chamfered, (10, 5), (5, 10), (5, 9), (9, 5))
    from quadlayer_cad import BSplineCurve

    angles = np.linspace(0.0, np.pi, 201)  # a bead: a half circle of radius 1 on a strip's top side
    arc = BSplineCurve.interpolate(np.column_stack([1.0 + np.cos(angles), 1.0 + np.sin(angles)]))
    lines = [PolylineCurve(np.array(p, float)) for p in ([(0, 1), (-5, 1)], [(-5, 1), (-5, 0)], [(-5, 0), (7, 0)], [(7, 0), (7, 1)], [(7, 1), (2, 1)])]
    bead = Wires([CurveChain([lines[4], arc, *lines[:4]])])
    assert nub(bead, (2, 1), (0, 1), (0, 0), (2, 0))  # its arc turns by 180°, the side across it not at all
    assert not nub(bead, (2, 1), (1, 2), (0, 0), (2, 0))  # half of it: 90°


@pytest.mark.parametrize("name, blocks, floor", [("stepped_strip", 1, 0.8), ("thinned_both_sides", 1, 0.8), ("plateau_strip", 1, 0.99),
                                                 ("notched_strip", 1, 0.8), ("grooved_ring", 1, 0.8), ("leaning_step", 1, 0.7)])
def test_a_step_in_a_strips_thickness_is_a_block_the_thick_arm_steps_into(name, blocks, floor):
    """A strip stepping from one thickness to another (a plateau, a notch: two steps) was refused for its corners; the
    thin side is cut square from each step's corner, a block of it is a junction of two cuts, and the thick arm's end,
    the cut with the step beside it, takes one layer more (a transition, at best sin 120°). A plateau shorter than
    three thicknesses (4 on a 1.5 strip) is one block with the strip under it, mapped: no transition (0.80 to 0.87
    with them)."""
    face = BRANCHES[name]()
    for size, layers in ((1.0, 1), (0.5, 3)):
        mesh = ql.mesh_face(face, size=size, layers=layers)
        assert coverage_problems(mesh, face) == []
        assert mesh.quality()["min_scaled_jacobian"] > floor  # (a leaning step's 115° corner: at best sin 115° = 0.906)
        assert sum("_JUNCTION_" in n for n in mesh.element_sets) == blocks


@pytest.mark.parametrize("name, floor", [("snap_fit", 0.85), ("snap_fit_tapered", 0.85), ("snap_fit_rounded", 0.86), ("arrow_clip", 0.83),
                                         ("arrow_clip_flat", 0.85), ("arrow_clip_rounded", 0.81)])
def test_a_snap_fits_head_is_a_block_at_the_beams_end(name, floor):
    """A cantilever snap-fit's head, standing below the beam at its end, is a step whose thick part ends within twice its
    thickness (a lip at the end: the head a junction of the step's cut alone). It was found only where the cut's foot fell
    inside the head's top: on the vertex where a polygon splits the top there it was not (the strip meshed the head
    skewed, 0.707); on the beam's top past a slight turn, a tapered beam's, neither (refused: a corner of 91.4°); nor where
    the head's corners are rounded (its end three curves: refused); nor an arrow's head, its sides ramping down to the
    tip (up to 40° off the bar's: refused) and stepping out both ways (the cut's foot the other step's corner)
    (2026-12-25)."""
    face = BRANCHES[name]()
    for size, layers, least in ((0.5, 2, floor), (0.25, 3, 0.7), (0.5, 1, 0.7)):  # (0.707: a head's 90° corner in two elements)
        mesh = ql.mesh_face(face, size=size, layers=layers)
        assert coverage_problems(mesh, face) == []
        assert sum("_JUNCTION_" in n for n in mesh.element_sets) == 1
        assert mesh.quality()["min_scaled_jacobian"] >= least


@pytest.mark.parametrize("width, height", [(4.4, 0.5), (4.0, 1.5), (3.0, 1.2), (2.5, 0.3), (1.83, 0.35)])
def test_a_low_rib_is_one_block_with_the_strip_under_it(width, height):
    """A rib lower than it is wide whose top is shorter than three strip thicknesses: its two steps are back to back, and
    stepping the layers up into it and down again squeezed the templates (0.69 to 0.87 on a 1.5 strip); the rib and
    the strip under it are one block, mapped on its corners (1.0); two such ribs off either side meshed too (refused
    before)."""
    face = (bd.Rectangle(20, 1.5) + bd.Pos(0, 0.75 + height / 2 - 0.01) * bd.Rectangle(width, height + 0.02)).face()
    for size, layers in ((1.5, 1), (0.75, 1), (0.5, 3)):
        mesh = ql.mesh_face(face, size=size, layers=layers)
        assert coverage_problems(mesh, face) == []
        assert sum("_JUNCTION_" in n for n in mesh.element_sets) == 1
        assert mesh.quality()["min_scaled_jacobian"] > 0.99
    both = (face + bd.Pos(5.0, -0.75 - height / 2 + 0.01) * bd.Rectangle(width, height + 0.02)).face()
    mesh = ql.mesh_face(both, size=0.75)
    assert coverage_problems(mesh, both) == [] and mesh.quality()["min_scaled_jacobian"] > 0.99


@pytest.mark.parametrize("gap, side, left", [(1.0, 1, True), (0.25, 1, False), (0.5, -1, True), (1.0, -1, False)])
def test_a_low_rib_near_the_strip_end_is_one_block_and_the_stub_beyond_it_an_arm(gap, side, left):
    """A low rib (1.83 x 0.35 on a 1.5 strip) whose foot is ``gap`` from the strip's end was refused: the step at that
    foot was not looked for, its thin side being shorter than the strip is thick (a short end, it was taken to be).
    Where the step's thick side is a low rib's top and its thin side runs to a convex corner, it is a step: the rib is
    one block, the stub beyond it an arm."""
    x = (-10.0 + gap + 0.915) if left else (10.0 - gap - 0.915)
    face = (bd.Rectangle(20, 1.5) + bd.Pos(x, side * (0.75 + 0.175 - 0.01)) * bd.Rectangle(1.83, 0.37)).face()
    for size, layers in ((1.5, 1), (0.75, 1), (0.5, 3)):
        mesh = ql.mesh_face(face, size=size, layers=layers)
        assert coverage_problems(mesh, face) == []
        assert sorted(mesh.element_sets) == ["FACE", "FACE_ARM_0", "FACE_ARM_1", "FACE_JUNCTION_0"]
        assert mesh.quality()["min_scaled_jacobian"] > 0.99


@pytest.mark.parametrize("gap, depth", [(1.39, 0.73), (1.0, 0.6), (1.39, 0.45)])
def test_a_groove_beside_a_low_rib_is_a_notch_and_the_strip_between_them_an_arm(gap, depth):
    """A rib and a groove in the same side ``gap`` apart: the groove's near wall was no step (its thick side, the strip
    between them, shorter than twice the wall: taken for a bend's leg), and where it was, the short arm between them did
    not take the wall into its end (a step over half as long as the cut beside it, whose arm's side beyond was short
    too): refused with a sharp corner where no bend is. A thick side that ends at a rib's foot is no bend's leg, and a
    step shorter than its cut is an end's."""
    from user_shapes import rib_beside_a_deep_groove

    face = rib_beside_a_deep_groove(gap, depth)
    for size, layers in ((1.84, 1), (0.92, 1), (0.6, 3)):
        mesh = ql.mesh_face(face, size=size, layers=layers)
        assert coverage_problems(mesh, face) == []
        assert sum("_JUNCTION_" in n for n in mesh.element_sets) == 2  # the rib's block, the groove's
        assert mesh.quality()["min_scaled_jacobian"] > 0.8


@pytest.mark.parametrize("width, depth, offset", [(1.1, 0.36, 0.0), (1.82, 0.47, 0.0), (1.1, 0.36, 0.3)])
def test_a_step_above_a_grooves_floor_is_that_notchs(width, depth, offset):
    """A strip stepping in thickness on one side right over a groove in the other: the step's cut lands on the groove's
    floor, and its block lay inside the notch's (cuts nested: "the cuts do not split it into arms"). A block inside
    another is left out: the step's corners are in the notch block's run."""
    from user_shapes import groove_under_a_step

    face = groove_under_a_step(width, depth, offset)
    for size, layers in ((1.45, 1), (0.725, 1), (0.5, 3)):
        mesh = ql.mesh_face(face, size=size, layers=layers)
        assert coverage_problems(mesh, face) == []
        assert sum("_JUNCTION_" in n for n in mesh.element_sets) == 1
        assert mesh.quality()["min_scaled_jacobian"] > 0.65


def test_a_short_arm_between_blocks_that_cannot_step_raises_the_count_at_its_cut(monkeypatch):
    """A 2.41 strip with a groove 1.81 x 0.81 in one side and, 1.5 along, a low rib 1.22 x 0.74 on the other: in three
    layers the short arm between their blocks ends at the groove's with its cut's three segments and two on the groove's
    wall beside it, and had to step to the rib block's three within 1.5 (refused: too short to step). The count at the
    rib block's cut is raised to what the arm has there, and the plans made again."""
    import quadlayer_cad.core.branching as branching

    face = (bd.Rectangle(30, 2.41) + bd.Pos(-3, 1.205 + 0.485 - 0.01) * bd.Rectangle(1.06, 0.99)
            + bd.Pos(12, 1.205 + 0.37 - 0.01) * bd.Rectangle(1.22, 0.76) - bd.Pos(9, -1.205 + 0.405 - 0.01) * bd.Rectangle(1.81, 0.83)).face()
    monkeypatch.setattr(branching, "_beside_steps", lambda sides, end, natural: natural)  # (the groove's cut at three, as then)
    mesh = ql.mesh_face(face, size=1.205, layers=3)
    assert coverage_problems(mesh, face) == [] and mesh.quality()["min_scaled_jacobian"] > 0.85
    monkeypatch.setattr(branching, "_RAISED_CUTS", 0)
    with pytest.raises(ql.NotNarrowError):
        ql.mesh_face(face, size=1.205, layers=3)


def test_a_cut_with_a_step_beside_it_takes_as_many_segments_fewer():
    """The groove's wall beside the short arm's cut is a step in the arm's end (two segments at three layers): the cut
    takes one, so that the arm's end column has the three its layers have, and the arm needs no layer step at all
    (before: a transition in the arm and the rib block's cut raised, 0.866; now 1.0)."""
    face = (bd.Rectangle(30, 2.41) + bd.Pos(-3, 1.205 + 0.485 - 0.01) * bd.Rectangle(1.06, 0.99)
            + bd.Pos(12, 1.205 + 0.37 - 0.01) * bd.Rectangle(1.22, 0.76) - bd.Pos(9, -1.205 + 0.405 - 0.01) * bd.Rectangle(1.81, 0.83)).face()
    for layers, at_least in ((3, 0.99), (2, 0.95)):
        mesh = ql.mesh_face(face, size=1.205, layers=layers)
        assert coverage_problems(mesh, face) == [] and mesh.quality()["min_scaled_jacobian"] >= at_least
        assert len(mesh.transition_elements) == 0


def test_steps_are_found_where_a_side_turns_in_and_out_at_once_between_parallel_sides():
    from quadlayer_cad.core.curve import CurveChain, PolylineCurve
    from quadlayer_cad.core.steps import find_steps, step_blocks
    from quadlayer_cad.core.wires import Wires

    def wires(points):
        points = np.array(points, float)
        return Wires([CurveChain([PolylineCurve(np.array([a, b])) for a, b in zip(points, np.roll(points, -1, axis=0))])])

    stepped = wires([(0, 0), (20, 0), (20, 1.5), (10, 1.5), (10, 2), (0, 2)])  # counter-clockwise: in at (10, 1.5), out at (10, 2)
    (step,) = find_steps(stepped)
    np.testing.assert_allclose(stepped.point(np.array([step.reflex, step.foot])), [[10, 1.5], [10, 0]], atol=1e-9)
    assert step.thickness == pytest.approx(1.5)
    (first, second), = step_blocks(stepped, [step])
    np.testing.assert_allclose(stepped.point(np.array(first)), [[10, 1.5], [10, 0]], atol=1e-9)  # the thick arm beyond
    np.testing.assert_allclose(stepped.point(np.array(second)), [[11.5, 0], [11.5, 1.5]], atol=1e-9)  # one thickness on
    assert len(find_steps(wires([(0, 0), (20, 0), (20, 1.5), (10, 1.5), (9, 2.5), (0, 2.5)]))) == 1  # its face leans 45°: a step
    assert find_steps(wires([(0, 0), (20, 0), (20, 1.5), (10, 1.5), (8.27, 2.5), (0, 2.5)])) == []  # 60°: a taper, no step
    l_bend = wires([(0, 0), (20, 0), (20, 10), (18, 10), (18, 2), (0, 2)])  # a sharp L: its corners turn, but not at once
    assert find_steps(l_bend) == []
    lipped = wires([(0, 0), (20, 0), (20, 2), (18.5, 2), (18.5, 1.5), (0, 1.5)])  # a lip at the end: the block itself
    (lip,) = find_steps(lipped)
    assert lip.end_block and not step.end_block
    ((cut,),) = step_blocks(lipped, [lip])  # one cut, the lip on its left
    np.testing.assert_allclose(lipped.point(np.array(cut)), [[18.5, 1.5], [18.5, 0]], atol=1e-9)


def test_a_stub_beyond_a_step_to_the_strips_end_keeps_the_layers_of_its_cut():
    """The stub past a groove near the strip's end takes one layer more at the groove (its cut and the step beside it);
    stepping back down before its free end put a layer transition into a piece as short as it is thick (0.707). It
    keeps the count instead: its elements are rectangles."""
    face = BRANCHES["groove_near_the_end"]()
    mesh = ql.mesh_face(face, size=1.91)
    assert coverage_problems(mesh, face) == [] and mesh.quality()["min_scaled_jacobian"] > 0.85
    stub = mesh.nodes[mesh.quads].mean(axis=1)[:, 0] > 12.91
    from quadlayer_cad.core.quality import scaled_jacobian

    assert stub.sum() == 2 and (scaled_jacobian(mesh.nodes, mesh.quads[stub]) > 0.95).all()


@pytest.mark.parametrize("name", ["lip_at_the_end", "taller_lip_at_the_end"])
def test_a_lip_at_a_strips_end_lower_than_it_is_long_is_a_block_of_one_cut(name):
    """The thick part past the step runs on to the strip's end, too short for an arm: it is the block itself, a
    junction of the one cut (a mapped patch: the lip's corners and the end's are its corners); refused before."""
    face = BRANCHES[name]()
    for size, layers in ((1.5, 1), (0.75, 3)):
        mesh = ql.mesh_face(face, size=size, layers=layers)
        assert coverage_problems(mesh, face) == [] and mesh.quality()["min_scaled_jacobian"] > 0.95
        assert sorted(mesh.element_sets) == ["FACE", "FACE_ARM_0", "FACE_JUNCTION_0"]


def test_where_a_face_that_branches_at_a_sharp_corner_cannot_be_cut_the_error_says_it_branches_and_why(monkeypatch):
    import quadlayer_cad.cad.face as face_module

    def refused(loops, hub_ratio):
        raise ql.NotNarrowError("the cuts cross (as told)")

    monkeypatch.setattr(face_module, "face_decomposition", refused)
    with pytest.raises(ql.BranchingError, match=r"^the cuts cross \(as told\)$"):
        ql.mesh_face(t_joint(), size=1.0)  # the strip attempt stops at a sharp corner; whether it branches is asked then
    with pytest.raises(ql.NotNarrowError, match="a long side has a sharp corner") as caught:
        ql.mesh_face(sharp_v_grooved_strip(), size=1.0)  # a corner that is no bend's, and no branch: the strip's own error
    assert not isinstance(caught.value, ql.BranchingError)


@pytest.mark.parametrize("radius, size, layers", [(1.2, 1.5, 1), (0.75, 1.5, 1), (0.75, 0.75, 1), (0.5, 0.75, 1), (0.75, 0.5, 3),
                                                 (1.2, 0.3, 5), (0.75, 0.1, 1), (0.5, 0.25, 6)])
def test_a_round_bead_is_a_nub_whose_top_is_kept_no_element_edge_spanning_more_than_a_quarter_of_its_circle(radius, size, layers):
    """Coarse, a trapezoid on two points of its arc; fine, a cap on the chord across its foot: 0.866 or better either way."""
    mesh = ql.mesh_face(bead_on_strip(radius), size=size, layers=layers)
    centre = np.array([0.0, 0.75])
    on_bead = (np.abs(np.hypot(*(mesh.nodes - centre).T) - radius) < 1e-6) & (mesh.nodes[:, 1] >= 0.75 - 1e-9)
    angles = np.sort(np.degrees(np.arctan2(*(mesh.nodes[on_bead] - centre).T[::-1])))
    assert angles[0] == pytest.approx(0.0, abs=1e-6) and angles[-1] == pytest.approx(180.0, abs=1e-6)  # its feet
    assert np.diff(angles).max() <= 90.01  # (one chord across the half circle would leave the bead out)
    assert any(name.startswith("FACE_JUNCTION") for name in mesh.element_sets)
    assert mesh.quality()["min_scaled_jacobian"] >= 0.865


@pytest.mark.parametrize("offset", [0.9, 1.2, 1.8])
def test_beads_on_either_side_a_bead_apart_are_one_junction(offset):
    """Beads of radius 0.6 on either side offset by 1.5 to 3 radii were refused ("a sharp corner where no bend is"):
    each run round a bead from one cut to the other has one of the bead's concave feet in it, so it turned by less
    than a nub's 100° net; counted convexly (the feet left out) both turn by 180°: one block for both beads (0.68 at
    worst, 0.92 where the columns fit)."""
    face = beads_facing_each_other(0.6, offset)
    for size, layers in ((0.75, 1), (0.375, 1), (0.375, 3)):
        mesh = ql.mesh_face(face, size=size, layers=layers)
        assert coverage_problems(mesh, face) == []
        assert sum("_JUNCTION_" in name for name in mesh.element_sets) == 1
        assert mesh.quality()["min_scaled_jacobian"] >= 0.65


@pytest.mark.parametrize("radius, gap, end, side", [(1.0, 1.0, "square", 1), (1.0, 0.5, "square", 1), (1.0, 0.25, "square", 1),
                                                    (0.6, 0.75, "square", 1), (0.8, 0.5, "round", 1), (0.8, 0.7, "offset", 1),
                                                    (0.6, 0.25, "square", 1), (1.0, 0.5, "square", -1), (0.6, 0.75, "square", -1),
                                                    (0.8, 0.5, "round", -1)])
def test_a_bead_near_the_strip_end_is_a_junction_with_the_stub_beyond_it_an_arm(radius, gap, end, side):
    """A bead whose foot is less than 0.75 strip widths from the strip's end was refused ("a sharp corner where no bend
    is"): the cut across the stub beyond it was dropped as one along the boundary (its boundary is short against it),
    leaving the bead's junction one cut. A cut parallel to the other, beyond which the boundary turns the strip round,
    is made from the bead's far foot (wherever the triangulation's corners lie on the stub: on a short slot, on its
    round end); the stub is an arm of one column. On the bottom side the kept cut runs toward the bead's foot, and the
    stub's cut was looked for the same way, out of the face: refused still (random_branches seed 66, 2026-12-25)."""
    face = bead_near_the_end(radius, gap, end, side)
    for size, layers in ((0.75, 1), (0.375, 2), (0.25, 3)):
        mesh = ql.mesh_face(face, size=size, layers=layers)
        assert coverage_problems(mesh, face) == []
        assert sorted(mesh.element_sets) == ["FACE", "FACE_ARM_0", "FACE_ARM_1", "FACE_JUNCTION_0"]
        assert mesh.quality()["min_scaled_jacobian"] >= (0.7 if end != "square" else 0.865)
        arms = [mesh.nodes[mesh.quads[mesh.element_sets[f"FACE_ARM_{k}"]]] for k in (0, 1)]
        stub = min(arms, key=len)  # the short arm: the stub beyond the bead, all of it (its cut's inner nodes smoothed)
        assert stub[..., 0].min() == pytest.approx(15.0 - gap, abs=0.05)


@pytest.mark.parametrize("thickness, beads", [(2.14, ((0, -1, 0.69), (9, 1, 1.26), (12, 1, 0.62))),
                                              (2.15, ((-12, -1, 0.72), (-9, -1, 1.11), (-3, 1, 1.16)))])
def test_two_beads_on_one_side_a_little_apart_are_two_junctions(thickness, beads):
    """Beads (x, side, radius) on a strip (random_branches seeds 68 and 65), two of them on one side, their feet 1.12 and 0.99
    apart: the straight edge between the feet, turning in at both ends, was taken for a chamfered crotch of the big bead's
    junction, whose cut then ran along the small bead; the big bead was left in an arm and refused. Between curved sides
    such an edge is two crotches (2026-12-25)."""
    face = bd.Rectangle(30, thickness)
    for x, side, radius in beads:
        face = face + bd.Pos(x, side * thickness / 2) * bd.Circle(radius)
    face = face.face()
    for size, layers in ((thickness, 1), (thickness / 2, 3)):
        mesh = ql.mesh_face(face, size=size, layers=layers)
        assert coverage_problems(mesh, face) == []
        assert sum("_JUNCTION_" in n for n in mesh.element_sets) >= 2
        assert mesh.quality()["min_scaled_jacobian"] > 0.92


@pytest.mark.parametrize("gap", [0.02, 0.1, 0.27])
def test_beads_nearly_touching_are_one_junction(gap):
    """Two beads of radius 1.41 and 1.32 on a 2.49 strip's side whose feet are ``gap`` apart (0.27: random_branches seed
    66) were refused, first with the strip's advice for a sharp corner, then with a BranchingError ("move them apart"):
    the cut to each outer foot was made twice. They are one junction (0.67-0.77 at one layer)."""
    face = (bd.Rectangle(30, 2.49) + bd.Pos(-3, -1.245) * bd.Circle(1.41) + bd.Pos(-3 + 1.41 + 1.32 + gap, -1.245) * bd.Circle(1.32)).face()
    mesh = ql.mesh_face(face, size=2.49)
    assert coverage_problems(mesh, face) == [] and mesh.quality()["min_scaled_jacobian"] > 0.6


def test_cuts_that_do_not_split_the_face_into_arms_are_told_so():
    """The walk round the arms finds a cut it has been round already (as two corners' cuts made twice did): the user
    is told the branch points are too close, near where, and what to do, not a corner's advice."""
    from quadlayer_cad.core.curve import CurveChain, PolylineCurve
    from quadlayer_cad.core.decomposition import Cut, _arms
    from quadlayer_cad.core.wires import Wires

    square = [(0.0, 0.0), (4.0, 0.0), (4.0, 4.0), (0.0, 4.0), (0.0, 0.0)]
    wires = Wires([CurveChain([PolylineCurve(np.array([a, b])) for a, b in zip(square[:-1], square[1:])])])
    cuts = [Cut(0.125, 0.625, 0, 0), Cut(0.125, 0.625, 0, 1), Cut(0.875, 0.375, 0, 2)]  # (the first two: one cut made twice)
    with pytest.raises(ql.BranchingError, match=r"branches at points closer together than its arms are wide near \(2, 2\).*move them "
                                                r"apart, or join them"):
        _arms(wires, cuts)


def test_a_t_slot_whose_lips_stand_out_less_than_they_are_thick_is_refused_saying_where():
    """Lips 0.4 past the cavity's walls and 0.55 thick are stubs, no arms: the cuts do not split the face. The error
    names the place (a lip's root) and says what to change; a T-slot rail with lips longer than thick meshes (among
    BRANCHES)."""
    face = (bd.Rectangle(30, 3) - bd.Pos(0, 1.25) * bd.Rectangle(0.6, 0.6) - bd.Pos(0, 0.6) * bd.Rectangle(1.4, 0.7)).face()
    with pytest.raises(ql.BranchingError, match=r"a stub standing out less far than it is thick") as refused:
        ql.mesh_face(face, size=0.55)
    x, y = (float(v) for v in re.search(r"near \((\S+), (\S+)\)", str(refused.value)).groups())
    assert abs(x) < 2.5 and abs(y) < 1.5  # (at the slot, a cut's width from its walls)


@pytest.mark.parametrize("thicknesses, overlap", [((1.0, 1.0), 0.5), ((1.0, 1.0), 2.0), ((1.0, 1.5), 1.0), ((1.0, 1.5), 3.0),
                                                    ((2.0, 1.0), 2.0), ((2.0, 1.0), 5.0), ((1.0, 1.0), 8.0)])
def test_a_lap_joint_s_overlap_is_one_block_between_its_steps(thicknesses, overlap):
    """Two plates overlapping (a lap joint, a joggle where the overlap is short): the overlap is one mapped block between
    the two steps' cuts, the plates arms. As an arm (shorter than it is wide where short), the overlap was refused ("a
    sharp corner") up to 1.5 times its thickness, and meshed at 0.73-0.87 past that."""
    from user_shapes import lap_joint

    face = lap_joint(thicknesses, overlap)
    size = min(thicknesses)
    for mesh in (ql.mesh_face(face, size=size), ql.mesh_face(face, size=size / 2, layers=3)):
        assert coverage_problems(mesh, face) == [] and mesh.quality()["min_scaled_jacobian"] > 0.95
        assert sorted(name for name in mesh.element_sets if name != "FACE") == ["FACE_ARM_0", "FACE_ARM_1", "FACE_JUNCTION_0"]


@pytest.mark.parametrize("overlap, leg", [(1.5, 0.5), (1.5, 0.8), (4.0, 0.6), (6.0, 0.5), (6.0, 0.8)])
def test_a_welded_lap_joint_s_overlap_and_welds_are_one_block(overlap, leg):
    """A lap joint with fillet welds drawn as triangles in its re-entrant corners: each step's corner is chamfered by the
    weld's face (two re-entrant corners of 45°), refused ("a sharp corner") at every overlap but 4, where the strip
    pipeline took the welds' corners for lone corners (0.37; 0.66 in 3 layers). The weld's face and the plate's end are
    the step's face; the overlap and both welds one block; a strip mesh worse than the pieces' gives way to it."""
    from user_shapes import welded_lap_joint

    face = welded_lap_joint(overlap, leg)
    for mesh in (ql.mesh_face(face, size=1.0), ql.mesh_face(face, size=0.5, layers=3)):
        assert coverage_problems(mesh, face) == [] and mesh.quality()["min_scaled_jacobian"] > 0.84
        assert sorted(name for name in mesh.element_sets if name != "FACE") == ["FACE_ARM_0", "FACE_ARM_1", "FACE_JUNCTION_0"]


def test_a_poor_strip_mesh_stands_where_meshing_the_face_in_pieces_fails(monkeypatch):
    """The welded lap joint at an overlap of 4 meshes as one strip at 0.37, and in pieces at 0.92; where meshing it in
    pieces raises (an inverted element, say), the strip's mesh is returned, not the error."""
    from user_shapes import welded_lap_joint

    import quadlayer_cad.cad.face as face_module

    def fails(*args, **kwargs):
        raise ql.InvertedElementError("in pieces")

    monkeypatch.setattr(face_module, "_mesh_if_branching", fails)
    mesh = ql.mesh_face(welded_lap_joint(4.0, 0.6), size=1.0)
    assert list(mesh.element_sets) == ["FACE"] and mesh.quality()["min_scaled_jacobian"] < face_module.PIECES_BELOW


@pytest.mark.parametrize("t, below, above, gap", [(1.65, (3.24, 1.07), (2.91, 0.65), 2.13), (1.57, (2.46, 0.79), (3.0, 1.09), 2.53),
                                                  (1.72, (3.33, 0.62), (1.9, 0.34), 2.04)])
def test_plateaus_on_opposite_sides_that_overlap_along_the_strip_are_one_block(t, below, above, gap):
    """A plateau under the strip and one on top ``gap`` further on, overlapping along it: each plateau's two steps are a
    low rib's, and the steps where they overlap a joggle's; the blocks of the two ribs overlapped, and the face was
    refused ("a sharp corner"). Steps linked back to back in a row are one block, from the first one's cut to the last's."""
    (w1, h1), (w2, h2) = below, above
    face = (bd.Rectangle(30, t) + bd.Pos(-5, -(t / 2 + h1 / 2 - 0.01)) * bd.Rectangle(w1, h1 + 0.02)
            + bd.Pos(-5 + gap, t / 2 + h2 / 2 - 0.01) * bd.Rectangle(w2, h2 + 0.02)).face()
    for mesh in (ql.mesh_face(face, size=t), ql.mesh_face(face, size=t / 2, layers=3)):
        assert coverage_problems(mesh, face) == [] and mesh.quality()["min_scaled_jacobian"] > 0.6


@pytest.mark.parametrize("middle, overlap", [(1.0, 3.0), (1.5, 6.0), (2.0, 4.0), (2.0, 6.0)])
def test_a_double_lap_joint_s_overlap_is_a_patch_with_three_arms(middle, overlap):
    """A plate ending between two plates that overlap it (a double lap joint): the overlap is wide, a patch, whose
    mouths included the fans into its corners at the outer plates' ends, cut off as arms that were no strips (refused:
    "a sharp corner"). A mouth whose cut runs round a corner (the wire between its ends at most STUB times as long as it)
    is none: the patch has three arms."""
    from user_shapes import double_lap_joint

    face = double_lap_joint(1.0, middle, overlap)
    for mesh in (ql.mesh_face(face, size=1.0), ql.mesh_face(face, size=0.5, layers=3)):
        assert coverage_problems(mesh, face) == [] and mesh.quality()["min_scaled_jacobian"] > 0.7
        assert sum(name.startswith("FACE_ARM") for name in mesh.element_sets) == 3


@pytest.mark.parametrize("gap", [1.6, 2.2, 2.6, 2.8, 3.0, 3.2])
def test_ribs_on_opposite_sides_about_a_strip_thickness_apart_mesh(gap):
    """A rib 1.88 x 0.41 under a 2.07 strip at x = -12 and one 0.84 x 0.53 on top ``gap`` further on, and a groove at 0
    (random_branches seed 72 at gap 3). Between gaps 2.8 and 3 the top rib's triangle reached across the strip to the
    bottom rib's foot: its junction took that foot and the top rib's for two stubs of a head and swallowed the strip's
    end, and the arm between did not close (refused). The head is checked to close round; the crotches looked for again
    nearer make it the top rib's own junction."""
    t = 2.07
    face = (bd.Rectangle(30, t) + bd.Pos(-12, -(t / 2 + 0.195)) * bd.Rectangle(1.88, 0.43)
            + bd.Pos(-12 + gap, t / 2 + 0.255) * bd.Rectangle(0.84, 0.55) - bd.Pos(0, -(t / 2 - 0.23)) * bd.Rectangle(0.56, 0.46)).face()
    for size, layers in ((t, 1), (t / 2, 3)):
        mesh = ql.mesh_face(face, size=size, layers=layers)
        assert coverage_problems(mesh, face) == [] and mesh.quality()["min_scaled_jacobian"] > 0.85


@pytest.mark.parametrize("width", [1.05, 1.5])
def test_stems_crossing_beside_a_hole_are_cut_where_the_hole_s_corner_stands_out(width):
    """Two stems crossing at 67° below a bar, closing a triangular hole with it, were refused ("not a narrow ring"):
    the X's crotch at the hole's corner stands an arm's width along the stems from its crotches outside, and the cut
    square across an upper stem from the outer crotch ran past that corner, across the other stem, to the far side;
    the cuts crossed. A cut whose foot is back on its crotch's own wire, where the arm's other side is another wire, is
    not taken: the upper stems are cut from the hole's corner."""
    face = stems_crossing_below_a_bar((51.0, 118.0), width)
    for size, layers in ((width, 1), (width / 2, 1), (width / 2, 3)):
        mesh = ql.mesh_face(face, size=size, layers=layers)
        assert coverage_problems(mesh, face) == []
        assert sum("_JUNCTION_" in name for name in mesh.element_sets) == 3  # the X and the two stems' roots at the bar
        assert mesh.quality()["min_scaled_jacobian"] >= 0.865


def test_a_face_with_a_hole_that_branches_but_does_not_mesh_says_why_not_that_it_is_no_ring():
    """Two stems crossing below a bar (a hole between), one stem's end corner standing 0.04 past the other's side: the
    refusal said "the face has 1 hole but is not a narrow ring", true and no help; it now says the face branches and
    what stopped its pieces (the tiny detail, where)."""
    stems = [bd.Pos(x, 0) * bd.Rot(0, 0, -a) * bd.Rectangle(12, w, align=(bd.Align.MIN, bd.Align.CENTER))
             for x, w, a in ((-15.0, 2.5, 66.0), (-10.0, 1.65, 92.0), (15.0, 2.0, 85.0))]
    face = (bd.Rectangle(40, 1.69) + stems[0] + stems[1] + stems[2]).face()
    assert len(face.inner_wires()) == 1
    with pytest.raises(ql.BranchingError, match=r"1 hole and branches.*; here a long side has a sharp corner.*0\.0389 from a corner"):
        ql.mesh_face(face, size=1.65)


def test_an_arm_that_does_not_end_at_its_cut_is_not_called_too_short():
    """Three stems below a bar, two crossing (a hole between): an arm's end there held 94 elements along its cut, and
    the refusal said the arm was "too short to step to the 1 layers its junction needs (it has 94)"; it says the arm
    does not end at its cut, the cuts do not split the face into strips."""
    stems = [bd.Pos(x, 0) * bd.Rot(0, 0, -a) * bd.Rectangle(12, w, align=(bd.Align.MIN, bd.Align.CENTER))
             for x, w, a in ((-10.0, 1.91, 55.0), (0.0, 1.06, 101.0), (10.0, 1.74, 53.0))]
    face = (bd.Rectangle(40, 1.65) + stems[0] + stems[1] + stems[2]).face()
    with pytest.raises(ql.BranchingError, match=r"does not end at the cut: \d+ of its elements lie along it where its junction needs 1 across"):
        ql.mesh_face(face, size=1.06)


@pytest.mark.parametrize("radius, offset", [(0.6, 0.0), (1.2, 0.0), (0.6, 0.3)])
def test_beads_facing_each_other_are_one_junction_with_a_cap_on_each_chord(radius, offset):
    """Two beads across the strip from each other were refused (the run across a round top must be nearly straight,
    or a disc between two arms would be one); where neither stands off its chord by more than the strip is thick,
    they are one junction: coarse, trapezoids; finer, a block with a cap on each side."""
    face = beads_facing_each_other(radius, offset)
    for size, layers in ((1.5, 1), (0.75, 1), (0.5, 3), (0.25, 1)):
        mesh = ql.mesh_face(face, size=size, layers=layers)
        assert coverage_problems(mesh, face) == []
        assert sum("_JUNCTION_" in name for name in mesh.element_sets) == 1
        assert mesh.quality()["min_scaled_jacobian"] >= 0.865


@pytest.mark.parametrize("widths, angles, size, layers, before", [
    ((1.82, 0.97, 2.65), (0.0, 101.0, 173.0), 0.485, 3, 0.07),  # random_branches seed 61: a crack 7° wide at the origin
])
def test_a_crack_like_notchs_tip_has_three_elements_not_two_nearly_flat(widths, angles, size, layers, before, monkeypatch):
    """Where the end of one rectangle meets the side of another at a slant, the union leaves a V notch a few degrees wide:
    its tip, with two elements, had each at nearly 180° (0.061 at a 7° crack). Given three, each can be far better."""
    from user_shapes import y_of_rectangles

    import quadlayer_cad.core.branching as branching
    import quadlayer_cad.core.cuts as cuts
    from quadlayer_cad.core.quality import corner_angles
    from quadlayer_cad.core.reflex_corners import REFLEX_DEGREES

    face = y_of_rectangles(widths, angles)
    monkeypatch.setattr(cuts, "STEPPED_SKEW_DEGREES", 0.0)  # (the cuts of the time: the crack's tip in a junction's corner)
    mesh = ql.mesh_face(face, size=size, layers=layers)
    assert coverage_problems(mesh, face) == [] and mesh.quality()["min_scaled_jacobian"] > 0.5
    assert_conforming(mesh)
    angle = corner_angles(mesh.nodes, mesh.quads)
    material = np.bincount(mesh.quads.ravel(), weights=angle.ravel(), minlength=len(mesh.nodes))
    deep = np.flatnonzero(material > REFLEX_DEGREES + 1.0)  # (an interior node's 360°, and the notch's tip)
    tips = deep[np.abs(material[deep] - 360.0) > 1.0]
    assert len(tips) and (np.bincount(mesh.quads.ravel())[tips] >= 3).all()
    monkeypatch.setattr(branching, "_with_reflex_corners_split", lambda mesh, edge_curve: None)  # as it was
    assert ql.mesh_face(face, size=size, layers=layers).quality()["min_scaled_jacobian"] < before


def test_two_elements_at_a_deep_reflex_corner_are_made_five_with_the_same_outline():
    from quadlayer_cad.core.mesh import QuadMesh
    from quadlayer_cad.core.reflex_corners import split_reflex_corners
    from quadlayer_cad.core.surfaces import boundary_sides

    def mesh_of(nodes, quads):
        return QuadMesh(nodes=nodes, quads=quads, node_edge=np.full(len(nodes), -1), node_parameter=np.full(len(nodes), np.nan),
                        element_face=np.zeros(len(quads), np.int64))

    # v (node 0) at the origin, a notch 10° wide below it: quad 0 (v, a, b, c) right of the line v-c, quad 1 (v, c, d, e) left
    nodes = np.array([[0.0, 0.0], [0.0, -1.0], [1.0, 0.0], [0.0, 1.0], [-1.0, 0.0], [-np.tan(np.radians(10.0)), -1.0]])
    split, pieces, touched = split_reflex_corners(mesh_of(nodes, np.array([[0, 1, 2, 3], [0, 3, 4, 5]])),
                                                  {"A": np.array([0]), "B": np.array([1])})
    assert len(split.quads) == 5 and len(split.nodes) == 9 and sorted(touched.tolist()) == [0, 1, 2, 3, 4]
    assert np.bincount(split.quads.ravel())[0] == 3  # v has three elements
    outline = {frozenset(split.quads[e, [k, (k + 1) % 4]].tolist()) for e, k in zip(*boundary_sides(split.quads))}
    assert outline == {frozenset(p) for p in ((0, 1), (1, 2), (2, 3), (3, 4), (4, 5), (5, 0))}
    assert_counter_clockwise(split)
    assert set(pieces["A"]) == {0, 2, 3, 4} and set(pieces["B"]) == {1}  # (the new ones in the first quad's piece)
    wide = mesh_of(np.array([[0.0, 0.0], [0.0, -1.0], [1.0, 0.0], [0.0, 1.0], [-1.0, 1.0], [-1.0, 0.18]]),
                   np.array([[0, 1, 2, 3], [0, 3, 4, 5]]))  # a notch 100° wide: 260° of material at v, two elements do
    assert split_reflex_corners(wide, {})[0] is wide


def test_a_cross_refused_for_a_detail_in_one_arm_is_told_it_branches_not_which_strip_ends_were_taken():
    """A cross of rectangles at 0, 69, 178 and 263° (random_branches seed 71) leaves an edge 0.014 long where two
    rectangles' sides nearly meet: an arm's side has a sharp corner that small. The user was told that, and then which
    two edges were taken for a strip's ends and how to give others (ends=): advice for a strip, which a cross is not.
    Now the message says the face branches and the corner is in one of its arms."""
    face = cross_of_rectangles(widths=(2.53, 0.88, 1.39, 1.72), angles=(0.0, 69.0, 178.0, 263.0))
    with pytest.raises(ql.NotNarrowError) as refused:
        ql.mesh_face(face, size=0.88)
    message = str(refused.value)
    assert "0.0143 from a corner turning by 69°" in message and "leave a detail that small out" in message
    assert "The face branches" in message and "short ends were taken" not in message and "ends=" not in message


@pytest.mark.parametrize("angle, size", [(a, s) for a in (30.0, 40.0) for s in (1.0, 0.5)])
def test_a_v_ring_seals_lip_leaving_its_wide_body_at_a_slant_is_an_arm_off_one_patch(angle, size):
    # (its foot's crotch was taken for a step's, a block beside the patch: refused at 30°; at one element across the lip,
    # the body's corner by the lip was in a patch triangle's side, the quad across the crotch inverted)
    face = v_ring_seal(angle)
    mesh = ql.mesh_face(face, size=size)
    assert sorted(n for n in mesh.element_sets if n != "FACE") == ["FACE_ARM_0", "FACE_PATCH_0"]
    assert coverage_problems(mesh, face) == []
    assert_conforming(mesh)
    assert mesh.quality()["min_scaled_jacobian"] >= 0.58


@pytest.mark.parametrize("radius, fillet", [(2.0, 0.0), (2.5, 0.0), (3.0, 0.0), (2.0, 0.8), (3.0, 1.0)])
def test_a_bulb_flat_is_an_arm_and_its_bulb_a_patch(radius, fillet):
    # (a bulb 2-3 times as wide as its bar is no hub at hub_ratio 3: refused as no narrow strip, its ends the bar's foot
    # and the bulb's arc; mesh_face tries face.BLOB_RATIOS where hub_ratio is left at its default)
    face = bulb_flat(radius, fillet)
    for size in (1.0, 0.5):
        mesh = ql.mesh_face(face, size=size)
        assert sorted(n for n in mesh.element_sets if n != "FACE") == ["FACE_ARM_0", "FACE_PATCH_0"]
        assert coverage_problems(mesh, face) == []
        assert mesh.quality()["min_scaled_jacobian"] >= 0.6
    with pytest.raises(ql.NotNarrowError):  # (a hub_ratio given is kept)
        ql.mesh_face(face, size=1.0, hub_ratio=4.0)

