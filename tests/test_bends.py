"""Sharp bends inside a long side: arms and corner blocks (quadlayer_cad.core.bends, core.bent)."""

from __future__ import annotations

import build123d as bd
import numpy as np
import pytest
from helpers import coverage_problems
from user_shapes import BENDS, MESHES, bent_polygon, l_bracket, stepped_bracket, z_arc

import quadlayer_cad as ql
from quadlayer_cad.core.bends import MITRE_DEGREES, find_bends, side_corners
from quadlayer_cad.core.quality import scaled_jacobian
from quadlayer_cad.core.sides import StripSides


def _bend_quality(turn: float, layers: int) -> float:
    """Min scaled Jacobian of the mesh of a polygon strip bent once by ``turn`` degrees (straight ends)."""
    return ql.mesh_face(bent_polygon(turn), size=2.0, layers=layers).quality()["min_scaled_jacobian"]


@pytest.mark.parametrize("name", sorted(BENDS))
@pytest.mark.parametrize("layers", [1, 2, 4])
def test_profiles_with_sharp_bends_mesh_covering_the_face_and_keeping_every_vertex(name, layers):
    from quadlayer_cad.cad.face import face_sides
    from quadlayer_cad.core.caps import DEEP_CAP, cap_depth, is_cap

    face = BENDS[name]()
    mesh = ql.mesh_face(face, size=1.0, layers=layers)
    assert coverage_problems(mesh, face, corner_degrees=0.5) == []
    sides = face_sides(face)
    deep_cap = any(is_cap(sides, end) and cap_depth(sides, end) >= DEEP_CAP for end in (1, 2))
    assert mesh.layers == (3 if layers == 2 and deep_cap else layers)  # (two layers step to three before a deep round cap)


@pytest.mark.parametrize("turn", [10, 30, 45, 59, 61, 75, 90, 105, 120, 150])
def test_a_sharp_bend_gets_the_quality_of_its_template_at_one_layer_and_at_four(turn):
    one, four = _bend_quality(turn, 1), _bend_quality(turn, 4)
    half = np.radians(turn) / 2
    theory = np.cos(half) if turn < MITRE_DEGREES else min(np.sin(np.radians(turn)), np.sin(np.radians(180 - turn)))
    assert one >= theory - 1e-3  # a mitre: 90° ± φ/2; a block: φ at R and 180° - φ at O (the face's own corner)
    assert one >= (0.95 if turn == 90 else 0.85 if turn <= 120 else theory - 1e-3)
    assert four >= one - 1e-9


def test_the_bends_of_an_l_bracket_are_its_inner_corner_with_feet_across():
    from quadlayer_cad.cad.face import face_sides

    sides = face_sides(l_bracket())
    (bend,) = find_bends(sides)
    assert bend.turn == pytest.approx(90.0) and not bend.mitred
    inner = sides.gamma1 if bend.inner == 1 else sides.gamma2
    outer = sides.gamma2 if bend.inner == 1 else sides.gamma1
    np.testing.assert_allclose(inner.point(np.array([bend.reflex]))[0], (28, 2), atol=1e-12)
    feet = outer.point(np.array([bend.before[2 - bend.inner], bend.after[2 - bend.inner]]))
    np.testing.assert_allclose(np.sort(feet, axis=0), [[28, 0], [30, 2]], atol=1e-9)
    np.testing.assert_allclose(outer.point(np.array([bend.outer]))[0], (30, 0), atol=1e-12)


def test_a_straight_strip_has_no_bends_and_its_mesh_is_the_strip_pipelines():
    sides = StripSides.from_curves(np.array([[0, 1.0], [30, 1.0]]), np.array([[0, 0.0], [30, 0.0]]))
    assert find_bends(sides) == [] and len(side_corners(sides.gamma1)[0]) == 0


