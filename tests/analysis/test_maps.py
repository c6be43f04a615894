"""The column density renderer (galsph.analysis.maps): mass conservation, analytic columns."""
import math

import numpy as np
import pytest

from galsph.analysis.maps import F_TABLE, column_density, projected_kernel
from galsph.errors import InputError


def test_projected_kernel_is_normalised_and_has_the_analytic_centre():
    q = np.linspace(0.0, 2.0, 4001)
    assert np.trapezoid(projected_kernel(q) * 2 * math.pi * q, q) == pytest.approx(1.0, rel=1e-6)
    # F(0) = (2/pi) int_0^2 w(s) ds = (2/pi) (1 - 1/2 + 3/16 + 1/16) = 3 / (2 pi)
    assert F_TABLE[0] == pytest.approx(1.5 / math.pi, rel=1e-4)
    assert projected_kernel(2.0) == 0.0 and projected_kernel(3.0) == 0.0


def test_mass_inside_the_extent_is_conserved_for_any_smoothing_length():
    rng = np.random.default_rng(3)
    n = 5000
    x, y = rng.normal(0.0, 0.15, n), rng.normal(0.2, 0.1, n)
    m = rng.uniform(1.0, 3.0, n)
    h = 10 ** rng.uniform(-3.5, -1.3, n)  # 0.3 pc .. 50 pc against 13 pc cells
    cmap = column_density(x, y, m, h, (-1.0, 1.0, -0.8, 1.2), cell=0.013)
    assert cmap.sigma.sum() * cmap.cell_area_pc2 == pytest.approx(m.sum(), rel=1e-12)
    assert cmap.units == "Msun pc-2"


def test_a_particle_half_outside_keeps_only_its_inside_share():
    cmap = column_density([0.0], [0.0], [1.0], [0.1], (0.0, 1.0, -1.0, 1.0), cell=0.005)
    assert cmap.sigma.sum() * cmap.cell_area_pc2 == pytest.approx(0.5, rel=1e-3)


def test_uniform_slab_gives_its_column():
    # particles on a 3D lattice filling 3 x 3 kpc x 200 pc: the column is M / area away from the
    # edges of the slab
    g = np.arange(-1.0 + 0.0125, 2.0, 0.025)
    z = np.arange(-0.1 + 0.0125, 0.1, 0.025)
    X, Y, Z = np.meshgrid(g, g, z, indexing="ij")
    n = X.size
    m = np.full(n, 10.0)
    h = np.full(n, 0.04)
    cmap = column_density(X.ravel(), Y.ravel(), m, h, (0.0, 1.0, 0.0, 1.0), cell=0.01)
    expected = 10.0 * z.size / (0.025 * 0.025 * 1e6)  # Msun per pc^2
    np.testing.assert_allclose(cmap.sigma, expected, rtol=2e-3)


def test_gaussian_blob_matches_the_analytic_column():
    # a lattice of particles whose masses follow a 2D Gaussian of sigma 0.2 kpc, total 1e6 Msun;
    # kernels (h = 10 pc) much smaller than sigma
    sig = 0.2
    g = np.arange(-1.0, 1.0 + 1e-9, 0.01)
    X, Y = np.meshgrid(g, g, indexing="ij")
    w = np.exp(-(X ** 2 + Y ** 2) / (2 * sig ** 2))
    m = 1e6 * w / w.sum()
    h = np.full(m.size, 0.01)
    cmap = column_density(X.ravel(), Y.ravel(), m.ravel(), h, (-0.4, 0.4, -0.4, 0.4), cell=0.02)
    xc, yc = np.meshgrid(cmap.x_centres, cmap.y_centres)
    # the kernel adds its own variance <R^2>/2 per axis = 0.9 h^2 / 2 (M4: <R^2> ~ 0.9 h^2, 2D)
    s2 = sig ** 2 + 0.45 * 0.01 ** 2
    analytic = 1e6 / (2 * math.pi * s2 * 1e6) * np.exp(-(xc ** 2 + yc ** 2) / (2 * s2))
    np.testing.assert_allclose(cmap.sigma, analytic, rtol=0.01)


def test_one_large_particle_has_the_projected_kernel_profile():
    h = 0.3
    cmap = column_density([0.0], [0.0], [1e6], [h], (-0.6, 0.6, -0.6, 0.6), cell=0.004)
    xc, yc = np.meshgrid(cmap.x_centres, cmap.y_centres)
    expected = 1e6 * projected_kernel(np.hypot(xc, yc) / h) / (h * 1e3) ** 2
    inner = np.hypot(xc, yc) < 1.8 * h
    np.testing.assert_allclose(cmap.sigma[inner], expected[inner], rtol=5e-3)


def test_weights_scale_the_column_and_mean_maps_recover_a_constant():
    rng = np.random.default_rng(1)
    x, y = rng.uniform(0, 1, 2000), rng.uniform(0, 1, 2000)
    m, h = np.ones(2000), np.full(2000, 0.03)
    plain = column_density(x, y, m, h, (0, 1, 0, 1), shape=(40, 50))
    assert plain.sigma.shape == (40, 50)
    twice = column_density(x, y, m, h, (0, 1, 0, 1), shape=(40, 50), weights=np.full(2000, 2.0))
    np.testing.assert_allclose(twice.sigma, 2 * plain.sigma, rtol=1e-12)
    mean = column_density(x, y, m, h, (-1, 1, 0, 1), shape=(40, 50), weights=np.full(2000, 0.3),
                          mean=True)
    covered = np.isfinite(mean.sigma)
    np.testing.assert_allclose(mean.sigma[covered], 0.3, rtol=1e-12)
    assert not covered.all()  # x < -0.1 holds no particle


def test_the_thread_count_does_not_change_the_map():
    import numba

    rng = np.random.default_rng(2)
    x, y = rng.uniform(0, 1, 3000), rng.uniform(0, 1, 3000)
    args = (x, y, np.ones(3000), rng.uniform(0.005, 0.05, 3000), (0, 1, 0, 1))
    one = column_density(*args, cell=0.01, threads=1)
    two = column_density(*args, cell=0.01, threads=min(2, numba.config.NUMBA_NUM_THREADS))
    np.testing.assert_allclose(one.sigma, two.sigma, rtol=1e-12, atol=1e-14)


@pytest.mark.parametrize("kwargs", [
    {"extent": (1, 0, 0, 1), "cell": 0.1},
    {"extent": (0, 1, 0, 1)},
    {"extent": (0, 1, 0, 1), "cell": -1.0},
    {"extent": (0, 1, 0, 1), "cell": 0.1, "mean": True},
])
def test_bad_input_is_refused(kwargs):
    with pytest.raises(InputError):
        column_density([0.5], [0.5], [1.0], [0.1], **kwargs)


def test_non_positive_smoothing_lengths_are_refused():
    with pytest.raises(InputError, match="smoothing"):
        column_density([0.5], [0.5], [1.0], [0.0], (0, 1, 0, 1), cell=0.1)
