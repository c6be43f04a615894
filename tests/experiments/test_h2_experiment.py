"""H2 post-processing of a snapshot series and the single parcel (galsph.experiments.h2)."""
import numpy as np
import pytest
import xarray as xr

from galsph.chem.h2 import H2Parameters
from galsph.chem.synthetic import synthetic_frame, write_synthetic_run
from galsph.errors import InputError
from galsph.experiments.h2 import post_process, run_parcel
from galsph.io import write_dataset

N = 1500


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    base = tmp_path_factory.mktemp("h2runs")
    write_synthetic_run(base / "shuffled", n=N, t_end=60.0, every=10.0, shuffle=True)
    write_synthetic_run(base / "sorted", n=N, t_end=60.0, every=10.0, shuffle=False)
    write_synthetic_run(base / "heavy", n=N, t_end=60.0, every=10.0, shuffle=True,
                        disk_mass=5e9, rho0=0.1)
    return base


def test_dataset_schema_and_first_snapshot_is_atomic(runs):
    ds = post_process(runs / "shuffled", 1.0, 1.0)
    assert ds["h2_fraction"].dims == ("time", "particle")
    assert ds.sizes == {"time": 7, "particle": N}
    np.testing.assert_array_equal(ds["time"].values, np.arange(0, 61, 10.0))
    assert np.all(ds["h2_fraction"].values[0] == 0)  # Section 5.1.2
    assert ds["h2_fraction"].values[1:].max() > 0
    f = ds["h2_fraction"].values
    assert np.all((f >= 0) & (f <= 1))
    for name in ("disk_mass_factor", "photodissociation_factor"):
        assert name in ds.coords and float(ds[name]) == 1.0
    for var in ds.variables.values():
        assert "units" in var.attrs
    m = synthetic_frame(N, 0.0)["mass"].values[0]
    np.testing.assert_allclose(ds["h2_mass"].values, m * f.sum(axis=1), rtol=1e-6)
    assert ds.attrs["zeta_diss0"] == 4.17e-11 and ds.attrs["dust"] == 1
    assert ds.attrs["column"] == "scale-height" and ds.attrs["column_time"] == "previous"


def test_particle_order_does_not_matter(runs):
    a = post_process(runs / "shuffled")
    b = post_process(runs / "sorted")
    xr.testing.assert_allclose(a[["h2_fraction", "h2_mass"]], b[["h2_fraction", "h2_mass"]])


def test_disk_mass_factor_is_a_run_with_heavier_gas(runs):
    """F scales every mass and density: the same as a run made with F times the mass."""
    scaled = post_process(runs / "shuffled", disk_mass_factor=10.0)
    heavy = post_process(runs / "heavy", disk_mass_factor=1.0)
    np.testing.assert_allclose(scaled["h2_fraction"].values, heavy["h2_fraction"].values,
                               rtol=1e-5, atol=1e-7)
    np.testing.assert_allclose(scaled["h2_mass"].values, heavy["h2_mass"].values, rtol=1e-5)
    base = post_process(runs / "shuffled")
    assert scaled["h2_mass_fraction"].values[-1] > base["h2_mass_fraction"].values[-1]


def test_h2_falls_with_photodissociation(runs):
    ends = [post_process(runs / "shuffled", photodissociation_factor=g)[
        "h2_mass_fraction"].values[-1] for g in (0.1, 1.0, 10.0)]
    assert ends[0] > ends[1] > ends[2] >= 0


def test_dust_raises_h2(runs):
    with_dust = post_process(runs / "shuffled")["h2_mass_fraction"].values[-1]
    without = post_process(runs / "shuffled", params=H2Parameters(dust=False))[
        "h2_mass_fraction"].values[-1]
    assert with_dust > without


def test_substeps_remove_the_column_lag(runs):
    """More sub-steps bring the previous-frame column and the self-consistent one together."""
    def end(**kw):
        return post_process(runs / "shuffled", **kw)["h2_fraction"].values[-1].astype(float)

    gap1 = np.abs(end(substeps=1) - end(substeps=1, column_time="current")).max()
    gap64 = np.abs(end(substeps=64) - end(substeps=64, column_time="current")).max()
    assert gap64 < 0.1 * gap1
    mid = end(substeps=64, column_time="midpoint")
    assert np.abs(mid - end(substeps=64, column_time="current")).max() < 2 * gap64


