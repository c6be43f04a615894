"""Spiral structure without a prescribed pattern (galsph.analysis.spiral_modes): a synthetic
logarithmic spiral gives back its arm count, pitch angle, sense and amplitude; an axisymmetric
disk gives amplitudes at the noise level 1/sqrt(N) of its rings and a contrast near 1."""
import math

import numpy as np
import pytest

from galsph.analysis.spiral_modes import (azimuthal_contrast, fourier_amplitudes, pitch_angle,
                                          spiral_summary)


def _spiral_disk(n, m, pitch_deg, amplitude, trailing=True, seed=1):
    """Particles of Sigma ~ 1 + amplitude cos(m (theta - ln R / tan(pitch))) (trailing for a
    clockwise disk: theta grows outwards along an arm), 4 < R < 10 kpc, by rejection."""
    rng = np.random.default_rng(seed)
    r = np.sqrt(rng.uniform(16.0, 100.0, 4 * n))
    theta = rng.uniform(-math.pi, math.pi, 4 * n)
    sign = 1.0 if trailing else -1.0
    shape = 1 + amplitude * np.cos(m * (theta - sign * np.log(r) / math.tan(math.radians(
        pitch_deg))))
    keep = rng.uniform(0, 1 + amplitude, 4 * n) < shape
    r, theta = r[keep][:n], theta[keep][:n]
    return r * np.cos(theta), r * np.sin(theta), np.full(r.size, 1.0)


@pytest.mark.parametrize("m, pitch", [(2, 12.0), (4, 15.0), (5, 30.0)])
def test_a_log_spiral_gives_back_its_arms_and_pitch(m, pitch):
    x, y, mass = _spiral_disk(60_000, m, pitch, 0.3)
    row = spiral_summary(x, y, mass, 4.0, 10.0)
    assert row["m_dominant"] == m
    assert row[f"A{m}"] == pytest.approx(0.15, abs=0.015)  # a/2 for 1 + a cos
    assert row["pitch_deg"] == pytest.approx(pitch, abs=1.0)
    # the densest quarter of the sectors over the thinnest: (1 + a c)/(1 - a c), c ~ 0.9,
    # plus the noise of 200 particles per sector
    assert 1.5 < row["contrast"] < 2.1


def test_leading_arms_have_negative_pitch():
    x, y, mass = _spiral_disk(60_000, 3, 20.0, 0.3, trailing=False)
    assert spiral_summary(x, y, mass, 4.0, 10.0)["pitch_deg"] == pytest.approx(-20.0, abs=1.0)
    assert pitch_angle(4, 0.0) == 90.0


def test_an_axisymmetric_disk_shows_noise_only():
    x, y, mass = _spiral_disk(40_000, 4, 15.0, 0.0)
    amp = fourier_amplitudes(x, y, mass, 4.0, 10.0)
    per_ring = 40_000 / 12  # 12 rings of 0.5 kpc
    assert np.all(amp < 2 / math.sqrt(per_ring))
    assert azimuthal_contrast(x, y, mass, 4.0, 10.0) < 1 + 3 * math.sqrt(24 / per_ring)