def test_every_vertex_is_in_the_node_sets_of_both_its_edges_and_every_node_of_a_set_on_its_edge():
    import build123d as bd

    face = l_bracket()
    mesh = ql.mesh_face(face, size=1.0, layers=2)
    for k, topods in enumerate(ql.face_edges(face)):
        edge = bd.Edge(topods)
        for vertex in edge.vertices():
            gap = np.linalg.norm(mesh.nodes - (vertex.X, vertex.Y), axis=1)
            assert gap.min() < 1e-12 and int(gap.argmin()) in mesh.node_sets[f"EDGE_{k}"]
        off = [edge.distance_to(bd.Vector(x, y)) for x, y in mesh.nodes[mesh.node_sets[f"EDGE_{k}"]]]
        assert max(off) < 1e-9


def test_no_node_of_a_cut_between_arm_and_corner_block_is_tied_to_an_edge():
    mesh = ql.mesh_face(l_bracket(), size=1.0, layers=4)
    inner = np.isnan(mesh.node_parameter)
    assert (mesh.node_edge[inner] == -1).all() and (mesh.node_edge[~inner] >= 0).all()
    tagged = np.concatenate([ids for name, ids in mesh.node_sets.items() if name.startswith("EDGE_")])
    assert set(np.unique(tagged)) == set(np.flatnonzero(~inner))


def test_legs_of_different_thickness_get_their_own_layer_counts_and_a_block_between():
    mesh = ql.mesh_face(stepped_bracket(), size=1.0, width_threshold=1.0, max_layers=4)  # legs 2 and 4 thick: 2 and 4 layers
    assert coverage_problems(mesh, stepped_bracket(), corner_degrees=0.5) == []
    assert mesh.layers == 4 and mesh.quality()["min_scaled_jacobian"] > 0.999
    centre = mesh.nodes[mesh.quads].mean(axis=1)
    in_block = (centre[:, 0] > 26) & (centre[:, 1] < 2)  # the square R (26, 2), F_a (26, 0), O (30, 0), F_b (30, 2)
    assert in_block.sum() == 2 * 4  # the corner block: 2 (across the thin leg) x 4 (across the thick one)


def test_a_round_outer_corner_gets_a_block_whose_corner_is_on_the_arc():
    mesh = ql.mesh_face(z_arc(), size=1.0)
    assert coverage_problems(mesh, z_arc(), corner_degrees=0.5) == []
    sj = scaled_jacobian(mesh.nodes, mesh.quads)
    caps = np.isin(mesh.quads, np.concatenate([mesh.node_sets["PI1"], mesh.node_sets["PI2"]])).any(axis=1)
    assert sj[~caps].min() > 0.94  # measured 0.943: the block's corner on the arc bisector
    assert sj[caps].min() > 0.92  # the round ends' trapezoids (0.924)


@pytest.mark.parametrize("layers", [2, 4])
def test_a_round_outer_corners_block_in_layers_is_searched_where_poor(layers, monkeypatch):
    """At two and four layers, the block of a bend whose inner corner is sharp and outer one round left elements at
    0.779 (the Z of build123d's default offset; a lipped channel's): the nodes round the elements under POOR_PIECE are
    placed by the node search, those on the long sides sliding along them."""
    import quadlayer_cad.core.pieces as pieces

    lipped = bd.make_face(bd.offset(bd.Polyline((3, 8), (0, 8), (0, 0), (10, 0), (10, 8), (7, 8)), 0.5, kind=bd.Kind.ARC))
    for face in (z_arc(), lipped):
        mesh = ql.mesh_face(face, size=1.0, layers=layers)
        assert coverage_problems(mesh, face, corner_degrees=0.5) == [] and mesh.quality()["min_scaled_jacobian"] > {2: 0.86, 4: 0.8}[layers]
    monkeypatch.setattr(pieces, "POOR_PIECE", 0.0)  # no search: as it was
    assert ql.mesh_face(lipped, size=1.0, layers=layers).quality()["min_scaled_jacobian"] < 0.78


