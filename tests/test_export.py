"""galsph export (GADGET/SWIFT HDF5, Phantom dumps), galsph ics --from-phantom, and the CF
metadata of every netCDF galsph writes (issue 18, part 3).

The exported files are read back with the readers the field uses (sarracen for Phantom; h5py,
yt and pynbody for GADGET HDF5, each skipped where it is not installed) and compared with the
netCDF they came from."""
import sys

import h5py
import netCDF4
import numpy as np
import pytest
import xarray as xr
import yaml

from galsph import cli, export, units
from galsph.experiments.disk import ICS_KIND, ICS_VARIABLES
from galsph.io import CF_CONVENTIONS, read_dataset, write_dataset
from galsph.names import snapshot_name

N = 64
KPC_CM = units.KPC_CM
MSUN_G = units.MSUN_KG * 1e3


def disk_like(n=N, seed=3, experiment="disk_ics", time=0.0):
    """A small two-phase disk with the variables and attributes of galsph's disk products."""
    rng = np.random.default_rng(seed)
    r, th = rng.uniform(5, 10, n), rng.uniform(0, 2 * np.pi, n)
    mass = np.full(n, 5e8 / n)
    h = rng.uniform(0.1, 0.3, n)
    temp = np.where(rng.random(n) < 0.5, 100.0, 1e4)
    spec = {"x": (r * np.cos(th), "kpc"), "y": (r * np.sin(th), "kpc"),
            "z": (rng.normal(0, 0.1, n), "kpc"),
            "vx": (220 * np.sin(th), "km s-1"), "vy": (-220 * np.cos(th), "km s-1"),
            "vz": (rng.normal(0, 5, n), "km s-1"), "mass": (mass, "Msun"), "h": (h, "kpc"),
            "rho": (mass * (export.HFACT / h) ** 3 * units.MSUN_KPC3_IN_MSUN_PC3, "Msun pc-3"),
            "temperature": (temp, "K"), "phase": ((temp > 100).astype(np.int8), "1")}
    data = {k: ("particle", v, {"units": u, "long_name": k}) for k, (v, u) in spec.items()}
    # ids not in storage order, and not 0..n-1: they must survive the trip
    return xr.Dataset(data, coords={"particle": ("particle", np.arange(n)[::-1] * 3 + 7)},
                      attrs={"experiment": experiment, "time": float(time), "time_units": "Myr",
                             "potential": "{}"})


@pytest.fixture
def ics_file(tmp_path):
    return write_dataset(disk_like(), tmp_path / "ics.nc")


@pytest.fixture
def run_dir(tmp_path):
    folder = tmp_path / "run"
    for k, t in enumerate((0.0, 10.0, 20.0)):
        write_dataset(disk_like(seed=k, experiment="disk", time=t),
                      folder / snapshot_name(t))
    (folder / "run_log.csv").write_text("time_myr\n0\n")
    return folder


def run(args, capsys):
    rc = cli.main([str(a) for a in args])
    return rc, capsys.readouterr().err


def bad_run(args, capsys):
    with pytest.raises(SystemExit) as exit_:
        cli.main([str(a) for a in args])
    err = capsys.readouterr().err
    assert exit_.value.code == 2
    assert err.count("\n") == 1 and err.startswith("galsph: error:"), err
    return err


# --- CF conventions ---------------------------------------------------------------------------

def test_every_netcdf_carries_cf_metadata(tmp_path):
    ds = disk_like(experiment="disk", time=12.5)
    path = write_dataset(ds, tmp_path / "snap.nc")
    with netCDF4.Dataset(path) as f:
        assert f.getncattr("Conventions") == CF_CONVENTIONS
        t = f.variables["time"]
        assert t.dimensions == () and float(t[...]) == 12.5
        assert (t.standard_name, t.units, t.axis) == ("time", "Myr", "T")
        for name in ds.data_vars:
            assert f.variables[name].units == ds[name].attrs["units"]
            assert "time" in f.variables[name].coordinates.split()
    # galsph reads back what it wrote: the scalar coordinate and Conventions are the file's
    back = read_dataset(path)
    xr.testing.assert_identical(back, ds)
    assert "Conventions" not in ds.attrs and "time" not in ds.variables  # caller's untouched


