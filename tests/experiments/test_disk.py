"""The disk-run stage: snapshots, log, resume, bad input (thesis Sections 4.5, 6.1)."""
import numpy as np
import pytest
import xarray as xr
import yaml

from galsph import units
from galsph.errors import InputError
from galsph.experiments.disk import run_disk, snapshot_path
from galsph.io import read_dataset
from galsph.potentials import GalacticPotential


def tiny_ics(n=1500, two_phase=False, seed=4):
    """A small disk on circular orbits of the axisymmetric potential (not settled), recorded as
    made in the thesis's potential (`potential` "{}", as `galsph ics --from-phantom` writes)."""
    rng = np.random.default_rng(seed)
    r = np.sqrt(rng.uniform(49, 64, n))
    phi = rng.uniform(0, 2 * np.pi, n)
    x, y, z = r * np.cos(phi), r * np.sin(phi), rng.normal(scale=0.1, size=n)
    ax, ay, _ = GalacticPotential(spiral=False).acceleration(x, y, np.zeros(n), 0.0)
    vc = np.sqrt(r * np.hypot(ax, ay))
    data = {"x": x, "y": y, "z": z, "vx": vc * np.sin(phi), "vy": -vc * np.cos(phi),
            "vz": rng.normal(scale=5.0, size=n), "mass": np.full(n, 1e8 / n)}
    if two_phase:
        data["temperature"] = np.where(rng.random(n) < 0.5, 100.0, 1e4)
        data["phase"] = (data["temperature"] == 100.0).astype(np.int8)
    return xr.Dataset({k: ("particle", v) for k, v in data.items()},
                      coords={"particle": np.arange(n)}, attrs={"time": 0.0, "potential": "{}"})


def test_snapshots_and_log(tmp_path):
    paths = run_disk(tiny_ics(), tmp_path, t_end=4.0, snapshot_every=2.0, temperature=50.0)
    assert paths == [snapshot_path(tmp_path, t) for t in (0.0, 2.0, 4.0)]
    ds = read_dataset(paths[-1])
    assert ds.attrs["time"] == pytest.approx(4.0) and ds.attrs["time_units"] == "Myr"
    assert ds.x.attrs["units"] == "kpc" and ds.vx.attrs["units"] == "km s-1"
    assert ds.rho.attrs["units"] == "Msun pc-3" and ds.temperature.attrs["units"] == "K"
    assert np.all(ds.temperature.values == 50.0)
    assert ds.attrs["potential_class"] == "GalacticPotential"
    r = np.hypot(ds.x.values, ds.y.values)
    assert 6.0 < r.min() and r.max() < 9.0  # gas stays on its orbits over 4 Myr
    # clockwise rotation: L_z < 0 and conserved to a percent over a short time without arms
    log = np.genfromtxt(tmp_path / "run_log.csv", delimiter=",", names=True, dtype=None,
                        encoding=None)
    assert len(log) == 3 and np.all(log["lz_total"] < 0)
    assert abs(log["lz_total"][-1] / log["lz_total"][0] - 1) < 0.01
    assert not (tmp_path / "checkpoints").exists()  # removed when complete



def test_progress_bar_and_a_start_after_zero(tmp_path, capsys):
    """With progress=True the run draws its bar (it once failed on an undefined name); initial
    conditions at t = 6 Myr give snapshots at 6 and 8 Myr, the bar counting from 6."""
    ics = tiny_ics(n=300)
    ics.attrs["time"] = 6.0
    paths = run_disk(ics, tmp_path, t_end=8.0, snapshot_every=2.0, temperature=50.0,
                     progress=True)
    assert paths == [snapshot_path(tmp_path, t) for t in (6.0, 8.0)]
    assert read_dataset(paths[-1]).attrs["time"] == pytest.approx(8.0)
    assert "8.0/8.0 Myr" in capsys.readouterr().err

def test_two_phase_keeps_each_particle_temperature(tmp_path):
    ics = tiny_ics(two_phase=True)
    paths = run_disk(ics, tmp_path, t_end=2.0, snapshot_every=2.0, two_phase=True)
    ds = read_dataset(paths[-1])
    assert np.array_equal(ds.temperature.values, ics.temperature.values)
    assert set(np.unique(ds.temperature.values)) == {100.0, 1e4}


