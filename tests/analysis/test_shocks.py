"""The analytic colliding-flow shocks (eqs 2.15-2.20) against the textbook Rankine-Hugoniot
conditions, and the SPH interpolation onto a line."""
import math

import numpy as np
import pytest
import xarray as xr

from galsph.analysis.shocks import (adiabatic_shock_speed, analytic_profile, interpolate,
                                    isothermal_shock_speed, l1_density_error, shock_state,
                                    smoothed_profile)
from galsph.experiments.shocktube import shocktube_lattice

GAMMA = 5.0 / 3.0
V0S = [0.1, 0.5, 1.0, 2.0, 5.0, 10.0, 20.0]  # units of c_s (Mach 2 v0)


def rankine_hugoniot_residuals(rho0, p0, rho1, p1, ua, ub, gamma):
    """Mass, momentum and energy fluxes through a stationary shock (upstream a, downstream b),
    as relative residuals (Landau & Lifshitz, Fluid Mechanics, section 85)."""
    mass = rho0 * ua - rho1 * ub
    mom = (p0 + rho0 * ua ** 2) - (p1 + rho1 * ub ** 2)
    h = lambda p, rho: gamma / (gamma - 1.0) * p / rho  # noqa: E731 (enthalpy per mass)
    energy = (h(p0, rho0) + 0.5 * ua ** 2) - (h(p1, rho1) + 0.5 * ub ** 2)
    return abs(mass) / (rho0 * ua), abs(mom) / (p0 + rho0 * ua ** 2), abs(energy) / (
        h(p0, rho0) + 0.5 * ua ** 2)


@pytest.mark.parametrize("v0", V0S)
def test_adiabatic_jump_satisfies_rankine_hugoniot(v0):
    """Eqs 2.15-2.18 with v0 converted to sqrt(p0/rho0) units conserve mass, momentum and
    energy across the shock, and give the textbook density and pressure ratios for the shock's
    upstream Mach number M = (v0 + v)/c_s."""
    s = shock_state("adiabatic", v0, GAMMA)
    cs = math.sqrt(GAMMA)
    ua, ub = (v0 + s["v_shock"]) * cs, s["v_shock"] * cs  # shock frame, code units
    assert max(rankine_hugoniot_residuals(1.0, 1.0, s["rho1"], s["p1"], ua, ub, GAMMA)) < 1e-12
    mach = ua / cs
    assert s["rho1"] == pytest.approx((GAMMA + 1) * mach ** 2 / ((GAMMA - 1) * mach ** 2 + 2),
                                      rel=1e-12)
    assert s["p1"] == pytest.approx((2 * GAMMA * mach ** 2 - (GAMMA - 1)) / (GAMMA + 1),
                                    rel=1e-12)
    assert s["p1"] == pytest.approx((GAMMA - 1) * s["rho1"] * s["u1"], rel=1e-12)  # eq of state
    assert s["u0"] == pytest.approx(1.5)


def test_thesis_units_of_eq_2_15_are_sqrt_p0_over_rho0():
    """Read literally ("v and v0 in units of c_s"), eqs 2.15-2.18 break the momentum jump
    condition; with velocities in units of sqrt(p0/rho0) they hold (the test above)."""
    v0 = 1.0  # taken as c_s units and put into eq 2.15 unchanged
    v = adiabatic_shock_speed(v0, GAMMA)
    rho1, p1 = 1.0 + v0 / v, 1.0 + v0 * (v + v0)
    cs = math.sqrt(GAMMA)
    residuals = rankine_hugoniot_residuals(1.0, 1.0, rho1, p1, (v0 + v) * cs, v * cs, GAMMA)
    assert residuals[1] > 0.05
    assert shock_state("adiabatic", v0 / cs, GAMMA)["rho1"] == pytest.approx(rho1, rel=1e-12)


def test_strong_adiabatic_shock_limit():
    """rho1/rho0 -> (gamma + 1)/(gamma - 1) = 4 for a strong shock."""
    assert shock_state("adiabatic", 1e4, GAMMA)["rho1"] == pytest.approx(4.0, rel=1e-6)


