"""Random narrow strips: a valid mesh or a QuadLayerError, never anything else, and never a wrong mesh
(the guard never has to refuse what the pipeline made)."""

import os
from contextlib import contextmanager
from pathlib import Path

import numpy as np
import pytest
from helpers import assert_conforming
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from strategies import narrow_strips

import quadlayer_cad as ql
import quadlayer_cad.core.strip as strip_module
from quadlayer_cad.core.quality import opposite_edge_ratio

EXAMPLES = int(os.environ.get("QUADLAYER_EXAMPLES", "200"))


@contextmanager
def _guard_watched():
    """A list that receives the error of the final mesh check (the guard), should it refuse the mesh:
    a random strip may be refused before meshing, but the pipeline must never make a wrong mesh."""
    tripped = []
    check = strip_module.check_mesh

    def watched(*args, **kwargs):
        try:
            check(*args, **kwargs)
        except ql.QuadLayerError as exc:
            tripped.append(exc)
            raise

    strip_module.check_mesh = watched
    try:
        yield tripped
    finally:
        strip_module.check_mesh = check


OUTCOMES = {"meshed": 0, "refused": 0}
FOUND = np.load(Path(__file__).parent / "data" / "property_failures.npz")
"""Strips these tests once drew (in CI, or with other seeds) that the pipeline meshed wrongly: Γ1, Γ2 and the size of each."""


def test_a_strip_bent_round_its_own_thickness_gets_columns_short_enough_for_the_bend():
    """A U whose bottom one column cut across (leaving out most of it: the guard refuses that now) has columns no
    longer than the axis turns 60° in."""
    gamma1, gamma2 = FOUND["u_bend_cut_across_gamma1"], FOUND["u_bend_cut_across_gamma2"]
    with _guard_watched() as tripped:
        mesh = ql.mesh_strip(gamma1, gamma2, size=float(FOUND["u_bend_cut_across_size"]))
    assert not tripped and len(mesh.quads) >= 13  # (it was 9, one across the bottom)
    assert mesh.quality()["min_scaled_jacobian"] > 0.7


def test_a_strip_whose_inner_side_turns_much_tighter_than_its_axis_gets_columns_short_enough_for_the_side():
    """A sampled offset bent to R/h 0.6 with layers where it is wide: its columns followed the axis alone, and the first
    layer's top edge cut across a dip of Γ1 deeper than the layer (the guard refused it); the columns follow the side now."""
    key = "inner_side_tighter_than_the_axis"
    gamma1, gamma2 = FOUND[f"{key}_gamma1"], FOUND[f"{key}_gamma2"]
    with _guard_watched() as tripped:
        mesh = ql.mesh_strip(gamma1, gamma2, size=float(FOUND[f"{key}_size"]), width_threshold=float(FOUND[f"{key}_width_threshold"]),
                             max_layers=int(FOUND[f"{key}_max_layers"]))
    assert not tripped
    assert mesh.quality()["min_scaled_jacobian"] > 0.75


@pytest.mark.parametrize(("name", "error", "says"), [
    ("zigzag_cusp", ql.NotNarrowError, "from a corner turning by"),  # a sampled offset at R = h: corners 1e-4 apart
    ("tapered_at_a_cusp", ql.NotNarrowError, "from a corner turning by"),
    ("corners_a_hair_apart", ql.NotNarrowError, "under 0.05 of the element length"),
    ("folded_wide", ql.GeometryError, "intersects itself"),  # a loop finer than the sampled crossing test
    ("folded_v", ql.InvertedElementError, "do not fit round a bend"),  # one layer: the bend's own check, not the guard's
    ("end_running_on_from_a_side", ql.NotNarrowError, "without a corner: they meet at 179.9°"),  # Γ1's end bent into Π2's line
])
def test_a_strip_the_random_search_found_meshed_wrongly_is_refused_before_the_guard(name, error, says):
    gamma1, gamma2, size = FOUND[f"{name}_gamma1"], FOUND[f"{name}_gamma2"], float(FOUND[f"{name}_size"])
    with _guard_watched() as tripped, pytest.raises(error, match=says):
        ql.mesh_strip(gamma1, gamma2, size=size)
    assert not tripped


@settings(max_examples=EXAMPLES, deadline=None, suppress_health_check=[HealthCheck.too_slow], derandomize=True)
@given(narrow_strips())
def test_random_strip_meshes_validly_or_raises_a_quadlayer_error(strip):
    gamma1, gamma2, size, _ = strip
    try:
        with _guard_watched() as tripped:
            mesh = ql.mesh_strip(gamma1, gamma2, size=size)
    except ql.QuadLayerError:
        assert not tripped, f"the guard refused a mesh the pipeline made: {tripped[0]}"
        OUTCOMES["refused"] += 1
        return
    OUTCOMES["meshed"] += 1
    assert mesh.quality()["inverted"] == 0
    assert opposite_edge_ratio(mesh.nodes, mesh.quads).min() > 1e-3, "a quad has tapered into a triangle"
    assert_conforming(mesh)
    scale = np.ptp(np.concatenate([gamma1, gamma2]), axis=0).max()
    for name, side in (("GAMMA1", gamma1), ("GAMMA2", gamma2)):
        curve = ql.PolylineCurve(side)
        p = mesh.nodes[mesh.node_sets[name]]
        assert np.abs(curve.point(curve.locate(p)) - p).max() <= 1e-9 * scale



@settings(max_examples=max(EXAMPLES // 4, 25), deadline=None, suppress_health_check=[HealthCheck.too_slow], derandomize=True)
@given(narrow_strips(), st.floats(0.3, 1.5), st.integers(2, 5))
def test_random_strip_with_a_width_threshold(strip, threshold_factor, max_layers):
    gamma1, gamma2, size, _ = strip
    width = np.linalg.norm(gamma1[0] - gamma2[0])
    try:
        with _guard_watched() as tripped:
            mesh = ql.mesh_strip(gamma1, gamma2, size=size, width_threshold=threshold_factor * width, max_layers=max_layers)
    except ql.QuadLayerError:
        assert not tripped, f"the guard refused a mesh the pipeline made: {tripped[0]}"
        return
    assert mesh.quality()["inverted"] == 0
    assert_conforming(mesh)