@pytest.mark.parametrize("kwargs,match", [
    (dict(), "either a temperature or --two-phase"),
    (dict(temperature=-5.0), "temperature"),
    (dict(two_phase=True), "needs initial conditions with a `temperature`"),
    (dict(temperature=50.0, snapshot_every=3.0), "whole number of snapshot intervals"),
    (dict(temperature=50.0, scheme="gsph"), "unknown scheme"),
    (dict(temperature=50.0, force_criterion="gravity"), "force_criterion"),
])
def test_bad_input_writes_nothing(tmp_path, kwargs, match):
    with pytest.raises(InputError, match=match):
        run_disk(tiny_ics(200), tmp_path / "out", t_end=4.0,
                 **{"snapshot_every": 2.0, **kwargs})
    assert not (tmp_path / "out").exists()


def test_initial_conditions_must_say_their_potential(tmp_path):
    """No potential is assumed for initial conditions that do not record theirs."""
    ics = tiny_ics(200)
    del ics.attrs["potential"]
    with pytest.raises(InputError, match="does not record the potential"):
        run_disk(ics, tmp_path / "out", t_end=4.0, snapshot_every=2.0, temperature=50.0)
    assert not (tmp_path / "out").exists()
    # nor are initial conditions made in another kind of potential run in the galactic one
    made_elsewhere = ics.assign_attrs(potential="{}", potential_class="SinusoidalPotential")
    with pytest.raises(InputError, match="made in a SinusoidalPotential, not the galactic"):
        run_disk(made_elsewhere, tmp_path / "out", t_end=4.0, snapshot_every=2.0,
                 temperature=50.0)
    assert not (tmp_path / "out").exists()
    # given explicitly, it runs, and every snapshot records it
    spiral_off = {"spiral": False}
    path = run_disk(ics, tmp_path / "out", t_end=2.0, snapshot_every=2.0, temperature=50.0,
                    potential_options=spiral_off)[-1]
    assert yaml.safe_load(read_dataset(path).attrs["config"])["potential"] == spiral_off


@pytest.mark.parametrize("options", [{}, {"gravitational_constant": units.G}],
                         ids=["", "self-gravity"])
def test_killed_run_resumes_to_the_same_snapshots(tmp_path, monkeypatch, options):
    """Killed at its third snapshot, its snapshots then deleted, the run resumes from its
    checkpoint and ends with every snapshot equal to an uninterrupted run's."""
    ics = tiny_ics()
    straight = run_disk(ics, tmp_path / "a", t_end=6.0, snapshot_every=2.0, temperature=1e3,
                        **options)
    import galsph.experiments.disk as disk
    real_write = disk.write_dataset
    calls = []

    def dies_at_third_snapshot(ds, path):
        calls.append(path)
        if len(calls) == 3:
            raise KeyboardInterrupt
        return real_write(ds, path)
    monkeypatch.setattr(disk, "write_dataset", dies_at_third_snapshot)
    with pytest.raises(KeyboardInterrupt):
        run_disk(ics, tmp_path / "b", t_end=6.0, snapshot_every=2.0, temperature=1e3,
                 **options)
    monkeypatch.setattr(disk, "write_dataset", real_write)
    assert list((tmp_path / "b" / "checkpoints").glob("*.h5"))
    for path in (tmp_path / "b").glob("snapshot_*.nc"):
        path.unlink()  # as Snakemake does with the outputs of a job it runs again
    resumed = run_disk(ics, tmp_path / "b", t_end=6.0, snapshot_every=2.0, temperature=1e3,
                       **options)
    assert not (tmp_path / "b" / "checkpoints").exists()
    for a, b in zip(straight, resumed):
        da, db = read_dataset(a), read_dataset(b)
        xr.testing.assert_equal(da, db)  # values bit for bit (attrs such as `created` aside)


