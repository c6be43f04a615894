"""The sinusoidal potential of thesis eq 3.1 and its oblique version (Section 3.2.5)."""
import math

import numpy as np
import pytest

from galsph.potentials import SinusoidalPotential


@pytest.fixture
def rng():
    return np.random.default_rng(12345)


def test_thesis_extrema_and_fall_speed():
    """A = 100, k = pi/4, B = 2: "a minimum at 2 and maxima at -2 and 6"; V_pot = sqrt(2A)."""
    pot = SinusoidalPotential()
    x = np.linspace(-4.0, 8.0, 120001)
    phi = pot.phi(x, 0.0, 0.0)
    assert x[np.argmin(phi)] == pytest.approx(2.0, abs=1e-3)
    inner = (x > -3) & (x < 0)
    assert x[inner][np.argmax(phi[inner])] == pytest.approx(-2.0, abs=1e-3)
    outer = (x > 4) & (x < 8)
    assert x[outer][np.argmax(phi[outer])] == pytest.approx(6.0, abs=1e-3)
    assert pot.v_pot == pytest.approx(math.sqrt(200.0))


@pytest.mark.parametrize("theta", [0.0, 30.0, 45.0])
def test_acceleration_is_minus_gradient(theta, rng):
    pot = SinusoidalPotential(theta=theta)
    x, y, z = rng.uniform(-3, 7, (3, 50))
    ax, ay, az = pot.acceleration(x, y, z)
    eps = 1e-6
    gx = (pot.phi(x + eps, y, z) - pot.phi(x - eps, y, z)) / (2 * eps)
    gy = (pot.phi(x, y + eps, z) - pot.phi(x, y - eps, z)) / (2 * eps)
    np.testing.assert_allclose(ax, -gx, atol=1e-5)
    np.testing.assert_allclose(ay, -gy, atol=1e-5)
    assert np.all(az == 0)


def test_oblique_minima_lie_in_inclined_planes():
    """theta = 30: psi is constant along the direction (-sin, cos) and has the eq 3.1 shape
    along the normal (cos, sin)."""
    pot = SinusoidalPotential(theta=30.0)
    n = pot.normal
    s = np.linspace(-1, 1, 11)
    along = pot.phi(2.0 * n[0] - s * n[1], 2.0 * n[1] + s * n[0], 0.0)
    np.testing.assert_allclose(along, -100.0, atol=1e-9)


def test_bad_parameters_are_refused():
    with pytest.raises(ValueError, match="wavenumber"):
        SinusoidalPotential(wavenumber=0.0)
