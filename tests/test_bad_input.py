"""The catalogue of bad input: each case gets its exact error class and a message naming the problem."""

import warnings

import build123d as bd
import numpy as np
import pytest
from helpers import load_model, straight_strip

import quadlayer_cad as ql
from quadlayer_cad import GeometryError, ModelError, NotNarrowError, OptionError, SizeFieldError
from quadlayer_cad.cli.main import EXIT_USER_ERROR, main

STRIP = bd.Face(bd.Wire.make_polygon([(0, 0), (20, 0), (20, 1), (0, 1)]))


def test_open_wire():
    wire = bd.Wire.make_polygon([(0, 0), (20, 0), (20, 1), (0, 1)], close=False)
    with pytest.raises(GeometryError, match="the wire is open"):
        ql.mesh_face(wire, size=1.0)


def test_self_intersecting_strip():
    g1 = np.array([[0, 0.5], [5, 0.5], [10, -2.0], [15, 0.5]])
    g2 = np.array([[0, 0.0], [15, 0.0]])
    with pytest.raises(GeometryError, match="intersects itself|touch"):
        ql.mesh_strip(g1, g2, size=1.0)


def test_a_straight_end_in_line_with_a_long_side_is_refused_saying_where():
    """Γ1 turns down at its end into the line of the straight end Π2: the end element would have an angle of 180°
    there (the guard refused its 0.039 element; now the ends are checked before meshing)."""
    g1 = np.array([[0.0, 1.0], [10.0, 1.0], [11.0, 0.0]])
    g2 = np.array([[0.0, 0.0], [10.0, 0.0], [11.5, -0.5]])
    with pytest.raises(NotNarrowError, match=r"the end Π2 runs on from Γ1 at \(11, 0\) without a corner"):
        ql.mesh_strip(g1, g2, size=1.0)


@pytest.mark.parametrize("layers", [1, 3])
def test_an_end_with_one_corner_rounded_into_its_side_is_meshed_not_taken_for_one_without_a_corner(layers):
    """The end runs on from the side without a corner there (its fillet leaves tangent), but its chord, the end
    element's edge, is steep: it meshes as before the flat-end refusal (0.981 at one layer)."""
    face = bd.Rectangle(30, 1.5).face()
    face = face.fillet_2d(0.3, [v for v in face.vertices() if v.X > 14 and v.Y > 0])
    mesh = ql.mesh_face(face, size=0.75, layers=layers)
    assert mesh.quality()["min_scaled_jacobian"] > 0.75


def test_a_face_whose_wire_is_not_one_closed_loop_is_refused_saying_where():
    """A face built on a wire whose edges do not join (OCC builds it without a check): it crashed deep in the
    triangulation (KeyError); now GeometryError says where the wire is open."""
    from OCP.BRep import BRep_Builder
    from OCP.BRepBuilderAPI import BRepBuilderAPI_MakeEdge, BRepBuilderAPI_MakeFace
    from OCP.gp import gp_Pln, gp_Pnt
    from OCP.TopoDS import TopoDS_Wire

    corners = [(0, 0), (20, 0), (20, 2.5), (0, 2.5)]
    edges = [BRepBuilderAPI_MakeEdge(gp_Pnt(*a, 0), gp_Pnt(*b, 0)).Edge() for a, b in zip(corners, corners[1:] + corners[:1])]
    edges[1] = BRepBuilderAPI_MakeEdge(gp_Pnt(20, 0, 0), gp_Pnt(20, 2, 0)).Edge()  # short of the next edge's start
    wire, builder = TopoDS_Wire(), BRep_Builder()
    builder.MakeWire(wire)
    for edge in edges:
        builder.Add(wire, edge)
    face = BRepBuilderAPI_MakeFace(gp_Pln(), wire).Face()
    with pytest.raises(GeometryError, match="not one closed loop"):
        ql.mesh_face(face, size=1.0)


def test_self_intersecting_face():
    bowtie = bd.Wire.make_polygon([(0, 0), (20, 1), (20, 0), (0, 1)])
    with pytest.raises(GeometryError, match="intersects itself|touch|no planar face"):
        ql.mesh_face(bowtie, size=1.0)


