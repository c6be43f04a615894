"""Cloud mass spectrum dN/dM ~ M^-alpha: the slopes of thesis Section 6.2.2 (Figs 6.10, 6.12).

The thesis quotes alpha ~ 2.35 (multi-phase) and ~ 1.6 (single-phase) for the CF1 clumps of
more than 30 particles (Fig 6.10), ~ 3.3 and ~ 2.6 for CF2, whose clumps stop at 1.5e5 Msun, and
~ 2.25 (arm) and ~ 2.9 (interarm, cut off near 3e4 Msun) in Fig 6.12, without saying how the
slopes were fitted. Here the slope is a maximum-likelihood (ML) fit to the masses themselves
(Clauset, Shalizi & Newman 2009, SIAM Rev 51, 661), which needs no bins. A least-squares fit to
the binned spectrum is kept for comparison only: with tens of clumps, empty bins drop out of it
and the log of a small count is a biased estimate of the log of its mean, so its slope is biased.

With x = ln(M / m_min), a power law above m_min is an exponential law in x of rate a = alpha - 1;
cut at m_max it is that law truncated to [0, L], L = ln(m_max / m_min).

Untruncated (m_max None). S = sum x_i is Gamma(n, a) distributed, so Clauset et al.'s eq 3.1,
alpha = 1 + n / S, has mean alpha + (alpha - 1) / (n - 1) (+0.03 at alpha = 2.35, n = 50). We use
alpha = 1 + (n - 1) / S, eq 3.1 with alpha - 1 scaled by (n - 1) / n, which is exactly unbiased,
and quote the error (alpha - 1) / sqrt(n - 2): the exact standard deviation of this estimator
with the estimate in place of the true alpha (its mean is the true standard deviation). For
large n these are eq 3.1 and its error (alpha - 1) / sqrt(n); at n = 2 the variance does not
exist and the error is inf.

Truncated ([m_min, m_max]). The log-likelihood is strictly concave in alpha (an exponential family
in x), so its maximum is the one root of the score equation mean(x) = E_alpha[x], found by
scipy.optimize.brentq in a bracket that always holds it. No closed-form bias correction exists,
so the O(1/n) bias remains. The error is 1 / sqrt(I), I = -d^2 ln L / d alpha^2 = n Var_alpha(x),
the observed Fisher information (equal to the expected one here). alpha <= 1 is allowed.

The KS distance is max |S(M) - P(M)| between the empirical and the fitted cumulative
distributions of the masses used (Clauset et al. Section 3.3).
"""
import dataclasses
import math

import numpy as np
import pandas as pd
from scipy import optimize

from ..errors import InputError
from .dispersion import fit_slope

_SERIES = 1e-2  # below this |t| = |alpha - 1| L the truncated moments use their Taylor series


@dataclasses.dataclass(frozen=True)
class PowerLawFit:
    """ML fit of dN/dM ~ M^-alpha to the n masses in [m_min, m_max] (m_max None: no upper cut);
    alpha_error is 1 sigma, ks_distance the KS distance of those masses from the fitted law."""
    alpha: float
    alpha_error: float
    n: int
    m_min: float
    m_max: float | None
    ks_distance: float


def _check_range(who, m_min, m_max):
    if not (math.isfinite(m_min) and m_min > 0):
        raise InputError(f"{who}: m_min must be positive and finite (got {m_min})")
    if m_max is not None and not (math.isfinite(m_max) and m_max > m_min):
        raise InputError(f"{who}: m_max must be finite and exceed m_min (got m_min={m_min}, "
                         f"m_max={m_max})")


def _select(who, masses, m_min, m_max=None):
    """The masses in [m_min, m_max] (m_min None: the smallest mass) and m_min, checked."""
    m = np.asarray(masses, dtype=float).ravel()
    bad = int(np.count_nonzero(~(np.isfinite(m) & (m > 0))))
    if bad:
        raise InputError(f"{who}: masses must be positive and finite ({bad} of {m.size} are not)")
    if m.size < 2:
        raise InputError(f"{who}: need at least 2 masses (got {m.size})")
    m_min = float(m.min()) if m_min is None else float(m_min)
    _check_range(who, m_min, m_max)
    keep = (m >= m_min) if m_max is None else (m >= m_min) & (m <= m_max)
    if np.count_nonzero(keep) < 2:
        raise InputError(f"{who}: {np.count_nonzero(keep)} of the {m.size} masses lie in "
                         f"[{m_min}, {m_max if m_max is not None else 'inf'}]; need at least 2")
    return m[keep], m_min


def _trunc_mean(t):
    """E[x] / L for the exponential law of rate t / L truncated to [0, L]."""
    if abs(t) < _SERIES:
        return 0.5 - t / 12.0 + t ** 3 / 720.0
    if t < 0:
        return 1.0 - _trunc_mean(-t)
    return 1.0 / t + math.exp(-t) / math.expm1(-t)


def _trunc_var(t):
    """Var[x] / L^2 for the same law (even in t)."""
    t = abs(t)
    if t < _SERIES:
        return 1.0 / 12.0 - t * t / 240.0 + t ** 4 / 6048.0
    return 1.0 / (t * t) - math.exp(-t) / math.expm1(-t) ** 2


