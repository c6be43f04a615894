"""H2 formation and destruction (thesis Section 5.1.1, eqs 5.3-5.4) and its time integration.

The model
---------
Eq 5.3 (Bergin et al. 2004, their eq 7):

    dn(H2)/dt = R_gr(T) n_p n(H) - [zeta_cr + zeta_diss(N(H2), A_V)] n(H2),

with n_p = n(H) + 2 n(H2) the number density of hydrogen nuclei, R_gr = 2.2e-18 S T^0.5 cm^3 s^-1,
S = 0.3 and zeta_cr = 6e-18 s^-1.  Written for the fraction of hydrogen nuclei in H2,
f = 2 n(H2) / n_p (0 <= f <= 1; the mass fraction of hydrogen that is molecular), of a Lagrangian
parcel (n_p may change, the number of nuclei does not):

    df/dt = 2 R_gr n_p (1 - f) - [zeta_cr + zeta_diss] f  =  a - b f,            (*)
    a = 2 R_gr n_p,   b = 2 R_gr n_p + zeta_cr + zeta_diss.

At fixed n_p this is eq 5.3 multiplied by 2/n_p.  Carrying f rather than n(H2) is what the thesis
does in Section 5.1.2 ("the ratio of molecular to atomic gas is calculated at each successive
time ... then converted to a volume density"): a parcel compressed between two frames keeps its
molecules.

Eq 5.4 as printed is garbled (it prints zeta_diss twice; the "x" opening its second line is a
multiplication sign).  We implement the original of Draine & Bertoldi (1996, their eq 37), which
Bergin et al. (2004, their eq 9) use:

    zeta_diss = zeta_diss(0) f_shield(N(H2)) exp(-tau_d,1000),   zeta_diss(0) = 4.17e-11 s^-1,
    f_shield  = 0.965 / (1 + x/b5)^2 + 0.035 / (1 + x)^0.5 exp[-8.5e-4 (1 + x)^0.5],
    x = N(H2) / 5e14 cm^-2,   b5 = 3 (Doppler parameter in km/s).

The thesis does not give tau_d,1000.  We take tau_d,1000 = 3.74 A_V with A_V = N_H / 1.87e21 cm^-2
(the ratio of the 1000 A to the visual extinction of Draine & Bertoldi 1996 and the Bohlin et al.
1978 gas-to-dust ratio, as Bergin et al. 2004 use), N_H = n_p L the column of hydrogen nuclei
over the same length L as N(H2) = n(H2) L.  Dust attenuation is ON by default, because eq 5.4
contains exp(-tau_d,1000); `dust=False` sets tau = 0.  The photodissociation factor G multiplies
zeta_diss(0) (Section 5.3.2: "the same approximation (Equation 5.4) was applied, but increased or
decreased by a constant factor").

Integration
-----------
1/zeta_diss(0) = 760 yr, four orders of magnitude below the 10 Myr between snapshots, so explicit
stepping is unstable unless dt < 2/b (about 1500 yr in unshielded gas).  With n_p, T and the
column frozen over an interval, (*) is linear and has the exact solution

    f(t + dt) = f_eq + (f - f_eq) exp(-b dt),   f_eq = a / b,                    (**)

which is unconditionally stable and keeps 0 <= f <= 1 for any dt (f_eq lies in [0, 1)).  The
coefficients couple to f only through the self-shielding column; the thesis takes that column
from the previous frame (Section 5.1.2: "the density of molecular gas is taken from the previous
time frame"), and so does `column_time="previous"` here.  `column_time="current"` instead solves
(**) for the f whose own column shields it at the end of the step (bisection on [0, 1]; the lag
is then gone, at ~40 rate evaluations per step instead of one).  `column_time="midpoint"` is
the exponential midpoint rule: rates at the middle of the step and the column of a half-step
predictor (two evaluations per step, second order in the step; the two above are first order).
Between two frames an interval can be
cut into `substeps` sub-steps: n_p is interpolated geometrically and the column length L
linearly between the frames, the rates of a sub-step are evaluated at its end (with one sub-step:
the rates of the current frame, as the thesis) and its column at its start ("previous") or end
("current").  As the number of sub-steps grows the result converges (first order) to the exact
solution of (*) along that interpolated history; `integrate_track` with method "reference" gives
that solution (scipy Radau, tolerances 1e-10).
"""
import dataclasses
import math

import numpy as np
from numba import njit, prange

from .. import units
from ..errors import InputError

