"""The cloud mass-spectrum fits of thesis Section 6.2.2 (Figs 6.10, 6.12; Clauset et al. 2009)."""
import numpy as np
import pytest

from galsph.analysis.mass_spectrum import (PowerLawFit, binned_least_squares_slope,
                                           fit_power_law, mass_spectrum, sample_power_law)
from galsph.errors import InputError

THESIS_SLOPES = (1.6, 2.35, 3.3)  # Fig 6.10 single- and multi-phase, and CF2


def _fits(alpha, n, seeds, m_max=None):
    """(alpha, alpha_error) of the fits to `seeds` independent samples of n masses."""
    out = []
    for seed in range(seeds):
        m = sample_power_law(np.random.default_rng(seed), n, alpha, 1.0, m_max)
        f = fit_power_law(m, 1.0, m_max)
        out.append((f.alpha, f.alpha_error))
    return np.array(out).T


@pytest.mark.parametrize("alpha", THESIS_SLOPES)
@pytest.mark.parametrize("n", [50, 200, 2000])
def test_ml_fit_recovers_the_slope_within_three_sigma(alpha, n):
    m = sample_power_law(np.random.default_rng(2007), n, alpha, 5000.0)
    f = fit_power_law(m, 5000.0)
    assert isinstance(f, PowerLawFit) and f.n == n and f.m_max is None
    assert abs(f.alpha - alpha) < 3 * f.alpha_error
    assert f.alpha_error == pytest.approx((f.alpha - 1) / np.sqrt(n - 2))


@pytest.mark.parametrize("alpha", THESIS_SLOPES)
def test_ml_fit_is_unbiased_at_fifty_clumps_where_the_binned_fit_is_not(alpha):
    ml = []
    binned = []
    for seed in range(200):
        m = sample_power_law(np.random.default_rng(seed), 50, alpha, 1.0)
        ml.append(fit_power_law(m, 1.0).alpha)
        binned.append(binned_least_squares_slope(m, 1.0)[0])
    ml_bias = np.mean(ml) - alpha
    binned_bias = np.mean(binned) - alpha
    assert abs(ml_bias) < 0.05
    assert binned_bias < -0.1 and abs(binned_bias) > 3 * abs(ml_bias)  # shallow, as the issue says


def test_small_sample_correction_removes_the_bias_of_eq_3_1():
    """At n = 10 eq 3.1 itself (alpha - 1 larger by n / (n - 1)) is 0.15 too steep."""
    n, alpha = 10, 2.35
    fitted, _ = _fits(alpha, n, 2000)
    assert abs(fitted.mean() - alpha) < 0.04
    eq_3_1 = 1 + (fitted - 1) * n / (n - 1)
    assert eq_3_1.mean() - alpha > 0.1


@pytest.mark.parametrize("alpha", THESIS_SLOPES)
def test_quoted_error_matches_the_scatter_over_seeds(alpha):
    fitted, error = _fits(alpha, 50, 200)
    assert error.mean() == pytest.approx(fitted.std(ddof=1), rel=0.25)


@pytest.mark.parametrize("alpha", THESIS_SLOPES + (1.0, 0.5))
def test_truncated_fit_is_unbiased_and_its_curvature_error_matches_the_scatter(alpha):
    fitted, error = _fits(alpha, 200, 200, m_max=100.0)
    assert abs(fitted.mean() - alpha) < 3 * fitted.std(ddof=1) / np.sqrt(fitted.size)
    assert error.mean() == pytest.approx(fitted.std(ddof=1), rel=0.25)


def test_truncated_fit_recovers_the_slope_where_the_untruncated_fit_is_biased():
    """Clumps cut at 100 m_min (CF2 stops at 1.5e5 Msun): the untruncated law reads the missing
    tail as a steeper slope."""
    m = sample_power_law(np.random.default_rng(6), 2000, 1.6, 1.0, 100.0)
    assert m.max() <= 100.0
    truncated = fit_power_law(m, 1.0, 100.0)
    untruncated = fit_power_law(m, 1.0)
    assert truncated.m_max == 100.0 and truncated.n == 2000
    assert abs(truncated.alpha - 1.6) < 3 * truncated.alpha_error
    assert untruncated.alpha - 1.6 > 5 * untruncated.alpha_error
    assert truncated.ks_distance < 0.03 < untruncated.ks_distance


