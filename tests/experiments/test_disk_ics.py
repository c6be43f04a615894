"""3D SPH initial conditions of the disk (thesis Sections 4.5, 6.1): reproducibility, heights,
dispersions, masses, the two-phase split, bad input."""
import numpy as np
import pytest
import xarray as xr

from galsph.errors import InputError
from galsph.experiments.disk_ics import make_disk_ics
from galsph.experiments.settle import run_settle
from galsph.ics.disk import mass_scale_height


@pytest.fixture(scope="module")
def settled():
    return run_settle(20_000, seed=2, t_settle=100.0)


@pytest.fixture(scope="module")
def ics(settled):
    return make_disk_ics(settled, seed=5, temperature=50.0)


def test_same_seed_same_initial_conditions(settled, ics):
    xr.testing.assert_identical(ics.drop_attrs(),
                                make_disk_ics(settled, seed=5, temperature=50.0).drop_attrs())
    other = make_disk_ics(settled, seed=6, temperature=50.0)
    assert not np.allclose(ics["z"], other["z"])


def test_positions_and_velocities(settled, ics):
    np.testing.assert_array_equal(ics["x"], settled["x"])
    np.testing.assert_array_equal(ics["y"], settled["y"])
    np.testing.assert_array_equal(ics["particle"], settled["particle"])
    z = ics["z"].values
    assert z.std() == pytest.approx(0.1, rel=0.02)
    assert mass_scale_height(z) == pytest.approx(0.0967, rel=0.03)  # "z ~ 100 pc"
    speed = np.hypot(settled["vx"].values, settled["vy"].values)
    for dv in (ics["vx"] - settled["vx"], ics["vy"] - settled["vy"], ics["vz"]):
        assert np.std(dv.values / speed) == pytest.approx(0.025, rel=0.03)


def test_masses_temperatures_and_schema(ics):
    np.testing.assert_allclose(ics["mass"], 5e8 / 20_000)
    assert float(ics["mass"].sum()) == pytest.approx(5e8)
    np.testing.assert_array_equal(ics["temperature"], 50.0)
    np.testing.assert_array_equal(ics["phase"], 0)
    assert ics.attrs["time"] == 0.0 and ics.attrs["time_units"] == "Myr"
    units = {"x": "kpc", "z": "kpc", "vz": "km s-1", "mass": "Msun", "h": "kpc",
             "rho": "Msun pc-3", "temperature": "K", "phase": "1"}
    for name, unit in units.items():
        assert ics[name].attrs["units"] == unit and ics[name].attrs["long_name"]
    assert ics.attrs["potential"]
    # Section 4.5: average density ~1e-2 Msun pc^-3 (Sigma ~ 2 Msun pc^-2 over ~200 pc)
    mid = np.abs(ics["z"].values) < 0.05
    assert 3e-3 < np.median(ics["rho"].values[mid]) < 3e-2
    assert np.all(ics["h"] > 0)


def test_two_phase(settled):
    two = make_disk_ics(settled, seed=5, two_phase=True)
    cold = two["phase"].values == 0
    assert cold.sum() == 10_000
    np.testing.assert_array_equal(two["temperature"].values[cold], 100.0)
    np.testing.assert_array_equal(two["temperature"].values[~cold], 1e4)
    assert float(two["mass"].sum()) == pytest.approx(1e9)  # Section 6.1
    assert float(two["mass"][cold].sum()) == pytest.approx(5e8)
    assert two["phase"].attrs["flag_meanings"] == "cold warm"
    heavy = make_disk_ics(settled, two_phase=True, disk_mass=2e9, cold_temperature=50.0)
    assert float(heavy["mass"].sum()) == pytest.approx(2e9)
    assert set(np.unique(heavy["temperature"])) == {50.0, 1e4}


@pytest.mark.parametrize("kwargs, named", [
    ({"temperature": -10.0}, "temperature=-10.0"),
    ({"temperature": float("nan")}, "temperature=nan"),
    ({}, "exactly one"),
    ({"temperature": 50.0, "two_phase": True}, "exactly one"),
    ({"two_phase": True, "warm_temperature": 0.0}, "warm_temperature=0.0"),
    ({"temperature": 50.0, "disk_mass": 0.0}, "disk_mass=0.0"),
    ({"temperature": 50.0, "scale_height": -0.1}, "scale_height=-0.1"),
    ({"temperature": 50.0, "dispersion": -0.1}, "dispersion=-0.1"),
    ({"temperature": 50.0, "seed": -2}, "seed=-2"),
])
def test_bad_input(settled, kwargs, named):
    with pytest.raises(InputError, match=named.replace(".", r"\.")):
        make_disk_ics(settled, **kwargs)


def test_bad_settled_dataset(settled):
    with pytest.raises(InputError, match="lacks the variable 'vx'"):
        make_disk_ics(settled.drop_vars("vx"), temperature=50.0)
    broken = settled.copy(deep=True)
    broken["x"][3] = np.nan
    with pytest.raises(InputError, match="'x' is not a finite"):
        make_disk_ics(broken, temperature=50.0)
    other = settled.copy()
    other.attrs["experiment"] = "shocktube"
    with pytest.raises(InputError, match="not written by the settle stage"):
        make_disk_ics(other, temperature=50.0)
