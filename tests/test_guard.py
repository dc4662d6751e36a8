"""Never a wrong mesh: every mesh is checked against its face before the library returns it.

Faces drawn the everyday way that the method cannot mesh yet are refused by their shape, naming
the place; faces it meshes are judged here without the library's tie-back (helpers.coverage_problems);
and the guard itself must trip on broken meshes.
"""

import re
from dataclasses import replace

import numpy as np
import pytest
from helpers import MODEL_NAMES, coverage_problems, exact_face_area, load_model
from user_shapes import MESHES, SHARP, cross, hat_sharp, i_beam, round_cap, sharp_v_grooved_strip, t_joint, z_purlin, z_sharp

import quadlayer_cad as ql
from quadlayer_cad.cad.face import face_sides
from quadlayer_cad.cad.occ import edge_loop
from quadlayer_cad.core.guard import check_mesh
from quadlayer_cad.core.sides import StripSides, find_ends


def _place(message: str) -> np.ndarray:
    """The first point (x, y) a message names."""
    x, y = re.search(r"\(([-\d.e+]+), ([-\d.e+]+)\)", message).groups()
    return np.array([float(x), float(y)])


@pytest.mark.parametrize("name", sorted(SHARP))
def test_sharp_bends_inside_a_long_side_are_refused_saying_where_and_what_works(name):
    with pytest.raises(ql.NotNarrowError, match=r"a long side has a sharp corner: it turns by .*° at once at \(.*\).* round this corner") as caught:
        ql.mesh_face(SHARP[name](), size=1.0)
    assert not isinstance(caught.value, ql.BranchingError)


def test_a_corner_that_is_no_bend_is_refused_saying_where_and_which_ends_were_taken():
    with pytest.raises(ql.NotNarrowError) as caught:
        ql.mesh_face(sharp_v_grooved_strip(), size=1.0)
    place = _place(str(caught.value))
    assert abs(place[0]) < 1e-9 and abs(place[1] - 0.2) < 1e-9  # the groove's root
    assert "The short ends were taken to be EDGE_" in str(caught.value) and "ends=(i, j)" in str(caught.value)


@pytest.mark.parametrize("name", sorted(MESHES))
@pytest.mark.parametrize("layers", [1, 4])
def test_faces_users_draw_mesh_covering_the_face_and_keeping_its_corners(name, layers):
    face = MESHES[name]()
    mesh = ql.mesh_face(face, size=1.0, layers=layers)
    assert coverage_problems(mesh, face) == []


def test_the_advice_for_a_sharp_bend_works_when_followed():
    from user_shapes import l_bracket_filleted

    face = l_bracket_filleted()
    mesh = ql.mesh_face(face, size=1.0)
    assert coverage_problems(mesh, face) == [] and mesh.quality()["min_scaled_jacobian"] > 0.9


@pytest.mark.parametrize("layers", [2, 3, 4, 5])
def test_a_round_cap_with_layers_has_its_nodes_spread_along_the_arc_and_good_elements(layers):
    mesh = ql.mesh_face(round_cap(), size=1.0, layers=layers)
    assert coverage_problems(mesh, round_cap()) == []
    sides = np.concatenate([mesh.node_sets["GAMMA1"], mesh.node_sets["GAMMA2"]])
    for name in ("PI1", "PI2"):
        ids = mesh.node_sets[name]
        corners = mesh.nodes[np.intersect1d(ids, sides)]
        assert len(corners) == 2 and len(ids) >= layers + 1
        centre = corners.mean(axis=0)
        np.testing.assert_allclose(np.linalg.norm(mesh.nodes[ids] - centre, axis=1), 1.0, rtol=1e-12)  # on the cap
        d, d0 = mesh.nodes[ids] - centre, corners[0] - centre
        angle = np.sort(np.abs(np.arctan2(d0[0] * d[:, 1] - d0[1] * d[:, 0], d @ d0)))  # from one corner, 0 to π
        gaps = np.diff(angle)
        assert angle[-1] == pytest.approx(np.pi) and gaps.max() < 2.5 * gaps.min()  # not piled on the corners
    assert mesh.quality()["min_scaled_jacobian"] > (0.86 if layers in (2, 3) else 0.8)  # 2 and 3: the polar cap


