"""Test-particle leapfrog in the galactic potential: Jacobi integral, reversibility, second-order
convergence, circular orbits with the right period."""
import numpy as np
import pytest

from galsph.ics.disk import annulus_positions, circular_velocities
from galsph.potentials import GalacticPotential
from galsph.potentials.orbits import integrate_orbits, jacobi_integral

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
