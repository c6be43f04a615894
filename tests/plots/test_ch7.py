"""The Chapter 7 figures (galsph.plots.ch7) on a synthetic self-gravitating snapshot: the sinks
are drawn where the gas map puts the same place, and their mass is counted."""
import numpy as np
import xarray as xr
import yaml

from galsph import units
from galsph.analysis.pattern import pattern_positions
from galsph.io import read_csv, write_dataset
from galsph.plots import ch7
from galsph.potentials import GalacticPotential


def snapshot(t, n=4000, n_sinks=3, seed=0):
    """Gas uniform in area over 5-10 kpc on circular orbits at 10^4 K, and sinks sitting on the
    first `n_sinks` gas particles."""
    rng = np.random.default_rng(seed)
    r = np.sqrt(rng.uniform(25, 100, n))
    phi = rng.uniform(-np.pi, np.pi, n)
    x, y = r * np.cos(phi), r * np.sin(phi)
    pot = GalacticPotential()
    ax, ay, _ = pot.acceleration(x, y, np.zeros(n), 0.0)
    vc = np.sqrt(r * np.hypot(ax, ay))
    gas = {"x": x, "y": y, "z": np.zeros(n), "vx": vc * np.sin(phi), "vy": -vc * np.cos(phi),
           "vz": np.zeros(n), "mass": np.full(n, 2e9 / n), "h": np.full(n, 0.1),
           "temperature": np.full(n, 1e4), "rho": np.full(n, 0.01)}
    ds = xr.Dataset({k: ("particle", v) for k, v in gas.items()},
                    coords={"particle": np.arange(n)},
                    attrs={"time": float(t), "time_units": "Myr", "two_phase": 0,
                           "temperature_k": 1e4,
                           "config": yaml.safe_dump({"potential": pot.parameters(),
                                                     "sph": {"gravitational_constant": units.G}})})
    for v in ("x", "y"):
        ds[f"sink_{v}"] = ("sink", gas[v][:n_sinks])
    ds["sink_mass"] = ("sink", np.arange(1.0, n_sinks + 1) * 1e6)
    return ds


def test_sinks_sit_in_the_maps_frame():
    """At t = 80 Myr the pattern frame is turned by 80 Myr of the pattern speed: a sink on a gas
    particle is drawn where that particle is mapped."""
    ds = snapshot(80.0)
    sx, sy, sm = ch7.sink_positions(ds)
    px, py = pattern_positions(ds)
    np.testing.assert_allclose(sx, px[:3], rtol=0, atol=1e-12)
    np.testing.assert_allclose(sy, py[:3], rtol=0, atol=1e-12)
    assert not np.allclose(sx, ds["x"].values[:3])  # the frame did turn
    np.testing.assert_array_equal(sm, [1e6, 2e6, 3e6])
    empty = ds.drop_vars(["sink_x", "sink_y", "sink_mass"])
    assert all(a.size == 0 for a in ch7.sink_positions(empty))


def test_fig7_1_counts_the_sinks(tmp_path):
    path = write_dataset(snapshot(80.0), tmp_path / "G2e9" / "snapshot_0080.00Myr.nc")
    out = tmp_path / "fig7_1.png"
    ch7.fig7_1([path], out)
    numbers = read_csv(tmp_path / "fig7_1_numbers.csv")
    sinks = numbers[numbers.quantity == "sink_mass_msun"]
    assert sinks["value"].tolist() == [6e6]
    assert float(numbers["disk_mass_msun"].iloc[0]) == 2e9 + 6e6
    assert out.stat().st_size > 0