def test_time_series_keep_their_time_coordinate(tmp_path):
    times = np.array([0.0, 10.0, 20.0])
    ds = xr.Dataset({"h2_mass": ("time", [1.0, 2.0, 3.0], {"units": "Msun", "long_name": "m"})},
                    coords={"time": ("time", times, {"units": "Myr", "long_name": "time"})})
    path = write_dataset(ds, tmp_path / "series.nc")
    with netCDF4.Dataset(path) as f:
        assert f.Conventions == CF_CONVENTIONS
        assert f.variables["time"].dimensions == ("time",)
        assert (f.variables["time"].standard_name, f.variables["time"].units) == ("time", "Myr")
        np.testing.assert_array_equal(f.variables["time"][:], times)
    back = read_dataset(path)
    np.testing.assert_array_equal(back["time"].values, times)
    assert back["time"].attrs["standard_name"] == "time"
    assert "standard_name" not in ds["time"].attrs


# --- Phantom ----------------------------------------------------------------------------------

def exported_dump(source, out, capsys):
    """`galsph export SOURCE --format phantom --out OUT`, read back with sarracen."""
    sarracen = pytest.importorskip("sarracen")
    rc, err = run(["export", source, "--format", "phantom", "--out", out], capsys)
    assert rc == 0, err
    return sarracen.read_phantom(str(out))


def test_phantom_dump_reads_back_with_sarracen(ics_file, tmp_path, capsys):
    sdf = exported_dump(ics_file, tmp_path / "disk_00000", capsys)
    ds = read_dataset(ics_file)
    assert len(sdf) == N
    np.testing.assert_array_equal(sdf["iorig"].to_numpy(), ds["particle"].values)
    for v in ("x", "y", "z", "vx", "vy", "vz", "temperature"):
        np.testing.assert_array_equal(sdf[v].to_numpy(), ds[v].values)  # default real: float64
    np.testing.assert_array_equal(sdf["phase"].to_numpy(), ds["phase"].values)
    np.testing.assert_allclose(sdf["h"].to_numpy(), ds["h"].values, rtol=1e-7)  # real*4
    p = sdf.params
    assert p["massoftype"] == ds["mass"].values[0] and p["hfact"] == export.HFACT
    # code units: kpc, Msun, kpc / (km/s)
    assert p["udist"] == pytest.approx(3.0857e21, rel=1e-4) and p["udist"] == KPC_CM
    assert p["umass"] == pytest.approx(1.9884e33, rel=1e-4) and p["umass"] == MSUN_G
    assert p["udist"] / p["utime"] == pytest.approx(1e5, rel=1e-12)  # cm/s: 1 km/s
    assert p["time"] == 0.0 and p["nparttot"] == N
    # the density sarracen computes from h (rho = m (hfact/h)^3) is the netCDF's
    sdf.calc_density()
    rho = sdf["rho"].to_numpy() * units.MSUN_KPC3_IN_MSUN_PC3
    np.testing.assert_allclose(rho, ds["rho"].values, rtol=1e-6)


def test_phantom_time_is_in_code_units(run_dir, tmp_path, capsys):
    sdf = exported_dump(run_dir, tmp_path / "dump", capsys)
    assert sdf.params["time"] * sdf.params["utime"] / units.MYR_S == pytest.approx(20.0)


def test_ics_from_phantom_round_trip(ics_file, tmp_path, capsys):
    pytest.importorskip("sarracen")
    dump, back = tmp_path / "ics_00000", tmp_path / "back.nc"
    assert run(["export", ics_file, "--format", "phantom", "--out", dump], capsys)[0] == 0
    rc, err = run(["ics", "--from-phantom", dump, "--out", back, "--potential",
                   "{spiral: false}"], capsys)
    assert rc == 0, err
    # what `galsph disk --ics` reads, with --two-phase
    got = read_dataset(back, ICS_KIND, ICS_VARIABLES + ("temperature", "h"), ("potential",))
    want = read_dataset(ics_file).sortby("particle")
    assert got.attrs["experiment"] == "disk_ics" and yaml.safe_load(got.attrs["potential"]) == {
        "spiral": False}
    np.testing.assert_array_equal(got["particle"].values, want["particle"].values)
    for v in ("x", "y", "z", "vx", "vy", "vz", "mass", "temperature", "phase"):
        np.testing.assert_array_equal(got[v].values, want[v].values, err_msg=v)
    for v in ("h", "rho"):
        np.testing.assert_allclose(got[v].values, want[v].values, rtol=3e-7, err_msg=v)
        assert got[v].attrs["units"] == want[v].attrs["units"]
    # and `galsph disk` runs it; its run folder exports again (the last snapshot, 2 Myr)
    rc, err = run(["disk", "--ics", back, "--two-phase", "--t-end", 2, "--snapshot-every", 2,
                   "--out-dir", tmp_path / "run"], capsys)
    assert rc == 0, err
    again = tmp_path / "run_00001"
    assert run(["export", tmp_path / "run", "--format", "phantom", "--out", again],
               capsys)[0] == 0
    snap = read_dataset(tmp_path / "run" / snapshot_name(2.0))
    import sarracen

    sdf = sarracen.read_phantom(str(again))
    assert sdf.params["time"] * units.KPC_PER_KMS_IN_MYR == pytest.approx(2.0)
    np.testing.assert_array_equal(sdf["iorig"].to_numpy(), snap["particle"].values)
    np.testing.assert_array_equal(sdf["x"].to_numpy(), snap["x"].values)