@pytest.mark.parametrize("fillet, layers_at_the_end, worst", [(None, 3, 0.86), (0.9, 3, 0.84), (0.6, 2, 0.82), (0.2, 2, 0.89)])
def test_a_deep_cap_at_two_layers_is_meshed_at_three_and_a_shallow_one_at_two(fillet, layers_at_the_end, worst):
    """Two quarter blocks of a half circle can be no better than 0.707 (a rim node between two 45° spans has 135°): at two
    layers a half-round end (fillet None) or one nearly so steps to three layers before it, and the polar cap takes it
    (0.866). A flatter end with fillets keeps its two quarters, the better there (depth 0.6: 0.824 against 0.735), each
    quarter's rim node in its fillet's middle: with small fillets (depth 0.2) it was in the flat's, and the quarters
    were slivers (0.412, now 0.898)."""
    import build123d as bd

    from quadlayer_cad.core.caps import cap_depth

    if fillet is None:
        face = round_cap()
    else:
        with bd.BuildSketch() as sketch:
            bd.Rectangle(30, 2)
            bd.fillet(sketch.vertices(), fillet)
        face = sketch.sketch.faces()[0]
    depth = cap_depth(face_sides(face), 2)
    assert depth == pytest.approx(1.0 if fillet is None else fillet, abs=1e-6)
    mesh = ql.mesh_face(face, size=1.0, layers=2)
    assert coverage_problems(mesh, face) == [] and mesh.quality()["min_scaled_jacobian"] > worst
    for end in ("PI1", "PI2"):  # the cap's own nodes, and the column before it: one more layer
        column = np.flatnonzero((mesh.node_column == (0 if end == "PI1" else mesh.node_column.max())))
        assert len(column) == layers_at_the_end + 1


@pytest.mark.parametrize("layers", [3, 4])
def test_small_fillets_at_a_strips_end_leave_no_sliver_at_three_or_four_layers(layers):
    """Ends rounded by fillets of 0.1 on a 2-wide strip (depth 0.1, under SHALLOW_CAP): the quarters' rim nodes by
    turn sit in the fillets' middles (0.60 and 0.75 at size 1 before, 0.39 and 0.52 at size 0.5)."""
    import build123d as bd

    with bd.BuildSketch() as sketch:
        bd.Rectangle(30, 2)
        bd.fillet(sketch.vertices(), 0.1)
    face = sketch.sketch.faces()[0]
    for size in (1.0, 0.5):
        mesh = ql.mesh_face(face, size=size, layers=layers)
        assert coverage_problems(mesh, face) == [] and mesh.quality()["min_scaled_jacobian"] > 0.78


@pytest.mark.parametrize("radius, layers, size, before, bound", [(0.3, 3, 1.0, 0.49, 0.78), (0.3, 3, 0.5, 0.49, 0.73),
                                                                  (0.35, 3, 1.0, 0.56, 0.80), (0.2, 4, 0.5, 0.64, 0.75),
                                                                  (0.75, 5, 0.4, 0.78, 0.82)])
def test_a_cap_is_chosen_by_how_its_elements_fare_once_smoothed(radius, layers, size, before, bound):
    """A 2-wide strip whose ends are rounded by fillets: of a cap's quarters (halfway, by turn) and polar caps, the
    one whose elements are the best once the mesh is smoothed is kept, not the best as first placed (the worst
    element was ``before``, and the polar caps at five layers were passed over)."""
    import build123d as bd

    with bd.BuildSketch() as sketch:
        bd.Rectangle(20, 2)
        bd.fillet(sketch.vertices(), radius)
    face = sketch.sketch.faces()[0]
    mesh = ql.mesh_face(face, size=size, layers=layers)
    assert coverage_problems(mesh, face) == [] and mesh.quality()["min_scaled_jacobian"] > bound > before


