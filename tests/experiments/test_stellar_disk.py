"""The live stellar disk's N-body run (galsph.experiments.stellar_disk): energy and L_z kept by
the leapfrog, a hot disk in equilibrium keeps its surface density (and one out of equilibrium
does not), resume and thread count change no bit."""
import numba
import numpy as np
import pandas as pd
import pytest
import xarray as xr

from galsph.errors import InputError
from galsph.experiments.stellar_disk import run_stellar_disk
from galsph.ics.stellar_disk import StellarDiskModel, make_stellar_disk
from galsph.io import read_dataset


def _arrays(path):
    ds = read_dataset(path)
    return {v: ds[v].values for v in ("x", "y", "z", "vx", "vy", "vz")}


@pytest.fixture(scope="module")
def small_run(tmp_path_factory):
    ics = make_stellar_disk(StellarDiskModel(), 2000, seed=2)
    out = tmp_path_factory.mktemp("stars")
    return ics, out, run_stellar_disk(ics, out, 20.0, dt=0.5, snapshot_every=5.0, threads=1)


def test_energy_and_lz_are_kept(small_run):
    _, _, paths = small_run
    first = read_dataset(paths[0]).attrs
    for path in paths[1:]:
        attrs = read_dataset(path).attrs
        assert abs(attrs["energy_drift"]) < 2e-5
        assert attrs["lz_total"] == pytest.approx(first["lz_total"], rel=2e-5)
    assert len(paths) == 5 and read_dataset(paths[-1]).attrs["time"] == 20.0


def test_resume_is_bit_for_bit(small_run, tmp_path):
    ics, _, paths = small_run
    run_stellar_disk(ics, tmp_path, 10.0, dt=0.5, snapshot_every=5.0, threads=1)
    (tmp_path / "stars_0010.00Myr.nc").unlink()  # killed after 5 Myr
    resumed = run_stellar_disk(ics, tmp_path, 20.0, dt=0.5, snapshot_every=5.0, threads=1)
    a, b = _arrays(paths[-1]), _arrays(resumed[-1])
    assert all(np.array_equal(a[k], b[k]) for k in a)


def test_a_killed_run_resumes_after_its_snapshots_were_deleted(small_run, tmp_path,
                                                              monkeypatch):
    """Killed after 12 Myr, its snapshots deleted (as Snakemake does before running a failed
    job again): the rerun restores them from checkpoints/delivered and ends as the run that
    was never stopped."""
    ics, _, paths = small_run
    from galsph.experiments import stellar_disk

    real, calls = stellar_disk.star_accelerations, []

    def dying(*args):
        calls.append(1)
        if len(calls) > 25:  # the first evaluation, then 24 steps of 0.5 Myr
            raise KeyboardInterrupt
        return real(*args)

    monkeypatch.setattr(stellar_disk, "star_accelerations", dying)
    with pytest.raises(KeyboardInterrupt):
        run_stellar_disk(ics, tmp_path, 20.0, dt=0.5, snapshot_every=5.0, threads=1)
    monkeypatch.setattr(stellar_disk, "star_accelerations", real)
    for path in tmp_path.glob("stars_*.nc"):
        path.unlink()
    assert sorted(p.name for p in (tmp_path / "checkpoints" / "delivered").iterdir()) == [
        "stars_0000.00Myr.nc", "stars_0005.00Myr.nc", "stars_0010.00Myr.nc"]
    resumed = run_stellar_disk(ics, tmp_path, 20.0, dt=0.5, snapshot_every=5.0, threads=1)
    a, b = _arrays(paths[-1]), _arrays(resumed[-1])
    assert all(np.array_equal(a[k], b[k]) for k in a)
    assert not (tmp_path / "checkpoints").exists()


@pytest.mark.skipif(numba.config.NUMBA_NUM_THREADS < 2, reason="needs two numba threads")
def test_thread_count_changes_nothing(small_run, tmp_path):
    ics, _, paths = small_run
    two = run_stellar_disk(ics, tmp_path, 10.0, dt=0.5, snapshot_every=5.0, threads=2)
    a, b = _arrays(paths[2]), _arrays(two[-1])
    assert all(np.array_equal(a[k], b[k]) for k in a)


def test_another_configuration_is_refused(small_run):
    ics, out, _ = small_run
    with pytest.raises(InputError, match="another configuration"):
        run_stellar_disk(ics, out, 20.0, dt=0.25, snapshot_every=5.0, threads=1)
    with pytest.raises(InputError, match="whole number of steps"):
        run_stellar_disk(ics, out / "x", 20.0, dt=0.3, snapshot_every=5.0)


