"""Analytic colliding-flow shocks (thesis Section 2.5, eqs 2.15-2.20) and smoothed SPH profiles.

Two streams of density rho0 meet at x = 0 with speeds +-v0; each is stopped by a shock moving
outwards at speed v (in the frame of the shocked gas, which is at rest).  The Hugoniot relations
(Zel'dovich & Raizer 1966) give

    adiabatic   v = ((gamma - 3) v0 + sqrt((gamma + 1)^2 v0^2 + 16 gamma)) / 4      (eq 2.15)
                rho1/rho0 = 1 + v0/v,  u1/u0 = rho0/rho1 + v0 v,  p1/p0 = 1 + v0 (v + v0)
                                                                      (eqs 2.16-2.18)
    isothermal  v = (-v0 + sqrt(v0^2 + 4)) / 2,  rho1/rho0 = p1/p0 = 1 + v0/v  (eqs 2.19-2.20)

Units: eqs 2.15-2.18 hold with velocities in units of sqrt(p0/rho0), not of c_s as the thesis
says (with u0 = 1/(gamma - 1) and p0 = rho0 = 1; e.g. the 16 gamma in eq 2.15 is 16 c_s^2 in
these units).  The isothermal eqs 2.19-2.20 use c_s = sqrt(p0/rho0) = 1, so there the two agree.
galsph gives v0 in units of the sound speed c_s = sqrt(gamma p0/rho0), so `shock_state`
multiplies v0 by sqrt(gamma) before using eqs 2.15-2.18; tests/analysis/test_shocks.py checks
the result against the textbook Rankine-Hugoniot conditions.
"""
import math

import numpy as np
from numba import njit, prange

from ..sph.kernel import SUPPORT, kernel


def isothermal_shock_speed(v0):
    """Speed of the isothermal shock front (eq 2.19), v0 and the result in units of c_s = 1."""
    return 0.5 * (-v0 + math.sqrt(v0 * v0 + 4.0))


def adiabatic_shock_speed(v0, gamma):
    """Speed of the adiabatic shock front (eq 2.15), v0 and the result in units of
    sqrt(p0/rho0)."""
    return 0.25 * ((gamma - 3.0) * v0 + math.sqrt((gamma + 1.0) ** 2 * v0 * v0 + 16.0 * gamma))


def sound_speed(eos, gamma=5.0 / 3.0):
    """c_s of the initial state in code units: 1 isothermal, sqrt(gamma p0/rho0) adiabatic."""
    return 1.0 if eos == "isothermal" else math.sqrt(gamma)


def shock_state(eos, v0, gamma=5.0 / 3.0):
    """The shocked state of the colliding flow with rho0 = p0 = 1, v0 in units of c_s.

    Returns a dict of the shock speed `v_shock` (units of c_s, like v0), `rho1`, `p1`, and for
    the adiabatic case `u1` and `u0` (code units, u0 = 1/(gamma - 1)); eqs 2.15-2.20.
    """
    if eos == "isothermal":
        v = isothermal_shock_speed(v0)
        rho1 = 1.0 + v0 / v
        return {"v_shock": v, "rho1": rho1, "p1": rho1}
    if eos != "adiabatic":
        raise ValueError(f"eos={eos!r}: choose isothermal or adiabatic")
    cs = sound_speed(eos, gamma)  # c_s in units of sqrt(p0/rho0)
    w0 = v0 * cs
    w = adiabatic_shock_speed(w0, gamma)
    u0 = 1.0 / (gamma - 1.0)
    rho1 = 1.0 + w0 / w
    return {"v_shock": w / cs, "rho1": rho1, "p1": 1.0 + w0 * (w + w0),
            "u1": u0 * (1.0 / rho1 + w0 * w), "u0": u0}


def analytic_profile(x, t, eos, v0, gamma=5.0 / 3.0):
    """rho, vx and u (adiabatic; zeros otherwise) of the exact solution at time t, in code units
    (velocities in units of sqrt(p0/rho0), like the particles'; v0 in units of c_s).

    Shocked gas at rest for |x| < v c_s t, the incoming streams (+v0 c_s at x < 0) outside.
    """
    x = np.asarray(x, dtype=float)
    s = shock_state(eos, v0, gamma)
    cs = sound_speed(eos, gamma)
    inside = np.abs(x) < s["v_shock"] * cs * t
    rho = np.where(inside, s["rho1"], 1.0)
    vx = np.where(inside, 0.0, -np.sign(x) * v0 * cs)
    u = np.where(inside, s["u1"], s["u0"]) if eos == "adiabatic" else np.zeros_like(x)
    return rho, vx, u


@njit(cache=True, parallel=True)
def interpolate(points, pos, mass, rho, h, values, period, ndim):
    """SPH interpolation (eq 2.4) of particle `values` (N, K) at `points` (M, 3).

    Returns (M, K + 1): column 0 the density sum_j m_j W(|r - r_j|, h_j) (eq 2.5), column k + 1
    sum_j m_j / rho_j values[j, k] W.  period[a] > 0 makes axis a periodic with that length
    (nearest image).  A brute-force sum over all particles for each point: meant for profiles
    along a line (a few hundred points).
    """
    m_points = points.shape[0]
    n = pos.shape[0]
    k_vals = values.shape[1]
    out = np.zeros((m_points, k_vals + 1))
    for p in prange(m_points):
        for j in range(n):
            r2 = 0.0
            for a in range(3):
                d = points[p, a] - pos[j, a]
                if period[a] > 0.0:
                    d -= period[a] * math.floor(d / period[a] + 0.5)
                r2 += d * d
            hj = h[j]
            if r2 >= (SUPPORT * hj) ** 2:
                continue
            w = mass[j] * kernel(math.sqrt(r2), hj, ndim)
            out[p, 0] += w
            for k in range(k_vals):
                out[p, k + 1] += w * values[j, k] / rho[j]
    return out


def smoothed_profile(ds, x_grid, names=("vx",), y=0.0, z=0.0):
    """Smoothed density and `names` of a shock-tube snapshot along the line (x, y, z), x_grid.

    Periodic in y and z with the box width of the snapshot (thesis Section 2.3).  Returns a dict
    of arrays: `rho` and each name.
    """
    x_grid = np.asarray(x_grid, dtype=float)
    points = np.column_stack([x_grid, np.full(x_grid.size, y), np.full(x_grid.size, z)])
    pos = np.column_stack([ds.x.values, ds.y.values, ds.z.values])
    values = np.zeros((pos.shape[0], len(names)))
    for k, name in enumerate(names):
        values[:, k] = ds[name].values
    width = 2.0 * float(ds.attrs.get("half_width", 1.0))
    period = np.array([0.0, width, width])
    out = interpolate(points, pos, ds.mass.values, ds.rho.values, ds.h.values, values,
                      period, 3)
    profile = {"rho": out[:, 0]}
    for k, name in enumerate(names):
        profile[name] = out[:, k + 1]
    return profile


def l1_density_error(ds, window, n_points=400):
    """Relative L1 error of the smoothed density along y = z = 0 over |x| < window:
    integral |rho - rho_exact| dx / integral rho_exact dx (analytic solution eqs 2.15-2.20)."""
    x = np.linspace(-window, window, n_points)
    rho = smoothed_profile(ds, x, names=())["rho"]
    exact = analytic_profile(x, ds.attrs["time"], ds.attrs["eos"], ds.attrs["v0"],
                             ds.attrs.get("sph_gamma", 5.0 / 3.0))[0]
    return float(np.trapezoid(np.abs(rho - exact), x) / np.trapezoid(exact, x))
