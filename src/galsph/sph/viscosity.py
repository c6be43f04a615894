"""Artificial viscosity: Monaghan & Gingold (1983) pair term (eq 2.10) and the Morris & Monaghan
(1997) switch (eqs 2.11-2.12).

eq 2.10 is implemented in the form of Monaghan & Gingold (1983),

    Pi_ij = (-alpha_ij c_ij mu_ij + beta_ij mu_ij^2) / rho_ij,   mu_ij = h_ij v_ij.r_ij / (r_ij^2 + 0.01 h_ij^2)

for approaching pairs (v_ij.r_ij < 0) and 0 otherwise, with pair means of h, c, rho and alpha.
The thesis prints alpha factored out of both terms (alpha beta mu^2); with the default
beta = 2 alpha of Section 2.2 the two agree only for alpha = 1, so we keep the original paper's
form, in which beta alone sets the quadratic (von Neumann-Richtmyer) term.  The 0.01 h^2 in the
denominator is the usual guard against r -> 0 (Monaghan 1992); the thesis omits it.
"""
from numba import njit, prange


@njit(cache=True, error_model="numpy", inline="always")
def pair_viscosity(vdotr, r2, hbar, cbar, rhobar, alpha_ij, beta_ij):
    """(Pi_ij, mu_ij) of eq 2.10; vdotr = (v_i - v_j).(r_i - r_j).

    Written without a branch (mu = 0 for receding pairs): about half the pairs approach, and a
    mispredicted test costs more than the arithmetic.
    """
    mu = hbar * min(vdotr, 0.0) / (r2 + 0.01 * hbar * hbar)
    return (-alpha_ij * cbar * mu + beta_ij * mu * mu) / rhobar, mu


@njit(cache=True, error_model="numpy", parallel=True)
def alpha_rate(idx, alpha, divv, c, h, alpha_star, c1, source_factor, out):
    """d alpha / dt of eq 2.12: decay to alpha* on h/(C1 c) plus source_factor max(-div v, 0)."""
    for k in prange(idx.shape[0]):
        i = idx[k]
        out[i] = -(alpha[i] - alpha_star) * c1 * c[i] / h[i] + source_factor * max(-divv[i], 0.0)
