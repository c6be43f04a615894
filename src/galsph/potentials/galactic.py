"""The galactic potential of thesis Section 4.3: logarithmic disk, spherical halo, spiral arms.

Units: positions in kpc, times in Myr, potentials in (km/s)^2, accelerations in (km/s)^2/kpc.

Orientation. The gas and the spiral pattern rotate clockwise seen from +z, as in the thesis's
figures ("gas is flowing clockwise"): a circular orbit has v_theta = -v_c with the azimuth
theta = atan2(y, x) measured counter-clockwise, and the pattern turns at -Omega_p. The arms trail:
going outwards along an arm, theta increases, i.e. the arm's outer end lags behind the rotation.

Components (each can be switched off in `GalacticPotential`):

- `LogarithmicDisk`, thesis eq 4.10:
  psi = 1/2 v0^2 ln(R^2 + Rc^2 + (z/q)^2).

- `Halo`, thesis eq 4.11: the potential of rho_h / (1 + (r/r_h)^2), in closed form
  psi = 4 pi G rho_h r_h^2 [1/2 ln(1 + x^2) + arctan(x)/x - 1], x = r/r_h, zero at the centre.
  Its enclosed mass is M(r) = 4 pi rho_h r_h^3 (x - arctan x) and dpsi/dr = G M(r)/r^2 > 0, so it
  attracts. The thesis prints Poisson's equation as nabla^2 psi = -4 pi G rho (and eq 4.4 the
  same), the sign convention of a potential whose gradient is the force; with its disk potential
  (eq 4.10, the force is -grad psi) that sign would make the halo repel. galsph uses
  nabla^2 psi = +4 pi G rho throughout.

- `CoxGomezSpiral`, thesis eq 4.12 from Cox & Gomez (2002, ApJS 142, 261):
  psi = -4 pi G H rho0 exp(-(R - r0)/Rs) sum_n C_n/(K_n D_n) cos(n gamma)
        sech^{B_n}(K_n z / B_n),
  K_n = n N / (R sin alpha), B_n = K_n H (1 + 0.4 K_n H),
  D_n = (1 + K_n H + 0.3 (K_n H)^2) / (1 + 0.3 K_n H),
  gamma = N [theta + Omega_p t - ln(R/r0) / tan(alpha)].
  Two changes from the printed eq 4.12:
  (1) the thesis omits the vertical factor sech^{B_n}(K_n z/B_n) of Cox & Gomez's potential;
      it is restored here (the thesis's runs are 3D, so the forces need it);
  (2) the printed phase gamma = N[theta - Omega_p t - ln(r/r0)/tan(alpha)] cannot give both a
      clockwise pattern and trailing arms: with theta counter-clockwise it turns the pattern
      anticlockwise against the gas; with theta clockwise (as the thesis measures it in
      Figs 4.9, 4.15, 4.16) the arms lead. The sign of the Omega_p t term is flipped here so
      that, with theta counter-clockwise, the pattern turns clockwise with the gas and the arms
      trail (Section 4.7.1: "the spiral arms are trailing"). It is Cox & Gomez's own phase
      gamma = N[phi - phi_p(r0) - ln(r/r0)/tan(alpha)] (their eq 3) with the pattern angle
      phi_p(r0) = -Omega_p t, for a disk that turns clockwise as the Milky Way does seen from
      the north Galactic pole (galpy, whose disks turn counter-clockwise, flips the signs of N
      and alpha to use the same formula).
  The amplitude rho0 = 1 "atom" cm^-3 carries Cox & Gomez's mean mass of 14/11 m_H per atom
  (`galsph.units.MU_ATOMIC`), i.e. 2.13e-24 g cm^-3 = 0.0315 Msun pc^-3.

The formulas are numba kernels (`@njit`, parallel over points) with analytic gradients.
"""
import math

import numpy as np
from numba import njit, prange

from .. import units
from .base import Potential

# Thesis Section 4.3 defaults.
DISK_DEFAULTS = {"v0": 220.0, "rc": 1.0, "q": 0.7}
HALO_DEFAULTS = {"rho_h": 0.0137, "r_h": 7.8}
SPIRAL_DEFAULTS = {"n_arms": 4, "pattern_speed": 2e-8, "rho0": 1.0, "mean_mass": units.MU_ATOMIC,
                   "pitch_angle": 15.0, "r0": 8.0, "rs": 7.0, "height": 0.18,
                   "cn": (8.0 / (3.0 * math.pi), 0.5, 8.0 / (15.0 * math.pi))}

