"""The H2 model (eqs 5.3-5.4) and its integration (galsph.chem.h2)."""
import math

import numba
import numpy as np
import pytest

from galsph import units
from galsph.chem import h2
from galsph.errors import InputError

R50 = 2.2e-18 * 0.3 * math.sqrt(50.0)  # R_gr at 50 K, cm^3 s^-1


def test_formation_rate_is_bergin_2004():
    assert h2.formation_rate(100.0, 2.2e-18 * 0.3) == pytest.approx(6.6e-18)


def test_shielding_is_draine_bertoldi_1996():
    # f(0) = 0.965 + 0.035 exp(-8.5e-4); x = 1e3 and 1e7 by hand from DB96 eq 37 (b5 = 3)
    assert h2.self_shielding(0.0, 5e14, 3.0) == pytest.approx(0.965 + 0.035 * math.exp(-8.5e-4))
    x = 1e3
    expect = 0.965 / (1 + x / 3) ** 2 + 0.035 / math.sqrt(1 + x) * math.exp(
        -8.5e-4 * math.sqrt(1 + x))
    assert h2.self_shielding(x * 5e14, 5e14, 3.0) == pytest.approx(expect, rel=1e-12)
    cols = np.logspace(12, 23, 50)
    f = np.array([h2.self_shielding(c, 5e14, 3.0) for c in cols])
    assert np.all(np.diff(f) < 0) and f[-1] < 1e-7


def test_dust_attenuation_follows_av():
    p_dust = h2.H2Parameters().as_array()
    p_none = h2.H2Parameters(dust=False).as_array()
    n_h = 1.87e21  # A_V = 1
    ratio = h2.dissociation_rate(0.0, n_h, p_dust) / h2.dissociation_rate(0.0, n_h, p_none)
    assert ratio == pytest.approx(math.exp(-3.74))
    assert h2.dissociation_rate(0.0, 0.0, p_dust) == pytest.approx(
        4.17e-11 * h2.self_shielding(0.0, 5e14, 3.0))


def test_photodissociation_factor_scales_the_rate():
    base = h2.dissociation_rate(1e15, 1e20, h2.H2Parameters().as_array())
    tenth = h2.dissociation_rate(1e15, 1e20, h2.H2Parameters(
        photodissociation_factor=0.1).as_array())
    assert tenth == pytest.approx(0.1 * base)


@pytest.mark.parametrize("bad", [{"zeta_diss0": -1.0}, {"recombination_efficiency": float("nan")},
                                 {"photodissociation_factor": -0.1}, {"dust": "yes"},
                                 {"shield_column": 0.0}])
def test_bad_parameters_are_input_errors(bad):
    with pytest.raises(InputError):
        h2.H2Parameters(**bad)


def test_exact_update_solves_the_linear_equation():
    a, b = 3e-14, 5e-11
    for dt in (1e6, 1e10, 1e14, 1e18):
        f = h2.exact_update(0.3, a, b, dt)
        assert f == pytest.approx(a / b + (0.3 - a / b) * math.exp(-b * dt), rel=1e-14)
    # composition: two half steps equal one full step (the flow property of the exact solution)
    half = h2.exact_update(h2.exact_update(0.3, a, b, 5e10), a, b, 5e10)
    assert half == pytest.approx(h2.exact_update(0.3, a, b, 1e11), rel=1e-13)


def test_cosmic_ray_only_is_exact_at_any_step():
    """With no photodissociation, (*) is linear with constant coefficients: every exponential
    method is exact whatever the step, and the reference agrees."""
    t = np.linspace(0.0, 50.0, 6)
    params = h2.H2Parameters(photodissociation_factor=0.0)
    a = 2 * R50 * 100.0
    b = a + 6e-18
    exact = a / b * (1 - np.exp(-b * t * units.MYR_S))
    for method in ("exponential", "exponential-current", "exponential-midpoint"):
        f = h2.integrate_track(t, 100.0, 50.0, 10 * units.PC_CM, params, method=method)
        np.testing.assert_allclose(f, exact, rtol=1e-12, atol=1e-15)
    ref = h2.integrate_track(t, 100.0, 50.0, 10 * units.PC_CM, params, method="reference")
    np.testing.assert_allclose(ref, exact, atol=1e-9)


def test_equilibrium_with_a_fixed_column():
    """Long after the start a parcel at fixed n_p and column sits at the self-consistent f_eq."""
    t = np.array([0.0, 2000.0])
    n_p, length = 30.0, 10 * units.PC_CM
    f = h2.integrate_track(t, n_p, 50.0, length, method="exponential-current", steps=1)[-1]
    f_eq = h2.equilibrium_fraction(n_p, 50.0, 0.5 * f * n_p * length, n_p * length)
    assert f == pytest.approx(f_eq, rel=1e-9)
    assert 0.0 < f < 1.0


