"""Gravitational softening by the M4 kernel (Price & Monaghan 2007, Appendix A).

A particle of mass m and softening length eps pulls as the mass m W(r, eps) spread by the
engine's cubic spline (`galsph.sph.kernel`, support 2 eps): beyond 2 eps its force and
potential are Newton's exactly, inside they are those of the mass the kernel encloses,

    phi(r) = G m g(q) / eps,       a(r) = -G m (r_vec / eps^3) f(q),       q = r / eps,

    g(q) = 2/3 q^2 - 3/10 q^4 + 1/10 q^5 - 7/5                        0 <= q < 1
           4/3 q^2 - q^3 + 3/10 q^4 - 1/30 q^5 - 8/5 + 1/(15 q)       1 <= q < 2
           -1/q                                                      q >= 2
    f(q) = (dg/dq) / q
         = 4/3 - 6/5 q^2 + 1/2 q^3                                    0 <= q < 1
           8/3 - 3 q + 6/5 q^2 - 1/6 q^3 - 1/(15 q^3)                 1 <= q < 2
           1/q^3                                                      q >= 2

(f is the force divided by r, finite at r = 0).  A pair with different softening lengths takes
the mean of the two kernels, so that the pair forces are equal and opposite and momentum is
conserved to round-off (the symmetrised form of Price & Monaghan 2007, Section 2).
"""
from numba import njit

SUPPORT = 2.0  # softening kernel radius in units of eps: Newtonian beyond


@njit(cache=True, error_model="numpy", inline="always")
def kernel_shapes(q, inv_q):
    """(f(q), g(q)) of the table above from q and 1/q (infinite at q = 0, where it is not
    used): every piece is evaluated and the right one selected, without branches, so that loops
    over pairs vectorise."""
    q2 = q * q
    inv_q3 = inv_q * inv_q * inv_q
    f_inner = 4.0 / 3.0 - 1.2 * q2 + 0.5 * q2 * q
    f_outer = 8.0 / 3.0 - 3.0 * q + 1.2 * q2 - q2 * q / 6.0 - inv_q3 / 15.0
    g_inner = 2.0 / 3.0 * q2 - 0.3 * q2 * q2 + 0.1 * q2 * q2 * q - 1.4
    g_outer = (4.0 / 3.0 * q2 - q2 * q + 0.3 * q2 * q2 - q2 * q2 * q / 30.0 - 1.6
               + inv_q / 15.0)
    f = inv_q3 if q >= 2.0 else (f_inner if q < 1.0 else f_outer)
    g = -inv_q if q >= 2.0 else (g_inner if q < 1.0 else g_outer)
    return f, g


@njit(cache=True, error_model="numpy", inline="always")
def pair_kernel(r, inv_r, eps_i, inv_eps_i, eps_j, inv_eps_j):
    """(F, P) of `pair_terms` from the distance, its inverse and both softenings with their
    inverses (one division per pair, for loops that have the inverses at hand)."""
    fi, gi = kernel_shapes(r * inv_eps_i, inv_r * eps_i)
    fj, gj = kernel_shapes(r * inv_eps_j, inv_r * eps_j)
    f = 0.5 * (fi * inv_eps_i * inv_eps_i * inv_eps_i + fj * inv_eps_j * inv_eps_j * inv_eps_j)
    p = 0.5 * (gi * inv_eps_i + gj * inv_eps_j)
    return f, p


@njit(cache=True, error_model="numpy", inline="always")
def pair_terms(r2, eps_i, eps_j):
    """(F, P) of a pair at squared distance r2: a_i = -G m_j (x_i - x_j) F and
    phi_i = G m_j P, each the mean of the kernels of eps_i and eps_j."""
    r = r2 ** 0.5
    return pair_kernel(r, 1.0 / r, eps_i, 1.0 / eps_i, eps_j, 1.0 / eps_j)
