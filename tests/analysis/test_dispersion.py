"""The dispersion measurement of thesis Section 3.2.4 and the analytic collisions of 3.3."""
import numpy as np
import pytest

from galsph.analysis.dispersion import (dispersion_curve, fit_slope, multiple_collision_dispersion,
                                        overlap_centre, region_dispersions, two_clump_dispersion,
                                        two_clump_monte_carlo)
from galsph.sph import Box


@pytest.fixture
def rng():
    return np.random.default_rng(12345)


@pytest.fixture
def cloud(rng):
    return rng.uniform(-1.0, 1.0, (40000, 3))


def test_cold_uniform_flow_has_no_dispersion(cloud):
    v = np.full(cloud.shape[0], 15.0)
    c = dispersion_curve(cloud, v, 1.0, np.ones(cloud.shape[0]), 0.0, [0.1, 0.2, 0.4])
    assert np.all(c["n_regions"] > 0)
    np.testing.assert_allclose(c["sigma"], 0.0, atol=1e-9)


def test_linear_shear_gives_the_known_dispersion(cloud):
    """v_x = g y in uniform gas: within a sphere of radius r, sigma = g r / sqrt(5) (slope 1)."""
    g = 2.0
    sizes = np.array([0.1, 0.2, 0.3, 0.4])
    c = dispersion_curve(cloud, g * cloud[:, 1], 1.0, np.ones(cloud.shape[0]), 0.0, sizes,
                         max_regions=20)
    np.testing.assert_allclose(c["sigma"][:, 0], g * sizes / np.sqrt(5.0), rtol=0.06)
    alpha, err, n = fit_slope(sizes, c["sigma"][:, 0])
    assert alpha == pytest.approx(1.0, abs=0.05) and n == 4


def test_random_velocities_give_their_dispersion(cloud, rng):
    v = rng.normal(0.0, 0.7, cloud.shape[0])
    c = dispersion_curve(cloud, v, 1.0, np.ones(cloud.shape[0]), 0.0, [0.1, 0.3])
    np.testing.assert_allclose(c["sigma"][:, 0], 0.7, rtol=0.05)


def test_only_gas_above_the_threshold_counts(cloud):
    rho = np.where(cloud[:, 0] > 0, 2.0, 1.0)
    v = np.where(cloud[:, 0] > 0, 1.0, -5.0)
    c = dispersion_curve(cloud, v, 1.0, rho, 1.5, [0.1, 0.5])
    assert c["n_shocked"] == np.sum(cloud[:, 0] > 0)
    np.testing.assert_allclose(c["sigma"], 0.0, atol=1e-12)


def test_regions_see_periodic_images(rng):
    """A sphere at a periodic wall holds the particles across it: counts as brute force."""
    x = rng.uniform(-1, 1, (5000, 3))
    box = Box(("periodic",) * 3, (-1, -1, -1), (1, 1, 1))
    centres = np.arange(0, 5000, 97)
    counts, _ = region_dispersions(x, x[:, :1], 1.0, centres, 0.3, box)
    d = x[centres][:, None, :] - x[None, :, :]
    d -= 2.0 * np.rint(d / 2.0)
    np.testing.assert_array_equal(counts, ((d ** 2).sum(axis=2) < 0.09).sum(axis=1))


def test_fit_slope_of_a_power_law():
    r = np.logspace(-2, 0, 10)
    a, e, n = fit_slope(r, 3 * r ** 0.43)
    assert a == pytest.approx(0.43) and e < 1e-10 and n == 10
    assert np.isnan(fit_slope(r[:2], r[:2])[0])


def test_head_on_collision_has_zero_dispersion():
    """b = 0 (Section 3.3.1): the clumps meet head on, Sigma_1 = Sigma_2 everywhere."""
    np.testing.assert_array_equal(two_clump_dispersion(0.0, 1.0, [0.1, 0.5, 1.0, 2.0]), 0.0)


@pytest.mark.parametrize("b,r2,radius", [(0.5, 1.0, 0.3), (1.0, 0.5, 0.2), (1.75, 1.0, 0.1),
                                         (1.0, 1.0, 1.2)])
def test_two_clump_dispersion_matches_monte_carlo(b, r2, radius):
    mc = two_clump_monte_carlo(b, r2, radius, 1_000_000, seed=1)
    assert two_clump_dispersion(b, r2, [radius])[0] == pytest.approx(mc, rel=0.02)


@pytest.mark.parametrize("b", [0.1, 0.5, 1.0, 1.75])
def test_two_clump_slope_is_one(b):
    """Figs 3.14: sigma ~ r^1 on the rising part (sizes < (r - b/2)/2), independent of b."""
    r = np.logspace(np.log10(0.05 * (1 - b / 2)), np.log10(0.5 * (1 - b / 2)), 8)
    a, _, _ = fit_slope(r, two_clump_dispersion(b, 1.0, r))
    assert a == pytest.approx(1.0, abs=0.06)


def test_two_clump_maximum_and_overlap_centre():
    """Section 3.3.1: for b >= 0.5 sigma reaches a maximum of ~0.3 v0; equal clumps are centred
    at y = 0."""
    assert overlap_centre(1.0, 1.0) == pytest.approx(0.0, abs=1e-9)
    big = two_clump_dispersion(1.0, 1.0, [3.0])[0]
    assert 0.2 < big < 0.4
    assert two_clump_dispersion(0.1, 1.0, [3.0])[0] < 0.12


def test_random_radii_flatten_the_multiple_collision_slope():
    """Fig 3.16: random b and r2 give a shallower slope than random b alone."""
    radii = np.logspace(-2, 0, 9)
    _, s_b, _, _ = multiple_collision_dispersion(40, 1, "uniform", False, radii)
    _, s_br, _, _ = multiple_collision_dispersion(40, 1, "uniform", True, radii)
    assert fit_slope(radii, s_br)[0] < fit_slope(radii, s_b)[0] - 0.1


def test_bad_analytic_input():
    with pytest.raises(ValueError, match="b="):
        two_clump_dispersion(-1.0)
    with pytest.raises(ValueError, match="b_pdf"):
        multiple_collision_dispersion(3, 1, "cubic")


def test_no_shocked_gas_gives_an_empty_curve(cloud):
    c = dispersion_curve(cloud[:0], np.zeros((0, 3)), 1.0, np.zeros(0), 0.0, [0.1, 0.2])
    assert c["n_shocked"] == 0 and np.all(np.isnan(c["sigma"])) and c["sigma"].shape == (2, 3)