def _trunc_cdf(y, t):
    """P(x / L <= y) for the same law."""
    if t < 0:
        return 1.0 - _trunc_cdf(1.0 - y, -t)
    return y if t == 0 else np.expm1(-t * y) / np.expm1(-t)


def _trunc_ppf(u, t):
    """Inverse of _trunc_cdf."""
    if t < 0:
        return 1.0 - _trunc_ppf(1.0 - u, -t)
    return u if t == 0 else -np.log1p(u * np.expm1(-t)) / t


def _ks_distance(cdf):
    """KS distance of a sample from a law, given the law's CDF at the sorted sample."""
    n = cdf.size
    i = np.arange(1, n + 1)
    return float(max(np.max(i / n - cdf), np.max(cdf - (i - 1) / n)))


def fit_power_law(masses, m_min, m_max=None):
    """ML fit of dN/dM ~ M^-alpha to the masses in [m_min, m_max] (Section 6.2.2; Clauset et al.
    2009): unbiased closed form without m_max, numerical maximum with it (module docstring)."""
    m, m_min = _select("fit_power_law", masses, m_min, m_max)
    x = np.sort(np.log(m / m_min))
    n = x.size
    if m_max is None:
        s = float(x.sum())
        if s == 0:
            raise InputError(f"fit_power_law: all {n} masses equal m_min; no slope to fit")
        alpha = 1.0 + (n - 1) / s
        error = (alpha - 1.0) / math.sqrt(n - 2) if n > 2 else math.inf
        cdf = -np.expm1(-(alpha - 1.0) * x)
    else:
        big_l = math.log(m_max / m_min)
        r = float(x.mean()) / big_l
        if not 0 < r < 1:
            raise InputError(f"fit_power_law: all {n} masses sit at m_min or at m_max; "
                             "no slope to fit")
        t = optimize.brentq(lambda t: _trunc_mean(t) - r, -1.0 / (1.0 - r), 1.0 / r)
        alpha = 1.0 + t / big_l
        error = 1.0 / (big_l * math.sqrt(n * _trunc_var(t)))
        cdf = _trunc_cdf(x / big_l, t)
    return PowerLawFit(float(alpha), float(error), int(n), m_min,
                       None if m_max is None else float(m_max), _ks_distance(cdf))


def sample_power_law(rng, n, alpha, m_min, m_max=None):
    """n masses from dN/dM ~ M^-alpha on [m_min, m_max] (m_max None: no upper cut; then alpha
    must exceed 1) by inverse-CDF sampling with the numpy Generator rng."""
    _check_range("sample_power_law", m_min, m_max)
    if m_max is None and not alpha > 1:
        raise InputError(f"sample_power_law: alpha must exceed 1 without m_max (got {alpha})")
    u = rng.random(n)
    if m_max is None:
        return m_min * np.exp(-np.log1p(-u) / (alpha - 1.0))
    big_l = math.log(m_max / m_min)
    y = _trunc_ppf(u, (alpha - 1.0) * big_l)
    return np.clip(m_min * np.exp(big_l * y), m_min, m_max)


def _bins(m, m_min, bins_per_decade):
    """Edges m_min 10^(k / bins_per_decade), k = 0..K, and counts of the masses m >= m_min."""
    if not (math.isfinite(bins_per_decade) and bins_per_decade > 0):
        raise InputError(f"bins_per_decade must be positive (got {bins_per_decade})")
    k = np.floor(bins_per_decade * np.log10(m / m_min)).astype(np.int64)
    counts = np.bincount(k)
    return m_min * 10.0 ** (np.arange(counts.size + 1) / bins_per_decade), counts


def binned_least_squares_slope(masses, m_min, bins_per_decade=5):
    """For comparison only: least-squares fit of log dN/dM against log M over the non-empty
    logarithmic bins above m_min (as a reading of Figs 6.10, 6.12 by eye would do). Returns
    (alpha, its standard error, number of bins), alpha minus the fitted slope; NaN if < 3 bins.
    Biased at small clump counts: use fit_power_law."""
    m, m_min = _select("binned_least_squares_slope", masses, m_min)
    edges, counts = _bins(m, m_min, bins_per_decade)
    slope, error, nbins = fit_slope(np.sqrt(edges[:-1] * edges[1:]), counts / np.diff(edges))
    return -slope, error, nbins


def mass_spectrum(masses, bins_per_decade=5, m_min=None):
    """Differential spectrum dN/dM in logarithmic bins from m_min (None: the smallest mass) for
    plotting, as Figs 6.10 and 6.12: DataFrame m_lo, m_hi, m_mid (geometric centre), n,
    dndm = n / (m_hi - m_lo) and its Poisson error dndm_err = sqrt(n) / (m_hi - m_lo)."""
    m, m_min = _select("mass_spectrum", masses, m_min)
    edges, counts = _bins(m, m_min, bins_per_decade)
    width = np.diff(edges)
    return pd.DataFrame({"m_lo": edges[:-1], "m_hi": edges[1:],
                         "m_mid": np.sqrt(edges[:-1] * edges[1:]), "n": counts,
                         "dndm": counts / width, "dndm_err": np.sqrt(counts) / width})