# Named variants of the potential (GalacticPotential keyword overrides).
# - printed: the thesis's Section 4.3 as printed; corotation at 13.1 kpc.
# - corotation11: the constants of Phantom's implementation of the same model (a log disk of
#   v0 = 214.9 km/s and no halo; the same spiral). Its corotation radius, 10.9 kpc, is the
#   "approximately 11 kpc" that the thesis states (Sections 4.3, 4.5, 4.6) and that its printed
#   constants do not give; the 4:1 resonance moves from 7.6 to 7.0 kpc.
#   Peer data: ../shared/reference/phantom_disk.
NAMED_POTENTIALS = {"printed": {}, "corotation11": {"v0": 214.9, "halo": False}}

# Below this cylindrical radius (kpc) the spiral term is set to zero: its phase ln(R) is
# undefined on the axis, while its amplitude there falls as R^2.
_R_AXIS = 1e-8
_LN2 = math.log(2.0)


# --- scalar kernels: one point each; the array kernels below loop over points ----------------

@njit(cache=True)
def _disk_phi(x, y, z, p):
    v0sq, rc2, q2 = p[0], p[1], p[2]
    return 0.5 * v0sq * math.log(x * x + y * y + rc2 + z * z / q2)


@njit(cache=True)
def _disk_acc(x, y, z, p):
    v0sq, rc2, q2 = p[0], p[1], p[2]
    f = -v0sq / (x * x + y * y + rc2 + z * z / q2)
    return f * x, f * y, f * z / q2


@njit(cache=True)
def _halo_phi(x, y, z, p):
    amp, r_h = p[0], p[1]  # amp = 4 pi G rho_h r_h^2
    s = math.sqrt(x * x + y * y + z * z) / r_h
    if s < 1e-3:
        return amp * s * s * (1.0 / 6.0 - s * s / 20.0)
    return amp * (0.5 * math.log1p(s * s) + math.atan(s) / s - 1.0)


@njit(cache=True)
def _halo_acc(x, y, z, p):
    amp, r_h = p[0], p[1]
    s = math.sqrt(x * x + y * y + z * z) / r_h
    if s < 1e-2:  # (s - arctan s) / s^3 by its series
        f = 1.0 / 3.0 - s * s / 5.0 + s ** 4 / 7.0
    else:
        f = (s - math.atan(s)) / s ** 3
    f *= -amp / (r_h * r_h)  # = -4 pi G rho_h (s - arctan s) / s^3
    return f * x, f * y, f * z


@njit(cache=True)
def _log_cosh_tanh(w):
    """(ln cosh w, tanh w) from one exponential, without overflow."""
    a = abs(w)
    e = math.exp(-2.0 * a)
    return a + math.log1p(e) - _LN2, math.copysign((1.0 - e) / (1.0 + e), w)


@njit(cache=True)
def _spiral_phi(x, y, z, t, p, cn):
    amp, r0, rs, height = p[0], p[1], p[2], p[3]
    n_arms, sin_a, tan_a, omega = p[4], p[5], p[6], p[7]
    r = math.sqrt(x * x + y * y)
    if r < _R_AXIS:
        return 0.0
    gamma = n_arms * (math.atan2(y, x) + omega * t - math.log(r / r0) / tan_a)
    c1, s1 = math.cos(gamma), math.sin(gamma)
    c, s = c1, s1  # cos(n gamma), sin(n gamma) by the addition formulas
    total = 0.0
    for k in range(cn.shape[0]):
        n = k + 1.0
        kn = n * n_arms / (r * sin_a)
        u = kn * height
        bn = u * (1.0 + 0.4 * u)
        dn = (1.0 + u + 0.3 * u * u) / (1.0 + 0.3 * u)
        lc, _ = _log_cosh_tanh(kn * z / bn)
        total += cn[k] / (kn * dn) * c * math.exp(-bn * lc)
        c, s = c * c1 - s * s1, s * c1 + c * s1
    return -amp * math.exp(-(r - r0) / rs) * total


