"""The column lengths of N(H2) = n(H2) L (galsph.chem.columns)."""
import numpy as np
import pytest

from galsph.chem import columns
from galsph.errors import InputError


def _disk(n, sigma, seed=1, r_lo=5.0, r_hi=10.0):
    rng = np.random.default_rng(seed)
    r = np.sqrt(rng.uniform(r_lo ** 2, r_hi ** 2, n))
    th = rng.uniform(0, 2 * np.pi, n)
    return r * np.cos(th), r * np.sin(th), sigma * rng.standard_normal(n), np.ones(n)


def test_gaussian_layer_gives_its_two_thirds_height():
    """Section 4.5: H holds 2/3 of the local mass; for a Gaussian layer that is 0.967 sigma."""
    x, y, z, m = _disk(200_000, 0.1)
    height = columns.local_scale_height(x, y, z, m, cell=0.5, min_particles=64)
    expect = columns.gaussian_scale_height(0.1)
    assert expect == pytest.approx(0.0967, abs=2e-4)
    assert np.median(height) == pytest.approx(expect, rel=0.02)
    assert np.all(np.isfinite(height)) and np.all(height > 0)


def test_scale_height_is_local():
    """A thin inner disk and a thick outer disk keep their own heights."""
    x1, y1, z1, m1 = _disk(50_000, 0.05, seed=1, r_lo=5.0, r_hi=7.0)
    x2, y2, z2, m2 = _disk(50_000, 0.2, seed=2, r_lo=8.0, r_hi=10.0)
    x, y, z, m = (np.concatenate(p) for p in ((x1, x2), (y1, y2), (z1, z2), (m1, m2)))
    height = columns.local_scale_height(x, y, z, m, cell=0.5, min_particles=32)
    inner = np.median(height[:50_000])
    outer = np.median(height[50_000:])
    assert inner == pytest.approx(columns.gaussian_scale_height(0.05), rel=0.05)
    assert outer == pytest.approx(columns.gaussian_scale_height(0.2), rel=0.05)


def test_mass_weighting():
    """Heavy particles at small |z| pull the height down."""
    x = np.zeros(100)
    y = np.zeros(100)
    z = np.linspace(-1, 1, 100)
    light = columns.local_scale_height(x, y, z, np.ones(100), cell=1.0, min_particles=10)
    m = np.where(np.abs(z) < 0.2, 100.0, 1.0)
    heavy = columns.local_scale_height(x, y, z, m, cell=1.0, min_particles=10)
    assert heavy[0] < 0.3 < light[0]


def test_sparse_cells_fall_back_to_wider_cells_then_the_disk():
    x, y, z, m = _disk(20_000, 0.1)
    x = np.append(x, 30.0)  # one particle far away, alone in every cell
    y = np.append(y, 30.0)
    z = np.append(z, 0.0)
    m = np.append(m, 1.0)
    height = columns.local_scale_height(x, y, z, m, cell=0.05, min_particles=16, levels=2)
    assert np.all(np.isfinite(height))
    # the lonely particle gets the whole disk's height
    assert height[-1] == pytest.approx(columns._weighted_quantile(np.abs(z), m, 2 / 3))


def test_smoothing_length_column_and_bad_input():
    h = np.array([0.01, 0.2])
    np.testing.assert_array_equal(columns.column_length("smoothing-length", h, h, h, h, h), h)
    with pytest.raises(InputError):
        columns.column_length("nope", h, h, h, h, h)
    with pytest.raises(InputError):
        columns.local_scale_height(h, h, h, h, cell=0.0)
