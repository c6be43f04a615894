"""Pressure and viscous forces (eq 2.6), the energy equation and the XSPH velocity (eq 2.13).

For each active particle i, summing over neighbours j (or their mirror images) within
2 max(h_i, h_j):

    dv_i/dt = - sum_j m_j (P_i/rho_i^2 + P_j/rho_j^2 + Pi_ij) grad_i W_ij                (2.6)
    du_i/dt =   sum_j m_j (P_i/rho_i^2 + Pi_ij/2) (v_i - v_j) . grad_i W_ij
    v-hat_i = v_i + epsilon sum_j (m_j/rho_j) (v_j - v_i) W_ij                          (2.13)

with the symmetrised kernel W_ij = [W(r_ij, h_i) + W(r_ij, h_j)]/2 (Hernquist & Katz 1989), so
that every pair term is antisymmetric: total momentum, and with the energy equation total
energy, are conserved up to round-off and time-integration error.  The energy equation includes
viscous heating (the Pi_ij/2 term).  Pi_ij is eq 2.10 (see `viscosity`).
"""
import math

import numpy as np
from numba import njit, prange

from .kernel import dw_q, w_q
from .neighbours import BLOCK, CHUNKS, compact, fill_leaf, leaf_buffer
from .viscosity import pair_viscosity

# pairs gathered and evaluated together by one vectorised loop (`_pair_block`)
PAIR_BLOCK = 64


@njit(cache=True, error_model="numpy", inline="always")
def pair_terms(d0, d1, d2, r2, dv0, dv1, dv2, hi, hinv_i, gn_i, wn_i, ci, rhoi, pri, alphai,
               hj, hinv_j, gn_j, wn_j, cj, rhoj, prj, alphaj, mj, beta_fixed, xsph):
    """What neighbour j contributes to particle i; d = r_i - r_j, dv = v_i - v_j.

    Returns (f, heat, wbar, mu): dv_i/dt gains -f d (eq 2.6), du_i/dt gains `heat`, the XSPH sum
    gains -wbar dv (eq 2.13, before the factor epsilon), and mu_ij (eq 2.10) for the Courant
    condition.  Swapping i and j gives f_ji = f_ij m_i / m_j: the pair force is antisymmetric.
    """
    rr = math.sqrt(r2)
    qi = rr * hinv_i
    qj = rr * hinv_j
    grad = 0.5 * (gn_i * dw_q(qi) + gn_j * dw_q(qj))
    vdotr = dv0 * d0 + dv1 * d1 + dv2 * d2
    alpha_ij = 0.5 * (alphai + alphaj)
    beta_ij = beta_fixed if beta_fixed >= 0.0 else 2.0 * alpha_ij
    visc, mu = pair_viscosity(vdotr, r2, 0.5 * (hi + hj), 0.5 * (ci + cj), 0.5 * (rhoi + rhoj),
                              alpha_ij, beta_ij)
    g = mj * grad * (1.0 / rr)
    wbar = 0.0
    if xsph:
        wbar = mj / rhoj * 0.5 * (wn_i * w_q(qi) + wn_j * w_q(qj))
    return g * (pri + prj + visc), g * (pri + 0.5 * visc) * vdotr, wbar, mu


@njit(cache=True, error_model="numpy")
def _force_set(xi0, xi1, xi2, h_i, n, buf, r2, keep, sel):
    """Buffer positions of the candidates j with 0 < r_ij < 2 max(h_i, h_j), in buffer order,
    with r^2 in `r2`; returns the count."""
    for b in range(n):
        d0 = xi0 - buf[0, b]
        d1 = xi1 - buf[1, b]
        d2 = xi2 - buf[2, b]
        rr = d0 * d0 + d1 * d1 + d2 * d2
        hm = max(h_i, buf[3, b])
        r2[b] = rr
        keep[b] = (rr < 4.0 * hm * hm) & (rr != 0.0)
    return compact(n, keep, sel)