def _profile_change(rotation_factor, tmp_path):
    """Largest change of the surface density in 2-kpc rings (1-11 kpc) over 100 Myr of a hot
    disk (Q = 2.5), in units of each ring's Poisson error, with the mean rotation scaled."""
    ics = make_stellar_disk(StellarDiskModel(q_toomre=2.5), 6000, seed=4)
    r0 = np.hypot(ics["x"].values, ics["y"].values)
    if rotation_factor != 1.0:
        ics = ics.copy()
        vphi_x = ics["vx"].values  # scale the whole azimuthal part
        vphi_y = ics["vy"].values
        v_r = (vphi_x * ics["x"].values + vphi_y * ics["y"].values) / r0
        ics["vx"] = ("particle", v_r * ics["x"].values / r0
                     + rotation_factor * (vphi_x - v_r * ics["x"].values / r0))
        ics["vy"] = ("particle", v_r * ics["y"].values / r0
                     + rotation_factor * (vphi_y - v_r * ics["y"].values / r0))
    paths = run_stellar_disk(ics, tmp_path, 100.0, dt=1.0, snapshot_every=50.0, threads=1)
    end = xr.open_dataset(paths[-1])
    r1 = np.hypot(end["x"].values, end["y"].values)
    edges = np.arange(1.0, 12.0, 2.0)
    n0, _ = np.histogram(r0, edges)
    n1, _ = np.histogram(r1, edges)
    return float(np.max(np.abs(n1 - n0) / np.sqrt(n0)))


def test_hot_disk_keeps_its_surface_density(tmp_path):
    """In equilibrium, every ring's count stays within 4 Poisson errors over half an orbit at
    8 kpc (100 Myr); with the rotation cut by 20% the same disk falls in, far beyond that."""
    assert _profile_change(1.0, tmp_path / "eq") < 4.0
    assert _profile_change(0.8, tmp_path / "slow") > 8.0


def test_gas_runs_in_the_live_disk(small_run, tmp_path):
    """galsph disk --stellar-disk: the snapshots record the live potential (stars and theta),
    the gas feels rigid + stars, and a gas run longer than the stars' is refused."""
    from galsph.experiments.disk import run_disk
    from galsph.experiments.disk_ics import make_disk_ics
    from galsph.experiments.settle import run_settle

    _, stars, _ = small_run
    ics = make_disk_ics(run_settle(60, t_settle=10.0, potential={"spiral": False}),
                        temperature=1e4)
    paths = run_disk(ics, tmp_path / "gas", 5.0, snapshot_every=5.0, temperature=1e4,
                     stellar_disk=stars, threads=1)
    import yaml

    snap = read_dataset(paths[-1])
    assert snap.attrs["potential_class"] == "LiveStellarDisk"
    assert yaml.safe_load(snap.attrs["config"])["potential"] == {"stars": str(stars),
                                                                 "theta": 0.5}
    with pytest.raises(InputError, match="spans 0-20 Myr"):
        run_disk(ics, tmp_path / "long", 30.0, snapshot_every=10.0, temperature=1e4,
                 stellar_disk=stars)
    assert not (tmp_path / "long").exists()


def test_fig7_2_measures_the_stars_and_the_gas_at_one_time(small_run, tmp_path):
    from galsph.experiments.disk import run_disk
    from galsph.experiments.disk_ics import make_disk_ics
    from galsph.experiments.settle import run_settle
    from galsph.plots.ch7 import fig7_2

    _, stars, _ = small_run
    ics = make_disk_ics(run_settle(200, t_settle=10.0, potential={"spiral": False}),
                        temperature=1e4)
    gas = run_disk(ics, tmp_path / "gas", 5.0, snapshot_every=5.0, temperature=1e4,
                   stellar_disk=stars, threads=1)[-1]
    measured = fig7_2(gas, stars / "stars_0005.00Myr.nc", tmp_path / "f.png")
    assert list(measured["component"]) == ["stars", "gas"]
    assert (measured["m_dominant"] >= 2).all() and (measured["contrast"] > 1).all()
    numbers = pd.read_csv(tmp_path / "f_numbers.csv", comment="#")
    assert len(numbers) == 8 and set(numbers["figure"]) == {"fig7_2"}
    with pytest.raises(InputError, match="at 0 Myr, the gas at 5"):
        fig7_2(gas, stars / "stars_0000.00Myr.nc", tmp_path / "g.png")
    assert not (tmp_path / "g.png").exists()


def test_the_command_line_draws_and_runs_the_disk(tmp_path):
    """galsph stellar-disk: the model's options reach the snapshots, and the same command run
    again finds the run done and changes no file."""
    from galsph import cli
    from galsph.ics.stellar_disk import model_of

    argv = ["stellar-disk", "--n", "300", "--t-end", "1", "--dt", "0.5", "--snapshot-every",
            "1", "--q-toomre", "1.8", "--softening", "0.2", "--out-dir", str(tmp_path / "s"),
            "--threads", "1", "--no-progress"]
    assert cli.main(argv) == 0
    paths = sorted((tmp_path / "s").glob("stars_*.nc"))
    assert [p.name for p in paths] == ["stars_0000.00Myr.nc", "stars_0001.00Myr.nc"]
    model = model_of(read_dataset(paths[-1]))
    assert (model.q_toomre, model.softening, model.disk_mass) == (1.8, 0.2, 3e10)
    before = paths[-1].stat().st_mtime_ns
    assert cli.main(argv) == 0
    assert paths[-1].stat().st_mtime_ns == before