def test_a_self_intersecting_straight_taper_and_a_crossing_loop_are_refused_as_such():
    # four straight edges are meshed in closed form, with no triangulation to notice the crossing: checked first
    for size in (1.0, 0.5):
        with pytest.raises(GeometryError, match="intersects itself"):
            ql.mesh_strip(np.array([[0.0, 0.0], [20.0, 1.0]]), np.array([[0.0, 1.0], [20.0, 0.0]]), size=size)
    # the face decomposition's triangulation adds a point where the loop crosses: refused, not an index out of range
    from quadlayer_cad.core.axis_graph import loops_triangulation

    with pytest.raises(GeometryError, match="intersects itself.* near \\(10, 0.5\\)"):
        loops_triangulation([np.array([[0.0, 0.0], [20.0, 1.0], [20.0, 0.0], [0.0, 1.0]])])


def test_degenerate_side():
    with pytest.raises(GeometryError, match="zero length"):
        ql.mesh_strip(np.zeros((5, 2)), np.array([[0, 1.0], [10, 1.0]]), size=1.0)


def test_zero_length_end():
    x = np.linspace(0, 10, 20)
    with pytest.raises(GeometryError, match="end Π1 has zero length"):
        ql.mesh_strip(np.column_stack([x, np.sin(x / 10 * np.pi)]), np.column_stack([x, 0 * x]), size=1.0)


def test_square_is_not_narrow():
    with pytest.raises(NotNarrowError, match="not a narrow strip"):
        ql.mesh_face(bd.Face(bd.Wire.make_polygon([(0, 0), (5, 0), (5, 5), (0, 5)])), size=1.0)


@pytest.mark.parametrize("corners, tip", [
    ([(0, 0), (20, 0), (0, 2)], r"\(20, 0\), where its sides meet at 5.71°"),  # a wedge: three edges
    ([(0, 0), (10, 0.3), (20, 0), (0, 2)], r"\(20, 0\), where its sides meet at 3.99°"),  # its lower side in two
])
def test_a_wedge_is_refused_saying_where_it_tapers_to_a_point_and_how_to_give_it_an_end(corners, tip):
    """A strip whose long sides meet at a point (a knife-edge lip) has no end there. It was refused with "not a narrow
    strip: its long sides are only 1 times as long as its ends", which it is not; the message now names the tip and
    says to cut it off or round it."""
    with pytest.raises(NotNarrowError, match=tip + r".*cut the tip off with a short edge or round it"):
        ql.mesh_face(bd.Face(bd.Wire.make_polygon(corners)), size=0.8)


def test_a_wedge_with_its_tip_cut_off_meshes_as_that_advice_says():
    mesh = ql.mesh_face(bd.Face(bd.Wire.make_polygon([(0, 0), (20, 0), (20, 0.2), (0, 2)])), size=0.8, layers=2)
    assert mesh.quality()["min_scaled_jacobian"] > 0.99


def test_a_lip_that_tapers_to_a_point_is_refused_saying_where_its_tip_is_and_meshes_with_the_tip_cut_off():
    """A strip with a wedge lip off one side (a knife-edge seal lip): the lip is an arm with no end at its tip."""
    lip = [(0, -1), (20, -1), (20, 1), (11, 1), (20, 8), (8, 1), (0, 1)]
    with pytest.raises(ql.BranchingError, match=r"its boundary has 3 edge\(s\).*tapers to a point at \(20, 8\)"):
        ql.mesh_face(bd.Face(bd.Wire.make_polygon(lip)), size=0.8)
    cut = lip[:4] + [(20, 7.7), (19.7, 8)] + lip[5:]
    assert ql.mesh_face(bd.Face(bd.Wire.make_polygon(cut)), size=0.8).quality()["min_scaled_jacobian"] > 0.85


def test_a_fold_shorter_than_the_elements_is_told_the_size_that_meshes_it():
    """A hem's 180° fold of inner radius 0.5 (its inner arc 1.57 long) at elements 2 long was refused as a sharp corner
    where no bend is, advice to round a corner that is round (2026-12-25)."""
    hem = load_model("hem")["face"]
    with pytest.raises(NotNarrowError, match=r"a round bend at \(29.5, 1\) turns by 180° along an inner side 1.57 long.*"
                       r"give a size of at most 1.57 there") as refused:
        ql.mesh_face(hem, size=2.0)
    assert "sharp corner" not in str(refused.value)
    assert ql.mesh_face(hem, size=1.55).quality()["min_scaled_jacobian"] > 0.8


