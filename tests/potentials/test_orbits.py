"""Test-particle leapfrog in the galactic potential: Jacobi integral, reversibility, second-order
convergence, circular orbits with the right period."""
import numpy as np
import pytest

from galsph.ics.disk import annulus_positions, circular_velocities
from galsph.potentials import GalacticPotential
from galsph.potentials.orbits import _ramped_acc, integrate_orbits, jacobi_integral, switch_on

POT = GalacticPotential()


def disk_particles(n=200, seed=5, kick=0.05):
    rng = np.random.default_rng(seed)
    x, y = annulus_positions(rng, n, 5.0, 10.0)
    vx, vy = circular_velocities(POT, x, y)
    pos = np.stack([x, y, rng.normal(0, 0.1, n)], axis=1)
    vel = np.stack([vx, vy, np.zeros(n)], axis=1) * (1 + kick * rng.standard_normal((n, 1)))
    return pos, vel


def test_jacobi_integral_is_conserved():
    pos, vel = disk_particles()
    ej0 = jacobi_integral(POT, pos, vel, -300.0)
    p, v = integrate_orbits(POT, pos, vel, -300.0, 0.0, 1.0)
    ej1 = jacobi_integral(POT, p, v, 0.0)
    assert np.max(np.abs(ej1 - ej0) / np.abs(ej0)) < 1e-4
    # the energy alone is not conserved in the turning potential: the check has teeth
    e0 = 0.5 * np.sum(vel ** 2, 1) + POT.phi(*pos.T, -300.0)
    e1 = 0.5 * np.sum(v ** 2, 1) + POT.phi(*p.T, 0.0)
    assert np.max(np.abs(e1 - e0) / np.abs(e0)) > 1e-3


def test_leapfrog_is_time_reversible():
    pos, vel = disk_particles(50)
    p, v = integrate_orbits(POT, pos, vel, 0.0, 150.0, 0.5)
    back_p, back_v = integrate_orbits(POT, p, v, 150.0, 0.0, 0.5)
    np.testing.assert_allclose(back_p, pos, atol=1e-9)
    np.testing.assert_allclose(back_v, vel, atol=1e-7)


def test_second_order_convergence():
    pos, vel = disk_particles(20)
    ref, _ = integrate_orbits(POT, pos, vel, 0.0, 100.0, 0.05)
    errors = [np.max(np.abs(integrate_orbits(POT, pos, vel, 0.0, 100.0, dt)[0] - ref))
              for dt in (2.0, 1.0, 0.5)]
    ratios = np.array(errors[:-1]) / np.array(errors[1:])
    assert np.all((ratios > 3.5) & (ratios < 4.5))


def test_circular_orbit_keeps_its_radius_and_period():
    axisym = GalacticPotential(spiral=False)
    r = np.array([5.0, 7.5, 10.0])
    pos = np.stack([r, np.zeros(3), np.zeros(3)], axis=1)
    vx, vy = circular_velocities(axisym, r, np.zeros(3))
    vel = np.stack([vx, vy, np.zeros(3)], axis=1)
    for k in range(3):
        period = float(axisym.orbital_period(r[k]))
        p, _ = integrate_orbits(axisym, pos[k:k + 1], vel[k:k + 1], 0.0, period, period / 2000)
        np.testing.assert_allclose(p[0], pos[k], atol=1e-4 * r[k])
        half, _ = integrate_orbits(axisym, pos[k:k + 1], vel[k:k + 1], 0.0, period / 4,
                                   period / 2000)
        # a quarter period clockwise from +x is -y
        np.testing.assert_allclose(half[0], [0.0, -r[k], 0.0], atol=1e-4 * r[k])


def test_bad_arguments():
    pos, vel = disk_particles(3)
    with pytest.raises(ValueError):
        integrate_orbits(POT, pos, vel[:2], 0.0, 1.0, 0.1)
    with pytest.raises(ValueError):
        integrate_orbits(POT, pos, vel, 0.0, 1.0, 0.0)
    p, v = integrate_orbits(POT, pos, vel, 3.0, 3.0, 1.0)
    np.testing.assert_array_equal(p, pos)


def test_quintic_switch_on_is_smooth_and_linear_is_not():
    s = np.linspace(0.0, 1.0, 2001)
    quintic = np.array([switch_on(v, 1) for v in s])
    linear = np.array([switch_on(v, 0) for v in s])
    np.testing.assert_allclose(linear, s)
    assert quintic[0] == 0.0 and quintic[-1] == 1.0 and quintic[1000] == pytest.approx(0.5)
    assert np.all(np.diff(quintic) > 0)
    # Dehnen (2000) eq 4: slope 15/8 at the middle, first and second derivatives 0 at both ends
    d1 = np.gradient(quintic, s)
    d2 = np.gradient(d1, s)
    assert d1[1000] == pytest.approx(15 / 8, rel=1e-5)
    assert abs(d1[0]) < 1e-5 and abs(d1[-1]) < 1e-5
    assert abs(d2[1]) < 0.05 and abs(d2[-2]) < 0.05  # analytic: 60 (1/2000) = 0.03
    # the linear ramp's slope jumps from 0 to 1 at both ends: the kink that excites epicycles
    eps = 1e-6
    for law, jump in ((0, 1.0), (1, 0.0)):
        for end in (0.0, 1.0):
            before = (switch_on(end, law) - switch_on(end - eps, law)) / eps
            after = (switch_on(end + eps, law) - switch_on(end, law)) / eps
            assert abs(after - before) == pytest.approx(jump, abs=1e-4)
    # clipped outside the switch-on
    assert switch_on(-0.5, 1) == 0.0 and switch_on(1.5, 1) == 1.0 and switch_on(2.0, 0) == 1.0


def test_switch_on_law_sets_the_spiral_amplitude_during_the_ramp():
    """Mid-ramp the pull is the axisymmetric one plus switch_on(s) times the spiral's."""
    x, y, z, t = 7.5, 0.3, 0.05, 40.0
    full = np.array(GalacticPotential().acceleration(x, y, z, t), dtype=float).ravel()
    axisym = np.array(GalacticPotential(spiral=False).acceleration(x, y, z, t),
                      dtype=float).ravel()
    flags, disk_p, halo_p, spiral_p, cn = POT.kernel_args()
    both = np.concatenate([flags, np.array([False, False, flags[2]])])
    for code in (0, 1):
        for s in (0.0, 0.25, 0.5, 0.8, 1.0):
            got = _ramped_acc(x, y, z, t, t - s * 200.0, 200.0, code, both, disk_p, halo_p,
                              spiral_p, cn)
            want = axisym + switch_on(s, code) * (full - axisym)
            np.testing.assert_allclose(got, want, rtol=1e-12, atol=1e-12 * np.abs(full).max())
    assert switch_on(0.25, 1) < 0.25  # the quintic starts slower than the linear ramp
    with pytest.raises(ValueError, match="switch_on_law='cubic'"):
        integrate_orbits(POT, np.zeros((1, 3)) + 7.0, np.zeros((1, 3)), 0.0, 1.0, 1.0,
                         spiral_ramp=1.0, switch_on_law="cubic")
