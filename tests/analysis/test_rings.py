"""The pattern frame and the 7.5 kpc ring (galsph.analysis.pattern, galsph.analysis.rings)."""
import math

import numpy as np
import pytest

from galsph.analysis.pattern import (arm_curve, arm_phase, flow_azimuth, lz,
                                     minimum_flow_azimuths, pattern_omega, to_pattern_frame)
from galsph.analysis.rings import arm_measures, ring_profile
from galsph.potentials import GalacticPotential

POT = GalacticPotential()
SPIRAL = POT.spiral


def test_the_pattern_frame_holds_the_potential_still():
    rng = np.random.default_rng(0)
    x, y = rng.uniform(-9, 9, 200), rng.uniform(-9, 9, 200)
    t = 73.0
    xp, yp = to_pattern_frame(x, y, t, pattern_omega(SPIRAL))
    np.testing.assert_allclose(SPIRAL.phi(x, y, 0 * x, t), SPIRAL.phi(xp, yp, 0 * x, 0.0),
                               rtol=1e-10, atol=1e-10)


def test_minima_and_arm_phase_agree_with_the_potential():
    r = 7.5
    theta = np.linspace(0, 2 * np.pi, 7200, endpoint=False)
    x, y = r * np.cos(-theta), r * np.sin(-theta)  # clockwise azimuth theta
    phi = SPIRAL.phi(x, y, 0 * x, 0.0)
    is_min = (phi < np.roll(phi, 1)) & (phi < np.roll(phi, -1))
    np.testing.assert_allclose(np.sort(theta[is_min]), minimum_flow_azimuths(SPIRAL, r),
                               atol=2e-3)
    np.testing.assert_allclose(flow_azimuth(x, y), theta, atol=1e-12)
    ph = arm_phase(SPIRAL, x[is_min], y[is_min])
    assert np.all(np.minimum(ph, 2 * np.pi / 4 - ph) < 2e-3)
    # an arm curve at phase 0 follows the minima at every radius
    rr = np.linspace(5, 10, 11)
    cx, cy = arm_curve(SPIRAL, rr, 2, 0.0)
    assert np.all(np.minimum(arm_phase(SPIRAL, cx, cy), 2 * np.pi / 4 - arm_phase(SPIRAL, cx, cy))
                  < 1e-9)


def test_lz_of_a_clockwise_circular_orbit_is_r_vc():
    r, vc = 7.5, float(POT.circular_velocity(7.5))
    phi = np.linspace(0, 2 * np.pi, 13)
    x, y = r * np.cos(phi), r * np.sin(phi)
    vx, vy = vc * np.sin(phi), -vc * np.cos(phi)  # clockwise
    np.testing.assert_allclose(lz(x, y, vx, vy), r * vc, rtol=1e-12)


def _ring_particles(n, rng, radius=7.5, width=0.2):
    theta = rng.uniform(0, 2 * np.pi, n)
    r = np.sqrt(rng.uniform((radius - width / 2) ** 2, (radius + width / 2) ** 2, n))
    return r * np.cos(-theta), r * np.sin(-theta), theta


def test_a_uniform_ring_gives_a_flat_profile():
    rng = np.random.default_rng(1)
    n = 200_000
    x, y, _ = _ring_particles(n, rng)
    v = rng.normal(0.0, 3.0, (3, n))
    prof = ring_profile(x, y, v[0], v[1], v[2], np.full(n, 2.0), np.full(n, 0.01))
    assert len(prof) == 100 and prof["n"].sum() == n
    np.testing.assert_allclose(prof["rho_mean"], 0.01)
    sigma = 2.0 * n / (2 * np.pi * 7.5 * 0.2 * 1e6)
    np.testing.assert_allclose(prof["sigma_msun_pc2"], sigma, rtol=5 * math.sqrt(100 / n))
    np.testing.assert_allclose(prof["sigma_vz"], 3.0, rtol=0.08)
    np.testing.assert_allclose(prof["sigma_v2d"], 3.0 * math.sqrt(2), rtol=0.08)
    m = arm_measures(prof, SPIRAL)
    assert m.contrast == pytest.approx(1.0)


def test_arm_measures_find_a_known_arm():
    rng = np.random.default_rng(2)
    n = 100_000
    x, y, theta = _ring_particles(n, rng)
    ph = arm_phase(SPIRAL, x, y)
    offset = math.radians(12.0)
    in_arm = np.abs(ph - offset) < math.radians(6.0)
    rho = np.where(in_arm, 0.3, 0.01)
    # a velocity dispersion of 10 km/s in the arm, 2 outside
    s = np.where(in_arm, 10.0, 2.0)
    v0 = 230.0 + rng.normal(0, 1, n) * s
    vx, vy = v0 * np.sin(-theta), -v0 * np.cos(-theta)
    prof = ring_profile(x, y, vx, vy, rng.normal(0, 1, n), np.ones(n), rho)
    m = arm_measures(prof, SPIRAL)
    assert m.contrast == pytest.approx(30.0, rel=0.02)
    assert m.offset_deg == pytest.approx(12.0, abs=3.6)  # one segment is 3.6 degrees
    assert m.offset_kpc == pytest.approx(math.radians(m.offset_deg) * 7.5)
    assert m.sigma_arm == pytest.approx(10.0, rel=0.25)  # edge segments mix arm and interarm
    assert m.sigma_interarm == pytest.approx(2.0, rel=0.1)


def test_a_shock_before_the_minimum_has_a_negative_offset():
    rng = np.random.default_rng(3)
    n = 100_000
    x, y, _ = _ring_particles(n, rng)
    ph = arm_phase(SPIRAL, x, y)
    w = 2 * np.pi / 4
    before = np.abs(ph - (w - math.radians(10.0))) < math.radians(2.0)
    prof = ring_profile(x, y, *np.zeros((3, n)), np.ones(n), np.where(before, 1.0, 0.02))
    assert arm_measures(prof, SPIRAL).offset_deg == pytest.approx(-10.0, abs=3.6)