ARM = dict(times_myr=np.linspace(0.0, 200.0, 21),
           n_p=1.0 + 299.0 * np.exp(-0.5 * ((np.linspace(0.0, 200.0, 21) - 100.0) / 15.0) ** 2),
           temperature=50.0, length_cm=100 * units.PC_CM)


def test_explicit_euler_blows_up_where_the_exponential_update_stays_accurate():
    """An arm passage sampled every 10 Myr (n_p 1 -> 300 -> 1 cm^-3): forward Euler with 1 Myr
    steps (b dt ~ 1e3 in the unshielded gas) overflows; the exponential midpoint rule with the
    same steps stays in [0, 1] within 1e-3 of the reference, and even one step per frame stays
    bounded."""
    ref = h2.integrate_track(**ARM, method="reference")
    with np.errstate(all="ignore"):
        euler = h2.integrate_track(**ARM, method="euler", steps=10)
    assert not np.all(np.isfinite(euler)) or np.max(np.abs(euler)) > 1e3
    ours = h2.integrate_track(**ARM, method="exponential-midpoint", steps=10)
    assert np.all((ours >= 0) & (ours <= 1))
    assert np.max(np.abs(ours - ref)) < 1e-3
    for method in ("exponential", "exponential-current", "exponential-midpoint"):
        coarse = h2.integrate_track(**ARM, method=method, steps=1)
        assert np.all((coarse >= 0) & (coarse <= 1))
    # with small enough steps (b dt < 2) Euler converges to the same answer
    fine = h2.integrate_track(**ARM, method="euler", steps=10000)
    assert np.max(np.abs(fine - ref)) < 1e-4


def _order(method, steps):
    ref = h2.integrate_track(**ARM, method="reference")
    errs = [np.max(np.abs(h2.integrate_track(**ARM, method=method, steps=s) - ref))
            for s in steps]
    return np.log2(errs[0] / errs[1]) / np.log2(steps[1] / steps[0]), errs


def test_convergence_orders():
    """The frozen-column updates converge at first order, the midpoint rule at second."""
    order, errs = _order("exponential", (64, 256))
    assert 0.85 < order < 1.15, errs
    order, errs = _order("exponential-current", (64, 256))
    assert 0.85 < order < 1.15, errs
    order, errs = _order("exponential-midpoint", (1024, 4096))
    assert order > 1.7, errs


def test_frame_kernel_matches_the_single_parcel_and_ignores_threads():
    rng = np.random.default_rng(3)
    n = 500
    np0, np1 = 10 ** rng.uniform(-2, 3, (2, n))
    l0, l1 = 10 ** rng.uniform(19, 21, (2, n))
    temp = rng.uniform(10, 1e4, n)
    f = rng.uniform(0, 1, n)
    p = h2.H2Parameters().as_array()
    dt = 10 * units.MYR_S
    for mode in (0, 1, 2):
        serial = np.array([h2.advance_one(f[i], np0[i], np1[i], temp[i], temp[i], l0[i], l1[i],
                                          dt, 3, p, mode) for i in range(n)])
        before = numba.get_num_threads()
        try:
            results = []
            for threads in {1, numba.config.NUMBA_NUM_THREADS}:
                numba.set_num_threads(threads)
                results.append(h2.advance_frame(f, np0, np1, temp, temp, l0, l1, dt, 3, p,
                                                mode))
        finally:
            numba.set_num_threads(before)
        for out in results:
            np.testing.assert_array_equal(out, serial)
            assert np.all((out >= 0) & (out <= 1))


def test_thesis_substep_uses_current_density_and_previous_column():
    """One sub-step (the thesis): the rates of the current frame, the column of the previous."""
    p = h2.H2Parameters().as_array()
    f0, np0, np1, l0, l1, dt = 0.2, 5.0, 50.0, 3e20, 1e20, 10 * units.MYR_S
    got = h2.advance_one(f0, np0, np1, 50.0, 50.0, l0, l1, dt, 1, p, 0)
    a = 2 * R50 * np1
    d = h2.dissociation_rate(0.5 * f0 * np0 * l0, np0 * l0, p)
    assert got == pytest.approx(h2.exact_update(f0, a, a + 6e-18 + d, dt), rel=1e-13)


def test_number_density_is_rho_over_m_h():
    # the thesis: 1e-20 g cm^-3 is n_p = 6000 cm^-3 (Fig 5.1)
    assert h2.number_density(1e-20) == pytest.approx(5975, rel=1e-3)