def test_a_blade_of_two_splines_is_told_both_its_tips_and_meshes_with_them_cut_off():
    """A blade drawn as two splines meeting at its two tips was told only that a strip needs four edges: with under
    four, every sharp vertex is a tip (2026-12-25)."""
    top, bottom = [(0, 0), (10, 1.2), (20, 1.0), (30, 0.2)], [(30, 0.2), (20, -0.3), (10, -0.2), (0, 0)]
    blade = bd.Face(bd.Wire([bd.Spline(*top), bd.Spline(*bottom)]))
    with pytest.raises(NotNarrowError, match=r"has 2 edge\(s\).*tapers to a point at \(30, 0.2\).*\(and at \(0, 0\)\).*short end at each"):
        ql.mesh_face(blade, size=1.0)
    top[0], top[-1], bottom[0], bottom[-1] = (0, 0.2), (30, 0.3), (30, 0.0), (0, -0.2)  # the tips cut off by short ends
    cut = bd.Face(bd.Wire([bd.Spline(*top), bd.Line(top[-1], bottom[0]), bd.Spline(*bottom), bd.Line(bottom[-1], top[0])]))
    assert ql.mesh_face(cut, size=1.0).quality()["min_scaled_jacobian"] > 0.95


def test_a_snap_hook_whose_barb_tapers_to_a_point_is_told_so_and_meshes_with_the_tip_cut_off():
    """A snap-fit hook's barb (a triangle standing below the beam's end) was refused at two layers as inverted elements,
    advised to use fewer layers, where one layer is refused: the barb beyond the branch point tapers to a point."""
    hook = [(0, 0), (20, 0), (20, -1.5), (22, 1.2), (20, 1.2), (0, 1.2)]
    with pytest.raises(ql.TaperedError, match=r"beyond the cut from \(20, 0\).*tapers to a point at \(20, -1.5\).*cut the tip off"):
        ql.mesh_face(bd.Face(bd.Wire.make_polygon(hook)), size=0.5, layers=2)
    cut = hook[:3] + [(20.3, -1.5)] + hook[3:]
    mesh = ql.mesh_face(bd.Face(bd.Wire.make_polygon(cut)), size=0.5, layers=2)
    assert mesh.quality()["min_scaled_jacobian"] > 0.8


def test_a_square_is_told_nothing_of_tips():
    with pytest.raises(NotNarrowError) as refused:
        ql.mesh_face(bd.Rectangle(5, 5), size=1.0)
    assert "tapers to a point" not in str(refused.value)


def test_a_strip_just_short_of_slender_is_told_a_number_below_the_bound():
    """An L whose inner sides are 5.9994 long and its legs 3 wide: 1.9998 times, and it said "only 2 times as long as its
    ends; expected at least 2"."""
    thick_l = bd.Face(bd.Wire.make_polygon([(0, 0), (6, 0), (6, 3), (3.0006, 3), (3.0006, 6), (0, 6)]))
    with pytest.raises(NotNarrowError, match=r"only 1\.999 times as long as its ends; expected at least 2"):
        ql.mesh_face(thick_l, size=1.0)


@pytest.mark.parametrize("centre", [(9.3, 0.3), (9.5, 0.25)])
def test_a_strip_with_a_bulb_at_its_end_is_told_its_ends_are_no_strip_s_not_that_its_sides_are_too_short(centre):
    """A bar with a small bulb at its end (a 20 x 1 bar, a disc of radius 0.75 sticking out on one side: too small to be
    a wide piece, even at BLOB_RATIOS) is refused; a bulb flat's was told its long sides were "only 20 times as long as
    its ends; expected at least 2". The message says why those ends are none (a turn far from a strip's two ends', or a
    corner turning back into the face) and names the bulb."""
    face = (bd.Rectangle(20, 1) + bd.Pos(*centre) * bd.Circle(0.75)).face()
    with pytest.raises(NotNarrowError, match=r"times as long as its ends, but those are no strip's ends: .*\(a bulb\)") as refused:
        ql.mesh_face(face, size=1.0)
    assert "expected at least" not in str(refused.value)


@pytest.mark.parametrize("length", [1.4, 3.6])
def test_a_slot_shorter_than_wide_is_told_its_sides_are_short_not_that_an_end_meets_a_side_at_180(length):
    """offset_2d of a short line with round caps: its straight sides are shorter than its arcs, and with the sides as
    the ends the arcs were slender enough (2.06 times), so it was told that "the end runs on from Γ1 without a corner"
    (true of that choice, and no help). Ends must turn the strip round: the arcs are the ends, and the sides too short."""
    face = bd.make_face(bd.offset(bd.Polyline((0, 0), (length, 0)), 0.9, kind=bd.Kind.ARC)).faces()[0]
    with pytest.raises(NotNarrowError, match=r"ends \(edges 0 and 3\) its long sides are only [01]\.\d+ times as long as its ends"):
        ql.mesh_face(face, size=0.9)


