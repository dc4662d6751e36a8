"""Rings: faces with one hole whose gap is narrow all round, meshed as closed strips (quadlayer_cad.core.ring)."""

from __future__ import annotations

from pathlib import Path

import build123d as bd
import numpy as np
import pytest
from helpers import coverage_problems

import quadlayer_cad as ql


def annulus():
    return bd.Circle(11.5) - bd.Circle(10)


def eccentric():
    """Walls 1 and 3 thick round the ring (ratio 3)."""
    return bd.Circle(12) - bd.Pos(1, 0) * bd.Circle(10)


def spline_walls():
    a = np.linspace(0, 2 * np.pi, 40, endpoint=False)
    wobble = 1 + 0.05 * np.sin(3 * a)
    outer = bd.Spline(*[(12 * np.cos(t) * w, 12 * np.sin(t) * w) for t, w in zip(a, wobble)], periodic=True)
    inner = bd.Spline(*[(10.5 * np.cos(t) * w, 10.5 * np.sin(t) * w) for t, w in zip(a, wobble)], periodic=True)
    return bd.Face(bd.Wire([outer])) - bd.Face(bd.Wire([inner]))


def rounded_tube():
    return bd.RectangleRounded(40, 20, 5) - bd.RectangleRounded(37, 17, 3.5)


def many_edges():
    """Wires of 8 and 6 arcs whose vertices do not face each other."""
    outer = bd.Wire([bd.CenterArc((0, 0), 12, a, 45) for a in range(0, 360, 45)])
    inner = bd.Wire([bd.CenterArc((0, 0), 10.8, a + 10, 60) for a in range(0, 360, 60)])
    return bd.Face(outer, inner_wires=[inner])  # as drawn: no boolean to merge the arcs


RINGS = {"annulus": annulus, "eccentric": eccentric, "spline_walls": spline_walls, "rounded_tube": rounded_tube, "many_edges": many_edges}


@pytest.mark.parametrize("name", sorted(RINGS))
@pytest.mark.parametrize("options", [{}, {"layers": 3}, {"width_threshold": 1.0, "max_layers": 3}, {"layers": 3, "bias": 1.4, "toward": "gamma2"}])
def test_rings_mesh_covering_both_wires(name, options):
    face = RINGS[name]()
    mesh = ql.mesh_face(face, size=1.0, **options)
    assert coverage_problems(mesh, face, corner_degrees=0.5) == []
    assert mesh.quality()["min_scaled_jacobian"] > (0.6 if "width_threshold" in options else 0.95)


def test_an_annulus_gets_columns_along_radii_and_layers_of_its_wall():
    mesh = ql.mesh_face(annulus(), size=1.5, layers=4)
    assert mesh.layers == 4 and mesh.quality()["min_scaled_jacobian"] > 0.99
    radius = np.linalg.norm(mesh.nodes, axis=1)
    assert np.allclose(np.sort(np.unique(np.round(radius, 9))), [10, 10.375, 10.75, 11.125, 11.5])
    gaps = np.linalg.norm(np.roll(mesh.stations, -1, axis=0) - mesh.stations, axis=1)  # round the axis, closing gap too
    assert gaps.max() < 1.02 * gaps.min()  # evenly round the ring: no seam where it closes


def test_a_ring_ties_its_nodes_to_its_wires_and_edges():
    face = many_edges()
    mesh = ql.mesh_face(face, size=1.0)
    edges = ql.face_edges(face)
    assert len(edges) == 14 and mesh.edge_names == tuple(f"EDGE_{k}" for k in range(14))
    radius = np.linalg.norm(mesh.nodes, axis=1)
    np.testing.assert_allclose(radius[mesh.node_sets["OUTER"]], 12, atol=1e-9)
    np.testing.assert_allclose(radius[mesh.node_sets["INNER"]], 10.8, atol=1e-9)
    tagged = np.concatenate([mesh.node_sets[f"EDGE_{k}"] for k in range(14)])
    assert set(tagged) == set(np.flatnonzero(mesh.node_edge >= 0))  # every boundary node in its edge's set
    for k, topods in enumerate(edges):
        edge = bd.Edge(topods)
        off = [edge.distance_to(bd.Vector(x, y)) for x, y in mesh.nodes[mesh.node_sets[f"EDGE_{k}"]]]
        assert max(off, default=0.0) < 1e-9