@njit(cache=True)
def _spiral_acc(x, y, z, t, p, cn):
    amp, r0, rs, height = p[0], p[1], p[2], p[3]
    n_arms, sin_a, tan_a, omega = p[4], p[5], p[6], p[7]
    r = math.sqrt(x * x + y * y)
    if r < _R_AXIS:
        return 0.0, 0.0, 0.0
    gamma = n_arms * (math.atan2(y, x) + omega * t - math.log(r / r0) / tan_a)
    dgamma_dr = -n_arms / (r * tan_a)
    c1, s1 = math.cos(gamma), math.sin(gamma)
    c, s = c1, s1  # cos(n gamma), sin(n gamma) by the addition formulas
    s_all = 0.0   # sum_n T_n, T_n = C_n/(K_n D_n) cos(n gamma) S_n
    s_r = 0.0     # sum_n dT_n/dR
    s_th = 0.0    # sum_n dT_n/dtheta
    s_z = 0.0     # sum_n dT_n/dz
    for k in range(cn.shape[0]):
        n = k + 1.0
        kn = n * n_arms / (r * sin_a)
        u = kn * height                      # dK/dR = -K/R, du/dR = -u/R
        bn = u * (1.0 + 0.4 * u)
        dn = (1.0 + u + 0.3 * u * u) / (1.0 + 0.3 * u)
        dlnb_dr = -(1.0 + 0.8 * u) / ((1.0 + 0.4 * u) * r)
        dlnd_dr = -u / r * (0.7 + 0.6 * u + 0.09 * u * u) / ((1.0 + 0.3 * u) ** 2 * dn)
        w = kn * z / bn
        lc, th = _log_cosh_tanh(w)
        dw_dr = w * (-1.0 / r - dlnb_dr)
        dlns_dr = -bn * dlnb_dr * lc - bn * th * dw_dr   # S_n = sech^B(w) = exp(-B ln cosh w)
        pre = cn[k] / (kn * dn) * math.exp(-bn * lc)
        term = pre * c
        s_all += term
        s_r += term * (1.0 / r - dlnd_dr + dlns_dr) - pre * n * s * dgamma_dr
        s_th += -pre * n * s * n_arms
        s_z += -term * kn * th
        c, s = c * c1 - s * s1, s * c1 + c * s1
    scale = -amp * math.exp(-(r - r0) / rs)
    dphi_dr = scale * (s_r - s_all / rs)
    dphi_dth = scale * s_th
    dphi_dz = scale * s_z
    cos_t = x / r
    sin_t = y / r
    a_r = -dphi_dr
    a_t = -dphi_dth / r
    return a_r * cos_t - a_t * sin_t, a_r * sin_t + a_t * cos_t, -dphi_dz


@njit(cache=True)
def point_phi(x, y, z, t, flags, disk_p, halo_p, spiral_p, cn):
    """Potential at one point from the components switched on in `flags` (disk, halo, spiral)."""
    phi = 0.0
    if flags[0]:
        phi += _disk_phi(x, y, z, disk_p)
    if flags[1]:
        phi += _halo_phi(x, y, z, halo_p)
    if flags[2]:
        phi += _spiral_phi(x, y, z, t, spiral_p, cn)
    return phi


@njit(cache=True)
def point_acc(x, y, z, t, flags, disk_p, halo_p, spiral_p, cn):
    """Acceleration (-grad phi) at one point from the components switched on in `flags`."""
    ax = 0.0
    ay = 0.0
    az = 0.0
    if flags[0]:
        a, b, c = _disk_acc(x, y, z, disk_p)
        ax += a
        ay += b
        az += c
    if flags[1]:
        a, b, c = _halo_acc(x, y, z, halo_p)
        ax += a
        ay += b
        az += c
    if flags[2]:
        a, b, c = _spiral_acc(x, y, z, t, spiral_p, cn)
        ax += a
        ay += b
        az += c
    return ax, ay, az


@njit(cache=True, parallel=True)
def phi_kernel(x, y, z, t, flags, disk_p, halo_p, spiral_p, cn, out):
    """out[i] = phi at point i; t holds one time for all points or one per point."""
    one_t = t.shape[0] == 1
    for i in prange(x.shape[0]):
        ti = t[0] if one_t else t[i]
        out[i] = point_phi(x[i], y[i], z[i], ti, flags, disk_p, halo_p, spiral_p, cn)


