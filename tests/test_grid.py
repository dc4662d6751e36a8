"""even_grid: np.linspace's numbers, bit for bit, so the meshes do not depend on which one made a grid."""

import numpy as np
import pytest

from quadlayer_cad.core.grid import even_grid


@pytest.mark.parametrize("start, stop", [(0.0, 1.0), (0.0, 37.25), (-3.5, 2.0), (1.0, 0.0), (2.0, 2.0), (0.0, 5e-324)])
@pytest.mark.parametrize("num", [0, 1, 2, 3, 129, 1000])
def test_even_grid_is_linspace_exactly(start, stop, num):
    expected = np.linspace(start, stop, num)
    got = even_grid(start, stop, num)
    assert got.shape == expected.shape and got.dtype == expected.dtype
    assert np.array_equal(got, expected)


def test_even_grid_matches_linspace_on_random_ends():
    rng = np.random.default_rng(7)
    for _ in range(2000):
        start, stop = rng.normal(size=2) * 10.0 ** rng.integers(-6, 6, size=2)
        num = int(rng.integers(2, 5000))
        assert np.array_equal(even_grid(start, stop, num), np.linspace(start, stop, num)), (start, stop, num)