def test_faces_with_holes_that_are_not_narrow_rings_are_refused_saying_why():
    with pytest.raises(ql.NotNarrowError, match="not a narrow ring"):
        ql.mesh_face(bd.Circle(30) - bd.Circle(5), size=1.0)
    with pytest.raises(ql.NotNarrowError, match="2 hole"):
        ql.mesh_face(bd.Rectangle(60, 20) - bd.Pos(-15, 0) * bd.Circle(3) - bd.Pos(15, 0) * bd.Circle(3), size=1.0)
    with pytest.raises(ql.OptionError, match="a face with holes has none"):
        ql.mesh_face(annulus(), size=1.0, ends=(0, 1))


def test_the_stations_follow_the_size_field_all_round_with_no_bubble_pinned_where_the_ring_closes():
    size = ql.FromPoints({(11, 0): 0.6, (-11, 0): 1.6})  # the short elements where the wires' vertices are
    mesh = ql.mesh_face(annulus(), size=size)
    x = mesh.stations
    gaps = np.linalg.norm(np.roll(x, -1, axis=0) - x, axis=1)
    asked = size.checked_lengths(ql.Stations(0.5 * (x + np.roll(x, -1, axis=0)), np.ones(len(x)), np.zeros(len(x))))
    assert np.abs(gaps / asked - 1).max() < 0.15  # the closing gap too


def test_offset_curves_are_meshed_on_their_exact_geometry():
    """``offset`` and ``offset_2d`` of splines make offset-curve edges, which have no exact B-spline: they are
    approximated to a hundredth of the model tolerance, so every node still lies on its CAD edge."""
    bulb = bd.Ellipse(7, 5)
    ring = bulb - bd.offset(bulb, -1.2)  # a bulb of constant wall
    with bd.BuildSketch() as cross:
        bd.Rectangle(40, 10)
        bd.Rectangle(20, 20)
        bd.fillet(cross.vertices(), 2.0)
    coating = bd.offset(cross.sketch, 1.0) - cross.sketch  # a coating of constant thickness round a profile
    strip = bd.Face(bd.Wire([bd.Spline((0, 0), (10, 3), (20, -2), (30, 1))]).offset_2d(0.75, side=bd.Side.BOTH))
    for face in (ring, strip):
        assert "OFFSET" in {bd.Edge(e).geom_type.name for e in ql.face_edges(face)}
    for face in (ring, coating, strip):  # (the coating's offset of lines and arcs is lines and arcs)
        mesh = ql.mesh_face(face, size=1.0)
        assert coverage_problems(mesh, face, corner_degrees=0.5) == [] and mesh.quality()["min_scaled_jacobian"] > 0.9


@pytest.mark.parametrize("layers", [1, 2])
def test_a_coated_tube_meshes_as_one_stack_of_rings_each_ply_whole(layers):
    from dataclasses import replace

    from helpers import exact_face_area, mesh_area

    tube, coating, liner = annulus(), bd.Circle(12) - bd.Circle(11.5), bd.Circle(10) - bd.Circle(9.7)
    faces = [coating, liner, tube]  # in any order
    mesh = ql.mesh_faces(faces, size=1.0, layers=layers, names=["COAT", "LINER", "TUBE"])  # each ply guarded
    assert mesh.face_names == ("COAT", "TUBE", "LINER") and mesh.layers == 3 * layers  # from the outside in
    assert mesh.quality()["min_scaled_jacobian"] > 0.99
    for name, face in zip(("COAT", "LINER", "TUBE"), faces):
        ply = mesh.element_face == mesh.face_names.index(name)
        part = replace(mesh, quads=mesh.quads[ply], element_face=mesh.element_face[ply], element_column=mesh.element_column[ply],
                       element_layer=mesh.element_layer[ply])
        assert mesh_area(part) == pytest.approx(exact_face_area(face), rel=2e-3)  # chords of circles at d = 1
        assert coverage_problems(part, face, corner_degrees=0.5) == []
    shared = set(mesh.node_sets["TUBE_EDGE_1"]) & set(mesh.node_sets["LINER_EDGE_0"])  # the interface at r = 10
    assert len(shared) == len(mesh.node_sets["TUBE_EDGE_1"]) > 0