@njit(cache=True, error_model="numpy", parallel=True)
def force_pass(leaves, active, slice_offsets, slices, depth, start, end, box_lo, box_hi, hmax, x,
               v, m, h, hinv, wnorm, gnorm, rho, c, p_over_rho2, alpha, beta_fixed, bins, signs,
               offsets, epsilon, acc, dudt, xsph, mu_max, neighbour_bin):
    """Accelerations, du/dt and XSPH corrections (epsilon * sum) of the active particles.

    The candidate leaves must be complete to 2 max(h_i, h_j).  Also returns, per particle, the
    largest approaching |mu_ij| (for the Courant condition) and the deepest timestep bin among
    its neighbours (for the timestep limiter).  `beta_fixed` < 0 means beta_ij = 2 alpha_ij.
    hinv, wnorm, gnorm are 1/h, sigma/h^d and sigma/h^(d+1) per particle
    (`kernel.kernel_norms`).
    """
    nleaf = leaves.shape[0]
    for t in prange(CHUNKS):
        bufs = leaf_buffer(256)
        P = np.empty((16, PAIR_BLOCK))
        out = np.empty((4, PAIR_BLOCK))
        qlo = np.empty(3)
        qhi = np.empty(3)
        for blk in range(t, (nleaf + BLOCK - 1) // BLOCK, CHUNKS):
            for c_ in range(blk * BLOCK, min(blk * BLOCK + BLOCK, nleaf)):
                k, nb, _, _, bufs = fill_leaf(c_, leaves, slice_offsets, slices, depth, start,
                                              end, box_lo, box_hi, hmax, active, x, h, v, 1.0,
                                              True, signs, offsets, bufs, qlo, qhi)
                buf, pj, pm, r2, keep, sel = bufs
                for i in range(start[k], end[k]):
                    if active[i]:
                        _particle_forces(i, nb, buf, pj, r2, keep, sel, P, out, x, v, m, h, hinv,
                                         wnorm, gnorm, rho, c, p_over_rho2, alpha, beta_fixed,
                                         bins, epsilon, acc, dudt, xsph, mu_max, neighbour_bin)


@njit(cache=True, error_model="numpy")
def _pair_block(nq, P, out, hi_, hinv_i, gn_i, wn_i, ci, rhoi, pri, ali, beta_fixed, xs_on):
    """pair_terms of nq gathered pairs (P rows: d, r^2, dv, then h, hinv, gnorm, wnorm, c, rho,
    P/rho^2, alpha, m of j) into out rows (f, heat, wbar, mu): one vectorised loop."""
    for q in range(nq):
        f, heat, wbar, mu = pair_terms(
            P[0, q], P[1, q], P[2, q], P[3, q], P[4, q], P[5, q], P[6, q], hi_, hinv_i, gn_i,
            wn_i, ci, rhoi, pri, ali, P[7, q], P[8, q], P[9, q], P[10, q], P[11, q], P[12, q],
            P[13, q], P[14, q], P[15, q], beta_fixed, xs_on)
        out[0, q] = f
        out[1, q] = heat
        out[2, q] = wbar
        out[3, q] = mu


@njit(cache=True, error_model="numpy", inline="always")
def _particle_forces(i, nb, buf, pj, r2, keep, sel, P, out, x, v, m, h, hinv, wnorm, gnorm, rho,
                     c, p_over_rho2, alpha, beta_fixed, bins, epsilon, acc, dudt, xsph, mu_max,
                     neighbour_bin):
    """The sums of eqs 2.6 and 2.13 and the energy equation for particle i over the buffered
    candidates, PAIR_BLOCK pairs at a time: gathered into P, evaluated by `_pair_block`, summed.
    """
    xi0, xi1, xi2 = x[i, 0], x[i, 1], x[i, 2]
    vi0, vi1, vi2 = v[i, 0], v[i, 1], v[i, 2]
    hi_ = h[i]
    n = _force_set(xi0, xi1, xi2, hi_, nb, buf, r2, keep, sel)
    xs_on = epsilon > 0.0
    a0 = 0.0
    a1 = 0.0
    a2 = 0.0
    du = 0.0
    xs0 = 0.0
    xs1 = 0.0
    xs2 = 0.0
    mumax = 0.0
    nbb = bins[i]
    for q0 in range(0, n, PAIR_BLOCK):
        nq = min(PAIR_BLOCK, n - q0)
        for q in range(nq):
            b = sel[q0 + q]
            j = pj[b]
            P[0, q] = xi0 - buf[0, b]
            P[1, q] = xi1 - buf[1, b]
            P[2, q] = xi2 - buf[2, b]
            P[3, q] = r2[b]
            P[4, q] = vi0 - buf[4, b]
            P[5, q] = vi1 - buf[5, b]
            P[6, q] = vi2 - buf[6, b]
            P[7, q] = buf[3, b]
            P[8, q] = hinv[j]
            P[9, q] = gnorm[j]
            P[10, q] = wnorm[j]
            P[11, q] = c[j]
            P[12, q] = rho[j]
            P[13, q] = p_over_rho2[j]
            P[14, q] = alpha[j]
            P[15, q] = m[j]
            nbb = max(nbb, bins[j])
        _pair_block(nq, P, out, hi_, hinv[i], gnorm[i], wnorm[i], c[i], rho[i], p_over_rho2[i],
                    alpha[i], beta_fixed, xs_on)
        for q in range(nq):
            f = out[0, q]
            wbar = out[2, q]
            a0 -= f * P[0, q]
            a1 -= f * P[1, q]
            a2 -= f * P[2, q]
            du += out[1, q]
            xs0 -= wbar * P[4, q]
            xs1 -= wbar * P[5, q]
            xs2 -= wbar * P[6, q]
            mumax = max(mumax, -out[3, q])
    acc[i, 0] = a0
    acc[i, 1] = a1
    acc[i, 2] = a2
    dudt[i] = du
    xsph[i, 0] = epsilon * xs0
    xsph[i, 1] = epsilon * xs1
    xsph[i, 2] = epsilon * xs2
    mu_max[i] = mumax
    neighbour_bin[i] = nbb