@pytest.mark.parametrize("layers", [2, 3, 4])
def test_a_bend_whose_outer_corner_has_a_small_fillet_of_its_own_keeps_it(layers):
    """A hat drawn sharp (offset_2d, Kind.INTERSECTION) with every corner filleted at one radius (0.4 on a 1.2 sheet):
    each bend's outer side is a small fillet between straight runs. Its block's outer nodes were spread evenly by
    parameter, so that no node fell in the fillet and the chord across it left part of the face out (the guard refused
    it); they are spread by length and turn together now."""
    hat = bd.Polyline((-12, 0), (-6, 0), (-6, 6), (6, 6), (6, 0), (12, 0))
    face = bd.make_face(bd.offset(hat, 0.6, kind=bd.Kind.INTERSECTION)).faces()[0]
    face = face.fillet_2d(0.4, [v for v in face.vertices() if 1 < abs(v.X) < 11.9])
    mesh = ql.mesh_face(face, size=1.0, layers=layers)
    assert coverage_problems(mesh, face, corner_degrees=0.5) == [] and mesh.quality()["min_scaled_jacobian"] > 0.85


def test_bent_meshes_are_biased_and_graded_across_their_bends():
    face = l_bracket()
    biased = ql.mesh_face(face, size=1.0, layers=4, bias=1.5, toward="gamma1")
    assert coverage_problems(biased, face, corner_degrees=0.5) == []
    assert biased.quality()["min_scaled_jacobian"] > 0.9
    graded = ql.mesh_face(face, size=lambda p: 0.5 + 0.05 * p[:, 0], grading=1.2)
    assert coverage_problems(graded, face, corner_degrees=0.5) == []
    lengths = graded.element_lengths()
    assert lengths.max() > 1.5 * lengths.min()


def test_a_corner_block_is_one_quad_at_one_layer_whose_opposite_corners_are_the_bend_corners():
    mesh = ql.mesh_face(l_bracket(), size=1.0)
    sj = scaled_jacobian(mesh.nodes, mesh.quads)
    corner = [q for q in mesh.quads if {tuple(p) for p in mesh.nodes[q].round(9)} == {(28, 2), (28, 0), (30, 0), (30, 2)}]
    assert len(corner) == 1 and sj.min() > 0.999


def test_the_press_brake_bend_leans_its_feet_back_and_beats_the_plain_quarter_disc():
    import runpy

    from helpers import ROOT

    bracket = runpy.run_path(str(ROOT / "models" / "bracket.py"), run_name="test")
    face = bracket["face"]  # inner radius 0, outer arc of radius 2 round R
    for layers, better_than in ((1, 0.83), (4, 0.84)):  # a quarter disc R, T_a, M, T_b alone: 0.707
        mesh = ql.mesh_face(face, size=2.0, layers=layers)
        assert coverage_problems(mesh, face, corner_degrees=0.5) == []
        assert mesh.quality()["min_scaled_jacobian"] > better_than


@pytest.mark.parametrize("layers", [1, 2])
def test_a_coated_l_bracket_meshes_as_one_stack_through_its_bend(layers):
    import build123d as bd
    from helpers import exact_face_area, mesh_area
    from user_shapes import coated_l_bracket

    faces = coated_l_bracket()
    mesh = ql.mesh_faces(faces, size=1.0, layers=layers)  # each ply checked against its own face by the guard
    assert mesh.layers == 2 * layers and mesh.quality()["min_scaled_jacobian"] > 0.999
    for f, face in enumerate(faces):
        ply = replace_quads(mesh, mesh.element_face == f)
        assert mesh_area(ply) == pytest.approx(exact_face_area(face), rel=1e-9)  # straight edges: exact
        for k, topods in enumerate(ql.face_edges(face)):
            ids = mesh.node_sets[f"FACE_{f}_EDGE_{k}"]
            for vertex in bd.Edge(topods).vertices():  # the interface's corner too, in both plies' sets
                assert np.linalg.norm(mesh.nodes[ids] - (vertex.X, vertex.Y), axis=1).min() < 1e-12
    corner = np.linalg.norm(mesh.nodes - (31, -1), axis=1).argmin()  # the interface's corner, inside the block
    assert np.linalg.norm(mesh.nodes[corner] - (31, -1)) < 1e-12 and mesh.node_edge[corner] >= 0