@njit(cache=True, parallel=True)
def acc_kernel(x, y, z, t, flags, disk_p, halo_p, spiral_p, cn, ax, ay, az):
    """(ax, ay, az)[i] = -grad phi at point i; t as in `phi_kernel`."""
    one_t = t.shape[0] == 1
    for i in prange(x.shape[0]):
        ti = t[0] if one_t else t[i]
        ax[i], ay[i], az[i] = point_acc(x[i], y[i], z[i], ti, flags, disk_p, halo_p, spiral_p,
                                        cn)


@njit(cache=True)
def phi_kernel_serial(x, y, z, t, flags, disk_p, halo_p, spiral_p, cn, out):
    """`phi_kernel` on one thread, for few points (no thread start-up)."""
    one_t = t.shape[0] == 1
    for i in range(x.shape[0]):
        ti = t[0] if one_t else t[i]
        out[i] = point_phi(x[i], y[i], z[i], ti, flags, disk_p, halo_p, spiral_p, cn)


@njit(cache=True)
def acc_kernel_serial(x, y, z, t, flags, disk_p, halo_p, spiral_p, cn, ax, ay, az):
    """`acc_kernel` on one thread, for few points (no thread start-up)."""
    one_t = t.shape[0] == 1
    for i in range(x.shape[0]):
        ti = t[0] if one_t else t[i]
        ax[i], ay[i], az[i] = point_acc(x[i], y[i], z[i], ti, flags, disk_p, halo_p, spiral_p,
                                        cn)


# Fewer points than this are evaluated on one thread: the engine asks for the accelerations of
# the few particles of a deep timestep bin many times per step, and starting threads costs more.
SERIAL_BELOW = 1000


def _points(x, y, z, t):
    """Flat contiguous float64 x, y, z broadcast together, the times (one, or one per point
    when t is an array), and the broadcast shape."""
    arrays = [np.asarray(a, dtype=np.float64) for a in (x, y, z, t)]
    if arrays[3].ndim == 0:
        x, y, z = np.broadcast_arrays(*arrays[:3])
        t = arrays[3].reshape(1)
    else:
        x, y, z, t = np.broadcast_arrays(*arrays)
        t = np.ascontiguousarray(t).ravel()
    shape = x.shape
    return (np.ascontiguousarray(x).ravel(), np.ascontiguousarray(y).ravel(),
            np.ascontiguousarray(z).ravel(), t, shape)


class _Potential(Potential):
    """The galactic potentials' `phi` and `acceleration`, on arrays through the numba kernels.

    Subclasses set `_flags` (which of disk, halo, spiral) and the parameter arrays.
    """

    _flags = np.zeros(3, dtype=np.bool_)
    _disk_p = np.zeros(3)
    _halo_p = np.zeros(2)
    _spiral_p = np.zeros(8)
    _cn = np.zeros(1)

    def kernel_args(self):
        """(flags, disk_p, halo_p, spiral_p, cn): the arguments of `point_phi`/`point_acc`."""
        return self._flags, self._disk_p, self._halo_p, self._spiral_p, self._cn

    def phi(self, x, y, z, t=0.0):
        """Potential in (km/s)^2 at positions in kpc and time t in Myr (a number, or an array
        broadcast with the positions)."""
        x, y, z, t, shape = _points(x, y, z, t)
        out = np.empty_like(x)
        kernel = phi_kernel_serial if x.shape[0] < SERIAL_BELOW else phi_kernel
        kernel(x, y, z, t, *self.kernel_args(), out)
        return out.reshape(shape)

    def acceleration(self, x, y, z, t=0.0):
        """(ax, ay, az) = -grad phi in (km/s)^2/kpc at positions in kpc and time t in Myr (a
        number, or an array broadcast with the positions)."""
        x, y, z, t, shape = _points(x, y, z, t)
        ax, ay, az = np.empty_like(x), np.empty_like(x), np.empty_like(x)
        kernel = acc_kernel_serial if x.shape[0] < SERIAL_BELOW else acc_kernel
        kernel(x, y, z, t, *self.kernel_args(), ax, ay, az)
        return ax.reshape(shape), ay.reshape(shape), az.reshape(shape)


