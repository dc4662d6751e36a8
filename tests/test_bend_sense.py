"""INNER and OUTER: a bent strip's long sides named by where they are, and toward="inner" for layer bias."""

import build123d as bd
import numpy as np
import pytest
from helpers import load_model

import quadlayer_cad as ql


def _length(mesh, name: str) -> float:
    elements, sides = mesh.surfaces[name]
    a, b = mesh.nodes[mesh.quads[elements, sides]], mesh.nodes[mesh.quads[elements, (sides + 1) % 4]]
    return float(np.linalg.norm(b - a, axis=1).sum())


@pytest.mark.parametrize("name", ["tire", "hem", "bracket", "purlin"])
def test_the_inner_side_of_a_bent_strip_is_the_shorter_one(name):
    model = load_model(name)
    mesh = ql.mesh_face(model["face"], size=model["SIZE"])
    inner, outer = mesh.node_sets["INNER"], mesh.node_sets["OUTER"]
    assert {tuple(inner), tuple(outer)} == {tuple(mesh.node_sets["GAMMA1"]), tuple(mesh.node_sets["GAMMA2"])}
    assert _length(mesh, "INNER") < _length(mesh, "OUTER")


def test_mirrored_the_inner_side_stays_inside():
    face = load_model("bracket")["face"]
    mirrored = ql.mesh_face(bd.mirror(face, bd.Plane.YZ), size=load_model("bracket")["SIZE"])
    assert _length(mirrored, "INNER") < _length(mirrored, "OUTER")


def test_toward_inner_biases_the_layers_to_the_inner_side():
    model = load_model("tire")
    mesh = ql.mesh_face(model["face"], size=model["SIZE"], layers=4, bias=2.0, toward="inner")
    side = "gamma1" if np.array_equal(mesh.node_sets["INNER"], mesh.node_sets["GAMMA1"]) else "gamma2"
    same = ql.mesh_face(model["face"], size=model["SIZE"], layers=4, bias=2.0, toward=side)
    np.testing.assert_array_equal(mesh.nodes, same.nodes)
    thin = mesh.element_layer == (0 if side == "gamma1" else 3)  # the layer at the inner side ...
    thick = mesh.element_layer == (3 if side == "gamma1" else 0)
    def area(ids):  # half the cross product of the diagonals
        d1, d2 = mesh.nodes[mesh.quads[ids, 2]] - mesh.nodes[mesh.quads[ids, 0]], mesh.nodes[mesh.quads[ids, 3]] - mesh.nodes[mesh.quads[ids, 1]]
        return np.abs(d1[:, 0] * d2[:, 1] - d1[:, 1] * d2[:, 0]).sum() / 2

    assert area(np.flatnonzero(thin)) < 0.3 * area(np.flatnonzero(thick))  # ... is the thinnest (1 : 8)
    ring = load_model("tube")
    np.testing.assert_array_equal(ql.mesh_face(ring["face"], size=ring["SIZE"], layers=3, bias=1.5, toward="inner").nodes,
                                  ql.mesh_face(ring["face"], size=ring["SIZE"], layers=3, bias=1.5, toward="gamma2").nodes)


def test_a_strip_that_does_not_bend_has_no_inner_side():
    hat = load_model("hat")  # up, across, down: it turns back to where it set out
    mesh = ql.mesh_face(hat["face"], size=hat["SIZE"])
    assert "INNER" not in mesh.node_sets and "OUTER" not in mesh.node_sets
    with pytest.raises(ql.OptionError, match=r"toward='inner' names a bent strip's inner side; this strip turns by only -?\d+°"):
        ql.mesh_face(hat["face"], size=hat["SIZE"], layers=2, bias=1.5, toward="inner")
    t_joint = load_model("t_joint")
    with pytest.raises(ql.OptionError, match="a face that branches has none"):
        ql.mesh_face(t_joint["face"], size=t_joint["SIZE"], layers=2, bias=1.5, toward="outer")


def _thinnest_side(mesh, column: int) -> int:
    """1 if the layer at Γ1 of the strip's node column ``column`` is its thinnest, 2 if the one at Γ2 is, 0 if they are
    as thick (the distances between the column's nodes, from its node on Γ1)."""
    ids = np.flatnonzero(mesh.node_column == column)
    start = mesh.nodes[np.intersect1d(ids, mesh.node_sets["GAMMA1"])[0]]
    points = mesh.nodes[ids][np.argsort(np.hypot(*(mesh.nodes[ids] - start).T))]
    thickness = np.hypot(*np.diff(points, axis=0).T)
    first, last = thickness[0], thickness[-1]
    return 0 if abs(first - last) <= 1e-6 * (first + last) else (1 if first < last else 2)