@pytest.mark.parametrize("make, ends", [(z_sharp, (0, 4)), (z_purlin, (0, 6)), (hat_sharp, (0, 6))])
def test_round_caps_are_found_as_the_ends_not_bends(make, ends):
    assert find_ends(edge_loop(ql.face_edges(make()))) == ((ends[0], 1), (ends[1], 1))


def test_a_polyline_strip_with_a_sharp_corner_meshes_with_its_corners_as_nodes_and_a_sampled_curve_too():
    outer = np.array([[0, 0], [30, 0], [30, 20.0]])
    inner = np.array([[0, 2], [28, 2], [28, 20.0]])
    mesh = ql.mesh_strip(inner, outer, size=1.0)
    for corner in ((28, 2), (30, 0)):
        assert np.linalg.norm(mesh.nodes - corner, axis=1).min() < 1e-12
    assert mesh.quality()["min_scaled_jacobian"] > 0.999
    x = np.linspace(0, 30, 300)
    mesh = ql.mesh_strip(np.column_stack([x, np.sin(x / 3) + 1]), np.column_stack([x, np.sin(x / 3)]), size=1.0)
    assert mesh.quality()["min_scaled_jacobian"] > 0.8


def test_polyline_kinks_are_turns_of_their_own():
    x = np.linspace(0, 10, 101)
    smooth = ql.PolylineCurve(np.column_stack([x, 0.5 * x**2]))  # turns a few degrees at every vertex
    assert len(smooth.kinks(5.0)[0]) == 0
    bent = ql.PolylineCurve(np.concatenate([np.column_stack([x, 0 * x]), np.column_stack([10 + 0 * x[1:], x[1:]])]))
    s, turn = bent.kinks(5.0)
    np.testing.assert_allclose(turn, [90.0])
    np.testing.assert_allclose(bent.point(s), [[10.0, 0.0]])
    s, turn = bent.reversed().kinks(5.0)
    np.testing.assert_allclose(turn, [-90.0])


def test_the_cli_refuses_a_sharp_v_grooved_strip_step_file_and_writes_nothing(tmp_path, capsys):
    import build123d as bd

    from quadlayer_cad.cli.main import EXIT_USER_ERROR, main

    step, out = tmp_path / "grooved.step", tmp_path / "grooved.inp"
    bd.export_step(sharp_v_grooved_strip(), str(step))
    assert main(["mesh", str(step), "--size", "0.5", "-o", str(out)]) == EXIT_USER_ERROR
    assert "a long side has a sharp corner" in capsys.readouterr().err
    assert not out.exists()


@pytest.mark.parametrize("name", MODEL_NAMES)
def test_the_area_the_guard_compares_with_is_the_cad_kernels(name):
    from quadlayer_cad.cad.face import ring_sides, to_topods_face
    from quadlayer_cad.cad.occ import hole_count

    face = load_model(name)["face"]
    if hole_count(to_topods_face(face)):  # a ring: the outer wire's area and the hole's (< 0)
        area = sum(b.area for b in ring_sides(face).boundaries())
    else:
        try:
            area = face_sides(face).boundary().area
        except ql.NotNarrowError:  # a face that branches (the spiral wheel): no strip's sides, the loop the guard has
            from quadlayer_cad.cad.face import edge_loop, face_in_plane, wire_edges_of
            from quadlayer_cad.core.boundary import FaceBoundary

            curves = edge_loop(wire_edges_of(face_in_plane(to_topods_face(face))[0])[0])
            area = FaceBoundary.from_loop(curves, list(range(len(curves)))).area
    assert area == pytest.approx(exact_face_area(face), rel=1e-9)


@pytest.mark.parametrize("name", sorted(MESHES))
def test_the_area_of_user_faces_is_the_cad_kernels(name):
    face = MESHES[name]()
    assert face_sides(face).boundary().area == pytest.approx(exact_face_area(face), rel=1e-9)