def _positive(name, value):
    value = float(value)
    if not (math.isfinite(value) and value > 0):
        raise ValueError(f"{name}={value!r}: must be a finite number > 0")
    return value


class LogarithmicDisk(_Potential):
    """Logarithmic disk potential, thesis eq 4.10: 1/2 v0^2 ln(R^2 + Rc^2 + (z/q)^2).

    v0 in km/s (220), rc in kpc (1), q dimensionless flattening (0.7).
    """

    def __init__(self, v0=DISK_DEFAULTS["v0"], rc=DISK_DEFAULTS["rc"], q=DISK_DEFAULTS["q"]):
        self.v0, self.rc, self.q = _positive("v0", v0), _positive("rc", rc), _positive("q", q)
        self._flags = np.array([True, False, False])
        self._disk_p = np.array([self.v0 ** 2, self.rc ** 2, self.q ** 2])

    def parameters(self):
        return {"v0": self.v0, "rc": self.rc, "q": self.q}

    def vc2(self, r):
        """Circular velocity squared (km/s)^2 in the plane at cylindrical radius r (kpc)."""
        r = np.asarray(r, dtype=np.float64)
        return self.v0 ** 2 * r * r / (r * r + self.rc ** 2)


class Halo(_Potential):
    """Spherical halo of density rho_h / (1 + (r/r_h)^2), thesis eq 4.11, in closed form.

    rho_h in Msun pc^-3 (0.0137), r_h in kpc (7.8). Zero potential at the centre.
    """

    def __init__(self, rho_h=HALO_DEFAULTS["rho_h"], r_h=HALO_DEFAULTS["r_h"]):
        self.rho_h, self.r_h = _positive("rho_h", rho_h), _positive("r_h", r_h)
        rho_kpc = self.rho_h / units.MSUN_KPC3_IN_MSUN_PC3  # Msun kpc^-3
        self.amplitude = 4.0 * math.pi * units.G * rho_kpc * self.r_h ** 2  # (km/s)^2
        self._flags = np.array([False, True, False])
        self._halo_p = np.array([self.amplitude, self.r_h])

    def parameters(self):
        return {"rho_h": self.rho_h, "r_h": self.r_h}

    def density(self, r):
        """Halo density in Msun pc^-3 at spherical radius r (kpc)."""
        r = np.asarray(r, dtype=np.float64)
        return self.rho_h / (1.0 + (r / self.r_h) ** 2)

    def enclosed_mass(self, r):
        """Mass in Msun within spherical radius r (kpc): 4 pi rho_h r_h^3 (x - arctan x)."""
        s = np.asarray(r, dtype=np.float64) / self.r_h
        rho_kpc = self.rho_h / units.MSUN_KPC3_IN_MSUN_PC3
        return 4.0 * math.pi * rho_kpc * self.r_h ** 3 * (s - np.arctan(s))

    def vc2(self, r):
        """Circular velocity squared (km/s)^2 at radius r (kpc): G M(r) / r."""
        r = np.asarray(r, dtype=np.float64)
        with np.errstate(invalid="ignore", divide="ignore"):
            v2 = units.G * self.enclosed_mass(r) / r
        return np.where(r > 0, v2, 0.0)