# Thesis Section 5.1.1 and Draine & Bertoldi (1996).
R_GR_COEFFICIENT = 2.2e-18  # cm^3 s^-1 K^-1/2 (times S)
RECOMBINATION_EFFICIENCY = 0.3  # S
ZETA_CR = 6e-18  # s^-1
ZETA_DISS0 = 4.17e-11  # s^-1
SHIELD_COLUMN = 5e14  # cm^-2, x = N(H2) / SHIELD_COLUMN
SHIELD_B5 = 3.0  # Doppler parameter b / (1 km/s)
# Dust (not in the thesis; Bergin et al. 2004, Draine & Bertoldi 1996, Bohlin et al. 1978)
TAU_PER_AV = 3.74
AV_COLUMN = 1.87e21  # cm^-2 of H nuclei per magnitude of A_V

COLUMN_TIMES = ("previous", "current", "midpoint")

# indices into the parameter array the compiled code takes
_P_R, _P_CR, _P_DISS, _P_X0, _P_B5, _P_DUST, _P_TAU, _P_AV = range(8)


@dataclasses.dataclass(frozen=True)
class H2Parameters:
    """Every constant of eqs 5.3-5.4, with the thesis's values as defaults.

    photodissociation_factor multiplies zeta_diss(0) (Section 5.3.2); dust switches the
    exp(-tau_d,1000) factor of eq 5.4 (tau = tau_per_av N_H / av_column).
    """

    recombination_efficiency: float = RECOMBINATION_EFFICIENCY
    r_gr_coefficient: float = R_GR_COEFFICIENT
    zeta_cr: float = ZETA_CR
    zeta_diss0: float = ZETA_DISS0
    photodissociation_factor: float = 1.0
    shield_column: float = SHIELD_COLUMN
    shield_b5: float = SHIELD_B5
    dust: bool = True
    tau_per_av: float = TAU_PER_AV
    av_column: float = AV_COLUMN

    def __post_init__(self):
        for field in dataclasses.fields(self):
            value = getattr(self, field.name)
            if field.name == "dust":
                if not isinstance(value, (bool, np.bool_)):
                    raise InputError(f"dust={value!r}: must be true or false")
                continue
            if not (isinstance(value, (int, float, np.number)) and math.isfinite(value)):
                raise InputError(f"{field.name}={value!r}: must be a finite number")
            positive = field.name not in ("zeta_cr", "photodissociation_factor",
                                          "recombination_efficiency", "tau_per_av")
            if value < 0 or (positive and value == 0):
                raise InputError(f"{field.name}={value!r}: must be "
                                 f"{'> 0' if positive else '>= 0'}")

    def as_array(self):
        """The parameters in the order the compiled kernels read them."""
        return np.array([self.r_gr_coefficient * self.recombination_efficiency, self.zeta_cr,
                         self.zeta_diss0 * self.photodissociation_factor, self.shield_column,
                         self.shield_b5, 1.0 if self.dust else 0.0, self.tau_per_av,
                         self.av_column])

    def as_dict(self):
        return {k: (bool(v) if isinstance(v, (bool, np.bool_)) else float(v))
                for k, v in dataclasses.asdict(self).items()}


# --- rates (eqs 5.3, 5.4) ----------------------------------------------------------------------

@njit(cache=True)
def formation_rate(temperature, coefficient):
    """R_gr = coefficient T^0.5 in cm^3 s^-1, coefficient = 2.2e-18 S (eq 5.3)."""
    return coefficient * math.sqrt(temperature)


@njit(cache=True)
def self_shielding(column_h2, shield_column, b5):
    """Draine & Bertoldi (1996) eq 37, f_shield(N(H2)) (thesis eq 5.4 corrected)."""
    x = column_h2 / shield_column
    s = math.sqrt(1.0 + x)
    return 0.965 / (1.0 + x / b5) ** 2 + 0.035 / s * math.exp(-8.5e-4 * s)


@njit(cache=True)
def dissociation_rate(column_h2, column_h, p):
    """zeta_diss(N(H2), A_V) in s^-1 (eq 5.4 corrected), p the parameter array."""
    rate = p[_P_DISS] * self_shielding(column_h2, p[_P_X0], p[_P_B5])
    if p[_P_DUST] != 0.0:
        rate *= math.exp(-p[_P_TAU] * column_h / p[_P_AV])
    return rate


@njit(cache=True)
def exact_update(f, a, b, dt):
    """Eq (**): the exact solution of df/dt = a - b f over dt with a, b frozen (b > 0)."""
    f_eq = a / b
    return f_eq + (f - f_eq) * math.exp(-b * dt)


@njit(cache=True)
def _step(f, a, n_h_col, dt, p):
    """Eq (**) over dt with the column of hydrogen nuclei n_h_col (cm^-2) and the H2 column
    of f itself: N(H2) = f n_h_col / 2."""
    d = dissociation_rate(0.5 * f * n_h_col, n_h_col, p)
    return exact_update(f, a, a + p[_P_CR] + d, dt)