@pytest.mark.parametrize("middle, quality", [
    (((0, 0), (20, 0), (20, 15), (40, 15)), 0.999),  # a coated Z: the bends' inner corners on either side
    (((0, 0), (20, 0), (20 + 14 * np.cos(0.7), 14 * np.sin(0.7))), 0.93),  # 40°: one mitre cut through the interface's corner
])
def test_coated_profiles_keep_every_ply_whole_through_their_bends(middle, quality):
    from user_shapes import coated_l_bracket

    for layers in (1, 2):
        mesh = ql.mesh_faces(coated_l_bracket(middle=middle), size=1.0, layers=layers)
        assert mesh.quality()["min_scaled_jacobian"] > quality and set(np.unique(mesh.element_face)) == {0, 1}


def replace_quads(mesh, keep):
    from dataclasses import replace

    return replace(mesh, quads=mesh.quads[keep], element_face=mesh.element_face[keep], element_column=mesh.element_column[keep],
                   element_layer=mesh.element_layer[keep], transition_elements=np.zeros(0, np.int64))


def test_inner_fillets_shorter_than_the_elements_get_a_node_at_each_end_and_a_block_along_them():
    import build123d as bd
    from user_shapes import din_rail

    face = din_rail()  # inner radius 0.25: each inner fillet 0.39 long, at element length 0.5
    mesh = ql.mesh_face(face, size=0.5)
    assert coverage_problems(mesh, face, corner_degrees=0.5) == []
    assert mesh.quality()["min_scaled_jacobian"] > 0.95  # the session before: 0.878
    for topods in ql.face_edges(face):
        edge = bd.Edge(topods)
        if edge.geom_type.name == "CIRCLE" and edge.radius < 0.3:
            for vertex in edge.vertices():
                assert np.linalg.norm(mesh.nodes - (vertex.X, vertex.Y), axis=1).min() < 1e-12


def test_long_fillets_and_filleted_models_are_left_to_the_columns():
    from helpers import load_model

    from quadlayer_cad.cad.face import face_sides
    from quadlayer_cad.core.sizing import as_size_field
    from quadlayer_cad.core.strip import lengths_at

    for name in ("hat", "hem", "letter_m", "purlin"):  # fillets (or runs of them) at least the element length
        model = load_model(name)
        sides = face_sides(model["face"])
        assert find_bends(sides, lengths_at(sides, as_size_field(model["MIN_WIDTH"]))) == []


def test_the_reverse_bend_gives_its_sharp_outer_corner_one_element():
    from user_shapes import reverse_bend

    face = reverse_bend(1.0)  # inner fillet r = 1, outer corner (30, 0) sharp
    for layers in (1, 4):
        mesh = ql.mesh_face(face, size=1.0, layers=layers)
        assert coverage_problems(mesh, face, corner_degrees=0.5) == []
        corner = int(np.linalg.norm(mesh.nodes - (30, 0), axis=1).argmin())
        assert (mesh.quads == corner).any(axis=1).sum() == 1  # two elements sharing its 90° would get 0.707
        assert mesh.quality()["min_scaled_jacobian"] > 0.92


@pytest.mark.parametrize("tips", [((20, -1.5),), ((20, -1.5), (22, 1.2))])
def test_a_snap_hook_whose_barb_tapers_to_a_round_tip_is_a_bend_into_a_tapered_leg(tips):
    """A snap hook's barb with its tip filleted: the strip's ends are the beam's end and the round tip (the whole barb
    was taken for an end, starting at the re-entrant corner, and its mesh left the barb out), and the beam bends into the
    barb, whose front runs 36.5° off its back: the block's angle at the foot there is 90° + 36.5° and at the outer corner
    53.5° (sharp, or the middle of its fillet): sin 53.5° = 0.804 is the face's own bound. It was refused, the barb's
    front not parallel to its back (2026-12-25)."""
    from user_shapes import snap_hook

    from quadlayer_cad.cad.face import face_sides

    face = snap_hook(tips)
    sides = face_sides(face)
    tip = sides.pi1 if sides.pi2.length > 1.0 else sides.pi2
    assert tip.length == pytest.approx(0.3 * np.radians(143.5), rel=1e-3)  # the round tip, an arc of 143.5°
    (bend,) = find_bends(sides)
    assert bend.turn == pytest.approx(90.0) and not bend.mitred
    for layers in (1, 3):
        mesh = ql.mesh_face(face, size=0.5, layers=layers)
        assert coverage_problems(mesh, face, corner_degrees=0.5) == []
        assert mesh.quality()["min_scaled_jacobian"] >= np.sin(np.radians(53.5)) - 2e-3