def test_bad_input(runs, tmp_path):
    with pytest.raises(InputError, match="no snapshot"):
        post_process(tmp_path)
    with pytest.raises(InputError, match="no such folder"):
        post_process(tmp_path / "missing")
    with pytest.raises(InputError, match="disk_mass_factor"):
        post_process(runs / "sorted", disk_mass_factor=-1)
    with pytest.raises(InputError, match="column"):
        post_process(runs / "sorted", column="nope")
    bad = tmp_path / "bad"
    write_synthetic_run(bad, n=100, t_end=10.0, every=10.0)
    ds = synthetic_frame(100, 10.0).isel(particle=slice(0, 99))
    write_dataset(ds, bad / "snapshot_0010.00Myr.nc")
    with pytest.raises(InputError, match="particle ids"):
        post_process(bad)
    write_dataset(synthetic_frame(100, 10.0).drop_vars("rho"), bad / "snapshot_0010.00Myr.nc")
    with pytest.raises(InputError, match="lacks rho"):
        post_process(bad)


def test_gas_accreted_by_sinks_leaves_the_sums(runs, tmp_path):
    """In a run with sinks, particles disappear: from the first snapshot without them their
    fraction is NaN and the totals are the remaining gas's.  With the smoothing-length column
    each particle's H2 depends on its own track only, so every other particle keeps its fraction
    exactly as in the run where nothing was accreted."""
    from galsph.names import snapshot_name

    full = post_process(runs / "sorted", column="smoothing-length")
    run = tmp_path / "sinks"
    gone = {30.0: np.arange(0, N, 7), 50.0: np.arange(3, N, 11)}  # accreted by these times

    def accreted(t):
        return np.concatenate([[], *(ids for when, ids in gone.items() if when <= t)])

    for t in full["time"].values:
        ds = synthetic_frame(N, t)
        ds = ds.isel(particle=np.setdiff1d(np.arange(N), accreted(t)))
        if t >= 30.0:
            ds["sink_mass"] = ("sink", np.array([1e6]))
        write_dataset(ds, run / snapshot_name(t))
    ds = post_process(run, column="smoothing-length")
    f, f_full = ds["h2_fraction"].values, full["h2_fraction"].values
    lost = np.array([np.isin(ds["particle"].values, accreted(t)) for t in ds["time"].values])
    assert np.isnan(f[lost]).all() and np.isfinite(f[~lost]).all()
    np.testing.assert_array_equal(f[~lost], f_full[~lost])
    m = synthetic_frame(N, 0.0)["mass"].values[0]
    np.testing.assert_allclose(ds["gas_mass"].values, m * (~lost).sum(axis=1), rtol=1e-12)
    np.testing.assert_allclose(ds["h2_mass"].values, m * np.nansum(f, axis=1), rtol=1e-6)
    # a particle that comes back is refused
    write_dataset(synthetic_frame(N, 60.0), run / snapshot_name(60.0))
    with pytest.raises(InputError, match="particle ids differ"):
        post_process(run, column="smoothing-length")


def test_parcel_writes_time_and_fraction():
    ds = run_parcel(600.0, 20.0, 5.0, "shock", output_every=0.5, step=0.01)
    assert ds["h2_fraction"].dims == ("time",) and ds["time"].attrs["units"] == "Myr"
    np.testing.assert_allclose(ds["time"].values, np.arange(0, 5.01, 0.5))
    np.testing.assert_allclose(ds["h2_over_np"].values, 0.5 * ds["h2_fraction"].values)
    assert ds["h2_fraction"].values[0] == 0.0
    assert ds.attrs["max_difference_from_reference"] < 1e-3
    # shock column: N_H = n0 v0 t
    t_s = ds["time"].values * 3.15576e13
    np.testing.assert_allclose(ds["column_h"].values, 1.0 * 15e5 * t_s, rtol=1e-6)


def test_fig5_1_trends():
    """The thesis's reading of Fig 5.1: H2 forms sooner at higher n_p (T = 20 K) and more of it
    at higher T (n_p = 1400 cm^-3), with either column."""
    for column in ("shock", "fixed"):
        at5 = [run_parcel(n, 20.0, 5.0, column, output_every=0.5, step=0.01,
                          reference=False)["h2_fraction"].values[-1] for n in (60, 600, 6000)]
        assert at5[0] < at5[1] < at5[2]
        at2 = [run_parcel(1400.0, t, 2.0, column, output_every=0.5, step=0.01,
                          reference=False)["h2_fraction"].values[-1] for t in (10, 100, 1000)]
        assert at2[0] < at2[1] < at2[2]