def test_self_gravity_is_recorded_and_pulls_the_gas(tmp_path):
    """`gravitational_constant` reaches the engine and the snapshot's configuration; the gas's
    own pull (2e9 Msun, Fig 7.1's disk mass, in a ring at R = 7-8 kpc) flattens the layer
    against the run without it."""
    ics = tiny_ics()
    ics["mass"] = ics["mass"] * 20.0
    plain = read_dataset(run_disk(ics, tmp_path / "a", t_end=4.0, snapshot_every=4.0,
                                  temperature=1e3)[-1])
    pulled = read_dataset(run_disk(ics, tmp_path / "b", t_end=4.0, snapshot_every=4.0,
                                   temperature=1e3, gravitational_constant=units.G)[-1])
    config = yaml.safe_load(pulled.attrs["config"])
    assert config["sph"]["gravitational_constant"] == units.G
    assert yaml.safe_load(plain.attrs["config"])["sph"]["gravitational_constant"] is None
    flattening = float(np.mean(pulled["z"] ** 2) / np.mean(plain["z"] ** 2))
    assert flattening < 0.99



def test_a_heavy_disk_collapses_into_sinks(tmp_path):
    """1e12 Msun in the ring (a free-fall time of ~2 Myr at its mean density) of 10 K gas with
    self-gravity collapses; the sinks take the gas, the snapshots list them (dimension `sink`)
    and the rest of the gas with its temperatures, and the run log's total mass (gas plus
    sinks) stays the disk mass without a warning."""
    paths = run_disk(tiny_ics(), tmp_path, t_end=6.0, snapshot_every=2.0, temperature=10.0,
                     gravitational_constant=units.G, disk_mass=1e12, sink_density_cm3=1e4,
                     sink_radius_pc=30.0)
    first, last = read_dataset(paths[0]), read_dataset(paths[-1])
    assert first.sizes["sink"] == 0 and first["mass"].sum() == pytest.approx(1e12, rel=1e-12)
    assert last.sizes["sink"] >= 1
    assert last["sink_mass"].attrs["units"] == "Msun"
    assert last["sink_t_form"].attrs["units"] == "Myr"
    assert 0.0 < float(last["sink_t_form"].min()) <= 6.0
    assert int(last["sink_n_accreted"].sum()) + last.sizes["particle"] == 1500
    assert float(last["mass"].sum() + last["sink_mass"].sum()) == pytest.approx(1e12, rel=1e-12)
    assert last["temperature"].shape == last["x"].shape
    config = yaml.safe_load(last.attrs["config"])
    assert config["disk_mass_msun"] == 1e12 and config["sph"]["sink_radius"] == 0.03
    log = np.genfromtxt(tmp_path / "run_log.csv", delimiter=",", names=True, dtype=None,
                        encoding=None)
    assert np.allclose(log["mass_total"], 1e12, rtol=1e-12)
    assert not any("mass" in str(w) for w in log["warnings"])


@pytest.mark.parametrize("kwargs, match", [
    ({"disk_mass": 0.0}, "disk_mass"),
    ({"gravitational_constant": units.G, "sink_density_cm3": 1e-6, "sink_radius_pc": 30.0},
     "not above the gas's mean density"),
    ({"gravitational_constant": units.G, "sink_density_cm3": 10.0}, "accretion radius"),
    ({"sink_density_cm3": 10.0, "sink_radius_pc": 30.0}, "need self-gravity")])
def test_bad_gravity_input_writes_nothing(tmp_path, kwargs, match):
    with pytest.raises(InputError, match=match):
        run_disk(tiny_ics(200), tmp_path / "out", t_end=4.0, snapshot_every=2.0,
                 temperature=50.0, **kwargs)
    assert not (tmp_path / "out").exists()


@pytest.mark.parametrize("option, other, temperature, n, offset_h, rho_rel, lz_rel", [
    # measured: 56% of the updates, median offset h/310, median density 9e-5 and L_z 1e-6 apart
    ("force_criterion", "total", 50.0, 1500, 0.05, 2e-3, 1e-4),
    # measured: 61% of the updates, median offset h/220, median density 7e-4 and L_z 9e-6 apart
    ("signal_speed", "monaghan1989", 1e4, 12000, 0.02, 3e-3, 5e-5)])