def test_an_end_is_never_a_run_of_edges_that_turns_back_into_the_face():
    """Of a loop whose only pair of ends that turns it round to 15° starts at a re-entrant corner (a snap hook's barb with
    its tip filleted: the barb's back, tip and front), that pair is not taken."""
    from user_shapes import snap_hook

    from quadlayer_cad.cad.face import face_in_plane, to_topods_face
    from quadlayer_cad.cad.occ import edge_loop, outer_edges
    from quadlayer_cad.core.sides import find_ends

    curves = edge_loop(outer_edges(face_in_plane(to_topods_face(snap_hook()))[0]))
    starts = np.array([c.ends()[0][0] for c in curves])
    reentrant = int(np.linalg.norm(starts - (20, 0), axis=1).argmin())  # the barb's back starts at (20, 0)
    ends = find_ends(curves)
    assert all(start != reentrant for start, _ in ends)
    assert sorted(count for _, count in ends) == [1, 1]


def test_a_stack_with_a_round_outer_corner_at_a_sharp_bend_is_refused_saying_what_works():
    import build123d as bd

    inner = bd.Face(bd.Wire.make_polygon([(0, 0), (20, 0), (20, 15), (19, 15), (19, 1), (0, 1)]))  # sharp bend
    coat = bd.Face(  # its coating, 0.5 thick, round about the outer corner
        bd.Wire([bd.Line((0, 0), (20, 0)), bd.Line((20, 0), (20, 15)), bd.Line((20, 15), (20.5, 15)), bd.Line((20.5, 15), (20.5, 0)),
                 bd.CenterArc((20, 0), 0.5, 0, -90), bd.Line((20, -0.5), (0, -0.5)), bd.Line((0, -0.5), (0, 0))]))
    with pytest.raises(ql.NotNarrowError, match="is not meshed yet; draw the bend sharp on both sides"):
        ql.mesh_faces([inner, coat], size=1.0)


@pytest.mark.parametrize("name, floor", [("ramp", 0.95), ("steep_ramp", 0.88), ("taper_both_sides", 0.95), ("shallow_v_groove", 0.92),
                                         ("trapezoid_groove", 0.92), ("chamfered_step", 0.92), ("v_grooved_strip", 0.707),
                                         ("round_grooved_strip", 0.707)])
def test_a_lone_corner_facing_no_corner_across_is_a_mitre_along_its_bisector(name, floor):
    """A corner of a long side turning by 90° or less with no corner turning with it across (a ramp from
    one thickness to another, a taper, a shallow groove) was refused as no bend's; it is cut along its bisector to
    the side across, or to a corner there (two lone corners facing each other: one cut). The elements there have 90° ± φ / 2
    (a 90° V groove's root: 0.707)."""
    face = MESHES[name]()
    for size, layers in ((2.0, 1), (1.0, 1), (0.5, 3)):
        mesh = ql.mesh_face(face, size=size, layers=layers)
        assert coverage_problems(mesh, face, corner_degrees=0.5) == []
        assert mesh.quality()["min_scaled_jacobian"] >= floor
        assert set(mesh.element_sets) == {"FACE"}  # one strip: no junction


def test_two_lone_corners_facing_each_other_are_one_cut():
    from quadlayer_cad.cad.face import face_sides

    bends = find_bends(face_sides(MESHES["taper_both_sides"]()))
    assert len(bends) == 2 and all(b.mitred for b in bends)
    for b in bends:
        assert b.before == b.after


