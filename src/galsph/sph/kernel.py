"""M4 cubic spline kernel (Monaghan & Lattanzio 1985), support 2h, in 1, 2 and 3 dimensions.

W(r, h) = sigma_d / h^d * w(q),  q = r/h,
    w(q) = 1 - 3/2 q^2 + 3/4 q^3   for 0 <= q < 1,
           1/4 (2 - q)^3           for 1 <= q < 2,
           0                       otherwise,
with sigma_1 = 2/3, sigma_2 = 10/(7 pi), sigma_3 = 1/pi, so that the integral of W over space is 1
(thesis eqs 2.1-2.3).  All functions are scalar numba functions used inside the engine's pair loops.
"""
import math

import numpy as np
from numba import njit, prange

SUPPORT = 2.0  # kernel radius in units of h


@njit(cache=True, error_model="numpy", inline="always")
def sigma(ndim):
    """Normalisation constant sigma_d of the M4 kernel."""
    if ndim == 1:
        return 2.0 / 3.0
    if ndim == 2:
        return 10.0 / (7.0 * math.pi)
    return 1.0 / math.pi


@njit(cache=True, error_model="numpy", inline="always")
def w_q(q):
    """Dimensionless kernel shape w(q) = (2 - q)_+^3 / 4 - (1 - q)_+^3 (the same polynomials as
    above, written without branches: the pair loops mispredict a q < 1 test)."""
    a = max(2.0 - q, 0.0)
    b = max(1.0 - q, 0.0)
    return 0.25 * a * a * a - b * b * b


@njit(cache=True, error_model="numpy", inline="always")
def dw_q(q):
    """Derivative dw/dq = -3/4 (2 - q)_+^2 + 3 (1 - q)_+^2."""
    a = max(2.0 - q, 0.0)
    b = max(1.0 - q, 0.0)
    return -0.75 * a * a + 3.0 * b * b


@njit(cache=True, error_model="numpy", inline="always")
def kernel(r, h, ndim):
    """W(r, h)."""
    return sigma(ndim) / h ** ndim * w_q(r / h)


@njit(cache=True, error_model="numpy", inline="always")
def kernel_dr(r, h, ndim):
    """dW/dr (<= 0); the gradient is dW/dr * (r_i - r_j)/|r_i - r_j|."""
    return sigma(ndim) / h ** (ndim + 1) * dw_q(r / h)


@njit(cache=True, error_model="numpy", inline="always")
def kernel_dh(r, h, ndim):
    """dW/dh = -sigma/h^(d+1) [d w(q) + q w'(q)], used by the Newton iteration for h."""
    q = r / h
    return -sigma(ndim) / h ** (ndim + 1) * (ndim * w_q(q) + q * dw_q(q))


@njit(cache=True, error_model="numpy")
def kernel_array(r, h, ndim):
    """Vectorised W(r, h) for tests and renderers (r array, scalar h)."""
    out = np.empty(r.shape[0])
    for i in range(r.shape[0]):
        out[i] = kernel(r[i], h, ndim)
    return out


@njit(cache=True, error_model="numpy")
def kernel_dr_array(r, h, ndim):
    """Vectorised dW/dr(r, h)."""
    out = np.empty(r.shape[0])
    for i in range(r.shape[0]):
        out[i] = kernel_dr(r[i], h, ndim)
    return out


@njit(cache=True, error_model="numpy", parallel=True)
def kernel_norms(h, ndim, hinv, wnorm, gnorm):
    """Per-particle 1/h, sigma/h^d and sigma/h^(d+1), so pair loops need no powers."""
    s = sigma(ndim)
    for i in prange(h.shape[0]):
        hinv[i] = 1.0 / h[i]
        wnorm[i] = s * hinv[i] ** ndim
        gnorm[i] = wnorm[i] * hinv[i]
