"""The command lines' shared pieces (galsph.commandline): the SPH options of `galsph shocktube`
and `galsph disk` are generated from SPHParameters, typed by its fields, refused by its own
checks, and reach a disk run from the command line and from the workflow's config."""
import dataclasses
import subprocess
import sys

import pytest
import yaml

from galsph import cli
from galsph.commandline import Parser, add_parameter_options, check_parameters, parameter_help
from galsph.experiments.disk_ics import make_disk_ics
from galsph.experiments.settle import run_settle
from galsph.io import read_dataset, write_dataset
from galsph.sph.parameters import SPHParameters
from snakemake_runs import REPO, snakemake

OPTIONS = ["alpha", "beta", "min_neighbours", "integrator", "wake_up"]


def test_every_sph_parameter_is_documented():
    """Each field's help comes from SPHParameters' docstring, so each field must be there."""
    texts = parameter_help(SPHParameters)
    assert set(texts) == {f.name for f in dataclasses.fields(SPHParameters)}
    assert texts["integrator"] == "rk2 (thesis, midpoint) | leapfrog (kick-drift-kick)"


def test_the_command_line_reads_the_parameters_without_loading_the_engine():
    """`galsph --help` builds every option, SPHParameters' included, without numba."""
    code = ("import sys, galsph.cli; "
            "print(sorted(m for m in ('numba', 'galsph.sph.integrator') if m in sys.modules))")
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert done.returncode == 0 and done.stdout.strip() == "[]", done.stdout + done.stderr


def test_generated_options_are_typed_and_unset_options_are_none():
    parser = Parser(prog="test")
    add_parameter_options(parser, SPHParameters, OPTIONS)
    assert all(getattr(parser.parse_args([]), name) is None for name in OPTIONS)
    args = parser.parse_args(["--alpha", "2", "--min-neighbours", "40", "--integrator",
                              "leapfrog", "--no-wake-up"])
    assert (args.alpha, args.min_neighbours, args.integrator, args.wake_up) == \
        (2.0, 40, "leapfrog", False)
    assert isinstance(args.alpha, float) and isinstance(args.min_neighbours, int)
    for bad in (["--integrator", "euler"], ["--min-neighbours", "2.5"]):
        with pytest.raises(SystemExit):
            parser.parse_args(bad)


def test_the_dataclass_refuses_a_value_naming_the_option(capsys):
    parser = Parser(prog="test")
    add_parameter_options(parser, SPHParameters, OPTIONS)
    args = parser.parse_args(["--beta", "3", "--integrator", "rk2"])
    assert check_parameters(parser, SPHParameters, args, OPTIONS) == {"beta": 3.0,
                                                                      "integrator": "rk2"}
    for argv, line in ((["--beta", "-1"], "--beta -1.0: must be >= 0"),
                       (["--alpha", "inf"], "--alpha inf: must be a finite number")):
        with pytest.raises(SystemExit) as exit_:
            check_parameters(parser, SPHParameters, parser.parse_args(argv), OPTIONS)
        assert exit_.value.code == 2
        assert capsys.readouterr().err == f"galsph: error: {line}\n"


def test_disk_options_reach_the_run(tmp_path):
    """galsph disk --beta 3 --min-neighbours 40 --no-wake-up: the snapshots' run configuration
    records them, and what was not given keeps galsph disk's defaults."""
    ics = tmp_path / "ics.nc"
    write_dataset(make_disk_ics(run_settle(60, t_settle=10.0), temperature=50.0), ics)
    assert cli.main(["disk", "--ics", str(ics), "--temperature", "50", "--t-end", "1",
                     "--snapshot-every", "1", "--out-dir", str(tmp_path / "run"), "--beta", "3",
                     "--min-neighbours", "40", "--no-wake-up", "--threads", "1",
                     "--no-progress"]) == 0
    snapshot = read_dataset(sorted((tmp_path / "run").glob("snapshot_*.nc"))[-1])
    sph = yaml.safe_load(snapshot.attrs["config"])["sph"]
    assert (sph["beta"], sph["min_neighbours"], sph["wake_up"]) == (3.0, 40, False)
    assert (sph["integrator"], sph["signal_speed"], sph["alpha"]) == ("leapfrog", "phantom", 1.0)


def test_the_workflow_passes_a_runs_sph_options(tmp_path):
    """config disk.runs[].sph becomes the options of that run's galsph disk command."""
    config = yaml.safe_load((REPO / "config" / "smoke.yaml").read_text())
    config["disk"]["runs"][0]["sph"] = {"alpha": 2, "courant": 0.2, "wake_up": False}
    configfile = tmp_path / "sph.yaml"
    configfile.write_text(yaml.safe_dump(config))
    result = snakemake(tmp_path / "work", configfile, "-n", "-p", timeout=120)
    assert result.returncode == 0, result.stderr
    name = config["disk"]["runs"][0]["name"]
    commands = [line for line in result.stdout.splitlines()
                if "galsph disk " in line and f"--out-dir results/disk/{name} " in line]
    assert len(commands) == 1 and "--alpha 2 --courant 0.2 --no-wake-up" in commands[0]