def test_disc_is_not_narrow():
    with pytest.raises(NotNarrowError, match="has 1 edge"):
        ql.mesh_face(bd.Face(bd.Wire([bd.CenterArc((0, 0), 5, 0, 360)])), size=1.0)


def test_face_with_a_hole_that_is_no_ring():
    from helpers import coverage_problems

    plate = bd.Rectangle(30, 30) - bd.Circle(2)  # wide all round the hole
    with pytest.raises(NotNarrowError, match="1 hole"):
        ql.mesh_face(plate, size=1.0)
    strip = bd.Face(bd.Wire.make_polygon([(0, 0), (30, 0), (30, 3), (0, 3)])) - bd.Pos(15, 1.5) * bd.Face(bd.Wire([bd.CenterArc((0, 0), 0.5, 0, 360)]))
    mesh = ql.mesh_face(strip, size=1.0)  # a strip with a bolt hole branches round it: two arms past the hole
    assert coverage_problems(mesh, strip) == [] and len([n for n in mesh.element_sets if "_JUNCTION_" in n]) == 2


def test_non_planar_face():
    face = bd.Cylinder(5, 20).faces().filter_by(bd.GeomType.CYLINDER)[0]
    with pytest.raises(GeometryError, match="not planar"):
        ql.mesh_face(face, size=1.0)


def test_ends_that_do_not_join_the_long_sides():
    with pytest.raises(OptionError, match="ends must be two edges that do not touch"):
        ql.mesh_face(STRIP, size=1.0, ends=(0, 1))
    with pytest.raises(OptionError, match="ends must be two edges that do not touch"):
        ql.mesh_face(STRIP, size=1.0, ends=(2, 2))
    with pytest.raises(OptionError, match="out of range"):
        ql.mesh_face(STRIP, size=1.0, ends=(0, 7))


@pytest.mark.parametrize("size", [0.0, -1.0, float("nan"), float("inf"), -float("inf")])
def test_bad_element_length(size):
    with pytest.raises(SizeFieldError, match="positive and finite"):
        ql.mesh_face(STRIP, size=size)


def test_size_field_bad_somewhere():
    with pytest.raises(SizeFieldError, match=r"gives nan at \("):
        ql.mesh_face(STRIP, size=lambda p: np.where(p[:, 0] > 10, np.nan, 1.0))


def test_size_that_is_not_a_number():
    with pytest.raises(SizeFieldError, match="size must be a number"):
        ql.mesh_face(STRIP, size="big")


def test_size_beyond_the_element_cap():
    g1, g2 = straight_strip(20.0)
    with pytest.raises(SizeFieldError, match="max_elements=1000"):
        ql.mesh_strip(g1, g2, size=1e-3, max_elements=1000)


@pytest.mark.parametrize("layers", [0, -3])
def test_layers_below_one(layers):
    with pytest.raises(OptionError, match=f"layers must be a whole number >= 1; got {layers}"):
        ql.mesh_face(STRIP, size=1.0, layers=layers)


def test_layers_below_one_on_the_command_line(capsys):
    from helpers import ROOT

    assert main(["mesh", str(ROOT / "models" / "tire.py"), "--size", "6", "--layers", "0"]) == EXIT_USER_ERROR
    assert "layers must be a whole number" in capsys.readouterr().err


def test_negative_width_threshold():
    with pytest.raises(OptionError, match="width_threshold must be a positive length; got -2.0"):
        ql.mesh_face(STRIP, size=1.0, width_threshold=-2.0)


@pytest.mark.parametrize("content", ["", "ISO-10303-21;\nnot really\n"])
def test_unreadable_or_empty_step(tmp_path, content):
    from quadlayer_cad.cad.load import load_model

    path = tmp_path / "part.step"
    path.write_text(content)
    with pytest.raises(ModelError, match="STEP"):
        load_model(path)


def test_model_script_that_raises(tmp_path):
    from quadlayer_cad.cad.load import load_model

    path = tmp_path / "m.py"
    path.write_text("raise ValueError('thickness must be positive')\n")
    with pytest.raises(ModelError, match="raised ValueError: thickness must be positive"):
        load_model(path)


