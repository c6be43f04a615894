"""Spacing of clumps and spurs along the arms (galsph.analysis.spacing)."""
import math

import numpy as np
import pytest

from galsph.analysis.pattern import arm_curve
from galsph.analysis.spacing import (along_arm_profiles, arm_spacing, clumpiness,
                                     dominant_wavelength, peak_spacing)
from galsph.potentials import GalacticPotential

SPIRAL = GalacticPotential().spiral
SIN_PITCH = math.sin(math.radians(SPIRAL.pitch_angle))


def _arm_particles(rng, spacing, n_per_clump=200, phase=0.1, r_min=5.5, r_max=9.5, arms=4,
                   clump_sigma=0.03, uniform=0):
    """Particles in clumps spaced `spacing` kpc along each arm at arm phase `phase`, plus
    `uniform` particles at random along the arms."""
    xs, ys = [], []
    length = (r_max - r_min) / SIN_PITCH
    for k in range(arms):
        centres = np.arange(spacing / 2, length, spacing)
        s = np.concatenate([c + rng.normal(0, clump_sigma, n_per_clump) for c in centres]
                           + [rng.uniform(0, length, uniform)])
        r = r_min + s * SIN_PITCH
        r = r[(r > r_min) & (r < r_max)]
        x, y = arm_curve(SPIRAL, r, k, phase + rng.normal(0, 0.002, r.size))
        xs.append(x)
        ys.append(y)
    return np.concatenate(xs), np.concatenate(ys)


@pytest.mark.parametrize("spacing", [0.6, 0.7, 1.1])
def test_periodic_clumps_along_the_arms_give_their_spacing(spacing):
    rng = np.random.default_rng(4)
    x, y = _arm_particles(rng, spacing)
    res = arm_spacing(x, y, np.ones(x.size), SPIRAL, 0.05, 0.15)
    assert res["spacing"] == pytest.approx(spacing, rel=0.05)
    assert res["wavelength"] == pytest.approx(spacing, rel=0.1)
    assert res["clumpiness"] > 0.8


def test_particles_at_random_along_the_arms_are_not_clumpy():
    rng = np.random.default_rng(5)
    x, y = _arm_particles(rng, 1.0, n_per_clump=0, uniform=20000)
    res = arm_spacing(x, y, np.ones(x.size), SPIRAL, 0.05, 0.15)
    assert res["clumpiness"] < 0.1
    assert res["n_peaks"] <= 8  # a few noise peaks at most, over 4 arms of 15 kpc


def test_the_band_selects_by_arm_phase():
    rng = np.random.default_rng(6)
    x, y = _arm_particles(rng, 0.6, phase=0.5)
    s, prof, counts = along_arm_profiles(x, y, np.ones(x.size), SPIRAL, 0.05, 0.15)
    assert counts.sum() == 0
    s, prof, counts = along_arm_profiles(x, y, np.full(x.size, 3.0), SPIRAL, 0.45, 0.55)
    assert counts.sum() == x.size
    assert prof.sum() * (s[1] - s[0]) == pytest.approx(3.0 * x.size)


def test_peak_spacing_of_a_sine_and_clumpiness_of_a_flat_profile():
    s = np.arange(0, 20, 0.05)
    p = 1.0 + 0.8 * np.sin(2 * np.pi * s / 1.3)
    spacing, n = peak_spacing(s, p)
    assert spacing == pytest.approx(1.3, rel=0.02) and n >= 14
    assert dominant_wavelength(s, p) == pytest.approx(1.3, rel=0.05)
    assert clumpiness(np.full(100, 5.0), np.full(100, 5)) == 0.0
    assert math.isnan(peak_spacing(s, np.ones_like(s))[0])