@njit(cache=True)
def _step_current(f, a, n_h, dt, p):
    """Eq (**) over dt with the column of the f it ends at (bisection on [0, 1])."""
    lo, hi = 0.0, 1.0
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        g = exact_update(f, a, a + p[_P_CR] + dissociation_rate(0.5 * mid * n_h, n_h, p), dt)
        if g > mid:
            lo = mid
        else:
            hi = mid
        if hi - lo < 1e-13:
            break
    mid = 0.5 * (lo + hi)
    return exact_update(f, a, a + p[_P_CR] + dissociation_rate(0.5 * mid * n_h, n_h, p), dt)


@njit(cache=True)
def advance_one(f, np0, np1, t0, t1, l0, l1, dt, substeps, p, mode):
    """Advance one parcel from one frame (n_p = np0 cm^-3, T = t0 K, column length l0 cm) to the
    next (np1, t1, l1) over dt seconds in `substeps` exponential sub-steps (see the module
    docstring): n_p geometric and T, L linear between the frames.

    mode 0 ("previous"): rates at each sub-step's end, the column of its start;
    mode 1 ("current"): rates and column at its end, the column self-consistent;
    mode 2 ("midpoint"): rates at its midpoint, the column of a half-step predictor (the
    exponential midpoint rule, second order in the sub-step).
    """
    h = dt / substeps
    ln0 = math.log(np0)
    ln1 = math.log(np1)
    for s in range(substeps):
        w0 = s / substeps
        w1 = (s + 1) / substeps
        if mode == 2:
            wm = 0.5 * (w0 + w1)
            n_mid = math.exp(ln0 + wm * (ln1 - ln0))
            a = 2.0 * formation_rate(t0 + wm * (t1 - t0), p[_P_R]) * n_mid
            n_h = n_mid * (l0 + wm * (l1 - l0))
            f_half = _step(f, a, n_h, 0.5 * h, p)
            d = dissociation_rate(0.5 * f_half * n_h, n_h, p)
            f = exact_update(f, a, a + p[_P_CR] + d, h)
            continue
        n_end = math.exp(ln0 + w1 * (ln1 - ln0))
        a = 2.0 * formation_rate(t0 + w1 * (t1 - t0), p[_P_R]) * n_end
        if mode == 1:
            f = _step_current(f, a, n_end * (l0 + w1 * (l1 - l0)), h, p)
        else:
            n_start = math.exp(ln0 + w0 * (ln1 - ln0))
            f = _step(f, a, n_start * (l0 + w0 * (l1 - l0)), h, p)
    return f


@njit(parallel=True, cache=True)
def advance_frame(f, np0, np1, t0, t1, l0, l1, dt, substeps, p, mode):
    """`advance_one` for every particle (arrays of one frame pair), in parallel; returns the new
    fractions (a new array; each thread writes only its own particles)."""
    out = np.empty_like(f)
    for i in prange(f.shape[0]):
        out[i] = advance_one(f[i], np0[i], np1[i], t0[i], t1[i], l0[i], l1[i], dt, substeps, p,
                             mode)
    return out


# --- a single track: our method, explicit Euler, the reference solution ------------------------

@njit(cache=True)
def _euler_track(times_s, n_p, temperature, length, steps, p, f0):
    """Forward Euler of (*) with `steps` equal steps per frame interval; everything (n_p
    geometric, T and L linear between frames, and the column) at each step's start."""
    out = np.empty(times_s.shape[0])
    f = f0
    out[0] = f
    for k in range(1, times_s.shape[0]):
        dt = (times_s[k] - times_s[k - 1]) / steps
        ln0 = math.log(n_p[k - 1])
        ln1 = math.log(n_p[k])
        for s in range(steps):
            w = s / steps
            n = math.exp(ln0 + w * (ln1 - ln0))
            temp = temperature[k - 1] + w * (temperature[k] - temperature[k - 1])
            ell = length[k - 1] + w * (length[k] - length[k - 1])
            a = 2.0 * formation_rate(temp, p[_P_R]) * n
            d = dissociation_rate(0.5 * f * n * ell, n * ell, p)
            f = f + dt * (a - (a + p[_P_CR] + d) * f)
        out[k] = f
    return out


@njit(cache=True)
def _exponential_track(times_s, n_p, temperature, length, steps, p, f0, mode):
    out = np.empty(times_s.shape[0])
    f = f0
    out[0] = f
    for k in range(1, times_s.shape[0]):
        f = advance_one(f, n_p[k - 1], n_p[k], temperature[k - 1], temperature[k],
                        length[k - 1], length[k], times_s[k] - times_s[k - 1], steps, p,
                        mode)
        out[k] = f
    return out


METHODS = ("exponential", "exponential-current", "exponential-midpoint", "euler", "reference")
COLUMN_MODES = {"previous": 0, "current": 1, "midpoint": 2}


