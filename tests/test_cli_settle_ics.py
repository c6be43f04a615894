"""`galsph settle` and `galsph ics`: wiring to the stage functions, and bad input (exit 2, one
line on stderr, nothing written)."""
import subprocess
import sys
from pathlib import Path

import pytest
import xarray as xr

from galsph import cli
from galsph.experiments.disk_ics import make_disk_ics
from galsph.experiments.settle import run_settle
from galsph.io import read_dataset

GALSPH = Path(sys.executable).parent / "galsph"
VOLATILE = {"created", "wall_time_s"}


def stable(attrs):
    return {k: v for k, v in attrs.items() if k not in VOLATILE}


@pytest.fixture(scope="module")
def settled_file(tmp_path_factory):
    path = tmp_path_factory.mktemp("settled") / "settled.nc"
    assert cli.main(["settle", "--n", "300", "--t-settle", "20", "--seed", "4",
                     "--no-progress", "--out", str(path)]) == 0
    return path


def test_settle_and_ics_match_the_stage_functions(settled_file, tmp_path):
    settled = read_dataset(settled_file)
    direct = run_settle(300, seed=4, t_settle=20.0)
    xr.testing.assert_allclose(settled, direct)
    assert stable(settled.attrs) == stable(direct.attrs)
    out = tmp_path / "ics.nc"
    assert cli.main(["ics", "--settled", str(settled_file), "--two-phase", "--seed", "9",
                     "--disk-mass", "2e9", "--out", str(out)]) == 0
    ics = read_dataset(out)
    expected = make_disk_ics(settled, seed=9, two_phase=True, disk_mass=2e9)
    xr.testing.assert_allclose(ics, expected)
    assert stable(ics.attrs) == stable(expected.attrs)


def test_subprocess_help_and_one_bad_value(tmp_path):
    for stage in ("settle", "ics"):
        result = subprocess.run([str(GALSPH), stage, "--help"], capture_output=True, text=True)
        assert result.returncode == 0 and "--out" in result.stdout
    result = subprocess.run([str(GALSPH), "settle", "--n", "0", "--out", "s.nc"], cwd=tmp_path,
                            capture_output=True, text=True)
    assert result.returncode == 2 and result.stderr.count("\n") == 1
    assert list(tmp_path.iterdir()) == []


def bad_run(args, capsys, tmp_path):
    with pytest.raises(SystemExit) as exit_:
        cli.main(args)
    err = capsys.readouterr().err
    assert exit_.value.code == 2
    assert err.count("\n") == 1 and err.startswith("galsph: error:"), err
    return err


@pytest.mark.parametrize("change, named", [
    (["--n", "0"], "--n 0"),
    (["--n", "-3"], "--n -3"),
    (["--n", "1.5"], "'1.5'"),
    (["--dt", "0"], "--dt 0"),
    (["--t-settle", "nan"], "--t-settle nan"),
    (["--t-settle", "-1"], "--t-settle -1"),
    (["--r-out", "4"], "--r-out 4"),
    (["--n-arms", "0"], "--n-arms 0"),
    (["--seed", "-1"], "--seed -1"),
    (["--threads", "0"], "--threads 0"),
])
def test_settle_bad_input(tmp_path, capsys, change, named):
    out = tmp_path / "out" / "s.nc"
    err = bad_run(["settle", "--n", "10", *change, "--out", str(out)], capsys, tmp_path)
    assert named in err
    assert not out.parent.exists()


@pytest.mark.parametrize("change, named", [
    (["--temperature", "-10"], "--temperature -10"),
    (["--temperature", "nan"], "--temperature nan"),
    (["--temperature", "0"], "--temperature 0"),
    (["--two-phase", "--cold-temperature", "-1"], "--cold-temperature -1"),
    (["--temperature", "50", "--two-phase"], "not allowed with"),
    ([], "one of the arguments --temperature --two-phase is required"),
    (["--temperature", "50", "--disk-mass", "0"], "--disk-mass 0"),
    (["--temperature", "50", "--dispersion", "-0.1"], "--dispersion -0.1"),
    (["--temperature", "50", "--scale-height", "0"], "--scale-height 0"),
])
def test_ics_bad_input(settled_file, tmp_path, capsys, change, named):
    out = tmp_path / "ics.nc"
    err = bad_run(["ics", "--settled", str(settled_file), *change, "--out", str(out)], capsys,
                  tmp_path)
    assert named in err
    assert list(tmp_path.iterdir()) == []


def test_ics_bad_settled_file(tmp_path, capsys, settled_file):
    (tmp_path / "corrupt.nc").write_text("not netCDF")
    shock = xr.Dataset({"x": ("particle", [0.0, 1.0])}, attrs={"experiment": "shocktube"})
    shock.to_netcdf(tmp_path / "shock.nc")
    for name, named in (("missing.nc", "no such file"), ("corrupt.nc", "not a readable netCDF"),
                        ("shock.nc", "not written by the settle stage")):
        err = bad_run(["ics", "--settled", str(tmp_path / name), "--temperature", "50",
                       "--out", str(tmp_path / "ics.nc")], capsys, tmp_path)
        assert named in err and name in err
    assert not (tmp_path / "ics.nc").exists()
    err = bad_run(["ics", "--settled", str(settled_file), "--temperature", "50", "--out",
                   str(settled_file)], capsys, tmp_path)
    assert "would overwrite" in err
