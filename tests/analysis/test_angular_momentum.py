"""L_z tracks, jumps and arm residence (galsph.analysis.angular_momentum), mass against density
(galsph.analysis.density_distribution)."""
import numpy as np
import pytest
import xarray as xr

from galsph.analysis.angular_momentum import (arm_residence, lz_distribution, lz_jumps,
                                              same_azimuth_sample, tracks)
from galsph.analysis.angular_momentum import test_particle_tracks as ballistic_tracks
from galsph.analysis.density_distribution import distribution_distance, mass_by_density
from galsph.potentials import GalacticPotential


def test_circular_orbits_keep_their_lz():
    pot = GalacticPotential(spiral=False)
    r = np.array([6.0, 7.0, 8.0])
    vc = pot.circular_velocity(r)
    track = ballistic_tracks(pot, r, 0 * r, 0 * r, -vc, 0.0, 50.0, 5.0, dt=0.25)
    assert track.sizes == {"time": 11, "particle": 3}
    np.testing.assert_allclose(track["lz"].values, np.broadcast_to(r * vc, (11, 3)), rtol=1e-5)
    np.testing.assert_allclose(track["r"].values, np.broadcast_to(r, (11, 3)), rtol=1e-4)


def test_test_particles_in_the_spiral_change_lz_only_a_little():
    """Fig 4.10: without hydrodynamics the spiral changes L_z by a few per cent at most."""
    pot = GalacticPotential()
    r = np.linspace(6.8, 7.8, 5)
    vc = pot.circular_velocity(r)
    track = ballistic_tracks(pot, r, 0 * r, 0 * r, -vc, 0.0, 100.0, 10.0)
    change = np.abs(track["lz"].values / track["lz"].values[0] - 1)
    assert change.max() < 0.05


def _snapshot(t, ids, x, y, vx, vy, rho):
    n = len(ids)
    return xr.Dataset({"x": ("particle", x), "y": ("particle", y), "z": ("particle", np.zeros(n)),
                       "vx": ("particle", vx), "vy": ("particle", vy),
                       "vz": ("particle", np.zeros(n)), "rho": ("particle", rho)},
                      coords={"particle": ids}, attrs={"time": float(t)})


def test_tracks_follow_particles_by_id_and_find_the_jump():
    ids = np.array([5, 9])
    snaps = []
    for k, t in enumerate([0.0, 2.0, 4.0, 6.0]):
        vy = np.array([-200.0, -210.0]) - (30.0 if k >= 2 else 0.0) * np.array([1.0, 0.0])
        snaps.append(_snapshot(t, ids, np.array([7.0, 7.5]), np.zeros(2), np.zeros(2), vy,
                               np.array([0.01, 0.02]) * (10 if k >= 2 else 1)))
    snaps = snaps[::-1]  # any order
    tr = tracks(snaps, [9, 5], spiral=GalacticPotential().spiral)
    assert list(tr["time"].values) == [0.0, 2.0, 4.0, 6.0]
    assert list(tr["particle"].values) == [9, 5]
    np.testing.assert_allclose(tr["lz"].values[0], [7.5 * 210.0, 7.0 * 200.0])
    j = lz_jumps(tr).set_index("particle")
    assert j.loc[5, "dlz"] == pytest.approx(7.0 * 30.0)
    assert (j.loc[5, "t1"], j.loc[5, "t2"]) == (2.0, 4.0)
    assert j.loc[5, "rho2"] == pytest.approx(0.1) and j.loc[5, "rho1"] == pytest.approx(0.01)


def test_arm_residence_counts_complete_passages():
    ph = np.array([[0.5, 0.5, 0.5], [0.1, 0.5, 0.1], [0.1, 0.1, 0.1], [0.5, 0.1, 0.1],
                   [0.5, 0.5, 0.1]])
    tr = xr.Dataset({"phase_arm": (("time", "particle"), ph)},
                    coords={"time": np.arange(5) * 2.0})
    lengths = arm_residence(tr, 0.0, 0.2)
    # particle 0: in at samples 1-2 (4 Myr); particle 1: in at 2-3 (4 Myr); particle 2 never
    # leaves before the end
    assert sorted(lengths) == [4.0, 4.0]


def test_same_azimuth_sample_spreads_in_radius():
    rng = np.random.default_rng(0)
    n = 20000
    r = np.sqrt(rng.uniform(25, 100, n))
    th = rng.uniform(0, 2 * np.pi, n)
    x, y = r * np.cos(-th), r * np.sin(-th)
    ids = same_azimuth_sample(x, y, np.arange(n), n=10, theta0=1.0, window_deg=2.0)
    rr = r[ids]
    assert np.all(np.diff(rr) > 0) and rr[0] < 6.9 and rr[-1] > 7.7
    assert np.all(np.abs(th[ids] - 1.0) < np.radians(1.0))


def test_mass_by_density_and_the_distance_of_two_distributions():
    rho = np.array([1e-3, 1e-3, 1e-2, 1.0])
    m = np.array([1.0, 2.0, 3.0, 4.0])
    d = mass_by_density(rho, m)
    assert d["mass"].sum() == pytest.approx(10.0)
    assert d.loc[np.isclose(d["log_rho_lo"], -3.0), "mass"].iloc[0] == pytest.approx(3.0)
    assert distribution_distance(rho, m, rho, m) == 0.0
    assert distribution_distance(rho, m, rho * 1e4, m) == pytest.approx(1.0)
    c = lz_distribution([1.0, 2.0, 2.5], [0, 1.5, 3])
    assert list(c["n"]) == [1, 2]
