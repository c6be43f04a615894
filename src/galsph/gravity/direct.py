"""Direct summation of softened self-gravity: O(N^2), the reference the tree is tested against."""
import numpy as np
from numba import njit, prange

from .. import units
from ..errors import InputError
from .softening import pair_terms


@njit(cache=True, error_model="numpy", inline="always")
def pair_sum(x, m, eps, xi, yi, zi, eps_i, skip, j0, j1):
    """Softened pull at the point (xi, yi, zi) of softening eps_i of particles j0..j1-1
    (particle `skip` left out: the point's own; -1 for none), per unit G: (a_x, a_y, a_z, phi),
    summed in index order."""
    ax = 0.0
    ay = 0.0
    az = 0.0
    p = 0.0
    for j in range(j0, j1):
        if j == skip:
            continue
        dx = xi - x[j, 0]
        dy = yi - x[j, 1]
        dz = zi - x[j, 2]
        f, pp = pair_terms(dx * dx + dy * dy + dz * dz, eps_i, eps[j])
        ax -= m[j] * f * dx
        ay -= m[j] * f * dy
        az -= m[j] * f * dz
        p += m[j] * pp
    return ax, ay, az, p


@njit(cache=True, error_model="numpy", parallel=True)
def _direct(x, m, eps, active, g):
    n = x.shape[0]
    acc = np.zeros((n, 3))
    phi = np.zeros(n)
    for i in prange(n):
        if active[i]:
            ax, ay, az, p = pair_sum(x, m, eps, x[i, 0], x[i, 1], x[i, 2], eps[i], i, 0, n)
            acc[i, 0] = g * ax
            acc[i, 1] = g * ay
            acc[i, 2] = g * az
            phi[i] = g * p
    return acc, phi


def direct_gravity(pos, mass, soft, active=None):
    """Softened acceleration ((N, 3), (km/s)^2/kpc) and potential ((N,), (km/s)^2) of every
    particle by direct summation over all others; pos (N, 3) in kpc, mass (N,) in Msun, soft (N,)
    or a scalar in kpc (`softening`).  With `active` (bool (N,)) only those particles are
    computed; the others get zeros."""
    x, m, eps, act = checked_inputs(pos, mass, soft, active)
    return _direct(x, m, eps, act, units.G)


def direct_acceleration(pos, mass, soft):
    """Softened gravitational acceleration by direct summation, (N, 3) in (km/s)^2/kpc."""
    return direct_gravity(pos, mass, soft)[0]


def checked_inputs(pos, mass, soft, active=None):
    """Contiguous float64 copies of the inputs, or InputError naming the bad one."""
    x = np.ascontiguousarray(pos, dtype=np.float64)
    if x.ndim != 2 or x.shape[1] != 3:
        raise InputError(f"pos must have shape (N, 3), not {x.shape}")
    n = x.shape[0]
    m = np.ascontiguousarray(np.broadcast_to(np.asarray(mass, dtype=np.float64), (n,)))
    eps = np.ascontiguousarray(np.broadcast_to(np.asarray(soft, dtype=np.float64), (n,)))
    if not np.all(np.isfinite(x)):
        raise InputError("pos must be finite")
    if not np.all(np.isfinite(m) & (m >= 0.0)):
        raise InputError("mass must be finite and >= 0")
    if not np.all(np.isfinite(eps) & (eps > 0.0)):
        raise InputError("soft must be finite and > 0")
    return x, m, eps, checked_active(active, n)


def checked_active(active, n):
    """The active mask as a contiguous bool array (all True if None), or InputError."""
    act = np.ones(n, dtype=np.bool_) if active is None else np.ascontiguousarray(active, bool)
    if act.shape != (n,):
        raise InputError(f"active must have shape ({n},), not {act.shape}")
    return act
