"""Filling factor (Table 3.1's F), mass loading (Section 3.2.6) and column-density maps."""
import numpy as np
import pytest

from galsph.analysis.column_density import column_density
from galsph.analysis.filling import filling_factor
from galsph.analysis.mass_loading import mass_loading_cells, mass_loading_curve


@pytest.fixture
def rng():
    return np.random.default_rng(12345)


def test_filling_factor_counts_occupied_cells():
    assert filling_factor(np.zeros((10, 3)) + 0.1, (0, 0, 0), (1, 1, 1)) == 1 / 32 ** 3
    g = (np.arange(32) + 0.5) / 32
    full = np.stack(np.meshgrid(g, g, g), axis=-1).reshape(-1, 3)
    assert filling_factor(full, (0, 0, 0), (1, 1, 1)) == 1.0


def test_mirror_symmetric_gas_stops_dead(rng):
    """Equal columns on both sides of the plane: every cell has v = 0, no dispersion."""
    half = rng.uniform([-0.2, -1, -1], [0.0, 1, 1], (20000, 3))
    x = np.concatenate([half, half * [-1, 1, 1]])
    c = mass_loading_curve(x, 1.0, (-1, -1, -1), (1, 1, 1), 0.2, 1 / 16, [0.2, 0.5])
    np.testing.assert_allclose(c["sigma"], 0.0, atol=1e-12)


def test_one_sided_cells_keep_their_speed():
    x = np.array([[-0.1, 0.05, 0.05], [0.1, 0.55, 0.55], [0.1, 0.05, 0.05], [-0.1, 0.05, 0.06]])
    centres, m, v = mass_loading_cells(x, 1.0, 0.0, 0.2, (0, 0), (1, 1), 0.5)
    assert sorted(zip(m, v)) == [(1.0, -1.0), (3.0, pytest.approx(1 / 3))]


def test_column_density_counts_particles(rng):
    x, y = rng.uniform(-0.5, 0.5, (2, 3000))
    h = np.full(3000, 0.02)
    grid, xe, ye = column_density(x, y, h, (-1, 1), (-1, 1), 100)
    assert grid.sum() * (xe[1] - xe[0]) * (ye[1] - ye[0]) == pytest.approx(3000, rel=1e-3)
