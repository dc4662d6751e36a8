"""The public API with bad values: every call raises a QuadLayerError subclass naming the problem, never
a TypeError, ValueError or AttributeError from deep inside (a parametric study catches one class)."""

import numpy as np
import pytest
from helpers import straight_strip

import quadlayer_cad as ql

G1, G2 = straight_strip(20.0, 1.0)
FACE = __import__("build123d").Face(__import__("build123d").Wire.make_polygon([(0, 0), (20, 0), (20, 1), (0, 1)]))

BAD_CALLS = {
    "mesh_face: misspelt option": lambda: ql.mesh_face(FACE, size=1.0, layer=2),
    "mesh_face: size a string": lambda: ql.mesh_face(FACE, size="big"),
    "mesh_face: size None": lambda: ql.mesh_face(FACE, size=None),
    "mesh_face: ends of three": lambda: ql.mesh_face(FACE, size=1.0, ends=(0, 1, 2)),
    "mesh_face: ends not edges": lambda: ql.mesh_face(FACE, size=1.0, ends=("a", "b")),
    "mesh_face: a number for a face": lambda: ql.mesh_face(3.0, size=1.0),
    "mesh_face: None for a face": lambda: ql.mesh_face(None, size=1.0),
    "mesh_face: layers a float": lambda: ql.mesh_face(FACE, size=1.0, layers=2.5),
    "mesh_face: toward unknown": lambda: ql.mesh_face(FACE, size=1.0, layers=3, bias=1.2, toward="up"),
    "mesh_face: grading below 1": lambda: ql.mesh_face(FACE, size=1.0, grading=0.5),
    "mesh_face: fraction out of range": lambda: ql.mesh_face(FACE, size=1.0, fraction=0.5),
    "mesh_face: max_elements a string": lambda: ql.mesh_face(FACE, size=1.0, max_elements="many"),
    "mesh_face: smooth a string": lambda: ql.mesh_face(FACE, size=1.0, smooth="yes"),
    "mesh_face: settings a dict": lambda: ql.mesh_face(FACE, size=1.0, settings={}),
    "mesh_face: name not a string": lambda: ql.mesh_face(FACE, size=1.0, name=3),
    "mesh_faces: one face": lambda: ql.mesh_faces([FACE], size=1.0),
    "mesh_faces: not a list": lambda: ql.mesh_faces(3, size=1.0),
    "mesh_faces: width threshold": lambda: ql.mesh_faces([FACE, FACE], size=1.0, width_threshold=2.0),
    "mesh_strip: one point": lambda: ql.mesh_strip([[0, 0]], G2, size=1.0),
    "mesh_strip: 3d points": lambda: ql.mesh_strip(np.zeros((5, 3)), G2, size=1.0),
    "mesh_strip: strings": lambda: ql.mesh_strip("a", "b", size=1.0),
    "mesh_strip: NaN points": lambda: ql.mesh_strip(np.full((5, 2), np.nan), G2, size=1.0),
    "mesh_strip: callable size giving strings": lambda: ql.mesh_strip(G1, G2, size=lambda p: "x"),
    "mesh_strip: callable size of the wrong shape": lambda: ql.mesh_strip(G1, G2, size=lambda p: np.ones(3)),
    "mesh_strip: callable size that raises": lambda: ql.mesh_strip(G1, G2, size=lambda p: 1 / 0),
    "face_edges: a string": lambda: ql.face_edges("face"),
    "pick_face: out of range": lambda: ql.pick_face(FACE, 3),
    "pick_face: not a number": lambda: ql.pick_face(FACE, "first"),
    "PolylineCurve: a scalar": lambda: ql.PolylineCurve(3.0),
    "CurveChain: not curves": lambda: ql.CurveChain([1, 2]),
    "BSplineCurve.interpolate: one point": lambda: ql.BSplineCurve.interpolate(np.zeros((1, 2))),
    "Uniform: negative": lambda: ql.Uniform(-1.0),
    "Uniform: a string": lambda: ql.Uniform("x"),
    "UniformAspect: zero": lambda: ql.UniformAspect(0.0),
    "CurvatureBased: min above max": lambda: ql.CurvatureBased(2.0, 1.0),
    "FromPoints: empty": lambda: ql.FromPoints({}),
    "FromPoints: not a mapping": lambda: ql.FromPoints(3),
    "FromField: mismatched lengths": lambda: ql.FromField(np.zeros((3, 2)), np.zeros(4), 0.5, 1.0),
    "MeshOptions: layers zero": lambda: ql.MeshOptions(layers=0),
    "QuadMesh: nodes of the wrong shape": lambda: ql.QuadMesh(np.zeros((4, 3)), np.zeros((1, 4), int), np.zeros(4, int), np.zeros(4), np.zeros(1, int)),
    "uniform_node_mesh: no elements": lambda: ql.uniform_node_mesh(G1, G2, 0),
    "write: unknown format": lambda: ql.mesh_strip(G1, G2, size=1.0).write("mesh.abc"),
}


@pytest.mark.parametrize("case", sorted(BAD_CALLS))
def test_bad_values_raise_a_quadlayer_error(case):
    with pytest.raises(ql.QuadLayerError) as caught:
        BAD_CALLS[case]()
    assert len(str(caught.value)) > 20  # a message that says what was wrong