class CoxGomezSpiral(_Potential):
    """Spiral potential of Cox & Gomez (2002), thesis eq 4.12 with their z-dependence.

    n_arms N (4), pattern_speed Omega_p in rad/yr (2e-8), rho0 in atoms cm^-3 (1) each of
    mean_mass m_H (14/11), pitch_angle alpha in degrees (15), r0, rs (Rs) and height (H) in kpc
    (8, 7, 0.18), cn the coefficients C_n (8/(3 pi), 1/2, 8/(15 pi)). Pattern and gas turn
    clockwise seen from +z and the arms trail (see the module docstring for the sign of the
    Omega_p t term).
    """

    def __init__(self, n_arms=SPIRAL_DEFAULTS["n_arms"],
                 pattern_speed=SPIRAL_DEFAULTS["pattern_speed"], rho0=SPIRAL_DEFAULTS["rho0"],
                 mean_mass=SPIRAL_DEFAULTS["mean_mass"],
                 pitch_angle=SPIRAL_DEFAULTS["pitch_angle"], r0=SPIRAL_DEFAULTS["r0"],
                 rs=SPIRAL_DEFAULTS["rs"], height=SPIRAL_DEFAULTS["height"],
                 cn=SPIRAL_DEFAULTS["cn"]):
        if isinstance(n_arms, bool) or int(n_arms) != n_arms or n_arms < 1:
            raise ValueError(f"n_arms={n_arms!r}: must be an integer >= 1")
        self.n_arms = int(n_arms)
        self.pattern_speed = float(pattern_speed)
        if not math.isfinite(self.pattern_speed):
            raise ValueError(f"pattern_speed={pattern_speed!r}: must be finite")
        self.rho0 = _positive("rho0", rho0)
        self.mean_mass = _positive("mean_mass", mean_mass)
        self.pitch_angle = float(pitch_angle)
        if not 0.0 < self.pitch_angle < 90.0:
            raise ValueError(f"pitch_angle={pitch_angle!r}: must lie strictly between 0 and 90 "
                             "degrees")
        self.r0, self.rs = _positive("r0", r0), _positive("rs", rs)
        self.height = _positive("height", height)
        self.cn = tuple(float(c) for c in np.atleast_1d(cn))
        if not self.cn or not all(math.isfinite(c) for c in self.cn):
            raise ValueError(f"cn={cn!r}: must be one or more finite numbers")
        rho_kpc = float(units.number_density_to_msun_pc3(self.rho0, self.mean_mass)) * 1e9
        self.amplitude = 4.0 * math.pi * units.G * self.height * rho_kpc  # (km/s)^2 / kpc
        alpha = math.radians(self.pitch_angle)
        self.omega = self.pattern_speed * 1e6  # rad/Myr
        self._flags = np.array([False, False, True])
        self._spiral_p = np.array([self.amplitude, self.r0, self.rs, self.height,
                                   float(self.n_arms), math.sin(alpha), math.tan(alpha),
                                   self.omega])
        self._cn = np.array(self.cn)

    def parameters(self):
        return {"n_arms": self.n_arms, "pattern_speed": self.pattern_speed, "rho0": self.rho0,
                "mean_mass": self.mean_mass, "pitch_angle": self.pitch_angle, "r0": self.r0,
                "rs": self.rs, "height": self.height, "cn": list(self.cn)}

    def minimum_azimuths(self, r, t=0.0):
        """Azimuths (rad, counter-clockwise from +x, in [0, 2 pi)) of the N potential minima
        at radius r (kpc) and time t (Myr), shape r.shape + (N,): where gamma = 0 mod 2 pi.

        This is the minimum of the dominant n = 1 term (exact when all C_n > 0, as by default).
        """
        r = np.asarray(r, dtype=np.float64)[..., None]
        k = np.arange(self.n_arms)
        alpha = math.radians(self.pitch_angle)
        theta = (np.log(r / self.r0) / math.tan(alpha) - self.omega * t
                 + 2.0 * math.pi * k / self.n_arms)
        return np.mod(theta, 2.0 * math.pi)