# the guard itself must be able to fail -------------------------------------------------------


def _meshed(layers: int = 1):
    """A correct mesh of the hat model and the boundary of its face."""
    face = load_model("hat")["face"]
    mesh = ql.mesh_face(face, size=load_model("hat")["MIN_WIDTH"], layers=layers)
    return mesh, face_sides(face).boundary()


def _check(mesh, boundary, nodes=None, quads=None, node_edge=None, node_parameter=None):
    check_mesh(
        mesh.nodes if nodes is None else nodes, mesh.quads if quads is None else quads,
        mesh.node_edge if node_edge is None else node_edge,
        mesh.node_parameter if node_parameter is None else node_parameter, boundary, mesh.edge_names,
    )


def test_the_guard_passes_a_correct_mesh():
    for layers in (1, 3):
        mesh, boundary = _meshed(layers)
        _check(mesh, boundary)


def test_the_guard_trips_when_a_column_is_removed():
    mesh, boundary = _meshed()
    with pytest.raises(ql.MeshCheckError, match=r"the mesh leaves out part of the face near \("):
        _check(mesh, boundary, quads=np.delete(mesh.quads, len(mesh.quads) // 2, axis=0))


def test_the_guard_trips_when_an_inner_element_is_removed():
    mesh, boundary = _meshed(layers=3)
    inner = int(np.flatnonzero((mesh.node_edge[mesh.quads] < 0).all(axis=1))[0])
    with pytest.raises(ql.MeshCheckError, match="a hole or a hanging node"):
        _check(mesh, boundary, quads=np.delete(mesh.quads, inner, axis=0))


def test_the_guard_trips_on_a_hanging_node():
    mesh, boundary = _meshed()
    j = len(mesh.quads) // 2
    a, b, c, d = mesh.quads[j]
    nodes = np.concatenate([mesh.nodes, [0.5 * (mesh.nodes[a] + mesh.nodes[d]), 0.5 * (mesh.nodes[b] + mesh.nodes[c])]])
    e, f = len(mesh.nodes), len(mesh.nodes) + 1  # a quad cut in two along its length: E, F hang on its neighbours
    quads = np.concatenate([np.delete(mesh.quads, j, axis=0), [[a, b, f, e], [e, f, c, d]]])
    with pytest.raises(ql.MeshCheckError, match="a hole or a hanging node"):
        _check(mesh, boundary, nodes=nodes, quads=quads, node_edge=np.concatenate([mesh.node_edge, [-1, -1]]),
               node_parameter=np.concatenate([mesh.node_parameter, [np.nan, np.nan]]))


def test_the_guard_trips_when_a_corner_node_is_moved_off_its_vertex():
    mesh, boundary = _meshed()
    corner = int(mesh.node_sets["PI1"][0])
    k = int(np.flatnonzero(boundary.edges == mesh.node_edge[corner])[0])
    t0, t1 = boundary.native[k]
    t = mesh.node_parameter[corner] + 0.05 * (t1 - t0) * (1 if mesh.node_parameter[corner] == t0 else -1)
    nodes, parameter = mesh.nodes.copy(), mesh.node_parameter.copy()
    nodes[corner], parameter[corner] = boundary.native_points(np.array([k]), np.array([t]))[0], t
    with pytest.raises(ql.MeshCheckError, match=r"cuts off the corner of the face at \("):
        _check(mesh, boundary, nodes=nodes, node_parameter=parameter)


def test_the_guard_trips_when_a_boundary_node_is_moved_off_its_edge():
    mesh, boundary = _meshed()
    node = int(mesh.node_sets["GAMMA1"][len(mesh.node_sets["GAMMA1"]) // 2])
    nodes = mesh.nodes.copy()
    nodes[node] += [0.0, 1e-6]
    with pytest.raises(ql.MeshCheckError, match="is off its edge"):
        _check(mesh, boundary, nodes=nodes)


def test_the_guard_trips_when_a_node_is_tied_to_another_face_or_outside_its_edge():
    mesh, boundary = _meshed()
    node = int(mesh.node_sets["GAMMA1"][3])
    edge, parameter = mesh.node_edge.copy(), mesh.node_parameter.copy()
    edge[node] = 99
    with pytest.raises(ql.MeshCheckError, match="not an edge of this face"):
        _check(mesh, boundary, node_edge=edge)
    parameter[node] = np.nan
    with pytest.raises(ql.MeshCheckError, match="outside the edge's range"):
        _check(mesh, boundary, node_parameter=parameter)


def _straight_two_layers():
    """A straight strip meshed in two layers, and its boundary."""
    x = np.linspace(0.0, 10.0, 11)
    gamma1, gamma2 = np.column_stack([x, np.full(11, 1.0)]), np.column_stack([x, np.zeros(11)])
    return ql.mesh_strip(gamma1, gamma2, size=1.0, layers=2), StripSides.from_curves(gamma1, gamma2).boundary()


def test_the_guard_trips_on_an_inverted_element():
    mesh, boundary = _straight_two_layers()
    middle = int(np.flatnonzero(mesh.node_edge < 0)[4])
    nodes = mesh.nodes.copy()
    nodes[middle] += [1.5, 0.0]  # past its neighbour: the elements on one side turn inside out
    with pytest.raises(ql.InvertedElementError, match="inverted"):
        _check(mesh, boundary, nodes=nodes)


def test_the_guard_trips_on_a_nearly_degenerate_element():
    from quadlayer_cad.core.quality import scaled_jacobian

    mesh, boundary = _straight_two_layers()
    a, b, c, _ = mesh.quads[8]  # (N1, M, M', N1'): M inside, between N1 on Γ1 and M' further along
    nodes = mesh.nodes.copy()
    nodes[b] = 0.5 * (nodes[a] + nodes[c]) + [0.0, -0.01]  # M nearly on the line N1 M': a corner of nearly 180°
    assert 0 < scaled_jacobian(nodes, mesh.quads).min() < 0.05
    with pytest.raises(ql.InvertedElementError, match="nearly degenerate"):
        _check(mesh, boundary, nodes=nodes)


def test_the_guard_trips_on_an_element_tapered_into_a_triangle_whose_corners_look_fine():
    from quadlayer_cad.core.quality import opposite_edge_ratio, scaled_jacobian

    mesh, boundary = _straight_two_layers()
    inside = np.flatnonzero(mesh.node_edge < 0)  # the middle row, along the strip
    middle = inside[np.argsort(mesh.nodes[inside, 0])]
    nodes = mesh.nodes.copy()
    nodes[middle[4]] = nodes[middle[5]] - [1e-4, 0.0]  # an edge 1e-4 long, the edge opposite about 1
    assert scaled_jacobian(nodes, mesh.quads).min() > 0.05  # what the corner Jacobians see
    assert opposite_edge_ratio(nodes, mesh.quads).min() < 1e-3
    with pytest.raises(ql.InvertedElementError, match="tapered into triangles"):
        _check(mesh, boundary, nodes=nodes)


def test_the_guard_trips_when_the_area_is_not_the_faces():
    mesh, boundary = _meshed()
    with pytest.raises(ql.MeshCheckError, match="area"):
        _check(mesh, replace(boundary, area=boundary.area * (1 + 1e-5)))


def test_a_stack_ply_is_checked_against_its_own_face(monkeypatch):
    import quadlayer_cad.core.laminate as laminate

    faces = load_model("laminate")["faces"]
    ql.mesh_faces(faces, size=2.0, layers=2)  # a correct stack passes every ply's check
    place = laminate.place_end_nodes

    def misplaced(sides, end, ids, nodes, node_edge, node_parameter):
        placed = place(sides, end, ids, nodes, node_edge, node_parameter)
        nodes[ids[1]] += [1e-6, 1e-6]  # one end node of each ply off its CAD edge
        return placed

    monkeypatch.setattr(laminate, "place_end_nodes", misplaced)
    with pytest.raises(ql.MeshCheckError, match="is off its edge"):
        ql.mesh_faces(faces, size=2.0, layers=2)


def test_the_advice_to_use_a_larger_size_names_one_that_works():
    from quadlayer_cad.cad.profiles import bent_strip

    face = bent_strip(np.array([(0, 0), (10, 0), (3, 6)], float), 0.53, 1.0)  # inner bend radius 0.03: longer than 0.05
    with pytest.raises(ql.InvertedElementError, match=r"use a larger size: size=[\d.]+ meshes this face") as caught:
        ql.mesh_face(face, size=0.05)
    assert "The short ends were taken to be" in str(caught.value)
    larger = float(re.search(r"size=([\d.]+) meshes", str(caught.value)).group(1))
    assert coverage_problems(ql.mesh_face(face, size=larger), face) == []


def test_a_curve_drawn_as_a_polygon_is_refused_and_drawn_as_a_spline_it_meshes():
    import build123d as bd
    from user_shapes import polyline_sine

    with pytest.raises(ql.NotNarrowError, match="draw it as a spline"):
        ql.mesh_face(polyline_sine(), size=1.0)
    x = np.linspace(0, 30, 61)
    top, bottom = bd.Spline(*[(a, np.sin(a / 4) + 1) for a in x]), bd.Spline(*[(a, np.sin(a / 4)) for a in x[::-1]])
    face = bd.Face(bd.Wire([top, bd.Line((30, np.sin(7.5) + 1), (30, np.sin(7.5))), bottom, bd.Line((0, 0), (0, 1))]))
    assert coverage_problems(ql.mesh_face(face, size=1.0), face) == []


@pytest.mark.parametrize("make, ends", [
    ("split_end", ((1, 2), (4, 1))),  # the two collinear halves are one end
    ("quarter_caps", ((1, 2), (4, 1))),  # the two quarter arcs are one cap
    ("chamfered_end", ((1, 3), (5, 1))),  # chamfer, cut, chamfer
])
def test_ends_of_several_edges_are_found(make, ends):
    import user_shapes

    assert find_ends(edge_loop(ql.face_edges(getattr(user_shapes, make)()))) == ends


def test_an_end_of_several_edges_gets_nodes_along_it_and_in_its_node_sets():
    from user_shapes import quarter_caps

    face = quarter_caps()
    mesh = ql.mesh_face(face, size=1.0, layers=4)
    assert coverage_problems(mesh, face) == [] and mesh.quality()["min_scaled_jacobian"] > 0.38
    cap = mesh.nodes[np.concatenate([mesh.node_sets["EDGE_1"], mesh.node_sets["EDGE_2"]])]
    np.testing.assert_allclose(np.linalg.norm(cap - (30, 1), axis=1), 1.0, rtol=1e-12)  # on the cap
    assert len(np.unique(cap, axis=0)) == 5  # 4 layers: 5 nodes on the cap, the middle one in both quarters' sets


def test_a_chamfered_end_needs_a_node_at_each_of_its_corners():
    from user_shapes import chamfered_end

    face = chamfered_end()
    with pytest.raises(ql.OptionError, match=r"has 2 corner\(s\) inside it .* \(use layers=3\)"):
        ql.mesh_face(face, size=1.0)
    mesh = ql.mesh_face(face, size=1.0, layers=3)  # the advice, followed
    assert coverage_problems(mesh, face) == [] and mesh.quality()["min_scaled_jacobian"] > 0.7


def test_ends_given_as_groups_of_edges():
    from user_shapes import split_end

    face = split_end()
    found = ql.mesh_face(face, size=1.0)
    given = ql.mesh_face(face, size=1.0, ends=((1, 2), 4))
    assert (found.nodes == given.nodes).all()
    with pytest.raises(ql.OptionError, match="consecutive edges"):
        ql.mesh_face(face, size=1.0, ends=((0, 2), 4))


def _annulus_mesh(n: int = 48):
    """A structured mesh of the ring between polygons of radius 1 and 2 (n sides each), with its boundaries:
    nodes, quads, node_edge, node_parameter, outer and hole."""
    from quadlayer_cad.core.boundary import FaceBoundary

    angle = np.linspace(0.0, 2 * np.pi, n + 1)
    circle = np.column_stack([np.cos(angle), np.sin(angle)])
    outer, inner = ql.PolylineCurve(2 * circle), ql.PolylineCurve(circle)
    s = np.linspace(0.0, 1.0, n + 1)[:-1]
    nodes = np.concatenate([outer.point(s), inner.point(s)])
    i = np.arange(n)
    quads = np.column_stack([n + i, i, (i + 1) % n, n + (i + 1) % n])  # counter-clockwise
    node_edge = np.repeat([0, 1], n)
    node_parameter = np.concatenate([s, s])
    return nodes, quads, node_edge, node_parameter, FaceBoundary.from_loop([outer], [0]), FaceBoundary.from_loop([inner], [1], hole=True)


def test_the_guard_checks_a_face_with_a_hole_loop_by_loop():
    nodes, quads, node_edge, node_parameter, outer, hole = _annulus_mesh()
    assert hole.area < 0 and outer.area > 0
    from quadlayer_cad.core.quality import signed_area

    assert signed_area(nodes, quads).min() > 0
    check_mesh(nodes, quads, node_edge, node_parameter, outer, ("OUTER", "INNER"), holes=[hole])
    with pytest.raises(ql.MeshCheckError, match="tied to INNER, which is not an edge of this face"):
        check_mesh(nodes, quads, node_edge, node_parameter, outer, ("OUTER", "INNER"))  # the hole not given
    with pytest.raises(ql.MeshCheckError, match=r"touches itself at \(1, 0\)"):  # an element missing: the ring is cut
        check_mesh(nodes, quads[1:], node_edge, node_parameter, outer, ("OUTER", "INNER"), holes=[hole])
    from quadlayer_cad.core.boundary import FaceBoundary

    smaller = FaceBoundary.from_loop(list(hole.curves), hole.edges, area=0.99 * hole.area, hole=True)  # another face's hole
    with pytest.raises(ql.MeshCheckError, match="the mesh's area with the chord areas added is"):
        check_mesh(nodes, quads, node_edge, node_parameter, outer, ("OUTER", "INNER"), holes=[smaller])
    moved = node_parameter.copy()
    moved[1] += 0.5 / 48  # a node off its tagged place on the outer polygon
    with pytest.raises(ql.MeshCheckError, match="off its edge"):
        check_mesh(nodes, quads, node_edge, moved, outer, ("OUTER", "INNER"), holes=[hole])


@pytest.mark.parametrize("make, branch_points, arms", [(t_joint, 1, 3), (i_beam, 2, 5), (z_sharp, 0, 1), (cross, 2, 5)])
def test_the_axis_graph_of_a_face_finds_its_branch_points_and_arms(make, branch_points, arms):
    graph = ql.axis_graph(make(), spacing=0.3)
    assert len(graph.branch_points) == branch_points and len(graph.arms) == arms
    assert len(graph.tips) == arms + 1 - branch_points if branch_points else len(graph.tips) == 2
    for arm, (a, b) in zip(graph.arms, graph.arm_nodes):  # each arm runs between two of the graph's nodes
        nodes = np.concatenate([graph.branch_points, graph.tips])
        np.testing.assert_allclose(arm[[0, -1]], nodes[[a, b]])


def test_the_axis_graph_of_a_ring_is_one_loop():
    import build123d as bd

    graph = ql.axis_graph(bd.Circle(11.5) - bd.Circle(10), spacing=0.4)
    assert len(graph.branch_points) == 0 and len(graph.arms) == 1 and tuple(graph.arm_nodes[0]) == (-1, -1)
    np.testing.assert_allclose(graph.arms[0][0], graph.arms[0][-1])
    np.testing.assert_allclose(np.linalg.norm(graph.arms[0], axis=1), 10.75, atol=0.05)


@pytest.mark.parametrize("name", ["round_cap", "slot", "quarter_caps"])
def test_a_round_end_at_one_layer_is_meshed_not_left_to_its_chord(name, monkeypatch):
    """One layer: the cap beyond the end column is a trapezoid on two points of its rim (it was left out, one chord
    across a half circle, and the area with the chord correction let it through); the guard refuses the old mesh."""
    import quadlayer_cad.core.pieces as pieces
    from quadlayer_cad.core.quality import signed_area

    face = MESHES[name]()
    mesh = ql.mesh_face(face, size=0.5, layers=1)
    assert coverage_problems(mesh, face, corner_degrees=0.5) == []
    assert mesh.quality()["min_scaled_jacobian"] > 0.92
    assert signed_area(mesh.nodes, mesh.quads).sum() > 0.985 * exact_face_area(face)  # 0.988: the trapezoids' chords; 0.950 left to one chord
    monkeypatch.setattr(pieces, "is_cap", lambda sides, end: False)  # the end column as the end, as before
    with pytest.raises(ql.MeshCheckError, match="leaves out part of the face"):
        ql.mesh_face(face, size=0.5, layers=1)


def test_a_nearly_degenerate_element_beside_a_crack_in_the_face_is_told_of_the_crack():
    """A crack 3.8° wide (the boundary turning back by 176.2° at its tip) within three element sizes of a nearly degenerate
    element: the message names the crack's tip and what leaves one; an element far from it is told nothing of it."""
    from quadlayer_cad.core.boundary import FaceBoundary
    from quadlayer_cad.core.curve import PolylineCurve
    from quadlayer_cad.core.guard import _check_element_quality
    from quadlayer_cad.core.quality import corner_jacobians_and_areas

    outline = [(0.0, 0.0), (10.0, 0.0), (10.0, 2.0), (5.05, 2.0), (5.0, 0.5), (4.95, 2.0), (0.0, 2.0)]
    curves = [PolylineCurve(np.array([a, b])) for a, b in zip(outline, outline[1:] + outline[:1])]
    boundary = FaceBoundary.from_loop(curves, np.arange(len(curves)))
    for centre, told in (((5.0, 0.2), True), ((1.0, 0.2), False)):
        corner = np.array([[-0.3, -0.1], [0.3, -0.1], [0.3, 0.1]])
        nearly_on = 0.5 * (corner[0] + corner[2]) + 0.002 * np.array([-0.316, 0.949])  # just off the diagonal: nearly 180° there
        nodes = np.array(centre) + np.vstack([corner, nearly_on])
        quads = np.array([[0, 1, 2, 3]])
        corners, _ = corner_jacobians_and_areas(nodes, quads)
        assert 0 < corners.min() < 0.05
        with pytest.raises(ql.InvertedElementError, match="nearly degenerate") as raised:
            _check_element_quality(nodes, quads, corners, np.zeros(4, bool), [boundary])
        assert ("crack in the face 3.8° wide whose tip is at (5, 0.5)" in str(raised.value)) == told


def test_a_y_of_rectangles_leaving_a_crack_is_refused_naming_the_crack():
    """Three rectangles drawn from one point (align MIN) at 0, 101 and 178°: the last one's end edge and the first one's
    leave a crack 2° wide, its tip at the origin. At half the narrowest width the junction beside it has nearly
    degenerate elements; the error says where the crack is and what leaves one."""
    import build123d as bd

    arms = [bd.Rot(0, 0, a) * bd.Rectangle(15, w, align=(bd.Align.MIN, bd.Align.CENTER)) for a, w in ((0, 1.49), (101, 2.38), (178, 1.17))]
    face = (arms[0] + arms[1] + arms[2]).face()
    with pytest.raises(ql.InvertedElementError, match=re.escape("beside a crack in the face 2° wide whose tip is at (0, 0)")):
        ql.mesh_face(face, size=0.585)