def test_the_command_line_meshes_a_tube_with_node_sets_per_wire(tmp_path):
    from helpers import ROOT

    from quadlayer_cad.cli.main import EXIT_OK, main

    out = tmp_path / "tube.inp"
    assert main(["mesh", str(ROOT / "models" / "tube.py"), "--size", "1.5", "--layers", "2", "-o", str(out)]) == EXIT_OK
    text = out.read_text()
    assert "NSET=OUTER" in text and "NSET=INNER" in text and text.count("*ELEMENT") == 1


def test_size_fields_and_grading_work_round_a_ring():
    face = eccentric()  # walls 1 to 3
    aspect = ql.mesh_face(face, size=ql.UniformAspect(1.0))  # elements as long as the wall is thick
    lengths = aspect.element_lengths()
    assert lengths.max() > 2 * lengths.min()
    sharp = ql.FromPoints({(12, 0): 0.3, (-12, 0): 3.0})
    graded = ql.mesh_face(face, size=sharp, grading=1.1)
    gaps = np.linalg.norm(np.roll(graded.stations, -1, axis=0) - graded.stations, axis=1)
    ratio = gaps / np.roll(gaps, 1)
    assert np.maximum(ratio, 1 / ratio).max() < 1.25  # neighbours within the grading (and the bubbles' settling)
    for mesh in (aspect, graded):
        assert coverage_problems(mesh, face, corner_degrees=0.5) == []


@pytest.mark.parametrize("layers", [1, 3])
def test_rings_with_sharp_corners_are_opened_by_one_cut_and_meshed_with_corner_blocks(layers):
    square = bd.Rectangle(30, 20) - bd.Rectangle(28, 18)  # a square tube drawn as two rectangles
    coating = bd.offset(bd.Rectangle(30, 10), 1.0) - bd.Rectangle(30, 10)  # round outside, sharp inside
    for face, quality in ((square, 0.999), (coating, 0.6)):
        mesh = ql.mesh_face(face, size=1.0, layers=layers)
        assert coverage_problems(mesh, face, corner_degrees=0.5) == []
        assert mesh.quality()["min_scaled_jacobian"] > quality and mesh.layers == layers
        assert "PI1" not in mesh.node_sets and len(mesh.node_sets["OUTER"]) and len(mesh.node_sets["INNER"])


def test_a_coating_of_constant_thickness_round_the_hat_profile_meshes_as_a_ring():
    from helpers import load_model

    hat = load_model("hat")["face"]
    coating = bd.offset(hat, 0.5) - hat  # round outside the hat's sharp end corners, sharp inside them
    mesh = ql.mesh_face(coating, size=1.0, layers=2)
    assert coverage_problems(mesh, coating, corner_degrees=0.5) == []
    assert mesh.quality()["min_scaled_jacobian"] > 0.8 and mesh.layers == 2


def test_random_rings_are_meshed_right():
    """Wavy rings of spline wires, 5 to 30 across, walls 5 % to 25 % of that, bores off centre, 1 to 3 layers:
    each meshed right by the independent judge (none is refused: they are narrow all round)."""
    rng = np.random.default_rng(11)
    a = np.linspace(0, 2 * np.pi, 48, endpoint=False)
    for _ in range(12):
        radius, lobes, amplitude, phase = rng.uniform(5, 30), int(rng.integers(2, 6)), rng.uniform(0, 0.15), rng.uniform(0, 6.3)
        wall = rng.uniform(0.05, 0.25) * radius
        off = rng.uniform(0, 0.3) * wall
        r = radius * (1 + amplitude * np.sin(lobes * a + phase))
        outer = bd.Spline(*[(x * np.cos(t), x * np.sin(t)) for x, t in zip(r, a)], periodic=True)
        inner = bd.Spline(*[((x - wall) * np.cos(t) + off, (x - wall) * np.sin(t)) for x, t in zip(r, a)], periodic=True)
        face = bd.Face(bd.Wire([outer]), inner_wires=[bd.Wire([inner])])
        mesh = ql.mesh_face(face, size=float(rng.uniform(0.5, 2) * wall), layers=int(rng.integers(1, 4)))
        assert coverage_problems(mesh, face, corner_degrees=0.5) == []
        assert mesh.quality()["min_scaled_jacobian"] > 0.8


