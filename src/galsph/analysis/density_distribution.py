"""The distribution of mass with density (thesis Figs 4.3, 6.3).

"The distribution of mass as a function of gas density" (Fig 4.3, the 50 K run at 0, 100 and
280 Myr; Fig 6.3, the single- and two-phase runs at 100 Myr): the mass of the particles in
bins of log10 SPH density. `mass_by_density` gives the table; `distribution_distance` the
largest difference of two cumulative mass fractions in log density (a Kolmogorov-Smirnov
distance, 0 for identical distributions), which measures "does not change significantly after
~100 Myr".
"""
import numpy as np
import pandas as pd

from ..errors import InputError

# 1e-5 .. 1e3 Msun pc^-3 in 0.1 dex: the thesis's Fig 4.3 spans 1e-4 to ~30
DEFAULT_EDGES = np.round(np.arange(-5.0, 3.0001, 0.1), 10)


def mass_by_density(rho, mass, log_edges=DEFAULT_EDGES):
    """Mass per bin of log10 rho (rho in Msun pc^-3): DataFrame log_rho_lo, log_rho_hi,
    log_rho_mid, mass (Msun), fraction (of the total mass, including any outside the bins)."""
    rho = np.asarray(rho, dtype=float)
    mass = np.asarray(mass, dtype=float)
    if rho.shape != mass.shape:
        raise InputError("mass_by_density: rho and mass must have the same length")
    if np.any(~(rho > 0)):
        raise InputError("mass_by_density: densities must be positive")
    edges = np.asarray(log_edges, dtype=float)
    m, _ = np.histogram(np.log10(rho), bins=edges, weights=mass)
    total = mass.sum()
    return pd.DataFrame({"log_rho_lo": edges[:-1], "log_rho_hi": edges[1:],
                         "log_rho_mid": 0.5 * (edges[1:] + edges[:-1]), "mass": m,
                         "fraction": m / total if total > 0 else m})


def distribution_distance(rho_a, mass_a, rho_b, mass_b):
    """Largest difference of the cumulative mass fractions of two sets in log density."""
    grid = np.sort(np.concatenate([np.log10(rho_a), np.log10(rho_b)]))

    def cdf(rho, mass):
        order = np.argsort(np.log10(rho))
        lr = np.log10(np.asarray(rho)[order])
        c = np.cumsum(np.asarray(mass)[order]) / np.sum(mass)
        k = np.searchsorted(lr, grid, side="right")
        return np.where(k > 0, c[np.maximum(k - 1, 0)], 0.0)

    return float(np.max(np.abs(cdf(rho_a, mass_a) - cdf(rho_b, mass_b))))