def test_ics_from_a_peer_dump_in_other_units(tmp_path, capsys):
    """A dump written in pc, 1e4 Msun and pc/(km/s) comes out in kpc, Msun, km/s; an
    isothermal polyk (no temperature array) gives the temperature."""
    pytest.importorskip("sarracen")
    n, pc_cm = 16, units.PC_CM
    rng = np.random.default_rng(5)
    xyz, vel = rng.normal(0, 500.0, (3, n)), rng.normal(0, 10.0, (3, n))
    h = np.full(n, 50.0)
    cs = float(units.sound_speed(1000.0))
    header = {"default_int": [("nparttot", n), ("ntypes", 1), ("npartoftype", n),
                              ("nblocks", 1)],
              "default_real": [("time", 2.0), ("hfact", 1.2), ("polyk", cs ** 2),
                               ("massoftype", 3.0)],
              "real8": [("udist", pc_cm), ("umass", 1e4 * MSUN_G), ("utime", pc_cm / 1e5)]}
    arrays = {"default_real": [(t, a) for t, a in zip("xyz", xyz)]
              + [(t, a) for t, a in zip(("vx", "vy", "vz"), vel)],
              "real4": [("h", h)]}
    dump = tmp_path / "peer_00010"
    with open(dump, "wb") as f:
        export._write_phantom_file(f, header, arrays, "FT:peer")
    out = tmp_path / "peer.nc"
    rc, err = run(["ics", "--from-phantom", dump, "--out", out], capsys)
    assert rc == 0, err
    ds = read_dataset(out, ICS_KIND, ICS_VARIABLES)
    np.testing.assert_allclose(ds["x"].values, xyz[0] * 1e-3, rtol=1e-12)
    np.testing.assert_allclose(ds["vz"].values, vel[2], rtol=1e-12)
    np.testing.assert_allclose(ds["mass"].values, 3e4, rtol=1e-12)
    np.testing.assert_allclose(ds["h"].values, 0.05, rtol=1e-7)
    np.testing.assert_allclose(ds["temperature"].values, 1000.0, rtol=1e-9)
    # 2 pc/(km/s) = 2 * 0.9778 Myr
    assert ds.attrs["time"] == pytest.approx(2.0 * units.KPC_PER_KMS_IN_MYR / 1e3, rel=1e-12)


# --- GADGET / SWIFT HDF5 ----------------------------------------------------------------------

def test_gadget_hdf5_layout(ics_file, tmp_path, capsys):
    out = tmp_path / "snap.hdf5"
    rc, err = run(["export", ics_file, "--format", "gadget-hdf5", "--out", out], capsys)
    assert rc == 0, err
    ds = read_dataset(ics_file)
    with h5py.File(out, "r") as f:
        hdr, u, gas = f["Header"].attrs, f["Units"].attrs, f["PartType0"]
        assert list(hdr["NumPart_ThisFile"]) == [N, 0, 0, 0, 0, 0]
        assert list(hdr["MassTable"]) == [0.0] * 6 and hdr["Time"] == 0.0
        assert hdr["BoxSize"] >= 2 * np.abs(ds["x"].values).max()
        assert u["UnitLength_in_cm"] == KPC_CM and u["UnitMass_in_g"] == MSUN_G
        assert u["UnitVelocity_in_cm_per_s"] == 1e5
        np.testing.assert_array_equal(gas["Coordinates"][:, 1], ds["y"].values)
        np.testing.assert_array_equal(gas["Velocities"][:, 2], ds["vz"].values)
        np.testing.assert_array_equal(gas["Masses"][:], ds["mass"].values)
        np.testing.assert_array_equal(gas["SmoothingLength"][:], ds["h"].values)
        np.testing.assert_allclose(gas["Density"][:] * units.MSUN_KPC3_IN_MSUN_PC3,
                                   ds["rho"].values, rtol=1e-14)
        np.testing.assert_array_equal(gas["ParticleIDs"][:], ds["particle"].values)
        d = gas["Density"].attrs
        assert (d["U_L exponent"], d["U_M exponent"], d["U_t exponent"]) == (-3, 1, 0)
        conv = d["Conversion factor to CGS (not including cosmological corrections)"]
        assert conv == pytest.approx(MSUN_G / KPC_CM ** 3, rel=1e-12)