@pytest.mark.parametrize("v0", V0S)
def test_isothermal_jump_is_the_textbook_one(v0):
    """Eqs 2.19-2.20: rho1/rho0 = M^2 for M = (v0 + v)/c_s, with mass and momentum conserved
    for P = c_s^2 rho, c_s = 1 (Zel'dovich & Raizer)."""
    v = isothermal_shock_speed(v0)
    s = shock_state("isothermal", v0)
    ua, ub = v0 + v, v
    assert s["rho1"] == pytest.approx(ua ** 2, rel=1e-12)
    assert 1.0 * ua == pytest.approx(s["rho1"] * ub, rel=1e-12)
    assert 1.0 + ua ** 2 == pytest.approx(s["rho1"] + s["rho1"] * ub ** 2, rel=1e-12)
    assert s["p1"] == s["rho1"]


def test_analytic_profile_code_units():
    """Shocked gas at rest inside |x| < v c_s t, streams at +-v0 c_s outside (code units)."""
    s = shock_state("adiabatic", 1.0, GAMMA)
    xs = s["v_shock"] * math.sqrt(GAMMA) * 1.0
    x = np.array([-2.0, -0.99 * xs, 0.0, 0.99 * xs, 2.0])
    rho, vx, u = analytic_profile(x, 1.0, "adiabatic", 1.0, GAMMA)
    assert np.allclose(rho, [1.0, s["rho1"], s["rho1"], s["rho1"], 1.0])
    assert np.allclose(vx, [math.sqrt(GAMMA), 0, 0, 0, -math.sqrt(GAMMA)])
    assert np.allclose(u, [1.5, s["u1"], s["u1"], s["u1"], 1.5])
    rho, vx, u = analytic_profile([0.0, 1.0], 1.0, "isothermal", 1.0)
    assert rho[0] == pytest.approx(1 + 1 / isothermal_shock_speed(1.0)) and rho[1] == 1.0
    assert vx[1] == -1.0 and np.all(u == 0)


def lattice_dataset(resolution=4, half_length=2.0, vx=None):
    """A shock-tube-like snapshot of the unaligned lattice at rest, density 1."""
    pos, _ = shocktube_lattice("unaligned", resolution, half_length)
    n = pos.shape[0]
    d = 1.0 / resolution
    data = {"x": pos[:, 0], "y": pos[:, 1], "z": pos[:, 2], "mass": np.full(n, d ** 3),
            "rho": np.ones(n), "h": np.full(n, 1.2 * d),
            "vx": pos[:, 0] if vx is None else vx}
    ds = xr.Dataset({k: ("particle", v) for k, v in data.items()})
    ds.attrs.update(half_width=1.0, time=0.0, eos="isothermal", v0=1.0, sph_gamma=GAMMA,
                    resolution=resolution)
    return ds


def test_smoothed_profile_of_a_lattice():
    """Along y = z = 0 the SPH density of the uniform lattice is 1 (the kernel sum of eq 2.5
    on a lattice, within 1%) and a linear field v_x = x is reproduced away from the ends."""
    ds = lattice_dataset()
    x = np.linspace(-1.0, 1.0, 41)
    prof = smoothed_profile(ds, x, ("vx",))
    assert np.allclose(prof["rho"], 1.0, rtol=0.01)
    assert np.allclose(prof["vx"], x, atol=0.01)


def test_interpolation_equals_the_direct_sum():
    """The numba sum equals a numpy evaluation of eq 2.4, periodic images included."""
    rng = np.random.default_rng(7)
    n = 300
    pos = rng.uniform(-1, 1, (n, 3))
    mass, rho, h = rng.uniform(0.5, 1, n), rng.uniform(0.5, 2, n), rng.uniform(0.2, 0.5, n)
    values = rng.normal(size=(n, 2))
    points = rng.uniform(-1, 1, (7, 3))
    period = np.array([0.0, 2.0, 2.0])
    out = interpolate(points, pos, mass, rho, h, values, period, 3)
    d = points[:, None, :] - pos[None, :, :]
    d[..., 1:] -= 2.0 * np.round(d[..., 1:] / 2.0)
    q = np.linalg.norm(d, axis=-1) / h
    w = np.where(q < 1, 1 - 1.5 * q ** 2 + 0.75 * q ** 3,
                 np.where(q < 2, 0.25 * (2 - q) ** 3, 0.0)) / (np.pi * h ** 3)
    assert np.allclose(out[:, 0], (mass * w).sum(1), rtol=1e-12)
    assert np.allclose(out[:, 1:], (mass / rho * w) @ values, rtol=1e-12, atol=1e-14)


def test_l1_error_vanishes_for_the_initial_state():
    """At t = 0 the analytic solution is the uniform density 1: the lattice's L1 error is the
    kernel-sum error only."""
    assert l1_density_error(lattice_dataset(), window=1.0) < 0.01