def test_by_default_the_layers_thin_toward_the_inside_of_each_bend():
    """toward="bends" (the default, bias 1.75 a layer): at each of a hat's four bends the layer on the inside of that bend
    is the thinnest, and its bends turn both ways, so that side changes; the default bias holds the thickest layer of a
    column to 3.4 times its thinnest (1.5 a layer at four layers); a strip with no bend, a ring and a strip meshed in
    pieces keep even layers."""
    from quadlayer_cad.cad.profiles import bent_strip
    from quadlayer_cad.core.layers import MOST_SPREAD, layer_ratio

    corners = np.array([[0.0, 0.0], [5.0, 0.0], [5.0, 6.0], [13.0, 6.0], [13.0, 0.0], [18.0, 0.0]])  # the middle line's
    face = bent_strip(corners, 1.5, 1.0)
    mesh = ql.mesh_face(face, size=1.0, layers=4)
    even = ql.mesh_face(face, size=1.0, layers=4, bias=1.0)
    assert len(mesh.quads) == len(even.quads) and mesh.quality()["min_scaled_jacobian"] >= even.quality()["min_scaled_jacobian"] - 0.01
    g1, g2 = mesh.nodes[mesh.node_sets["GAMMA1"]], mesh.nodes[mesh.node_sets["GAMMA2"]]
    inner_sides = []
    for corner in corners[1:-1]:
        column = int(mesh.node_column[np.argmin(np.hypot(*(mesh.nodes - corner).T) + 1e9 * (mesh.node_column < 0))])
        inner = 1 if np.hypot(*(g1 - corner).T).min() > np.hypot(*(g2 - corner).T).min() else 2  # (the corner is outside the middle arc: nearer the outer one)
        assert _thinnest_side(mesh, column) == inner and _thinnest_side(even, column) == 0
        inner_sides.append(inner)
    assert set(inner_sides) == {1, 2}  # both ways
    assert layer_ratio(None, 2) == 1.75 and layer_ratio(None, 3) == 1.75 and layer_ratio(None, 4) ** 3 <= MOST_SPREAD + 1e-12
    assert layer_ratio(2.0, 6) == 2.0  # a bias given is kept
    for name in ("taper", "tube", "bracket"):  # no bend; a ring; sharp bends (in pieces)
        model = load_model(name)
        np.testing.assert_array_equal(ql.mesh_face(model["face"], size=model["SIZE"], layers=3).nodes,
                                      ql.mesh_face(model["face"], size=model["SIZE"], layers=3, bias=1.0).nodes)


def test_bend_sides_follow_each_bend_and_run_from_one_to_the_next():
    """Columns of a strip that bends left, runs straight, then bends right: thinned toward the left side at the first
    bend (-1 where Γ1 is on the left), toward the right at the second, from one to the other along the straight between,
    each bend's side past it; a straight strip: even."""
    from quadlayer_cad.core.bend_sense import bend_sides

    quarter = np.linspace(0.0, np.pi / 2, 30)[1:]
    path = np.concatenate([np.column_stack([np.linspace(-10, 0, 50), np.zeros(50)]),  # straight, a left bend, straight, a right bend
                           np.column_stack([4 * np.sin(quarter), 4 - 4 * np.cos(quarter)]),
                           np.column_stack([np.full(40, 4.0), np.linspace(4, 14, 41)[1:]]),
                           np.column_stack([8 - 4 * np.cos(quarter), 14 + 4 * np.sin(quarter)]),
                           np.column_stack([np.linspace(8, 18, 51)[1:], np.full(50, 18.0)])])
    step = np.gradient(path, axis=0)
    left = np.column_stack([-step[:, 1], step[:, 0]]) / np.hypot(*step.T)[:, None]
    side = bend_sides(path + 0.5 * left, path - 0.5 * left, gamma1_left=True)  # Γ1 on the left
    first, between, second = side[50:79], side[79:119], side[119:148]
    assert (first == -1.0).all() and (second == 1.0).all()
    assert (np.diff(between) >= 0).all() and between[0] < 0 < between[-1]
    assert (side[:40] == -1.0).all() and (side[-40:] == 1.0).all()
    straight = np.column_stack([np.linspace(0.0, 20.0, 50), np.zeros(50)])
    assert not bend_sides(straight, straight + (0.0, 1.0), True).any()