@pytest.mark.parametrize("bad", [{"n_p": -1.0}, {"column": "wall"}, {"t_end": 0.25},
                                 {"method": "reference"}])
def test_parcel_bad_input(bad):
    args = {"n_p": 100.0, "temperature": 20.0, "t_end": 1.0, "column": "fixed",
            "output_every": 0.5, **bad}
    with pytest.raises(InputError):
        run_parcel(**args)


def test_disk_mass_factor_needs_no_new_run(tmp_path):
    """Section 5.3.2: without self-gravity the disk mass can be scaled after the run.  An
    isothermal SPH run with every mass x 10 moves its particles exactly as before (h follows
    m/rho, pressure forces and viscosity go as P/rho^2 m and rho): densities x 10, nothing else."""
    from galsph.experiments.disk import run_disk
    from galsph.potentials import GalacticPotential

    rng = np.random.default_rng(4)
    n = 800
    r = np.sqrt(rng.uniform(49, 64, n))
    phi = rng.uniform(0, 2 * np.pi, n)
    x, y, z = r * np.cos(phi), r * np.sin(phi), rng.normal(scale=0.1, size=n)
    ax, ay, _ = GalacticPotential(spiral=False).acceleration(x, y, np.zeros(n), 0.0)
    vc = np.sqrt(r * np.hypot(ax, ay))
    base = {"x": x, "y": y, "z": z, "vx": vc * np.sin(phi), "vy": -vc * np.cos(phi),
            "vz": rng.normal(scale=5.0, size=n)}
    out = {}
    for factor in (1.0, 10.0):
        ics = xr.Dataset({**{k: ("particle", v) for k, v in base.items()},
                          "mass": ("particle", np.full(n, factor * 1e8 / n))},
                         coords={"particle": np.arange(n)}, attrs={"time": 0.0, "potential": "{}"})
        paths = run_disk(ics, tmp_path / str(factor), t_end=2.0, snapshot_every=2.0,
                         temperature=50.0)
        out[factor] = xr.open_dataset(paths[-1]).load()
    for v in ("x", "y", "z", "vx", "vy", "vz", "h"):
        np.testing.assert_allclose(out[10.0][v].values, out[1.0][v].values, rtol=1e-9,
                                   atol=1e-12)
    np.testing.assert_allclose(out[10.0]["rho"].values, 10 * out[1.0]["rho"].values, rtol=1e-9)


def test_disk_mass_factor_is_refused_on_a_self_gravitating_run(tmp_path):
    """With self-gravity the gas moves as its mass makes it (Toomre's Q goes as 1/Sigma), so
    the disk mass is no longer a free rescaling: a factor other than 1 is refused."""
    from galsph import units
    from galsph.experiments.disk import run_disk
    from galsph.potentials import GalacticPotential

    rng = np.random.default_rng(5)
    n = 400
    r = np.sqrt(rng.uniform(49, 64, n))
    phi = rng.uniform(0, 2 * np.pi, n)
    x, y = r * np.cos(phi), r * np.sin(phi)
    ax, ay, _ = GalacticPotential(spiral=False).acceleration(x, y, np.zeros(n), 0.0)
    vc = np.sqrt(r * np.hypot(ax, ay))
    ics = xr.Dataset({"x": ("particle", x), "y": ("particle", y),
                      "z": ("particle", rng.normal(scale=0.1, size=n)),
                      "vx": ("particle", vc * np.sin(phi)), "vy": ("particle", -vc * np.cos(phi)),
                      "vz": ("particle", np.zeros(n)), "mass": ("particle", np.full(n, 2.5e5))},
                     coords={"particle": np.arange(n)}, attrs={"time": 0.0, "potential": "{}"})
    run_disk(ics, tmp_path / "run", t_end=2.0, snapshot_every=2.0, temperature=1e4,
             gravitational_constant=units.G)
    assert float(post_process(tmp_path / "run", 1.0, 1.0)["disk_mass_factor"]) == 1.0
    with pytest.raises(InputError, match="self-gravity"):
        post_process(tmp_path / "run", 10.0, 1.0)