def test_model_script_without_a_face(tmp_path):
    from quadlayer_cad.cad.load import load_model

    path = tmp_path / "m.py"
    path.write_text("thickness = 2\n")
    with pytest.raises(ModelError, match="defines neither `face` nor `model\\(\\)`"):
        load_model(path)


def test_not_a_cad_object():
    with pytest.raises(GeometryError, match="type str"):
        ql.mesh_face("tire.step", size=1.0)


def test_every_catalogue_error_is_a_user_error_on_the_command_line(tmp_path, capsys):
    path = tmp_path / "square.py"
    path.write_text("import build123d as bd\nface = bd.Face(bd.Wire.make_polygon([(0,0),(5,0),(5,5),(0,5)]))\n")
    assert main(["mesh", str(path), "--size", "1"]) == EXIT_USER_ERROR
    assert "not a narrow strip" in capsys.readouterr().err


def test_a_long_wavy_strip_is_not_taken_for_a_self_intersecting_one_and_a_crossing_on_it_is_found():
    # 300,000 long, 1 wide, waves 20 long: samples spaced for a short strip's cost would be 15 apart, and their chords
    # cross where the sides do not (this was refused); the check samples finer where its chords stray from the sides
    from quadlayer_cad.core.chordal import check_simple
    from quadlayer_cad.core.curve import as_curve

    x = np.linspace(0.0, 3e5, 150_000)
    k = 2 * np.pi / 20
    centre = np.column_stack([x, 3 * np.sin(k * x)])
    normal = np.column_stack([-3 * k * np.cos(k * x), np.ones_like(x)]) / np.hypot(1.0, 3 * k * np.cos(k * x))[:, None]
    check_simple(as_curve(centre + 0.5 * normal), as_curve(centre - 0.5 * normal))
    bump = 1.5 * np.exp(-(((x - 1.5e5) / 3.0) ** 2))[:, None] * normal  # the lower side pushed through the upper, 10 long
    with pytest.raises(GeometryError, match="intersects itself"):
        check_simple(as_curve(centre + 0.5 * normal), as_curve(centre - 0.5 * normal + bump))


def test_an_edge_far_shorter_than_the_elements_that_makes_one_poor_is_warned_of_saying_where():
    """A comb drawn as rectangles whose slanted stem's corners land 0.0006 off the bar's sides (random_branches seed 62):
    the mesh is right but 0.12 there, forced by edges 0.0007 long; the user is told which and what to change."""
    bar = bd.Rectangle(40, 1.44)
    stems = [bd.Pos(x, 0) * bd.Rot(0, 0, -a) * bd.Rectangle(12, w, align=(bd.Align.MIN, bd.Align.CENTER))
             for x, w, a in ((0.0, 1.92, 81.0), (10.0, 2.29, 129.0))]
    comb = (bar + stems[0] + stems[1]).face()
    with pytest.warns(ql.QuadLayerWarning, match=r"edge from \(9.11017, 0.720572\) to \(9.1097, 0.72\) is 0.000736 long.*Line up"):
        mesh = ql.mesh_face(comb, size=0.72)
    assert mesh.quality()["min_scaled_jacobian"] < 0.5
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # a good mesh, or a poor one with no short edge at it, warns of nothing
        ql.mesh_face(STRIP, size=0.5)
        ql.mesh_face(bd.Face(bd.Wire.make_polygon([(0, 0), (20, 0), (20, 1), (0, 3)])), size=0.5)


def test_a_lip_whose_foot_corner_pokes_out_past_its_body_is_told_of_the_short_edge_and_meshes_sunk_in():
    """A V-ring's lip drawn as a rotated rectangle sunk 0.3 into its body: its foot's corner pokes out past the body's top,
    a 0.133 edge between two corners; the message said only that the corner beside it is no bend's (2026-12-25)."""
    def v_ring(sink: float) -> bd.Face:
        body = bd.Rectangle(5, 6, align=(bd.Align.MIN, bd.Align.MIN))
        lip = bd.Pos(3.5, 6 - sink) * bd.Rot(0, 0, -40) * bd.Rectangle(1.2, 9, align=(bd.Align.CENTER, bd.Align.MIN))
        return (body + lip).face()

    with pytest.raises(NotNarrowError, match=r"at \(3.14247, 6\).*it is 0.133 from the next corner, at \(3.04037, 6.08567\).*"
                       r"pokes a corner out past its side: sink it in further or trim it flush"):
        ql.mesh_face(v_ring(0.3), size=1.0)
    assert ql.mesh_face(v_ring(0.5), size=1.0).quality()["min_scaled_jacobian"] > 0.55
