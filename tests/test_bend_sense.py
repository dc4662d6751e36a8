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