def test_rings_and_bent_profiles_drawn_on_other_planes_mesh_in_their_own_plane():
    tube = bd.Plane.XZ * annulus()
    bracket = bd.Plane.YZ * bd.Face(bd.Wire.make_polygon([(0, 0), (30, 0), (30, 20), (28, 20), (28, 2), (0, 2)]))
    for face in (tube, bracket):
        mesh = ql.mesh_face(face, size=1.5, layers=2)
        assert mesh.frame is not None and coverage_problems(mesh, face, corner_degrees=0.5) == []
        points = mesh.model_points()
        normal = np.cross(mesh.frame[1], mesh.frame[2])
        assert np.abs((points - mesh.frame[0]) @ normal).max() < 1e-9  # the nodes in the face's plane


@pytest.mark.parametrize("layers", [1, 3])
def test_a_tube_wall_of_concentric_circles_gets_radial_columns_at_even_angles_in_closed_form(layers):
    import runpy

    model = runpy.run_path(str(Path(__file__).resolve().parents[1] / "models" / "tube.py"))["model"]
    mesh = ql.mesh_face(model(), size=1.5, layers=layers)
    general = ql.mesh_face(model(), size=lambda p: np.full(len(p), 1.5), layers=layers)  # a callable size: the bubbles' way
    assert len(mesh.quads) == len(general.quads)
    assert mesh.quality()["min_scaled_jacobian"] >= general.quality()["min_scaled_jacobian"] - 1e-9
    angles = np.arctan2(mesh.nodes[:, 1], mesh.nodes[:, 0])
    for column in np.unique(mesh.node_column[mesh.node_column >= 0]):
        assert np.ptp(np.unwrap(angles[mesh.node_column == column])) < 1e-9  # radial
    outer = mesh.node_sets["OUTER"]
    np.testing.assert_allclose(np.linalg.norm(mesh.nodes[outer], axis=1), 11.5, rtol=1e-12)
    step = np.diff(np.sort(np.mod(angles[outer], 2 * np.pi)))
    np.testing.assert_allclose(step, 2 * np.pi / len(outer), rtol=1e-9)
    with pytest.raises(ql.NotNarrowError, match="not a narrow ring"):  # concentric but wide: refused, not meshed in closed form
        ql.mesh_face(model(inner_radius=1.0, wall=9.0), size=1.0)


@pytest.mark.parametrize(("name", "most"), [("tube", 60.0), ("half_ring", 60.0), ("ellipse_ring", 62.0)])
def test_a_ring_or_sector_far_shorter_than_the_element_length_gets_a_column_every_60_degrees(name, most):
    """Asked for elements longer than the ring: no column turns by more than 60° (a tube took 3 columns of 120°, 0.5; an
    elliptical ring was refused, its columns crossing; a half ring's one column was degenerate, refused)."""
    ring = bd.Circle(5) - bd.Circle(4)
    face = {"tube": ring.face(), "ellipse_ring": (bd.Ellipse(6, 4) - bd.Ellipse(5, 3)).face(),
            "half_ring": (ring - bd.Pos(0, -5) * bd.Rectangle(12, 10)).face()}[name]
    mesh = ql.mesh_face(face, size=40.0)
    assert coverage_problems(mesh, face, corner_degrees=0.5) == []
    assert mesh.quality()["min_scaled_jacobian"] > 0.85
    centre = np.zeros(2)
    angles = np.degrees(np.arctan2(*(mesh.nodes[mesh.quads] - centre).transpose(2, 0, 1)[::-1]))  # (M, 4)
    spread = np.ptp(np.unwrap(np.radians(angles), axis=1), axis=1)
    assert np.degrees(spread).max() <= most + 1e-6  # (round a circle the angle at its centre is how far its axis turns)
