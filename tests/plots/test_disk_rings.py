"""The ring diagnostic figure of every disk run (galsph.plots.disk_rings) on synthetic snapshots:
the numbers it writes, Phantom's beside the matching scene only, bad input refused."""
import numpy as np
import pytest
import xarray as xr
import yaml

from galsph.analysis.radial_profile import phantom_reference, ring_metrics
from galsph.io import read_csv, write_dataset
from galsph.plots import disk_rings
from galsph.potentials import GalacticPotential


def snapshot(t, rings, n_arms=4, temperature=50.0, n=20000, seed=0):
    """Particles uniform in area over 5-10 kpc, or (rings) in two Gaussian rings at 7 and
    8.8 kpc over a thin floor."""
    rng = np.random.default_rng(seed)
    if rings:
        r = np.concatenate([rng.normal(7.0, 0.15, n // 2 - n // 10),
                            rng.normal(8.8, 0.15, n // 2 - n // 10),
                            np.sqrt(rng.uniform(25, 100, 2 * (n // 10)))])
    else:
        r = np.sqrt(rng.uniform(25, 100, n))
    phi = rng.uniform(-np.pi, np.pi, r.size)
    zeros = np.zeros(r.size)
    return xr.Dataset(
        {"x": ("particle", r * np.cos(phi)), "y": ("particle", r * np.sin(phi)),
         "z": ("particle", zeros), "mass": ("particle", np.full(r.size, 5e8 / r.size))},
        coords={"particle": np.arange(r.size)},
        attrs={"time": float(t), "time_units": "Myr", "two_phase": 0,
               "temperature_k": temperature,
               "config": yaml.safe_dump({"potential": GalacticPotential(n_arms=n_arms)
                                         .parameters()})})


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    root = tmp_path_factory.mktemp("disk")
    paths = []
    for run, rings, arms in (("T50", True, 4), ("N2-T50", False, 2)):
        (root / run).mkdir()
        for t in (0.0, 160.0):
            p = root / run / f"snapshot_{t:07.2f}Myr.nc"
            write_dataset(snapshot(t, rings and t > 0, n_arms=arms), p)
            paths.append(str(p))
    return root, paths


def test_rings_table_and_figure(runs, tmp_path):
    root, paths = runs
    out = tmp_path / "fig" / "disk_rings.png"
    assert disk_rings.main(["--snapshots", *paths, "--out", str(out)]) == 0
    assert out.stat().st_size > 10_000
    table = read_csv(out.with_suffix(".csv"))
    ours = table[table["source"] == "galsph"].set_index(["run", "time_myr"])
    assert sorted(ours.index) == [("N2-T50", 0.0), ("N2-T50", 160.0), ("T50", 0.0),
                                  ("T50", 160.0)]
    ringed = snapshot(160.0, True)
    want = ring_metrics(ringed["x"].values, ringed["y"].values, ringed["mass"].values)
    for key in ("radial_max_over_min_6_9p5", "gap_depth", "A4_6_9p5"):
        assert ours.loc[("T50", 160.0), key] == pytest.approx(want[key], rel=1e-5)
    assert ours.loc[("T50", 160.0), "gap_depth"] < 0.2
    assert ours.loc[("N2-T50", 160.0), "gap_depth"] > 0.8
    assert set(ours["potential"]) == {"printed"}
    # Phantom's printed-potential 50 K run sits beside the 4-armed 50 K run only
    phantom = table[table["source"] == "phantom"]
    assert set(phantom["run"]) == {"phantom-printed"}
    metrics, _ = phantom_reference()
    ref = metrics[metrics["potential"] == "printed"].set_index("time_myr")
    got = phantom.set_index("time_myr")
    np.testing.assert_allclose(got.loc[ref.index, "gap_depth"], ref["gap_depth"])


def test_no_phantom_for_other_scenes(runs, tmp_path):
    _, paths = runs
    table, profiles = disk_rings.rings_table([p for p in paths if "N2-T50" in p])
    assert set(table["source"]) == {"galsph"}
    assert len(profiles) == 2


def test_bad_input(tmp_path, capsys):
    out = tmp_path / "out" / "disk_rings.png"
    with pytest.raises(SystemExit) as exit_:
        disk_rings.main(["--snapshots", str(tmp_path / "missing.nc"), "--out", str(out)])
    assert exit_.value.code == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "missing.nc" in err
    assert not out.parent.exists()
