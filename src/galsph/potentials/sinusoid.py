"""The 1D sinusoidal potential of thesis Section 3.2.2 (eq 3.1) and its oblique version (3.2.5).

    psi = A cos(k (x cos(theta) + y sin(theta) + B))                         (eq 3.1 at theta = 0)

Dimensionless code units. With the thesis values A = 100, k = pi/4, B = 2 the minimum lies at
x = 2 and the maxima at x = -2 and x = 6; gas falling from a peak to the base gains
V_pot = sqrt(2 A) (Section 3.2.2). For the oblique shocks of Section 3.2.5 the minima lie in
planes inclined by theta to the yz plane (their normal is (cos theta, sin theta, 0)), i.e. at
90 - theta degrees to the initial flow along x; the thesis gives no formula for this "dependence
on y", and the rotation above is the simplest one that keeps the potential's shape along the
normal.
"""
import math

import numpy as np
from numba import njit, prange

from .base import Potential

SINUSOID_DEFAULTS = {"amplitude": 100.0, "wavenumber": math.pi / 4.0, "offset": 2.0}


@njit(cache=True, parallel=True)
def _sinusoid_phi(x, y, amplitude, wavenumber, offset, cos_t, sin_t):
    out = np.empty(x.shape[0])
    for i in prange(x.shape[0]):
        out[i] = amplitude * math.cos(wavenumber * (x[i] * cos_t + y[i] * sin_t + offset))
    return out


@njit(cache=True, parallel=True)
def _sinusoid_acc(x, y, amplitude, wavenumber, offset, cos_t, sin_t):
    """-grad psi = A k sin(k (x cos + y sin + B)) (cos theta, sin theta, 0)."""
    n = x.shape[0]
    ax = np.empty(n)
    ay = np.empty(n)
    for i in prange(n):
        s = amplitude * wavenumber * math.sin(wavenumber * (x[i] * cos_t + y[i] * sin_t + offset))
        ax[i] = s * cos_t
        ay[i] = s * sin_t
    return ax, ay


class SinusoidalPotential(Potential):
    """psi = A cos(k (x cos theta + y sin theta + B)) (thesis eq 3.1; theta in degrees).

    `phi(x, y, z, t)` and `acceleration(x, y, z, t)` take arrays (or scalars) of positions; the
    potential does not depend on z or t. Defaults are the thesis's A = 100, k = pi/4, B = 2,
    theta = 0.
    """

    def __init__(self, amplitude=SINUSOID_DEFAULTS["amplitude"],
                 wavenumber=SINUSOID_DEFAULTS["wavenumber"], offset=SINUSOID_DEFAULTS["offset"],
                 theta=0.0):
        for name, value in (("amplitude", amplitude), ("wavenumber", wavenumber),
                            ("offset", offset), ("theta", theta)):
            if not math.isfinite(value):
                raise ValueError(f"{name}={value!r}: must be finite")
        if not wavenumber > 0:
            raise ValueError(f"wavenumber={wavenumber!r}: must be > 0")
        self.amplitude = float(amplitude)
        self.wavenumber = float(wavenumber)
        self.offset = float(offset)
        self.theta = float(theta)
        self._cos = math.cos(math.radians(self.theta))
        self._sin = math.sin(math.radians(self.theta))

    @property
    def normal(self):
        """Unit normal of the planes of constant potential."""
        return np.array([self._cos, self._sin, 0.0])

    @property
    def v_pot(self):
        """Speed gained falling from a maximum to a minimum, sqrt(2 A) (Section 3.2.2)."""
        return math.sqrt(2.0 * self.amplitude)

    def _args(self, x, y):
        x = np.ascontiguousarray(np.atleast_1d(np.asarray(x, dtype=np.float64)).ravel())
        y = np.ascontiguousarray(np.broadcast_to(np.asarray(y, dtype=np.float64),
                                                 np.shape(x)).ravel())
        return x, y, self.amplitude, self.wavenumber, self.offset, self._cos, self._sin

    def phi(self, x, y, z, t=0.0):
        shape = np.broadcast(np.asarray(x), np.asarray(y), np.asarray(z)).shape
        x, y = np.broadcast_arrays(np.asarray(x, dtype=float), np.asarray(y, dtype=float))
        return _sinusoid_phi(*self._args(x, y)).reshape(shape)

    def acceleration(self, x, y, z, t=0.0):
        shape = np.broadcast(np.asarray(x), np.asarray(y), np.asarray(z)).shape
        x, y = np.broadcast_arrays(np.asarray(x, dtype=float), np.asarray(y, dtype=float))
        ax, ay = _sinusoid_acc(*self._args(x, y))
        return ax.reshape(shape), ay.reshape(shape), np.zeros(shape)

    def parameters(self):
        """Keyword arguments of SinusoidalPotential that rebuild this potential."""
        return {"amplitude": self.amplitude, "wavenumber": self.wavenumber,
                "offset": self.offset, "theta": self.theta}
