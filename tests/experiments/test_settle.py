"""Test-particle settling (thesis Section 4.5, Fig 4.2): reproducibility, distribution, schema,
bad input."""
import numpy as np
import pytest
import xarray as xr
import yaml

from galsph.errors import InputError
from galsph.analysis.radial_profile import ring_metrics
from galsph.experiments.settle import run_settle
from galsph.potentials import GalacticPotential


@pytest.fixture(scope="module")
def settled():
    return run_settle(3000, seed=3, t_settle=150.0)


def test_same_seed_same_particles(settled):
    again = run_settle(3000, seed=3, t_settle=150.0)
    xr.testing.assert_identical(settled.drop_attrs(), again.drop_attrs())
    other = run_settle(3000, seed=4, t_settle=150.0)
    assert not np.allclose(settled["x"], other["x"])


def test_schema(settled):
    assert settled.attrs["time"] == 0.0 and settled.attrs["time_units"] == "Myr"
    assert settled["particle"].dtype == np.int64
    np.testing.assert_array_equal(settled["particle"], np.arange(3000))
    for name, unit in (("x", "kpc"), ("y", "kpc"), ("z", "kpc"), ("vx", "km s-1"),
                       ("vy", "km s-1"), ("vz", "km s-1")):
        assert settled[name].attrs["units"] == unit and settled[name].attrs["long_name"]
    assert yaml.safe_load(settled.attrs["potential"]) == GalacticPotential().parameters()
    assert yaml.safe_load(settled.attrs["config"])["n"] == 3000
    assert settled.attrs["git_commit"] and settled.attrs["galsph_version"]


def test_settled_particles_stay_near_the_annulus_in_the_plane(settled):
    r = np.hypot(settled["x"], settled["y"])
    assert 4.5 < float(r.min()) < 5.2 and 9.8 < float(r.max()) < 10.6
    np.testing.assert_array_equal(settled["z"], 0.0)
    np.testing.assert_array_equal(settled["vz"], 0.0)
    lz = settled["x"] * settled["vy"] - settled["y"] * settled["vx"]
    assert np.all(lz < 0)  # still clockwise
    assert settled.attrs["jacobi_rel_change_max"] < 1e-4
    # the spiral has perturbed the circular orbits
    vr = (settled["x"] * settled["vx"] + settled["y"] * settled["vy"]) / r
    assert 1.0 < float(np.std(vr)) < 30.0


def test_no_settling_gives_circular_orbits_uniform_in_area():
    start = run_settle(4000, seed=1, t_settle=0.0)
    r = np.hypot(start["x"].values, start["y"].values)
    assert r.min() >= 5.0 and r.max() < 10.0
    assert np.mean(r < 7.5) == pytest.approx((7.5 ** 2 - 25) / 75, abs=0.03)
    speed = np.hypot(start["vx"].values, start["vy"].values)
    np.testing.assert_allclose(speed, GalacticPotential().circular_velocity(r))


def test_default_time_is_a_couple_of_orbits_at_the_middle_radius():
    ds = run_settle(2, t_settle=None, dt=50.0)
    assert ds.attrs["t_settle"] == 330.0
    assert 1.6 < ds.attrs["t_settle"] / GalacticPotential().orbital_period(7.5) < 1.8
    two = run_settle(2, t_settle=0.0, potential={"n_arms": 2, "halo": False})
    assert yaml.safe_load(two.attrs["potential"])["n_arms"] == 2
    assert two.attrs["corotation_radius_kpc"] == pytest.approx(11.2, abs=0.1)


def test_default_switch_on_is_quintic_over_the_whole_settling_time():
    ds = run_settle(2, t_settle=None, dt=50.0)
    assert ds.attrs["switch_on"] == "quintic"
    assert ds.attrs["spiral_ramp"] == ds.attrs["t_settle"]


@pytest.fixture(scope="module")
def radial_structure():
    """Radial rms/mean of Sigma(R) (6-9.5 kpc) of 4e4 test particles settled the default way
    and the way galsph did before issue 21 (a linear ramp over one orbit, then one orbit at full
    strength)."""
    out = {}
    orbit = float(GalacticPotential().orbital_period(7.5))
    for name, options in (("default", {}),
                          ("before", {"switch_on": "linear", "spiral_ramp": orbit,
                                      "t_settle": 2 * orbit})):
        ds = run_settle(40000, seed=2, **options)
        out[name] = ring_metrics(ds["x"].values, ds["y"].values,
                                 np.ones(40000))["radial_rms_over_mean_6_9p5"]
    return out


def test_default_settling_leaves_no_radial_rings(radial_structure):
    """Orbits near the 4:1 resonance (7.6 kpc) do not settle: the longer the particles feel the
    full spiral, the more their crossing orbits bunch into radial rings, which the cold gas then
    collapses into (issue 21). Switched on smoothly until t = 0, Sigma(R) stays within Poisson
    noise (~0.035 at 4e4 particles) plus the arms' own radial imprint; the old settling gave
    three times as much structure (1e5 particles: 0.161 against 0.056 for Phantom's way)."""
    assert radial_structure["default"] < 0.08
    assert radial_structure["before"] > 0.12


@pytest.mark.parametrize("kwargs, named", [
    ({"n": 0}, "n=0"),
    ({"n": 2.5}, "n=2.5"),
    ({"n": 10, "seed": -1}, "seed=-1"),
    ({"n": 10, "dt": 0.0}, "dt=0.0"),
    ({"n": 10, "t_settle": -5.0}, "t_settle=-5.0"),
    ({"n": 10, "t_settle": float("nan")}, "t_settle=nan"),
    ({"n": 10, "r_in": 6.0, "r_out": 5.0}, "r_out=5.0"),
    ({"n": 10, "potential": {"n_arms": 0}}, "n_arms"),
    ({"n": 10, "potential": {"arms": 2}}, "arms"),
    ({"n": 10, "potential": {"disk": False, "halo": False}}, "disk or the halo"),
    ({"n": 10, "switch_on": "cubic"}, "switch_on='cubic'"),
    ({"n": 10, "t_settle": 50.0, "spiral_ramp": 60.0}, "spiral_ramp=60.0"),
])
def test_bad_input(kwargs, named):
    with pytest.raises(InputError, match=named.replace(".", r"\.").replace("(", r"\(")):
        run_settle(**kwargs)
