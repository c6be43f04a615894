"""Pure functions of the disk initial conditions (thesis Section 4.5)."""
import numpy as np
import pytest

from galsph.ics.disk import (add_dispersion, annulus_positions, circular_velocities,
                             gaussian_heights, mass_scale_height, smoothing_lengths,
                             two_phase_split)
from galsph.potentials import GalacticPotential


def test_annulus_is_uniform_in_area():
    rng = np.random.default_rng(1)
    x, y = annulus_positions(rng, 200_000, 5.0, 10.0)
    r = np.hypot(x, y)
    assert r.min() >= 5.0 and r.max() < 10.0
    for r_mid in (6.0, 7.5, 9.0):
        expected = (r_mid ** 2 - 25.0) / 75.0
        assert np.mean(r < r_mid) == pytest.approx(expected, abs=4e-3)
    theta = np.arctan2(y, x)
    assert np.histogram(theta, 8)[0] == pytest.approx(25_000, rel=0.03)


def test_circular_velocities_are_clockwise_with_the_circular_speed():
    pot = GalacticPotential()
    x, y = annulus_positions(np.random.default_rng(2), 100, 5.0, 10.0)
    vx, vy = circular_velocities(pot, x, y)
    np.testing.assert_allclose(np.hypot(vx, vy), pot.circular_velocity(np.hypot(x, y)))
    np.testing.assert_allclose(x * vx + y * vy, 0.0, atol=1e-9)
    assert np.all(x * vy - y * vx < 0)


def test_gaussian_heights_and_the_thesis_scale_height():
    z = gaussian_heights(np.random.default_rng(3), 400_000, 0.1)
    assert z.std() == pytest.approx(0.1, rel=5e-3)
    # Section 4.5: the height holding 2/3 of the mass; 0.967 sigma for a Gaussian
    assert mass_scale_height(z) == pytest.approx(0.0967, rel=5e-3)


def test_dispersion_is_a_fraction_of_the_orbital_speed():
    rng = np.random.default_rng(4)
    speed = rng.uniform(200, 250, 200_000)
    theta = rng.uniform(0, 2 * np.pi, speed.size)
    vx0, vy0 = speed * np.sin(theta), -speed * np.cos(theta)
    vx, vy, vz = add_dispersion(rng, vx0, vy0, 0.025)
    for dv in (vx - vx0, vy - vy0, vz):
        assert np.std(dv / speed) == pytest.approx(0.025, rel=0.01)
        assert abs(np.mean(dv / speed)) < 2e-4
    np.testing.assert_array_equal(add_dispersion(rng, vx0, vy0, 0.0)[2], 0.0)


def test_two_phase_split_is_exactly_half_at_random():
    phase = two_phase_split(np.random.default_rng(5), 1001)
    assert np.sum(phase == 0) == 500 and np.sum(phase == 1) == 501
    assert 200 < np.sum(phase[:500] == 0) < 300  # not the first half
    again = two_phase_split(np.random.default_rng(5), 1001)
    np.testing.assert_array_equal(phase, again)


def test_smoothing_lengths_recover_a_uniform_density():
    rng = np.random.default_rng(6)
    n = 20_000
    pos = rng.uniform(0, 1, (n, 3))
    mass = np.full(n, 2.0 / n)  # density 2
    h, rho = smoothing_lengths(pos, mass)
    inner = np.all((pos > 0.2) & (pos < 0.8), axis=1)
    assert np.median(rho[inner]) == pytest.approx(2.0, rel=0.05)
    np.testing.assert_allclose(rho, mass * (1.2 / h) ** 3)
    np.testing.assert_array_equal(smoothing_lengths(pos, mass, chunk=3000)[0], h)
    with pytest.raises(ValueError):
        smoothing_lengths(pos[:1], mass[:1])
