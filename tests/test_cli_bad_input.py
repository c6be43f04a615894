"""Every `galsph` subcommand checks its input files, its outputs and its numbers before it
computes (issue 19): bad input gives one line on stderr starting `galsph: error:`, exit status 2,
and nothing written.

The table runs the installed console script in a subprocess, one row per (subcommand, class of
bad input): a missing file, a corrupt one (text, a truncated netCDF), one of the wrong kind, an
output that cannot be written (under a regular file, under a read-only folder) and numbers out of
range. The sweep below it tries nan and inf for every float option of every subcommand, found
from the parser itself, in-process (it is fast there), so that a new option cannot escape it.
"""
import argparse
import os
import shutil
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import pytest

from galsph import cli
from galsph.chem.synthetic import write_synthetic_run
from galsph.experiments.disk_ics import make_disk_ics
from galsph.experiments.h2 import post_process
from galsph.experiments.settle import run_settle
from galsph.experiments.shocktube import run_shocktube_history
from galsph.io import write_dataset

GALSPH = Path(sys.executable).parent / "galsph"
ROOT = os.geteuid() == 0  # root writes under a read-only folder anyway
SHOCK = ["--scheme", "sph", "--lattice", "unaligned", "--eos", "isothermal", "--v0", "1",
         "--resolution", "4", "--t-end", "0.2"]