def test_gadget_hdf5_reads_back_with_yt(ics_file, tmp_path, capsys):
    yt = pytest.importorskip("yt")
    out = tmp_path / "snap.hdf5"
    assert run(["export", ics_file, "--format", "gadget-hdf5", "--out", out], capsys)[0] == 0
    with h5py.File(out, "r") as f:  # yt's GADGET frontend takes the units as unit_base
        unit_base = {k: float(v) for k, v in f["Units"].attrs.items()}
        box = f["Header"].attrs["BoxSize"] / 2
    snap = yt.load(str(out), unit_base=unit_base, bounding_box=[[-box, box]] * 3)
    ad = snap.all_data()
    ds = read_dataset(ics_file)
    order = np.argsort(ad["PartType0", "ParticleIDs"].d)
    ids = ad["PartType0", "ParticleIDs"].d[order]
    want = ds.sortby("particle")
    np.testing.assert_array_equal(ids, want["particle"].values)
    # compared in cgs: yt's kpc and Msun differ from galsph's (IAU 2012/2015) by 2e-10
    np.testing.assert_allclose(ad["PartType0", "Coordinates"].to("cm").d[order, 0],
                               want["x"].values * KPC_CM, rtol=1e-12)
    np.testing.assert_allclose(ad["PartType0", "Velocities"].to("km/s").d[order, 1],
                               want["vy"].values, rtol=1e-12)
    np.testing.assert_allclose(ad["PartType0", "Masses"].to("g").d[order],
                               want["mass"].values * MSUN_G, rtol=1e-12)
    np.testing.assert_allclose(ad["PartType0", "Density"].to("g/cm**3").d[order],
                               units.msun_pc3_to_g_cm3(want["rho"].values), rtol=1e-12)


def test_gadget_hdf5_reads_back_with_pynbody(ics_file, tmp_path, capsys):
    pynbody = pytest.importorskip("pynbody")
    out = tmp_path / "snap.hdf5"
    assert run(["export", ics_file, "--format", "gadget-hdf5", "--out", out], capsys)[0] == 0
    with pytest.warns(UserWarning):  # no cosmological factors: pynbody says so
        gas = pynbody.load(str(out)).gas
        ids = np.asarray(gas["iord"])
        order = np.argsort(ids)
        want = read_dataset(ics_file).sortby("particle")
        np.testing.assert_array_equal(ids[order], want["particle"].values)
        # compared in cgs: pynbody's Msol is 1.98892e33 g, galsph's (IAU 2015) 1.98841e33
        np.testing.assert_allclose(gas["pos"].in_units("cm")[order, 2],
                                   want["z"].values * KPC_CM, rtol=1e-12)
        np.testing.assert_allclose(gas["vel"].in_units("km s**-1")[order, 0],
                                   want["vx"].values, rtol=1e-12)
        np.testing.assert_allclose(gas["mass"].in_units("g")[order],
                                   want["mass"].values * MSUN_G, rtol=1e-12)
        np.testing.assert_allclose(gas["rho"].in_units("g cm**-3")[order],
                                   units.msun_pc3_to_g_cm3(want["rho"].values), rtol=1e-12)


# --- run folders ------------------------------------------------------------------------------