def test_masses_outside_the_range_are_ignored():
    rng = np.random.default_rng(3)
    m = sample_power_law(rng, 300, 2.35, 10.0, 1000.0)
    low = rng.uniform(0.1, 9.99, 500)
    high = rng.uniform(1000.01, 1e5, 50)
    assert fit_power_law(np.concatenate([low, m]), 10.0) == fit_power_law(m, 10.0)
    both = fit_power_law(np.concatenate([high, m, low]), 10.0, 1000.0)
    assert both == fit_power_law(m, 10.0, 1000.0) and both.n == 300
    assert binned_least_squares_slope(np.concatenate([m, low]), 10.0) == \
        binned_least_squares_slope(m, 10.0)


def test_ks_distance_tells_a_power_law_from_a_lognormal():
    rng = np.random.default_rng(11)
    power = fit_power_law(sample_power_law(rng, 2000, 2.35, 1.0), 1.0)
    lognormal = fit_power_law(np.exp(rng.normal(0.0, 1.0, 4000)), 1.0)
    assert power.ks_distance < 0.03
    assert lognormal.ks_distance > 0.07


def test_sample_respects_its_range():
    rng = np.random.default_rng(5)
    m = sample_power_law(rng, 1000, 0.5, 2.0, 20.0)
    assert m.min() >= 2.0 and m.max() <= 20.0
    assert fit_power_law(m, 2.0, 20.0).ks_distance < 0.04
    assert sample_power_law(rng, 1000, 3.3, 2.0).min() >= 2.0


def test_mass_spectrum_bins():
    df = mass_spectrum([1.0, 1.5, 2.0, 5.0, 9.9, 0.5], bins_per_decade=2, m_min=1.0)
    assert list(df.columns) == ["m_lo", "m_hi", "m_mid", "n", "dndm", "dndm_err"]
    np.testing.assert_allclose(df.m_lo, [1.0, 10 ** 0.5])
    np.testing.assert_allclose(df.m_hi, [10 ** 0.5, 10.0])
    np.testing.assert_allclose(df.m_mid, [10 ** 0.25, 10 ** 0.75])
    assert list(df.n) == [3, 2]
    width = df.m_hi - df.m_lo
    np.testing.assert_allclose(df.dndm, df.n / width)
    np.testing.assert_allclose(df.dndm_err, np.sqrt(df.n) / width)
    # m_min defaults to the smallest mass, which lies in the first bin
    assert mass_spectrum([0.5, 1.0, 7.0], bins_per_decade=1).n.tolist() == [2, 1]


def test_binned_spectrum_of_a_large_sample_has_the_slope():
    m = sample_power_law(np.random.default_rng(8), 20000, 2.35, 1.0, 1e3)
    alpha, error, nbins = binned_least_squares_slope(m, 1.0)
    assert nbins == 15 and abs(alpha - 2.35) < 0.05 and error > 0


M = [1.0, 2.0, 3.0, 4.0]


@pytest.mark.parametrize("call", [
    lambda: fit_power_law([], 1.0),
    lambda: fit_power_law([2.0], 1.0),
    lambda: fit_power_law([0.5, 0.7, 3.0], 1.0),
    lambda: fit_power_law([1.0, -2.0, 3.0], 1.0),
    lambda: fit_power_law([1.0, 0.0, 3.0], 1.0),
    lambda: fit_power_law([1.0, np.nan, 3.0], 1.0),
    lambda: fit_power_law([1.0, np.inf, 3.0], 1.0),
    lambda: fit_power_law(M, 0.0),
    lambda: fit_power_law(M, -1.0),
    lambda: fit_power_law(M, np.nan),
    lambda: fit_power_law(M, 2.0, 2.0),
    lambda: fit_power_law(M, 2.0, 1.0),
    lambda: fit_power_law(M, 1.0, np.inf),
    lambda: fit_power_law([1.0, 1.0, 1.0], 1.0),
    lambda: fit_power_law([1.0, 1.0, 1.0], 1.0, 4.0),
    lambda: fit_power_law([4.0, 4.0, 4.0], 1.0, 4.0),
    lambda: sample_power_law(np.random.default_rng(0), 10, 1.0, 1.0),
    lambda: sample_power_law(np.random.default_rng(0), 10, 0.5, 1.0),
    lambda: sample_power_law(np.random.default_rng(0), 10, 2.35, 0.0),
    lambda: sample_power_law(np.random.default_rng(0), 10, 2.35, 2.0, 1.0),
    lambda: binned_least_squares_slope([1.0], 1.0),
    lambda: binned_least_squares_slope(M, 1.0, bins_per_decade=0),
    lambda: mass_spectrum([]),
    lambda: mass_spectrum(M, bins_per_decade=-1),
    lambda: mass_spectrum(M, m_min=10.0),
])
def test_bad_input_raises_input_error_with_one_line(call):
    with pytest.raises(InputError) as err:
        call()
    assert "\n" not in str(err.value) and str(err.value)