class GalacticPotential(_Potential):
    """Disk + halo + spiral potential of thesis Section 4.3, thesis defaults.

    Keyword overrides: disk, halo, spiral (True/False: switch a component on or off) and the
    parameters of `LogarithmicDisk` (v0, rc, q), `Halo` (rho_h, r_h) and `CoxGomezSpiral`
    (n_arms, pattern_speed, rho0, mean_mass, pitch_angle, r0, rs, height, cn). `pot.disk`,
    `pot.halo`, `pot.spiral` are the components (None when switched off), each with `phi` and
    `acceleration`; `pot.parameters()` gives keyword arguments that rebuild the same potential.

    phi(x, y, z, t) is in (km/s)^2 and acceleration(x, y, z, t) in (km/s)^2/kpc, for x, y, z in
    kpc and t in Myr.
    """

    def __init__(self, disk=True, halo=True, spiral=True, **overrides):
        known = set(DISK_DEFAULTS) | set(HALO_DEFAULTS) | set(SPIRAL_DEFAULTS)
        unknown = sorted(set(overrides) - known)
        if unknown:
            raise TypeError(f"GalacticPotential: unknown parameter(s) {', '.join(unknown)}; "
                            f"known: {', '.join(sorted(known))}")
        def pick(defaults):
            return {k: overrides.get(k, v) for k, v in defaults.items()}

        self.disk = LogarithmicDisk(**pick(DISK_DEFAULTS)) if disk else None
        self.halo = Halo(**pick(HALO_DEFAULTS)) if halo else None
        self.spiral = CoxGomezSpiral(**pick(SPIRAL_DEFAULTS)) if spiral else None
        self._flags = np.array([disk, halo, spiral], dtype=np.bool_)
        if self.disk is not None:
            self._disk_p = self.disk._disk_p
        if self.halo is not None:
            self._halo_p = self.halo._halo_p
        if self.spiral is not None:
            self._spiral_p = self.spiral._spiral_p
            self._cn = self.spiral._cn

    @property
    def components(self):
        """The components switched on, in the order disk, halo, spiral."""
        return [c for c in (self.disk, self.halo, self.spiral) if c is not None]

    def parameters(self):
        """Keyword arguments of GalacticPotential that rebuild this potential (plain types)."""
        params = {"disk": self.disk is not None, "halo": self.halo is not None,
                  "spiral": self.spiral is not None}
        for c in self.components:
            params.update(c.parameters())
        return params

    def circular_velocity(self, r):
        """Circular speed (km/s) of the axisymmetric part (disk + halo) at radius r (kpc), z = 0.

        The gas orbits clockwise: its velocity is -v_c in the counter-clockwise azimuthal
        direction.
        """
        r = np.asarray(r, dtype=np.float64)
        v2 = np.zeros_like(r)
        if self.disk is not None:
            v2 = v2 + self.disk.vc2(r)
        if self.halo is not None:
            v2 = v2 + self.halo.vc2(r)
        return np.sqrt(v2)

    def angular_velocity(self, r):
        """Angular speed v_c/r of the axisymmetric part in km/s/kpc at radius r (kpc)."""
        r = np.asarray(r, dtype=np.float64)
        return self.circular_velocity(r) / r

    def orbital_period(self, r):
        """Period 2 pi r / v_c of a circular orbit at radius r (kpc), in Myr."""
        r = np.asarray(r, dtype=np.float64)
        return 2.0 * math.pi * r / self.circular_velocity(r) * units.KPC_PER_KMS_IN_MYR

    @property
    def pattern_speed_kms_kpc(self):
        """Omega_p of the spiral in km/s/kpc (2e-8 rad/yr = 19.56 km/s/kpc); 0 without spiral."""
        if self.spiral is None:
            return 0.0
        return float(units.rad_per_yr_to_kms_per_kpc(self.spiral.pattern_speed))

    def corotation_radius(self, r_max=1e3):
        """Radius (kpc) where the circular angular speed equals the pattern speed.

        Omega(r) of the disk + halo falls monotonically with r; ValueError when there is no
        spiral, no axisymmetric component, or no corotation inside r_max.
        """
        from scipy.optimize import brentq

        omega_p = self.pattern_speed_kms_kpc
        if self.spiral is None or omega_p <= 0:
            raise ValueError("corotation needs a spiral with a positive pattern speed")
        if self.disk is None and self.halo is None:
            raise ValueError("corotation needs the disk or the halo")
        f = lambda r: float(self.angular_velocity(r)) - omega_p  # noqa: E731
        lo = 1e-3
        if f(lo) <= 0 or f(r_max) >= 0:
            raise ValueError(f"no corotation radius between {lo} and {r_max} kpc")
        return brentq(f, lo, r_max, xtol=1e-10)


def named_potential(name):
    """The GalacticPotential keyword overrides of the variant `name` (NAMED_POTENTIALS)."""
    if name not in NAMED_POTENTIALS:
        raise ValueError(f"potential {name!r}: unknown; known: {', '.join(NAMED_POTENTIALS)}")
    return dict(NAMED_POTENTIALS[name])


def potential_name(potential):
    """The NAMED_POTENTIALS variant that the GalacticPotential `potential` is (None if none);
    the spiral's number of arms may differ (Fig 4.8 runs two)."""
    def shape(params):
        return {k: v for k, v in params.items() if k != "n_arms"}

    for name, overrides in NAMED_POTENTIALS.items():
        if shape(potential.parameters()) == shape(GalacticPotential(**overrides).parameters()):
            return name
    return None
