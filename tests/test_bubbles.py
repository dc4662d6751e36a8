import numpy as np
import pytest
from helpers import sine_strip

from quadlayer_cad import BubbleSettings, Integrator, PolylineCurve, SizeFieldError
from quadlayer_cad.core.bubbles import initial_guess, pack_bubbles, spring_force


def spacing_ratio(packing):
    gaps = np.linalg.norm(np.diff(packing.points, axis=0), axis=1)
    return gaps / (0.5 * (packing.diameters[1:] + packing.diameters[:-1]))


def test_spring_force_is_the_papers_cubic():
    w = np.array([0.0, 1.0, 1.2, 1.5, 1.6])
    f = spring_force(w, k=2.0)
    np.testing.assert_allclose(f[:4], 2.0 * (1.25 * w[:4] ** 3 - 2.375 * w[:4] ** 2 + 1.125))
    assert f[0] == pytest.approx(2.25) and f[1] == pytest.approx(0.0) and f[2] < 0 and f[4] == 0.0


@pytest.mark.parametrize("integrator", list(Integrator))
def test_graded_packing_matches_diameters(integrator):
    curve, _ = sine_strip()
    d = lambda s: 0.4 + 0.6 * s
    packing = pack_bubbles(curve, d, BubbleSettings(integrator=integrator))
    assert packing.converged
    ratio = spacing_ratio(packing)
    assert np.all(np.abs(ratio - 1) < 0.05)
    assert packing.s[0] == 0.0 and packing.s[-1] == 1.0
    assert np.all(np.diff(packing.s) > 0)


def test_population_control_fixes_a_bad_initial_count():
    curve = PolylineCurve([[0, 0], [10, 0]])
    for start in (np.linspace(0, 1, 4), np.linspace(0, 1, 60)):
        packing = pack_bubbles(curve, lambda s: np.full_like(s, 0.5), BubbleSettings(max_iterations=2000), initial=start)
        assert len(packing.s) == 21, f"started with {len(start)}"
        assert np.all(np.abs(spacing_ratio(packing) - 1) < 0.05)


def test_dynamics_settle_a_perturbed_packing():
    curve = PolylineCurve([[0, 0], [10, 0]])
    rng = np.random.default_rng(1)
    start = np.linspace(0, 1, 21)
    start[1:-1] += rng.uniform(-0.015, 0.015, 19)
    dynamics_only = BubbleSettings(max_iterations=3000, equalise_sweeps=0)
    packing = pack_bubbles(curve, lambda s: np.full_like(s, 0.5), dynamics_only, initial=start)
    assert packing.converged and packing.iterations > 5
    assert np.all(np.abs(spacing_ratio(packing) - 1) < 0.01)


def test_equalising_first_reaches_the_same_equilibrium_in_fewer_steps():
    t = np.linspace(0.0, 3 * np.pi, 300)
    curve = PolylineCurve(np.column_stack([t, np.sin(t)]))

    def diameter(s):
        return 0.1 + 0.2 * s

    start = np.linspace(0.0, 1.0, 61) ** 1.3  # too dense at the start, too sparse at the end
    paper = pack_bubbles(curve, diameter, BubbleSettings(equalise_sweeps=0), initial=start)
    fast = pack_bubbles(curve, diameter, initial=start)
    assert paper.converged and fast.converged
    assert len(fast.s) == len(paper.s)
    assert fast.iterations < paper.iterations / 3
    assert np.abs(fast.points - paper.points).max() < 0.02 * 0.1  # 2 % of the smallest diameter


def test_periodic_packing_on_a_closed_curve():
    t = np.linspace(0, 2 * np.pi, 400)
    circle = PolylineCurve(np.column_stack([np.cos(t), np.sin(t)]))
    packing = pack_bubbles(circle, lambda s: np.full_like(s, 0.2))
    closed = np.concatenate([packing.points, packing.points[:1]])
    gaps = np.linalg.norm(np.diff(closed, axis=0), axis=1)
    assert np.all(np.abs(gaps / 0.2 - 1) < 0.05)
    assert len(packing.s) == round(circle.length / 0.2)


@pytest.mark.parametrize("value", [0.0, -1.0, np.nan, np.inf])
def test_bad_diameters_are_size_field_errors(value):
    curve = PolylineCurve([[0, 0], [1, 0]])
    with pytest.raises(SizeFieldError, match="positive and finite"):
        pack_bubbles(curve, lambda s: np.where(s > 0.5, value, 0.1))


def test_too_many_bubbles_is_refused():
    curve = PolylineCurve([[0, 0], [1, 0]])
    with pytest.raises(SizeFieldError, match="cap"):
        initial_guess(curve, lambda s: np.full_like(s, 1e-7), max_bubbles=1000)
