"""Ring measures of a disk's Sigma(R) (galsph.analysis.radial_profile): Phantom's own numbers
reproduced from its profiles, and analytic distributions."""
import math

import numpy as np
import pandas as pd
import pytest

from galsph.analysis.radial_profile import (PHANTOM_REFERENCE, gap_measures, ring_metrics,
                                            surface_density_profile)
from galsph.errors import InputError



def uniform_annulus(rng, n, r_in=5.0, r_out=10.0):
    r = np.sqrt(rng.uniform(r_in ** 2, r_out ** 2, n))
    phi = rng.uniform(-math.pi, math.pi, n)
    return r, phi


def test_phantom_gap_measures_are_reproduced_from_its_profiles():
    sigma = pd.read_csv(PHANTOM_REFERENCE / "sigma_R.csv")
    metrics = pd.read_csv(PHANTOM_REFERENCE / "metrics.csv").set_index(["potential", "time_myr"])
    matched = 0
    for key, prof in sigma.groupby(["potential", "time_myr"]):
        radius, s = prof["R_kpc"].to_numpy(), prof["sigma_msun_pc2"].to_numpy()
        want = metrics.loc[key]
        inner = (radius > 6.0) & (radius < 9.5)
        assert s[inner].max() / s[inner].min() == pytest.approx(
            want["radial_max_over_min_6_9p5"], abs=2e-3)
        p1, p2, gap = gap_measures(radius, s)
        matched += (p1 == pytest.approx(want["peak1_R"]) and p2 == pytest.approx(want["peak2_R"])
                    and gap == pytest.approx(want["gap_depth"], abs=3e-3))
    assert matched >= 26  # of 28; in the two others near-equal peaks compete


def test_uniform_disk_has_a_flat_profile_and_no_arms():
    rng = np.random.default_rng(2)
    r, phi = uniform_annulus(rng, 400_000)
    mass = np.full(r.size, 5e8 / r.size)
    radius, s = surface_density_profile(r * np.cos(phi), r * np.sin(phi), mass)
    np.testing.assert_allclose(radius[[0, -1]], [5.05, 9.95])
    np.testing.assert_allclose(s, 5e8 / (math.pi * 75e6), rtol=0.06)  # Poisson, ~8000 per annulus
    m = ring_metrics(r * np.cos(phi), r * np.sin(phi), mass)
    assert m["radial_max_over_min_6_9p5"] < 1.15 and m["radial_rms_over_mean_6_9p5"] < 0.03
    assert m["A4_6_9p5"] < 0.02
    assert m["ring7p5_max_over_min"] < 2.0  # ~160 particles per segment


def test_four_arms_give_the_m4_amplitude():
    """Density 1 + a cos 4 phi: |sum exp(4 i phi)| / N = a / 2."""
    rng = np.random.default_rng(3)
    r, phi = uniform_annulus(rng, 600_000)
    a = 0.6
    keep = rng.uniform(0, 1 + a, r.size) < 1 + a * np.cos(4 * phi + 0.7)
    r, phi = r[keep], phi[keep]
    m = ring_metrics(r * np.cos(phi), r * np.sin(phi), np.ones(r.size))
    assert m["A4_6_9p5"] == pytest.approx(a / 2, abs=0.01)
    assert m["radial_max_over_min_6_9p5"] < 1.15
    assert m["gap_depth"] > 0.85  # no radial gap
    assert m["ring7p5_p90_over_p10"] > 3.0  # arms and interarm along the 7.5 kpc ring


def test_two_rings_give_a_deep_gap_between_them():
    """Two Gaussian rings (7.0 and 8.8 kpc, 0.15 kpc wide) over a floor of 5% of the peak."""
    rng = np.random.default_rng(4)
    ring = np.concatenate([rng.normal(7.0, 0.15, 200_000), rng.normal(8.8, 0.15, 200_000)])
    floor, _ = uniform_annulus(rng, 40_000)
    r = np.concatenate([ring, floor])
    phi = rng.uniform(-math.pi, math.pi, r.size)
    m = ring_metrics(r * np.cos(phi), r * np.sin(phi), np.ones(r.size))
    assert m["peak1_R"] == pytest.approx(6.95, abs=0.11) and m["peak2_R"] == pytest.approx(
        8.85, abs=0.11)
    radius, s = surface_density_profile(r * np.cos(phi), r * np.sin(phi), np.ones(r.size))
    gap = s[(radius > 7.6) & (radius < 8.2)].min() / s[np.argmin(abs(radius - 8.85))]
    assert m["gap_depth"] == pytest.approx(gap, rel=0.2) and m["gap_depth"] < 0.1
    assert m["radial_max_over_min_6_9p5"] > 10
    assert m["A4_6_9p5"] < 0.02


def test_bad_input():
    with pytest.raises(InputError, match="one length"):
        ring_metrics(np.ones(3), np.ones(2), np.ones(3))
    with pytest.raises(InputError, match="non-empty"):
        ring_metrics([], [], [])
    radius = np.arange(5.05, 10.0, 0.1)
    one_peak = np.exp(-((radius - 7.5) / 0.5) ** 2)
    assert all(math.isnan(v) for v in gap_measures(radius, one_peak))
