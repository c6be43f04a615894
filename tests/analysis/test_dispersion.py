"""The dispersion measurement of thesis Section 3.2.4 and the analytic collisions of 3.3."""
import numpy as np
import pytest

from galsph.analysis.dispersion import (dispersion_curve, fit_range, fit_slope,
                                        gaussian_field_dispersion, gaussian_velocity_field,
                                        local_slopes, multiple_collision_dispersion,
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


def test_local_slopes_of_a_broken_power_law():
    """Centred differences give a power law's exponent exactly; missing sizes are skipped."""
    r = np.logspace(-2, 0, 15)
    sigma = np.where(r < 0.1, r, 0.1 * (r / 0.1) ** 0.3)
    sigma[3] = np.nan
    s = local_slopes(r, sigma)
    assert np.isnan(s[3])
    np.testing.assert_allclose(s[[0, 1, 2, 4, 5]], 1.0)
    np.testing.assert_allclose(s[r > 0.2], 0.3)


def _kernel_power_plateau(r, h, slope, r_flat):
    """sigma ~ r below 3 h (a smoothed field), r^slope up to r_flat, flat beyond."""
    s = np.where(r < 3 * h, r / (3 * h), (r / (3 * h)) ** slope)
    return np.minimum(s, (r_flat / (3 * h)) ** slope)


def test_fit_range_keeps_the_resolved_power_law():
    """From 3 h to the last size before sigma levels off, the fit returns the power law's
    exponent, whatever the kernel does below 3 h and however long the plateau."""
    r = np.logspace(-2, 0, 15)
    h = 0.01
    for r_flat in (0.2, 0.5, 2.0):
        sigma = _kernel_power_plateau(r, h, 0.45, r_flat)
        lo, hi = fit_range(r, sigma, h)
        assert lo == pytest.approx(0.03)
        assert hi == pytest.approx(r[r < r_flat][-1] if r_flat < 0.5 else 0.5)
        assert fit_slope(r, sigma, lo, hi)[0] == pytest.approx(0.45, abs=1e-9)
        # the old range, 2 h to 0.5, takes in the kernel's slope and the plateau
        if r_flat < 0.5:
            assert abs(fit_slope(r, sigma, 2 * h, 0.5)[0] - 0.45) > 0.05


def test_fit_range_stops_below_a_step_steeper_than_r():
    """A flat sigma that steps up by 2.5 over one size interval (a region reaching the
    uniform slab's second layer, benchmarks/2026-12-25-ch3-uniform-sp) and levels off again:
    the fit ends below the step and finds the flat part, where the plateau rule alone would
    fit through the step."""
    r = np.logspace(-2, 0, 15)
    h = 0.01
    sigma = np.where(r < 3 * h, r / (3 * h), 1.0) * np.where(r > 0.2, 2.5, 1.0)
    sigma *= 1.0 + 0.01 * np.cos(7.0 * np.arange(r.size))  # a little noise on the flat parts
    lo, hi = fit_range(r, sigma, h)
    assert hi == pytest.approx(r[r <= 0.2][-1])
    assert abs(fit_slope(r, sigma, lo, hi)[0]) < 0.05
    lo_all, hi_all = fit_range(r, sigma, h, jump=np.inf)
    assert hi_all > 0.2
    assert fit_slope(r, sigma, lo_all, hi_all)[0] > 0.2


@pytest.mark.parametrize("slope", [0.3, 0.95])
def test_fit_range_keeps_a_power_law_shallower_than_r(slope):
    """A resolved power law below r^1, however steep, is not cut by the step rule."""
    r = np.logspace(-2, 0, 15)
    h = 0.01
    sigma = _kernel_power_plateau(r, h, slope, 0.3)
    assert fit_range(r, sigma, h) == fit_range(r, sigma, h, jump=np.inf)


def test_fit_range_of_a_flat_curve_resolves_no_slope():
    """sigma flat from 3 h on (uniform gas, Section 3.2.4): fewer than 3 sizes lie in the
    range, and no slope is fitted."""
    r = np.logspace(-2, 0, 15)
    sigma = np.minimum(r / 0.03, 1.0)
    lo, hi = fit_range(r, sigma, 0.01)
    assert ((r >= lo) & (r <= hi)).sum() < 3
    assert np.isnan(fit_slope(r, sigma, lo, hi)[0])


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


@pytest.fixture(scope="module")
def synthetic():
    """20000 particles at random in a periodic unit cube carrying a Gaussian random velocity
    field with sigma(r) ~ r^0.5 (`gaussian_velocity_field`); h as an SPH run of that N has."""
    n = 20000
    x = np.random.default_rng(1).uniform(0.0, 1.0, (n, 3))
    box = Box(("periodic",) * 3, (0.0,) * 3, (1.0,) * 3)
    h = 1.2 * n ** (-1.0 / 3.0)
    sizes = np.logspace(np.log10(1.5 * h), np.log10(0.25), 8)
    return x, box, h, sizes, gaussian_velocity_field(x, 0.5, seed=2)


@pytest.mark.parametrize("noise", [0.0, 0.3])
def test_synthetic_field_dispersion_is_measured(synthetic, noise):
    """The measurement on a field whose answer is known: the root mean square of the regions'
    dispersions is the field's own sigma(r) (from its Fourier amplitudes) to 4% from 1.5 h to
    a quarter of the box, particle noise adds in quadrature, the thesis's mean over regions
    lies at most 7% below the rms, and its fitted slope is the field's to 0.05."""
    x, box, h, sizes, v = synthetic
    v = v + noise * np.random.default_rng(5).normal(size=v.size)
    n = v.size
    c = dispersion_curve(x, v, 1.0 / n, np.ones(n), -np.inf, sizes, box=box, max_regions=200)
    expected = np.sqrt(gaussian_field_dispersion(sizes, 0.5, seed=2) ** 2 + noise ** 2)
    rms, mean = c["sigma_rms"][:, 0], c["sigma"][:, 0]
    np.testing.assert_allclose(rms, expected, rtol=0.04)
    assert np.all(mean <= rms) and np.all(mean > 0.93 * rms)
    measured = fit_slope(sizes, mean, 2.0 * h, 0.25)[0]
    assert measured == pytest.approx(fit_slope(sizes, expected, 2.0 * h, 0.25)[0], abs=0.05)


def test_synthetic_field_variance_and_bad_slope():
    """The field's sigma over regions much larger than the box is its variance at random
    points (the interpolation's window included, to 1%); slopes outside (0, 1) are refused."""
    x = np.random.default_rng(0).uniform(0.0, 1.0, (200000, 3))
    for slope in (0.3, 0.7):
        var = gaussian_velocity_field(x, slope, seed=2, grid=64).var()
        assert gaussian_field_dispersion([100.0], slope, seed=2, grid=64)[0] ** 2 == \
            pytest.approx(var, rel=0.01)
    with pytest.raises(ValueError, match="slope"):
        gaussian_velocity_field(x, 1.0, seed=0)
