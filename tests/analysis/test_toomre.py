"""Toomre's Q of the gas (galsph.analysis.toomre) against its analytic value."""
import numpy as np
import pytest

from galsph import units
from galsph.analysis.toomre import epicyclic_frequency, toomre_profile
from galsph.potentials import GalacticPotential


class FlatRotation:
    """v_c = v0 everywhere: kappa = sqrt(2) v0 / R."""

    def __init__(self, v0):
        self.v0 = v0

    def angular_velocity(self, r):
        return self.v0 / np.asarray(r, dtype=np.float64)


def test_epicyclic_frequency_of_a_flat_rotation_curve():
    r = np.array([5.0, 7.5, 10.0])
    np.testing.assert_allclose(epicyclic_frequency(FlatRotation(220.0), r),
                               np.sqrt(2.0) * 220.0 / r, rtol=1e-6)


def test_epicyclic_frequency_lies_between_omega_and_two_omega():
    """Between solid-body rotation (2 Omega) and a Keplerian fall (Omega) for the thesis's
    potential, whose curve rises then flattens."""
    pot = GalacticPotential()
    r = np.linspace(5.0, 10.0, 6)
    kappa, omega = epicyclic_frequency(pot, r), pot.angular_velocity(r)
    assert np.all((kappa > omega) & (kappa < 2.0 * omega))


def test_q_of_a_uniform_annulus_is_the_analytic_value():
    """1e9 Msun spread uniformly over 6-8 kpc at c = 10 km/s on circular orbits: Sigma =
    M / (pi (8^2 - 6^2)), Q = c kappa / (pi G Sigma) in every annulus; sigma_R = 0."""
    rng = np.random.default_rng(2)
    n = 200_000
    r = np.sqrt(rng.uniform(36.0, 64.0, n))
    phi = rng.uniform(0.0, 2.0 * np.pi, n)
    x, y = r * np.cos(phi), r * np.sin(phi)
    v = 220.0
    vx, vy = v * np.sin(phi), -v * np.cos(phi)
    mass = np.full(n, 1e9 / n)
    prof = toomre_profile(x, y, vx, vy, mass, np.full(n, 10.0), FlatRotation(v),
                          r_edges=np.arange(6.0, 8.01, 0.5))
    sigma = 1e9 / (np.pi * 28.0)  # Msun kpc^-2
    expected = 10.0 * np.sqrt(2.0) * v / prof["r_kpc"] / (np.pi * units.G * sigma)
    np.testing.assert_allclose(prof["q_thermal"], expected, rtol=0.02)
    np.testing.assert_allclose(prof["sigma_msun_pc2"], sigma * 1e-6, rtol=0.02)
    assert np.all(prof["sigma_r_kms"] < 1e-9)
    np.testing.assert_allclose(prof["q_effective"], prof["q_thermal"])


def test_the_thesis_heavy_disk_is_marginal():
    """Section 7.2's 5e9 Msun disk (20 Msun pc^-2) of 10^4 K gas: Q = 1.5 at 8 kpc, where the
    thesis sees collapse; 2e9 Msun (8 Msun pc^-2), Q = 3.8."""
    pot = GalacticPotential()
    c = float(units.sound_speed(1e4))
    kappa = float(epicyclic_frequency(pot, 8.0))
    q = lambda sigma_pc2: c * kappa / (np.pi * units.G * sigma_pc2 * 1e6)  # noqa: E731
    assert q(20.0) == pytest.approx(1.51, abs=0.02)
    assert q(8.0) == pytest.approx(q(20.0) * 2.5)
