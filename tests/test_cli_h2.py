"""`galsph h2` and `galsph h2-parcel`: outputs, and bad input (one line, exit 2, no output)."""
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import xarray as xr

from galsph.chem.synthetic import write_synthetic_run
from galsph.experiments.h2 import post_process

GALSPH = [str(Path(sys.executable).parent / "galsph")]


def galsph(*args, cwd=None):
    return subprocess.run([*GALSPH, *map(str, args)], capture_output=True, text=True,
                          timeout=300, cwd=cwd)


@pytest.fixture(scope="module")
def run_dir(tmp_path_factory):
    d = tmp_path_factory.mktemp("run")
    write_synthetic_run(d, n=400, t_end=20.0, every=10.0)
    return d


def test_h2_writes_what_the_stage_function_returns(run_dir, tmp_path):
    out = tmp_path / "h2.nc"
    r = galsph("h2", "--run-dir", run_dir, "--disk-mass-factor", 10, "--photodissociation-factor",
               0.1, "--no-dust", "--column-time", "current", "--substeps", 2, "--threads", 1,
               "--out", out)
    assert r.returncode == 0, r.stderr
    with xr.open_dataset(out) as ds:
        ran = ds.load()
    from galsph.chem.h2 import H2Parameters

    direct = post_process(run_dir, 10.0, 0.1, params=H2Parameters(dust=False),
                          column_time="current", substeps=2)
    xr.testing.assert_allclose(ran[["h2_fraction", "h2_mass"]], direct[["h2_fraction", "h2_mass"]])
    assert float(ran["disk_mass_factor"]) == 10.0
    assert float(ran["photodissociation_factor"]) == 0.1
    assert ran.attrs["dust"] == 0


@pytest.mark.parametrize("args, message", [
    (["--disk-mass-factor", "-1"], "--disk-mass-factor"),
    (["--photodissociation-factor", "nan"], "--photodissociation-factor"),
    (["--substeps", "0"], "--substeps"),
    (["--zeta-diss0=-4e-11"], "--zeta-diss0"),
    (["--column", "wall"], "--column"),
])
def test_h2_bad_input(run_dir, tmp_path, args, message):
    out = tmp_path / "h2.nc"
    r = galsph("h2", "--run-dir", run_dir, "--out", out, *args)
    assert r.returncode == 2
    assert message in r.stderr and len(r.stderr.strip().splitlines()) == 1, r.stderr
    assert not out.exists()


def test_h2_bad_folders(tmp_path):
    out = tmp_path / "h2.nc"
    for run, msg in ((tmp_path / "missing", "no such folder"), (tmp_path, "no snapshot")):
        r = galsph("h2", "--run-dir", run, "--out", out)
        assert r.returncode == 2 and msg in r.stderr, r.stderr
        assert len(r.stderr.strip().splitlines()) == 1
    r = galsph("h2", "--run-dir", tmp_path, "--out", tmp_path / "h2.csv")
    assert r.returncode == 2 and "ending in .nc" in r.stderr
    assert not list(tmp_path.iterdir())


def test_h2_parcel(tmp_path):
    out = tmp_path / "p.nc"
    r = galsph("h2-parcel", "--n-p", 600, "--temperature", 20, "--t-end", 2, "--column",
               "shock", "--output-every", 0.5, "--step", 0.01, "--out", out)
    assert r.returncode == 0, r.stderr
    with xr.open_dataset(out) as ds:
        assert ds["h2_fraction"].dims == ("time",)
        np.testing.assert_allclose(ds["time"].values, [0, 0.5, 1, 1.5, 2])
        assert ds["time"].attrs["units"] == "Myr"
        assert 0 < float(ds["h2_fraction"][-1]) < 1
    bad = tmp_path / "bad.nc"
    for args in (["--n-p", -5], ["--n-p", 5, "--t-end", 0], ["--n-p", 5, "--column-length", 0]):
        r = galsph("h2-parcel", "--temperature", 20, "--t-end", 2, "--column", "fixed",
                   "--out", bad, *(args if "--t-end" not in args else args))
        assert r.returncode == 2 and len(r.stderr.strip().splitlines()) == 1, r.stderr
        assert not bad.exists()