def test_a_step_no_block_takes_has_its_corners_as_lone_corners():
    """A step whose face leans 20° from square, 1 from the strip's end: too near the end for a step's block (the
    thin side runs on less than it is thick), it was refused; its corners (70°) are lone corners instead: cos 35°."""
    lean = 0.5 * np.tan(np.radians(20.0))
    import build123d as bd

    face = bd.Polygon((-15, -0.75), (15, -0.75), (15, 0.75), (14 + lean, 0.75), (14, 1.25), (-15, 1.25), align=None).face()
    for size, layers in ((1.0, 1), (0.5, 3)):
        mesh = ql.mesh_face(face, size=size, layers=layers)
        assert coverage_problems(mesh, face, corner_degrees=0.5) == []
        assert mesh.quality()["min_scaled_jacobian"] >= np.cos(np.radians(35.0)) - 1e-3


def _parabola_strip(half: float) -> tuple[np.ndarray, np.ndarray]:
    """Γ1, Γ2 (301, 2): the offsets by ±``half`` of y = x²/2 sampled on [-3, 3]; its radius at the apex is 1, so Γ1
    (the inner side) has a cusp there at half = 1 and a small loop past it."""
    x = np.linspace(-3.0, 3.0, 301)
    tangent = np.column_stack([np.ones_like(x), x]) / np.hypot(1.0, x)[:, None]
    normal = np.column_stack([-tangent[:, 1], tangent[:, 0]])
    centre = np.column_stack([x, x**2 / 2])
    return centre + half * normal, centre - half * normal


def test_a_sampled_offset_meshes_up_to_its_cusp_and_past_it_is_refused_as_crossing_itself():
    for half in (0.99, 1.0):
        assert ql.mesh_strip(*_parabola_strip(half), size=0.2).quality()["min_scaled_jacobian"] > 0.85
    with pytest.raises(ql.GeometryError, match="intersects itself") as refused:
        ql.mesh_strip(*_parabola_strip(1.001), size=0.2)  # its loop is 3e-5 across: finer than the sampled crossing test
    assert not isinstance(refused.value, ql.NotNarrowError)


@pytest.mark.parametrize("chamfer", [1e-4, 0.02])
def test_two_corners_closer_than_a_twentieth_of_an_element_are_refused_saying_how_close(chamfer):
    """A step down by ``chamfer`` in a long side, at 45°: its two corners are 1.4 ``chamfer`` apart."""
    top = np.array([[0.0, 1.0], [5.0, 1.0], [5.0 + chamfer, 1.0 - chamfer], [10.0, 1.0 - chamfer]])
    bottom = np.array([[0.0, 0.0], [10.0, 0.0]])
    with pytest.raises(ql.NotNarrowError, match=f"{np.sqrt(2) * chamfer:.3g} from a corner turning by 45°, under 0.05 of "
                                                 "the element length 1"):
        ql.mesh_strip(top, bottom, size=1.0)
    mesh = ql.mesh_strip(top, bottom, size=10 * chamfer)  # elements short enough for the step
    assert mesh.quality()["min_scaled_jacobian"] > 0.5


@pytest.mark.parametrize("make", ["bent_strip", "bent_polygon", "offset_strip"])
def test_the_profiles_faces_face_up_and_fuse_with_a_sketch_into_one_face(make):
    """bent_strip's faces faced down (a clockwise outer wire): fused with a Rectangle they stayed two faces, and
    ``.face()`` refused them ("Expected exactly one face, found 2"), a hat stiffener on a panel (2026-12-25)."""
    from quadlayer_cad.cad import profiles

    line = np.array([[-10.0, 0.4], [0.0, 0.4], [5.0, 6.0]])
    face = {"bent_strip": lambda: profiles.bent_strip(line, [1.5], 1.0), "bent_polygon": lambda: profiles.bent_polygon(line, 1.0),
            "offset_strip": lambda: profiles.offset_strip(np.array([[-10.0, 0.4], [-5.0, 0.4], [0.0, 0.6], [5.0, 6.0]]),
                                                          lambda t: np.full_like(t, 1.0))}[make]()
    assert face.normal_at().Z > 0
    fused = bd.Pos(0, -0.75) * bd.Rectangle(30, 1.5) + face
    assert len(fused.faces()) == 1