@pytest.fixture(scope="module")
def files(tmp_path_factory):
    """Small inputs of every kind, made by the project's own stage functions."""
    d = tmp_path_factory.mktemp("inputs")
    snap, hist = run_shocktube_history("sph", "unaligned", "isothermal", 1.0, 4, 0.2, samples=5)
    write_dataset(snap, d / "shock.nc")
    write_dataset(hist, d / "history.nc")
    settled = run_settle(60, t_settle=10.0)
    write_dataset(settled, d / "settled.nc")
    write_dataset(make_disk_ics(settled, temperature=50.0), d / "ics.nc")
    write_synthetic_run(d / "run", n=200, t_end=10.0, every=10.0)
    write_dataset(post_process(d / "run"), d / "h2.nc")
    (d / "text.nc").write_text("this is not netCDF\n")
    data = (d / "ics.nc").read_bytes()
    (d / "truncated.nc").write_bytes(data[: len(data) // 2])
    # folders of the wrong kind or with a corrupt file
    for name, first in (("ch3_wrong", "shock.nc"), ("ch3_corrupt", "text.nc")):
        (d / name).mkdir()
        shutil.copy(d / first, d / name / "t0.000.nc")
        shutil.copy(d / "shock.nc", d / name / "t0.050.nc")
    (d / "disk_wrong").mkdir()
    shutil.copy(d / "h2.nc", d / "disk_wrong" / "snapshot_0000.00Myr.nc")
    (d / "disk_corrupt").mkdir()
    shutil.copy(d / "run" / "snapshot_0000.00Myr.nc", d / "disk_corrupt")
    shutil.copy(d / "text.nc", d / "disk_corrupt" / "snapshot_0010.00Myr.nc")
    return d


def listing(folder):
    return sorted(str(p.relative_to(folder)) for p in folder.rglob("*"))


@pytest.fixture(scope="module")
def inputs(files):
    """What the inputs' folder holds before any command runs."""
    return listing(files)


def expand(args, files):
    return [a.format(f=files) if isinstance(a, str) else str(a) for a in args]


# (id, arguments ({f} is the folder of the inputs), fragments the one line must hold)
TABLE = [
    # shocktube: no input file but --config-yaml
    ("shocktube-yaml-missing", ["shocktube", "--config-yaml", "{f}/none.yaml", *SHOCK,
                                "--out", "run.nc"], ["--config-yaml", "none.yaml"]),
    ("shocktube-yaml-corrupt", ["shocktube", "--config-yaml", "{f}/text.nc", *SHOCK,
                                "--out", "run.nc"], ["--config-yaml", "mapping"]),
    ("shocktube-out-under-file", ["shocktube", *SHOCK, "--out", "afile/run.nc"],
     ["--out", "is not a folder"]),
    ("shocktube-out-read-only", ["shocktube", *SHOCK, "--out", "ro/run.nc"],
     ["--out", "cannot create files"]),
    ("shocktube-out-sysfs", ["shocktube", *SHOCK, "--out", "/sys/galsph/run.nc"],
     ["--out", "cannot create files under /sys"]),
    ("shocktube-history-read-only", ["shocktube", *SHOCK, "--out", "run.nc", "--history",
                                     "ro/h.nc"], ["--history", "cannot create files"]),
    ("shocktube-checkpoint-under-file", ["shocktube", *SHOCK, "--out", "run.nc",
                                         "--checkpoint-dir", "afile/ck"],
     ["--checkpoint-dir", "is not a folder"]),
    # disk
    ("disk-ics-missing", ["disk", "--ics", "{f}/none.nc", "--temperature", "50", "--t-end", "10",
                          "--out-dir", "d"], ["--ics", "no such file", "none.nc"]),
    ("disk-ics-text", ["disk", "--ics", "{f}/text.nc", "--temperature", "50", "--t-end", "10",
                       "--out-dir", "d"], ["--ics", "not a readable netCDF"]),
    ("disk-ics-truncated", ["disk", "--ics", "{f}/truncated.nc", "--temperature", "50",
                            "--t-end", "10", "--out-dir", "d"], ["--ics", "not a readable"]),
    ("disk-ics-shocktube", ["disk", "--ics", "{f}/shock.nc", "--temperature", "50", "--t-end",
                            "10", "--out-dir", "d"],
     ["--ics", "not disk initial conditions", "'potential'", "a shock-tube result"]),
    ("disk-ics-settled", ["disk", "--ics", "{f}/settled.nc", "--temperature", "50", "--t-end",
                          "10", "--out-dir", "d"],
     ["--ics", "variable 'mass'", "a settled test-particle disk"]),
    ("disk-two-phase-single", ["disk", "--ics", "{f}/ics.nc", "--two-phase", "--t-end", "10",
                               "--out-dir", "d"], ["--two-phase", "single temperature"]),
    ("disk-out-under-file", ["disk", "--ics", "{f}/ics.nc", "--temperature", "50", "--t-end",
                             "10", "--out-dir", "afile/d"], ["--out-dir", "is not a folder"]),
    ("disk-out-sysfs", ["disk", "--ics", "{f}/ics.nc", "--temperature", "50", "--t-end", "10",
                        "--out-dir", "/sys/galsph/d"], ["--out-dir", "cannot create files"]),
    ("disk-out-read-only", ["disk", "--ics", "{f}/ics.nc", "--temperature", "50", "--t-end",
                            "10", "--out-dir", "ro/d"], ["--out-dir", "cannot create files"]),
    ("disk-gravity-theta", ["disk", "--ics", "{f}/ics.nc", "--temperature", "50", "--t-end",
                            "10", "--out-dir", "d", "--self-gravity", "--gravity-theta", "1.6"],
     ["--gravity-theta 1.6", "(0, 1.5]"]),
    ("disk-gravity-theta-alone", ["disk", "--ics", "{f}/ics.nc", "--temperature", "50",
                                  "--t-end", "10", "--out-dir", "d", "--gravity-theta", "0.5"],
     ["--gravity-theta needs --self-gravity"]),
    ("disk-sinks-without-gravity", ["disk", "--ics", "{f}/ics.nc", "--temperature", "50",
                                    "--t-end", "10", "--out-dir", "d", "--sink-density", "30",
                                    "--sink-radius", "50"],
     ["--sink-density needs --self-gravity"]),
    ("disk-sinks-without-radius", ["disk", "--ics", "{f}/ics.nc", "--temperature", "50",
                                   "--t-end", "10", "--out-dir", "d", "--self-gravity",
                                   "--sink-density", "30"], ["go together"]),
    ("disk-sinks-below-mean", ["disk", "--ics", "{f}/ics.nc", "--temperature", "50", "--t-end",
                               "10", "--out-dir", "d", "--self-gravity", "--sink-density",
                               "1e-9", "--sink-radius", "50"], ["not above the gas's mean"]),
    ("disk-mass-negative", ["disk", "--ics", "{f}/ics.nc", "--temperature", "50", "--t-end",
                            "10", "--out-dir", "d", "--disk-mass", "-1"],
     ["--disk-mass -1", "> 0"]),
    # chapter2
    ("chapter2-history-text", ["chapter2", "table2_1", "--out", "t.csv", "--histories",
                               "{f}/text.nc"], ["--histories", "not a readable netCDF"]),
    ("chapter2-snapshot-as-history", ["chapter2", "table2_1", "--out", "t.csv", "--histories",
                                      "{f}/shock.nc"],
     ["--histories", "not a shock-tube history", "'alpha_max'", "a shock-tube result"]),
    ("chapter2-ics-as-snapshot", ["chapter2", "fig2_8", "--out", "f.png", "--snapshots",
                                  "{f}/ics.nc"],
     ["--snapshots", "not a shock-tube snapshot", "'scheme'", "disk initial conditions"]),
    ("chapter2-out-read-only", ["chapter2", "table2_1", "--out", "ro/t.csv", "--histories",
                                "{f}/history.nc"], ["--out", "cannot create files"]),
    # settle and ics
    ("settle-out-under-file", ["settle", "--n", "10", "--out", "afile/s.nc"],
     ["--out", "is not a folder"]),
    ("ics-settled-missing", ["ics", "--settled", "{f}/none.nc", "--temperature", "50", "--out",
                             "i.nc"], ["--settled", "no such file"]),
    ("ics-settled-truncated", ["ics", "--settled", "{f}/truncated.nc", "--temperature", "50",
                               "--out", "i.nc"], ["--settled", "not a readable netCDF"]),
    ("ics-settled-is-ics", ["ics", "--settled", "{f}/ics.nc", "--temperature", "50", "--out",
                            "i.nc"],
     ["--settled", "not written by the settle stage", "disk initial conditions"]),
    ("ics-out-read-only", ["ics", "--settled", "{f}/settled.nc", "--temperature", "50",
                           "--out", "ro/i.nc"], ["--out", "cannot create files"]),
    # ch3-run, dispersion, mass-loading
    ("ch3-out-under-file", ["ch3-run", "--scene", "sp-uniform", "--n", "1000", "--out-dir",
                            "afile/run"], ["--out-dir", "is not a folder"]),
    ("dispersion-corrupt", ["dispersion", "--run-dir", "{f}/ch3_corrupt", "--out", "d.csv"],
     ["--run-dir", "t0.000.nc", "not a readable netCDF"]),
    ("dispersion-wrong-kind", ["dispersion", "--run-dir", "{f}/ch3_wrong", "--out", "d.csv"],
     ["--run-dir", "not a Chapter 3 snapshot", "'scene'", "a shock-tube result"]),
    ("dispersion-out-read-only", ["dispersion", "--run-dir", "{f}/ch3_wrong", "--out",
                                  "ro/d.csv"], ["--out", "cannot create files"]),
    ("mass-loading-out-under-file", ["mass-loading", "--distribution", "clumps0.1", "--n",
                                     "1000", "--out", "afile/m.csv"],
     ["--out", "is not a folder"]),
    # h2 and h2-parcel
    ("h2-run-dir-missing", ["h2", "--run-dir", "{f}/none", "--out", "h.nc"],
     ["--run-dir", "no such folder"]),
    ("h2-run-dir-is-a-file", ["h2", "--run-dir", "{f}/h2.nc", "--out", "h.nc"],
     ["--run-dir", "is not a folder"]),
    ("dispersion-run-dir-missing", ["dispersion", "--run-dir", "{f}/none", "--out", "d.csv"],
     ["--run-dir", "no such folder"]),
    ("h2-snapshot-corrupt", ["h2", "--run-dir", "{f}/disk_corrupt", "--out", "h.nc"],
     ["--run-dir", "snapshot_0010.00Myr.nc", "not a readable netCDF"]),
    ("h2-snapshot-wrong-kind", ["h2", "--run-dir", "{f}/disk_wrong", "--out", "h.nc"],
     ["--run-dir", "not a disk snapshot", "lacks x", "an H2 post-processing result"]),
    ("h2-out-read-only", ["h2", "--run-dir", "{f}/run", "--out", "ro/h.nc"],
     ["--out", "cannot create files"]),
    ("h2-parcel-out-under-file", ["h2-parcel", "--n-p", "100", "--temperature", "20",
                                  "--t-end", "1", "--column", "shock", "--out", "afile/p.nc"],
     ["--out", "is not a folder"]),
    ("disk-stellar-disk-missing", ["disk", "--ics", "{f}/ics.nc", "--temperature", "50",
                                   "--t-end", "10", "--out-dir", "d", "--stellar-disk",
                                   "{f}/none"],
     ["stellar disk:", "needs at least two stellar-disk snapshots"]),
    # clumps
    ("clumps-h2-missing", ["clumps", "--h2", "{f}/none.nc", "--time", "10", "--method", "cf1",
                           "--out", "c.nc"], ["--h2", "no such file"]),
    ("clumps-h2-text", ["clumps", "--h2", "{f}/text.nc", "--time", "10", "--method", "cf1",
                        "--out", "c.nc"], ["--h2", "not a readable netCDF"]),
    ("clumps-h2-is-ics", ["clumps", "--h2", "{f}/ics.nc", "--time", "10", "--method", "cf1",
                          "--out", "c.nc"],
     ["--h2", "not an H2 post-processing result", "'h2_fraction'", "disk initial conditions"]),
    ("clumps-snapshot-missing", ["clumps", "--h2", "{f}/h2.nc", "--time", "10", "--method",
                                 "cf1", "--snapshot", "{f}/none.nc", "--out", "c.nc"],
     ["--snapshot", "no such file"]),
    ("clumps-snapshot-is-h2", ["clumps", "--h2", "{f}/h2.nc", "--time", "10", "--method", "cf1",
                               "--snapshot", "{f}/h2.nc", "--out", "c.nc"],
     ["--snapshot", "not a disk snapshot", "'x'", "an H2 post-processing result"]),
    ("clumps-snapshot-is-shocktube", ["clumps", "--h2", "{f}/h2.nc", "--time", "10", "--method",
                                      "cf1", "--snapshot", "{f}/shock.nc", "--out", "c.nc"],
     ["--snapshot", "not a disk snapshot", "it is a shock-tube result"]),
    ("clumps-out-is-input", ["clumps", "--h2", "{f}/h2.nc", "--time", "10", "--method", "cf1",
                             "--snapshot", "{f}/run/snapshot_0010.00Myr.nc", "--out",
                             "{f}/h2.nc"], ["--out", "would overwrite the --h2 input"]),
    ("clumps-out-read-only", ["clumps", "--h2", "{f}/h2.nc", "--time", "10", "--method", "cf1",
                              "--snapshot", "{f}/run/snapshot_0010.00Myr.nc", "--out",
                              "ro/c.nc"], ["--out", "cannot create files"]),
]


def read_only_case(args):
    return any(a.startswith("ro/") for a in args)


def skipped(args):
    """Why a row cannot run here, or None: root writes under a read-only folder anyway; sysfs
    (where not even root can create a file) is Linux's."""
    if ROOT and read_only_case(args):
        return "root can write under a read-only folder"
    if any(a.startswith("/sys/") for a in args) and not Path("/sys/kernel").is_dir():
        return "no sysfs here"
    return None


@pytest.fixture(scope="module")
def table_runs(request, files, inputs, tmp_path_factory):
    """Each selected row of TABLE run in its own folder, which holds a regular file `afile` and
    a read-only folder `ro`: {id: (result, folder listing before, after)}. Two at a time: each
    command spends most of its second starting up."""
    base = tmp_path_factory.mktemp("work")
    selected = {item.callspec.id for item in request.session.items
                if getattr(item, "originalname", "") == TABLE_TEST}

    def run(row):
        name, args, _ = row
        work = base / name
        work.mkdir()
        (work / "afile").write_text("a regular file\n")
        (work / "ro").mkdir()
        (work / "ro").chmod(0o500)
        before = listing(work)
        try:
            result = subprocess.run([str(GALSPH), *expand(args, files)], cwd=work,
                                    capture_output=True, text=True, timeout=120)
        finally:
            after = listing(work)
            (work / "ro").chmod(0o700)
        return name, (result, before, after)

    rows = [row for row in TABLE
            if row[0] in selected and not skipped(row[1])]
    with ThreadPoolExecutor(2) as pool:
        return dict(pool.map(run, rows))


TABLE_TEST = "test_bad_input_one_line_exit_2_nothing_written"


@pytest.mark.parametrize("args, fragments", [row[1:] for row in TABLE],
                         ids=[row[0] for row in TABLE])
def test_bad_input_one_line_exit_2_nothing_written(request, files, inputs, args, fragments):
    if skipped(args):
        pytest.skip(skipped(args))
    result, before, after = request.getfixturevalue("table_runs")[request.node.callspec.id]
    assert result.returncode == 2, result.stderr
    lines = result.stderr.splitlines()
    assert len(lines) == 1 and lines[0].startswith("galsph: error:"), result.stderr
    for fragment in fragments:
        assert fragment in lines[0], lines[0]
    assert after == before
    assert listing(files) == inputs  # nor into the folders of its inputs


# --- every float option of every subcommand refuses nan and inf --------------------------------

def base_arguments(files):
    """A command line per subcommand that passes its checks of numbers."""
    f = files
    return {
        "shocktube": [*SHOCK, "--out", "run.nc"],
        "disk": ["--ics", f / "ics.nc", "--temperature", "50", "--t-end", "10",
                 "--out-dir", "d"],
        "chapter2": ["ch2_courant", "--out", "f.png"],
        "settle": ["--n", "10", "--out", "s.nc"],
        "ics": ["--settled", f / "settled.nc", "--temperature", "50", "--out", "i.nc"],
        "ch3-run": ["--scene", "sp-uniform", "--n", "1000", "--out-dir", "run"],
        "dispersion": ["--run-dir", f / "ch3_wrong", "--out", "d.csv"],
        "mass-loading": ["--distribution", "clumps0.1", "--n", "1000", "--out", "m.csv"],
        "h2": ["--run-dir", f / "run", "--out", "h.nc"],
        "h2-parcel": ["--n-p", "100", "--temperature", "20", "--t-end", "1", "--column",
                      "shock", "--out", "p.nc"],
        "clumps": ["--h2", f / "h2.nc", "--time", "10", "--method", "cf1", "--out", "c.nc"],
        "export": [f / "run", "--format", "gadget-hdf5", "--out", "e.hdf5"],
        "zoom": ["--run-dir", f / "run", "--time", "10", "--start", "0", "--centre", "7", "0",
                 "--size", "1", "--factor", "4", "--out-dir", "z"],
        "stellar-disk": ["--n", "1000", "--t-end", "10", "--out-dir", "s"],
    }


def numeric_options(kind):
    """(subcommand, flag, nargs) of every option whose type is `kind` (without choices)."""
    found = []
    parser = cli.build_parser()
    sub = next(a for a in parser._actions if isinstance(a, argparse._SubParsersAction))
    for name, p in sub.choices.items():
        for action in p._actions:
            if action.type is kind and action.option_strings and not action.choices:
                found.append((name, action.option_strings[0], action.nargs))
    return found


FLOATS = numeric_options(float)
INTS = numeric_options(int)


def test_the_sweep_sees_every_subcommand():
    assert {name for name, _, _ in FLOATS} >= {"shocktube", "disk", "chapter2", "settle", "ics",
                                              "ch3-run", "dispersion", "mass-loading", "h2",
                                              "h2-parcel", "clumps", "export", "zoom",
                                              "stellar-disk"}
    assert len(FLOATS) > 50 and len(INTS) > 20


@pytest.mark.parametrize("value", ["nan", "inf"])
@pytest.mark.parametrize("command, flag, nargs", FLOATS,
                         ids=[f"{c}{f}" for c, f, _ in FLOATS])
def test_every_float_option_refuses_non_finite(files, tmp_path, monkeypatch, capsys, command,
                                               flag, nargs, value):
    monkeypatch.chdir(tmp_path)
    count = nargs if isinstance(nargs, int) else 1
    values = [value, *["1"] * (count - 1)] if flag != "--extent" else [value, "1", "0", "1"]
    argv = [command, *map(str, base_arguments(files)[command]), flag, *values]
    with pytest.raises(SystemExit) as exit_:
        cli.main(argv)
    err = capsys.readouterr().err
    assert exit_.value.code == 2, err
    assert err.count("\n") == 1 and err.startswith("galsph: error:"), err
    assert flag in err and value in err, err
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize("command, flag, nargs", INTS, ids=[f"{c}{f}" for c, f, _ in INTS])
def test_every_integer_option_refuses_negative(files, tmp_path, monkeypatch, capsys, command,
                                               flag, nargs):
    """No count, seed or thread number of galsph can be negative."""
    monkeypatch.chdir(tmp_path)
    argv = [command, *map(str, base_arguments(files)[command]), flag, "-5"]
    with pytest.raises(SystemExit) as exit_:
        cli.main(argv)
    err = capsys.readouterr().err
    assert exit_.value.code == 2, err
    assert err.count("\n") == 1 and f"{flag} -5" in err, err
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize("command, change, named", [
    ("shocktube", ["--epsilon", "1.5"], "--epsilon 1.5: XSPH epsilon must lie in [0, 1]"),
    ("disk", ["--beta", "-1"], "--beta -1.0: must be >= 0"),
    ("disk", ["--force-factor", "0"], "--force-factor 0.0: must be > 0"),
    ("disk", ["--limiter-levels", "0"], "--limiter-levels 0: must be >= 1"),
    ("shocktube", ["--epsilon", "-0.5"], "--epsilon -0.5"),
    ("disk", ["--t-end", "15"], "--t-end 15: must be a whole number of --snapshot-every 10"),
    ("disk", ["--temperature", "-10"], "--temperature -10"),
    ("settle", ["--t-settle", "10", "--spiral-ramp", "20"], "spiral_ramp=20"),
    ("ch3-run", ["--times", "0.07"], "--times 0.07: must be a multiple of 0.05"),
    ("dispersion", ["--times", "-1"], "--times -1"),
    ("mass-loading", ["--cell", "-1"], "--cell -1"),
    ("h2", ["--scale-height-fraction", "1"], "--scale-height-fraction 1"),
    ("h2-parcel", ["--temperature", "-20"], "--temperature -20"),
    ("clumps", ["--threshold", "-1"], "--threshold -1"),
    ("shocktube", ["--courant", "0"], "--courant 0"),
    ("shocktube", ["--min-neighbours", "-1"], "--min-neighbours -1"),
    ("shocktube", ["--alpha", "-1"], "--alpha -1"),
    ("shocktube", ["--history", "h.nc", "--history-samples", "0"], "--history-samples 0"),
    ("disk", ["--snapshot-every", "0"], "--snapshot-every 0"),
    ("disk", ["--threads", "0"], "--threads 0"),
    ("settle", ["--dt", "-1"], "--dt -1"),
    ("ics", ["--warm-temperature", "0", "--seed", "1"], "--warm-temperature 0"),
    ("ch3-run", ["--settle-segments", "0"], "--settle-segments 0"),
    ("ch3-run", ["--checkpoint-every", "0"], "--checkpoint-every 0"),
    ("dispersion", ["--n-sizes", "1"], "--n-sizes 1"),
    ("dispersion", ["--size-max", "0.001"], "--size-max 0.001"),
    ("mass-loading", ["--seeds", "0"], "--seeds 0"),
    ("h2", ["--scale-height-min-particles", "0"], "--scale-height-min-particles 0"),
    ("h2", ["--scale-height-cell", "-0.1"], "--scale-height-cell -0.1"),
    ("h2", ["--substeps", "0"], "--substeps 0"),
    ("h2-parcel", ["--step", "0"], "--step 0"),
    ("h2-parcel", ["--zeta-diss0", "0"], "--zeta-diss0 0"),
    ("clumps", ["--cell-pc", "0"], "--cell-pc 0"),
    ("chapter2", ["--resolution", "1"], "--resolution 1"),
    ("stellar-disk", ["--q-toomre", "0"], "--q-toomre 0.0: must be a positive finite number"),
    ("stellar-disk", ["--disk-mass", "3e11"], "--disk-mass 300000000000.0: the stars alone "
                                              "pull harder at 8 kpc"),
    ("stellar-disk", ["--theta", "2"], "--theta 2: must lie in (0, 1.5]"),
    ("stellar-disk", ["--dt", "0.3"], "snapshot_every=5.0 Myr is not a whole number of steps"),
    ("stellar-disk", ["--n", "50"], "--n 50: must be an integer >= 100"),
    ("stellar-disk", ["--t-end", "12"], "t_end=12.0 Myr is not a whole number of snapshot "
                                        "intervals"),
])
def test_numbers_out_of_range(files, tmp_path, monkeypatch, capsys, command, change, named):
    monkeypatch.chdir(tmp_path)
    with pytest.raises(SystemExit) as exit_:
        cli.main([command, *map(str, base_arguments(files)[command]), *change])
    err = capsys.readouterr().err
    assert exit_.value.code == 2, err
    assert err.count("\n") == 1 and named in err, err
    assert list(tmp_path.iterdir()) == []