def test_run_folder_gives_its_last_snapshot_or_the_one_at_time(run_dir, tmp_path, capsys):
    assert export.find_snapshot(run_dir) == run_dir / snapshot_name(20.0)
    assert export.find_snapshot(run_dir, 10.0) == run_dir / snapshot_name(10.0)
    out = tmp_path / "t10.hdf5"
    rc, err = run(["export", run_dir, "--time", "10", "--format", "gadget-hdf5", "--out", out],
                  capsys)
    assert rc == 0, err
    want = read_dataset(run_dir / snapshot_name(10.0))
    with h5py.File(out, "r") as f:
        assert f["Header"].attrs["Time"] * units.KPC_PER_KMS_IN_MYR == pytest.approx(10.0)
        np.testing.assert_array_equal(f["PartType0/Coordinates"][:, 0], want["x"].values)


# --- bad input: one line, status 2, nothing written -------------------------------------------

def test_export_bad_input(ics_file, run_dir, tmp_path, capsys):
    out = tmp_path / "out.dump"
    shocktube = disk_like(experiment="shocktube")
    write_dataset(shocktube, tmp_path / "tube.nc")
    write_dataset(disk_like().drop_vars("h"), tmp_path / "noh.nc")
    unequal = disk_like()
    unequal["mass"].values[0] *= 2
    write_dataset(unequal, tmp_path / "unequal.nc")
    (tmp_path / "junk.nc").write_text("not netCDF\n")
    (tmp_path / "empty").mkdir()
    cases = [
        ([tmp_path / "missing.nc", "--format", "phantom"], "no such file or folder"),
        ([tmp_path / "junk.nc", "--format", "phantom"], "not a readable netCDF"),
        ([tmp_path / "tube.nc", "--format", "phantom"], "it is a shock-tube result"),
        ([tmp_path / "noh.nc", "--format", "gadget-hdf5"], "lacks variable 'h'"),
        ([tmp_path / "unequal.nc", "--format", "phantom"], "one mass per particle type"),
        ([ics_file, "--format", "vtk"], "--format vtk: unknown"),
        ([run_dir, "--time", "15", "--format", "phantom"], "--time 15: "),
        ([ics_file, "--time", "0", "--format", "phantom"], "only for a run folder"),
        ([tmp_path / "empty", "--format", "phantom"], "holds no snapshot_<t>Myr.nc files"),
    ]
    for args, named in cases:
        err = bad_run(["export", *args, "--out", out], capsys)
        assert named in err, (args, err)
        assert not out.exists()
    err = bad_run(["export", ics_file, "--format", "phantom", "--out", ics_file / "x"], capsys)
    assert "--out" in err and "not a folder" in err
    err = bad_run(["export", ics_file, "--format", "phantom", "--out", ics_file], capsys)
    assert "would overwrite" in err
    err = bad_run(["export", ics_file, "--format", "phantom", "--out", tmp_path], capsys)
    assert "is a directory" in err
    assert sorted(p.name for p in tmp_path.iterdir()) == [
        "empty", "ics.nc", "junk.nc", "noh.nc", "run", "tube.nc", "unequal.nc"]


def test_ics_from_phantom_bad_input(ics_file, tmp_path, capsys, monkeypatch):
    pytest.importorskip("sarracen")
    out = tmp_path / "ics_out.nc"
    dump = tmp_path / "good_00000"
    export.write_phantom(read_dataset(ics_file), dump)
    (tmp_path / "junk").write_bytes(b"\0" * 200)
    cases = [
        (["--from-phantom", tmp_path / "missing"], "--from-phantom no such file"),
        (["--from-phantom", tmp_path / "junk"], "not a readable Phantom dump"),
        (["--from-phantom", dump, "--potential", "[1, 2]"], "--potential"),
        (["--from-phantom", dump, "--potential", "{no_such_option: 1}"], "--potential"),
        (["--from-phantom", dump, "--two-phase"], "--two-phase"),
        (["--from-phantom", dump, "--temperature", "-5"], "--temperature -5"),
        (["--from-phantom", dump, "--seed", "4"], "--seed: has no effect"),
        (["--from-phantom", dump, "--settled", ics_file], "not allowed with"),
        (["--settled", ics_file, "--temperature", "50", "--potential", "{}"], "--potential"),
        (["--temperature", "50"], "one of the arguments --settled --from-phantom is required"),
    ]
    for args, named in cases:
        err = bad_run(["ics", *args, "--out", out], capsys)
        assert named in err, (args, err)
        assert not out.exists()
    monkeypatch.setitem(sys.modules, "sarracen", None)  # as if it were not installed
    err = bad_run(["ics", "--from-phantom", dump, "--out", out], capsys)
    assert "needs sarracen" in err and not out.exists()
