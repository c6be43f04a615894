"""Test-particle settling (thesis Section 4.5, Fig 4.2): reproducibility, distribution, schema,
bad input."""
import numpy as np
import pytest
import xarray as xr
import yaml

from galsph.errors import InputError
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


def test_default_time_is_two_orbits_at_the_middle_radius():
    ds = run_settle(2, t_settle=None, dt=50.0)
    assert ds.attrs["t_settle"] == pytest.approx(2 * GalacticPotential().orbital_period(7.5))
    assert 380 < ds.attrs["t_settle"] < 395
    two = run_settle(2, t_settle=0.0, potential={"n_arms": 2, "halo": False})
    assert yaml.safe_load(two.attrs["potential"])["n_arms"] == 2
    assert two.attrs["corotation_radius_kpc"] == pytest.approx(11.2, abs=0.1)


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
])
def test_bad_input(kwargs, named):
    with pytest.raises(InputError, match=named.replace(".", r"\.").replace("(", r"\(")):
        run_settle(**kwargs)
