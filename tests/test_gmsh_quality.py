"""Our quality function against gmsh's own, and what gmsh's "minSJ" is (it is not Verdict's)."""

import sys

import numpy as np
import pytest
from helpers import ROOT, load_model

from quadlayer_cad.core.quality import corner_jacobian_ratio, scaled_jacobian

sys.path.insert(0, str(ROOT / "benchmarks"))
from gmsh_meshes import gmsh_face_transfinite, gmsh_min_sj  # noqa: E402


def test_gmsh_min_sj_is_min_over_mean_corner_jacobian():
    nodes, quads, gmsh_quality = gmsh_min_sj(load_model("tire")["face"], 6.0)
    np.testing.assert_allclose(corner_jacobian_ratio(nodes, quads), gmsh_quality, atol=1e-9)
    assert np.any(np.abs(scaled_jacobian(nodes, quads) - gmsh_quality) > 0.05)  # a different measure


def test_rhombus_scores_one_in_gmsh_terms_and_0866_in_verdict():
    rhombus = np.array([[0, 0], [1, 0], [1.5, np.sqrt(3) / 2], [0.5, np.sqrt(3) / 2]])
    one = np.array([[0, 1, 2, 3]])
    assert corner_jacobian_ratio(rhombus, one)[0] == pytest.approx(1.0)
    assert scaled_jacobian(rhombus, one)[0] == pytest.approx(np.sqrt(3) / 2)


def test_gmsh_transfinite_of_a_model_has_the_same_count():
    from quadlayer_cad.cad.face import face_sides

    face = load_model("hat")["face"]
    nodes, quads, triangles = gmsh_face_transfinite(face, face_sides(face), 81, across=1)
    assert len(quads) == 81 and triangles == 0
    assert scaled_jacobian(nodes, quads).min() > 0