def test_default_disk_step_is_longer_and_moves_the_gas_alike(option, other, temperature, n,
                                                             offset_h, rho_rel, lz_rel):
    """The disk's default step options against the engine's: the force criterion
    0.25 sqrt(h/|a|) on the SPH acceleration alone (FORCE_CRITERION, "hydro", against the field
    in |a|) and Phantom's signal speed c + beta max|mu| in the Courant condition (SIGNAL_SPEED,
    against Monaghan's 1989 form; a 10^4 K disk, where the Courant condition sets the steps).
    On a small disk over 8 Myr each default takes far fewer updates and moves the gas to the
    same places, with the same density and L_z."""
    from galsph import units
    from galsph.experiments import disk

    runs = []
    for value in (None, other):
        sim, _ = disk.setup_disk(tiny_ics(n=n), temperature=temperature, snapshot_every=8.0,
                                 **{option: value})
        sim.advance_to(8.0 / units.KPC_PER_KMS_IN_MYR)
        runs.append(sim)
    default, alt = runs
    assert getattr(default.params, option) == getattr(disk, option.upper()) != other
    assert default.particle_updates < 0.7 * alt.particle_updates
    offset = np.linalg.norm(default.x[default.sorted_by_id()] - alt.x[alt.sorted_by_id()], axis=1)
    assert np.median(offset) < offset_h * np.median(alt.h)
    assert np.median(default.rho) == pytest.approx(np.median(alt.rho), rel=rho_rel)
    assert disk.angular_momentum_z(default) == pytest.approx(disk.angular_momentum_z(alt),
                                                             rel=lz_rel)


@pytest.mark.parametrize("timestepping, bound", [("global", 1e-14), ("individual", 1e-5)])
def test_health_takes_out_the_spiral_torque(timestepping, bound):
    """What the spiral gives the gas (`external_impulse`) accounts for the change of L_z and
    momentum: to round-off on one global leapfrog step (kick-drift-kick changes x × v by
    dt (x0 × a0 + x1 × a1)/2 and the SPH pair forces cancel), and to the block steps' drift
    (measured 3e-6 of |L_z| in 8 Myr) on individual steps, where the torque itself changed
    L_z by 6e-6."""
    from galsph import units
    from galsph.experiments.disk import health_reference, run_health, setup_disk

    sim, _ = setup_disk(tiny_ics(), temperature=50.0, snapshot_every=8.0,
                        timestepping=timestepping)
    start = health_reference(sim)
    sim.advance_to(8.0 / units.KPC_PER_KMS_IN_MYR)
    row = run_health(sim, start)
    assert row["lz_external"] / abs(start["lz"]) > 5e-6  # the torque is there to take out
    assert abs(row["lz_drift"]) < bound and row["momentum_drift"] < bound
    assert row["mass_total"] == start["mass"] and row["warnings"] == ""
    assert row["h_ratio"] > 1 and row["dt_min_myr"] == pytest.approx(
        2.0 / 2 ** row["deepest_bin"])


def test_run_log_warns_when_a_drift_passes_its_bound(tmp_path, monkeypatch, caplog):
    import galsph.experiments.disk as disk

    run_disk(tiny_ics(), tmp_path / "a", t_end=4.0, snapshot_every=2.0, temperature=50.0)
    log = read_csv_log(tmp_path / "a")
    assert np.all(log["mass_total"] == log["mass_total"][0])
    assert np.all(np.abs(log["lz_drift"]) < disk.LZ_DRIFT_BOUND)
    assert not any(log["warnings"])
    monkeypatch.setattr(disk, "LZ_DRIFT_BOUND", 1e-9)
    with caplog.at_level("WARNING", logger="galsph.experiments.disk"):
        run_disk(tiny_ics(), tmp_path / "b", t_end=4.0, snapshot_every=2.0, temperature=50.0)
    log = read_csv_log(tmp_path / "b")
    assert log["warnings"].iloc[0] == "" and "L_z drift" in log["warnings"].iloc[-1]
    assert "exceeds 1e-09 of |L_z|" in caplog.text


def read_csv_log(run_dir):
    import pandas as pd

    return pd.read_csv(run_dir / "run_log.csv", keep_default_na=False)
