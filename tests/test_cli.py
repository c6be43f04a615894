"""The `galsph` command line: help, bad input (exit 2, one line, nothing written), wiring."""
import subprocess
import sys
from pathlib import Path

import pytest
import xarray as xr

from galsph import cli
from galsph.errors import SimulationError

GALSPH = Path(sys.executable).parent / "galsph"
RUN = ["--scheme", "sph", "--lattice", "unaligned", "--eos", "isothermal", "--v0", "1",
       "--resolution", "4", "--t-end", "0.2"]


def galsph(*args, cwd):
    return subprocess.run([str(GALSPH), *args], cwd=cwd, capture_output=True, text=True,
                          timeout=120)


def test_help():
    for args in ([], ["shocktube"]):
        result = subprocess.run([str(GALSPH), *args, "--help"], capture_output=True, text=True)
        assert result.returncode == 0
        assert "shocktube" in result.stdout
    assert "--t-end" in result.stdout


@pytest.mark.parametrize("change, named", [
    (["--scheme", "foo"], "'foo'"),
    (["--lattice", "hexagonal"], "'hexagonal'"),
    (["--v0", "-1"], "--v0 -1"),
    (["--v0", "nan"], "--v0 nan"),
    (["--resolution", "1"], "--resolution 1"),
    (["--resolution", "8.5"], "'8.5'"),
    (["--t-end", "0"], "--t-end 0"),
    (["--threads", "0"], "--threads 0"),
    (["--epsilon", "2"], "--epsilon 2.0: XSPH epsilon"),  # refused by SPHParameters itself
])
def test_bad_input_exits_2_with_one_line(tmp_path, change, named):
    result = galsph("shocktube", *RUN, *change, "--out", "out/run.nc", cwd=tmp_path)
    assert result.returncode == 2
    lines = result.stderr.splitlines()
    assert len(lines) == 1 and lines[0].startswith("galsph: error:"), result.stderr
    assert named in lines[0]
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize("out", ["run.txt", "file/run.nc"])
def test_bad_output_path(tmp_path, out):
    (tmp_path / "file").touch()
    result = galsph("shocktube", *RUN, "--out", out, cwd=tmp_path)
    assert result.returncode == 2
    assert result.stderr.count("\n") == 1 and out in result.stderr
    assert sorted(p.name for p in tmp_path.iterdir()) == ["file"]


def test_missing_argument_and_bad_yaml_key(tmp_path):
    result = galsph("shocktube", *RUN, cwd=tmp_path)
    assert result.returncode == 2 and "--out" in result.stderr
    (tmp_path / "run.yaml").write_text("scheme: sph\nmach: 2\n")
    result = galsph("shocktube", "--config-yaml", "run.yaml", *RUN, "--out", "a.nc",
                    cwd=tmp_path)
    assert result.returncode == 2 and "'mach'" in result.stderr
    assert not (tmp_path / "a.nc").exists()


def fake_run(calls):
    def run_shocktube(**params):
        calls.append(params)
        return xr.Dataset({"x": ("particle", [0.0, 1.0], {"units": "1", "long_name": "x"})})
    return run_shocktube


def test_yaml_and_command_line_reach_run_shocktube(tmp_path, monkeypatch):
    calls = []
    monkeypatch.setattr("galsph.experiments.shocktube.run_shocktube", fake_run(calls))
    (tmp_path / "run.yaml").write_text(
        "scheme: axsph\nlattice: offset\neos: adiabatic\nv0: 5\nresolution: 8\nt_end: 0.8\n"
        "epsilon: 0.3\nsource_factor: 4\nalpha_init: 1\nprogress: true\n")
    out = tmp_path / "sub" / "run.nc"
    status = cli.main(["shocktube", "--config-yaml", str(tmp_path / "run.yaml"), "--v0", "2",
                       "--no-progress", "--checkpoint-dir", str(tmp_path / "ck"),
                       "--out", str(out)])
    assert status == 0
    assert calls == [dict(scheme="axsph", lattice="offset", eos="adiabatic", v0=2.0,
                          resolution=8, t_end=0.8, alpha=None, beta=None, epsilon=0.3,
                          source_factor=4.0, alpha_init=1.0, alpha_star=None, integrator=None,
                          timestepping=None, courant=None, threads=None,
                          checkpoint_dir=str(tmp_path / "ck"), checkpoint_every=600.0,
                          progress=False)]
    with xr.open_dataset(out) as ds:
        assert ds["x"].values.tolist() == [0.0, 1.0]


def test_simulation_error_exits_1_and_writes_nothing(tmp_path, monkeypatch, capsys):
    def run_shocktube(**params):
        raise SimulationError("t=0.1: particle 7 has a non-finite density")
    monkeypatch.setattr("galsph.experiments.shocktube.run_shocktube", run_shocktube)
    status = cli.main(["shocktube", *RUN, "--out", str(tmp_path / "run.nc")])
    assert status == 1
    assert capsys.readouterr().err == ("galsph: simulation failed: "
                                       "t=0.1: particle 7 has a non-finite density\n")
    assert list(tmp_path.iterdir()) == []