def _track_arrays(times_myr, n_p, temperature, length_cm):
    times = np.asarray(times_myr, dtype=np.float64)
    arrays = [np.broadcast_to(np.asarray(a, dtype=np.float64), times.shape).copy()
              for a in (n_p, temperature, length_cm)]
    if times.ndim != 1 or times.size < 2 or np.any(np.diff(times) <= 0):
        raise InputError("a track needs at least two increasing times")
    if np.any(~(arrays[0] > 0)) or np.any(~(arrays[1] > 0)) or np.any(~(arrays[2] >= 0)):
        raise InputError("a track needs n_p > 0, T > 0 and column lengths >= 0")
    return times * units.MYR_S, *arrays


def integrate_track(times_myr, n_p, temperature, length_cm, params=None, method="exponential",
                    steps=1, f0=0.0, rtol=1e-10):
    """f = 2 n(H2)/n_p of one parcel at `times_myr`, given n_p (cm^-3), T (K) and the column
    length (cm) at those times (interpolated between them as in `advance_one`).

    method: "exponential" (eq ** with the column of each sub-step's start: the thesis's
    previous-frame column when steps = 1), "exponential-current" (the self-consistent column),
    "exponential-midpoint" (the exponential midpoint rule, second order), "euler" (forward Euler, `steps` steps per interval) or "reference" (scipy Radau on (*),
    relative and absolute tolerance `rtol`).  Returns an array like `times_myr`.
    """
    params = params or H2Parameters()
    p = params.as_array()
    t, n, temp, ell = _track_arrays(times_myr, n_p, temperature, length_cm)
    if method not in METHODS:
        raise InputError(f"method={method!r}: choose one of {', '.join(METHODS)}")
    if not (isinstance(steps, (int, np.integer)) and steps >= 1):
        raise InputError(f"steps={steps!r}: must be an integer >= 1")
    if method == "euler":
        return _euler_track(t, n, temp, ell, int(steps), p, float(f0))
    if method.startswith("exponential"):
        mode = {"exponential": 0, "exponential-current": 1, "exponential-midpoint": 2}[method]
        return _exponential_track(t, n, temp, ell, int(steps), p, float(f0), mode)
    return _reference_track(t, n, temp, ell, p, float(f0), rtol)


def _reference_track(t, n, temp, ell, p, f0, rtol):
    from scipy.integrate import solve_ivp

    out = np.empty_like(t)
    out[0] = f0
    f = f0
    for k in range(1, t.size):
        t0, t1 = t[k - 1], t[k]
        ln0, ln1 = math.log(n[k - 1]), math.log(n[k])

        def coefficients(time, k=k, t0=t0, t1=t1, ln0=ln0, ln1=ln1):
            w = (time - t0) / (t1 - t0)
            n_now = math.exp(ln0 + w * (ln1 - ln0))
            temp_now = temp[k - 1] + w * (temp[k] - temp[k - 1])
            ell_now = ell[k - 1] + w * (ell[k] - ell[k - 1])
            return 2.0 * formation_rate(temp_now, p[_P_R]) * n_now, n_now * ell_now

        def rhs(time, y):
            a, n_h = coefficients(time)
            fy = y[0]
            return [a - (a + p[_P_CR] + dissociation_rate(0.5 * fy * n_h, n_h, p)) * fy]

        def jac(time, y):
            a, n_h = coefficients(time)
            fy = y[0]
            d = dissociation_rate(0.5 * fy * n_h, n_h, p)
            eps = max(1e-8 * abs(fy), 1e-14)
            d2 = dissociation_rate(0.5 * (fy + eps) * n_h, n_h, p)
            return [[-(a + p[_P_CR] + d) - fy * (d2 - d) / eps]]

        sol = solve_ivp(rhs, (t0, t1), [f], method="Radau", rtol=rtol, atol=rtol * 1e-3,
                        jac=jac, first_step=min(10.0, t1 - t0))
        if not sol.success:
            raise RuntimeError(f"reference solver failed: {sol.message}")
        f = float(sol.y[0, -1])
        out[k] = f
    return out


def equilibrium_fraction(n_p, temperature, column_h2, column_h, params=None):
    """f_eq = a / b of (*) at fixed columns: the fraction a parcel relaxes to."""
    p = (params or H2Parameters()).as_array()
    a = 2.0 * formation_rate(float(temperature), p[_P_R]) * n_p
    return a / (a + p[_P_CR] + dissociation_rate(float(column_h2), float(column_h), p))


def number_density(rho_g_cm3):
    """n_p = rho / m_H in cm^-3 for rho in g cm^-3 (Section 5.1.1; helium is not counted, as in
    the thesis's own conversion 1e-20 g cm^-3 -> n_p = 6000 cm^-3 of Fig 5.1)."""
    return np.asarray(rho_g_cm3) / units.M_H_G
