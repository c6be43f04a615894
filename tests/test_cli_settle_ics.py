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
from galsph.potentials import NAMED_POTENTIALS, named_potential
from galsph.potentials.orbits import SWITCH_ON_LAWS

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
    assert settled.attrs["potential_class"] == ics.attrs["potential_class"] == "GalacticPotential"


def test_settle_potential_variant_and_switch_on(tmp_path):
    out = tmp_path / "c11.nc"
    assert cli.main(["settle", "--n", "50", "--t-settle", "10", "--potential", "corotation11",
                     "--switch-on", "linear", "--no-progress", "--out", str(out)]) == 0
    ds = read_dataset(out)
    direct = run_settle(50, t_settle=10.0, switch_on="linear",
                        potential={**named_potential("corotation11"), "spiral": True})
    xr.testing.assert_allclose(ds, direct)
    assert stable(ds.attrs) == stable(direct.attrs)
    assert ds.attrs["switch_on"] == "linear" and ds.attrs["spiral_ramp"] == 10.0
    assert ds.attrs["corotation_radius_kpc"] == pytest.approx(10.94, abs=0.01)
    # the command line offers every variant and law the stages know
    for potential in NAMED_POTENTIALS:
        for law in SWITCH_ON_LAWS:
            args = cli.build_parser().parse_args(["settle", "--n", "2", "--out", "s.nc",
                                                  "--potential", potential, "--switch-on", law])
            assert (args.potential, args.switch_on) == (potential, law)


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
    (["--switch-on", "cubic"], "--switch-on: invalid choice: 'cubic'"),
    (["--potential", "corotation8"], "--potential: invalid choice: 'corotation8'"),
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
