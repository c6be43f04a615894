"""Every figure and report command refuses bad input before it computes: one line on stderr
(`galsph: error: ...`) naming the bad option, file or missing variable, exit status 2, and
nothing written.

The table of cases runs through each command's main() in this process (fast), and its first
case per command again as the workflow's rules run it, `python -m galsph.plots.<name> ...` (or
`python -m galsph.report`) in a subprocess. The bad inputs are tiny and made once for the
module: a file that does not exist, a text file named .nc, a truncated netCDF file, a dataset
of the wrong kind (a cloud catalogue or a Chapter 3 snapshot where a disk snapshot is wanted, a
disk snapshot where an H2 result or a catalogue is wanted), CSV tables that are not CSV or lack
columns; outputs under a read-only folder (under /sys when the suite runs as root) or under an
existing regular file; and non-finite or out-of-range numbers.
"""
import importlib
import os
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np
import pytest
import xarray as xr

from galsph.io import write_dataset

PYTHON = sys.executable
N = 8  # particles of the tiny datasets


def _particles(ds_vars, experiment, **attrs):
    ds = xr.Dataset({k: ("particle", v) for k, v in ds_vars.items()},
                    coords={"particle": np.arange(N)})
    ds.attrs.update(experiment=experiment, **attrs)
    return ds


def _disk():
    rng = np.random.default_rng(1)
    names = ("x", "y", "z", "vx", "vy", "vz", "mass", "rho", "h", "temperature")
    return _particles({k: rng.random(N) for k in names}, "disk", time=100.0,
                      time_units="Myr", config="potential: {}\n")  # as galsph disk writes it


def _catalogue():
    ds = xr.Dataset({"mass_h2": ("clump", [1e4, 2e4]), "n_particles": ("clump", [40, 50]),
                     "arm": ("clump", [1, 0]), "x_centre": ("clump", [0.1, 0.2]),
                     "y_centre": ("clump", [0.3, 0.4]),
                     "member_clump": ("particle", np.zeros(N, dtype=int))},
                    coords={"clump": [1, 2], "particle": np.arange(N)})
    ds.attrs.update(experiment="clumps", method="cf1", time_myr=100.0, run="T50")
    return ds


def _h2():
    ds = xr.Dataset({"h2_fraction": (("time", "particle"), np.zeros((2, N))),
                     "h2_mass_fraction": ("time", [0.0, 0.0]),
                     "disk_mass_factor": ((), 1.0), "photodissociation_factor": ((), 1.0)},
                    coords={"time": [0.0, 100.0], "particle": np.arange(N)})
    ds.attrs.update(experiment="h2")
    return ds


@pytest.fixture(scope="module")
def bad(tmp_path_factory):
    """Paths of the bad inputs, by name."""
    d = tmp_path_factory.mktemp("bad")
    p = {"dir": d, "missing": d / "missing.nc", "missing_csv": d / "missing.csv"}
    p["text_nc"] = d / "text.nc"
    p["text_nc"].write_text("this is a text file, not netCDF\n")
    write_dataset(_disk(), d / "disk.nc")
    p["disk"] = d / "disk.nc"
    chapter3 = _disk()  # a snapshot's variables, but of a Chapter 3 run
    chapter3.attrs["experiment"] = "chapter3"
    write_dataset(chapter3, d / "chapter3.nc")
    p["chapter3"] = d / "chapter3.nc"
    unplaced = _disk()  # a disk snapshot that does not say which potential it ran in
    del unplaced.attrs["config"]
    write_dataset(unplaced, d / "unplaced.nc")
    p["unplaced"] = d / "unplaced.nc"
    write_dataset(_catalogue(), d / "catalogue.nc")
    p["catalogue"] = d / "catalogue.nc"
    write_dataset(_h2(), d / "h2.nc")
    p["h2"] = d / "h2.nc"
    whole = p["disk"].read_bytes()
    p["trunc"] = d / "truncated.nc"
    p["trunc"].write_bytes(whole[:len(whole) // 3])
    p["binary_csv"] = d / "binary.csv"
    p["binary_csv"].write_bytes(b"\xff\xfe\x00\x81\x82 not text\n\x00\x00")
    p["empty_csv"] = d / "empty.csv"
    p["empty_csv"].write_text("")
    p["other_csv"] = d / "other.csv"
    p["other_csv"].write_text("a,b\n1,2\n")
    p["afile"] = d / "afile"
    p["afile"].write_text("a regular file\n")
    # Chapter 3 runs are folders of snapshots t0.000.nc ...: one holding a catalogue
    p["wrong_run"] = d / "wrong-run"
    p["wrong_run"].mkdir()
    write_dataset(_catalogue(), p["wrong_run"] / "t0.000.nc")
    p["empty_run"] = d / "empty-run"
    p["empty_run"].mkdir()
    # a folder no file can be created in: read-only to us, or (root writes anywhere) one
    # under /sys where the suite runs as root, as in containers
    ro = d / "read-only"
    ro.mkdir()
    ro.chmod(0o500)
    p["ro"] = ro if os.geteuid() != 0 else Path("/sys/galsph-test-out")
    p["manifest_bad"] = d / "figures.yaml"
    p["manifest_bad"].write_text("figures: [unclosed\n")
    p["manifest_csv"] = d / "corrupt-table.yaml"  # an entry whose built table is not CSV
    p["manifest_csv"].write_text("figures:\n  - {id: fig4_3, output: binary.csv}\n")
    yield p
    ro.chmod(0o700)


# (id, module, arguments, words the one line must hold); {name} is a path of `bad`, {out} a
# fresh empty folder for the outputs
CASES = [
    # --- Chapter 3
    ("ch3-runs-missing", "ch3", "fig3_1 --runs {dir}/no-such-run --out {out}/f.png",
     ["--runs", "no-such-run"]),
    ("ch3-runs-empty", "ch3", "fig3_1 --runs {empty_run} --out {out}/f.png",
     ["--runs", "t0.000.nc"]),
    ("ch3-runs-wrong-kind", "ch3", "table3_1 --runs {wrong_run} --out {out}/t.csv",
     ["--runs", "cloud catalogue"]),
    ("ch3-dispersion-binary", "ch3", "fig3_4 --dispersion {binary_csv} --out {out}/f.png",
     ["--dispersion", "binary.csv"]),
    ("ch3-dispersion-columns", "ch3", "fig3_4 --dispersion {other_csv} --out {out}/f.png",
     ["--dispersion", "other.csv", "sigma"]),
    ("ch3-mass-loading-missing", "ch3",
     "ch3_mass_loading --mass-loading {missing_csv} --out {out}/t.csv",
     ["--mass-loading", "missing.csv"]),
    ("ch3-out-under-file", "ch3", "fig3_12 --out {afile}/f.png", ["--out", "afile"]),
    ("ch3-out-read-only", "ch3", "ch3_fractals --n-seeds 2 --out {ro}/t.csv",
     ["--out", "cannot create files"]),
    ("ch3-out-suffix", "ch3", "fig3_12 --out {out}/f.csv", ["--out", ".png"]),
    ("ch3-fit-max-nan", "ch3", "fig3_4 --fit-max nan --out {out}/f.png", ["--fit-max", "nan"]),
    ("ch3-n-collisions", "ch3", "fig3_16 --n-collisions 0 --out {out}/f.png",
     ["--n-collisions", "0"]),
    ("ch3-n-seeds", "ch3", "ch3_fractals --n-seeds 0 --out {out}/t.csv", ["--n-seeds", "0"]),
    # --- Chapter 4
    ("ch4-spacing-nan", "ch4", "fig4_1 --spacing nan --out {out}/f.png", ["--spacing", "nan"]),
    ("ch4-fig4_1-read-only", "ch4", "fig4_1 --out {ro}/f.png", ["--out", "cannot create files"]),
    ("ch4-potential-under-file", "ch4", "potential_table --out {afile}/t.csv",
     ["--out", "afile"]),
    ("ch4-settled-wrong-kind", "ch4", "fig4_2 --settled {catalogue} --out {out}/f.png",
     ["--settled", "catalogue.nc", "cloud catalogue"]),
    ("ch4-settled-text", "ch4", "fig4_10 --settled {text_nc} --out {out}/f.png",
     ["--settled", "text.nc"]),
    ("ch4-fig4_10-t-end", "ch4", "fig4_10 --settled {disk} --t-end inf --out {out}/f.png",
     ["--t-end", "inf"]),
    ("ch4-snapshot-wrong-kind", "ch4", "fig4_7 --snapshots {catalogue} --out {out}/f.png",
     ["--snapshots", "catalogue.nc", "cloud catalogue"]),
    ("ch4-snapshot-chapter3", "ch4", "fig4_7 --snapshots {chapter3} --out {out}/f.png",
     ["--snapshots", "chapter3.nc", "Chapter 3 snapshot"]),
    ("ch4-snapshot-truncated", "ch4",
     "disk_summary --ring-snapshots {trunc} --spur-snapshots {trunc} --out {out}/t.csv",
     ["--ring-snapshots", "truncated.nc"]),
    ("ch4-threads", "ch4", "fig4_7 --snapshots {disk} --threads 0 --out {out}/f.png",
     ["--threads", "0"]),
    ("ch4-extent-nan", "ch4",
     "fig4_18 --snapshots {disk} {disk} {disk} --extent 0 nan 0 1 --out {out}/f.png",
     ["--extent", "nan"]),
    ("ch4-summary-binary", "ch4", "ch4_comparison --summary {binary_csv} --out {out}/t.csv",
     ["--summary", "binary.csv"]),
    ("ch4-summary-columns", "ch4", "ch4_comparison --summary {other_csv} --out {out}/t.csv",
     ["--summary", "other.csv", "run"]),
    ("ch4-convergence-missing", "ch4",
     "ch4_convergence --snapshots {missing} --out {out}/f.png", ["--snapshots", "missing.nc"]),
    ("ch4-run-threads", "ch4", "ch4_convergence --snapshots {disk} --run-threads 0 "
     "--out {out}/f.png", ["--run-threads", "0"]),
    # --- Chapter 5
    ("ch5-parcel-wrong-kind", "ch5", "fig5_1 --parcels {disk} --out {out}/f.png",
     ["disk.nc", "H2 parcel", "disk snapshot"]),
    ("ch5-h2-wrong-kind", "ch5", "fig5_2 --h2 {catalogue} --snapshots {disk} --out {out}/f.png",
     ["--h2", "catalogue.nc", "cloud catalogue"]),
    ("ch5-snapshot-wrong-kind", "ch5", "fig5_2 --h2 {h2} --snapshots {catalogue} "
     "--out {out}/f.png", ["--snapshots", "catalogue.nc", "cloud catalogue"]),
    ("ch5-runs-text", "ch5", "fig5_4 --runs A={text_nc} --out {out}/f.png",
     ["--runs", "text.nc"]),
    ("ch5-reference", "ch5", "h2_variants --runs A={h2} --reference B --out {out}/f.png",
     ["--reference", "B"]),
    ("ch5-runs-label", "ch5", "fig5_4 --runs {h2} --out {out}/f.png", ["--runs", "LABEL=FILE"]),
    ("ch5-sweep-lacks", "ch5", "fig5_8 --sweep {h2} --out {out}/f.png",
     ["--sweep", "h2.nc", "'h2_mass'", "'gas_mass'"]),
    ("ch5-out-read-only", "ch5", "fig5_4 --runs A={h2} --out {ro}/f.png",
     ["--out", "cannot create files"]),
    ("ch5-out-suffix", "ch5", "h2_summary --runs A={h2} --out {out}/t.png", ["--out", ".csv"]),
    ("ch5-t-max-nan", "ch5", "h2_resolution --runs A={h2} --t-max nan --out {out}/f.png",
     ["--t-max", "nan"]),
    ("ch5-numbers-binary", "ch5",
     "h2_summary --numbers {binary_csv} --runs A={h2} --out {out}/t.csv",
     ["--numbers", "binary.csv"]),
    ("ch5-integration-under-file", "ch5", "h2_integration --out {afile}/f.png",
     ["--out", "afile"]),
    ("ch5-point-inf", "ch5", "fig5_3 --h2 {h2} --snapshots {disk} --point inf 0 "
     "--out {out}/f.png", ["--point", "inf"]),
    # --- Section 6.2 dynamics and H2
    # --- Chapter 7
    ("ch7-fig7_2-not-live", "ch7", "fig7_2 --gas {disk} --stars {disk} --out {out}/f.png",
     ["--gas", "not from a run in a live stellar disk"]),
    ("ch7-modes-stars-missing", "ch7",
     "spiral_modes --gas-run {dir} --stars-run {dir}/no-such-run --out {out}/f.png",
     ["--stars-run", "no-such-run", "no stellar-disk snapshots"]),
    ("ch6-wrong-kind", "ch6",
     "ch6_two_phase --two-phase {catalogue} --single-phase {disk} --out {out}/t.csv",
     ["--two-phase", "catalogue.nc", "cloud catalogue"]),
    ("ch6-out-under-file", "ch6", "fig6_2 --snapshots {disk} --out {afile}/f.png",
     ["--out", "afile"]),
    ("ch6-threads", "ch6", "fig6_2 --snapshots {disk} --threads -1 --out {out}/f.png",
     ["--threads", "-1"]),
    ("ch6-thesis-times-nan", "ch6", "fig6_2 --snapshots {disk} --thesis-times nan "
     "--out {out}/f.png", ["--thesis-times", "nan"]),
    ("ch6-snapshot-text", "ch6", "fig6_2 --snapshots {text_nc} --out {out}/f.png",
     ["--snapshots", "text.nc"]),
    ("ch6_h2-h2-wrong-kind", "ch6_h2", "fig6_4 --h2 {disk} --snapshots {disk} --out {out}/f.png",
     ["--h2", "disk.nc", "disk snapshot"]),
    ("ch6_h2-runs-missing", "ch6_h2", "fig6_6 --runs A={missing} --out {out}/f.png",
     ["--runs", "missing.nc"]),
    ("ch6_h2-out-read-only", "ch6_h2", "fig6_6 --runs A={h2} --out {ro}/f.png",
     ["--out", "cannot create files"]),
    ("ch6_h2-out-under-file", "ch6_h2", "fig6_5 --h2 {h2} --snapshots {disk} "
     "--out {afile}/f.png", ["--out", "afile"]),
    ("ch6_h2-snapshot-truncated", "ch6_h2", "fig6_5 --h2 {h2} --snapshots {trunc} "
     "--out {out}/f.png", ["--snapshots", "truncated.nc", "not a readable netCDF"]),
    # --- rings
    ("disk_rings-wrong-kind", "disk_rings", "--snapshots {catalogue} --out {out}/f.png",
     ["--snapshots", "catalogue.nc", "cloud catalogue"]),
    ("disk_rings-text", "disk_rings", "--snapshots {text_nc} --out {out}/f.png",
     ["--snapshots", "text.nc"]),
    ("disk_rings-read-only", "disk_rings", "--snapshots {disk} --out {ro}/f.png",
     ["--out", "cannot create files"]),
    # --- cloud mass spectra
    ("cloud_spectra-wrong-kind", "cloud_spectra", "fig6_12 --catalogues {disk} --out {out}/f.png",
     ["--catalogues", "disk.nc", "disk snapshot"]),
    ("cloud_spectra-truncated", "cloud_spectra", "slopes --catalogues {trunc} --out {out}/t.csv",
     ["--catalogues", "truncated.nc"]),
    ("cloud_spectra-m-min-nan", "cloud_spectra",
     "fig6_12 --catalogues {catalogue} --m-min nan --out {out}/f.png", ["--m-min", "nan"]),
    # --- l-v diagrams
    ("lv-catalogue-wrong-kind", "lv", "fig5_11 --catalogue {disk} --snapshot {disk} "
     "--out {out}/f.png", ["--catalogue", "disk.nc", "disk snapshot"]),
    ("lv-snapshot-wrong-kind", "lv", "fig5_11 --catalogue {catalogue} --snapshot {catalogue} "
     "--out {out}/f.png", ["--snapshot", "catalogue.nc", "cloud catalogue"]),
    ("lv-snapshot-chapter3", "lv", "fig5_11 --catalogue {catalogue} --snapshot {chapter3} "
     "--out {out}/f.png", ["--snapshot", "chapter3.nc", "Chapter 3 snapshot"]),
    ("lv-no-potential", "lv", "fig5_11 --catalogue {catalogue} --snapshot {unplaced} "
     "--out {out}/f.png", ["--snapshot", "does not record the potential"]),
    ("lv-survey-binary", "lv", "fig5_11 --catalogue {catalogue} --snapshot {disk} "
     "--survey {binary_csv} --out {out}/f.png", ["survey", "binary.csv"]),
    ("lv-wedge-nan", "lv", "fig5_11 --catalogue {catalogue} --snapshot {disk} "
     "--wedge-centre nan --out {out}/f.png", ["--wedge-centre"]),
    ("lv-out-under-file", "lv", "fig5_11 --catalogue {catalogue} --snapshot {disk} "
     "--out {afile}/f.png", ["--out", "afile"]),
    # --- molecular clouds
    ("clouds-wrong-kind", "clouds", "fig6_9 --two-phase {disk} --single {catalogue} "
     "--out {out}/f.png", ["--two-phase", "disk.nc", "disk snapshot"]),
    ("clouds-snapshot-wrong-kind", "clouds", "fig6_11 --catalogue {catalogue} "
     "--snapshot {catalogue} --out {out}/f.png", ["--snapshot", "catalogue.nc",
                                                  "cloud catalogue"]),
    ("clouds-extent-nan", "clouds", "fig6_9 --two-phase {catalogue} --single {catalogue} "
     "--extent 0 nan 0 1 --out {out}/f.png", ["--extent", "nan"]),
    ("clouds-spectra-binary", "clouds", "clumps_summary --catalogues {catalogue} "
     "--spectra {binary_csv} --out {out}/t.csv", ["--spectra", "binary.csv"]),
    ("clouds-read-only", "clouds", "clumps_resolution --catalogues {catalogue} "
     "--out {ro}/t.csv", ["--out", "cannot create files"]),
    # --- the report page
    ("report-manifest-missing", "report", "--manifest {missing_csv} --out {out}/index.html",
     ["--manifest", "missing.csv"]),
    ("report-manifest-not-yaml", "report", "--manifest {manifest_bad} --out {out}/index.html",
     ["--manifest", "figures.yaml", "YAML"]),
    ("report-table-corrupt", "report", "--manifest {manifest_csv} --root {dir} "
     "--out {out}/index.html", ["manifest entry fig4_3", "binary.csv", "not a readable CSV"]),
    ("report-root-file", "report", "--root {afile} --out {out}/index.html", ["--root", "afile"]),
    ("report-out-read-only", "report", "--out {ro}/index.html", ["--out", "cannot create files"]),
]


def _can_create(path):
    """Whether this user can create a file in the nearest existing folder at or above path."""
    folder = Path(path)
    while not folder.exists():
        folder = folder.parent
    try:
        tempfile.TemporaryFile(dir=folder).close()
    except OSError:
        return False
    return True


def _argv(bad, arguments, out):
    return arguments.format(out=out, **{k: str(v) for k, v in bad.items()}).split()


def _check(bad, out, before, returncode, stderr, words):
    lines = stderr.splitlines()
    assert returncode == 2, stderr
    assert len(lines) == 1 and lines[0].startswith("galsph: error: "), stderr
    for word in words:
        assert word in lines[0], f"{word!r} not in: {lines[0]}"
    assert not any(out.iterdir()), sorted(out.iterdir())
    assert sorted(p.name for p in bad["dir"].rglob("*")) == before


def _setup(bad, tmp_path, arguments):
    if "{ro}" in arguments and _can_create(bad["ro"]):
        pytest.skip("no folder here refuses new files to this user")
    out = tmp_path / "out"
    out.mkdir()
    return out, sorted(p.name for p in bad["dir"].rglob("*"))


@pytest.mark.parametrize("module, arguments, words", [c[1:] for c in CASES],
                         ids=[c[0] for c in CASES])
def test_bad_input_is_one_line_and_exit_2_with_nothing_written(bad, tmp_path, monkeypatch,
                                                               capsys, module, arguments, words):
    """Every case through the command's main() in this process (fast)."""
    out, before = _setup(bad, tmp_path, arguments)
    monkeypatch.chdir(tmp_path)
    target = "galsph.report" if module == "report" else f"galsph.plots.{module}"
    main = importlib.import_module(target).main
    with pytest.raises(SystemExit) as stop:
        main(_argv(bad, arguments, out))
    _check(bad, out, before, stop.value.code, capsys.readouterr().err, words)


# the first case of each command again, as the workflow runs it: `python -m ...` in a subprocess
FIRST = {}
for _case in CASES:
    FIRST.setdefault(_case[1], _case)


@pytest.mark.parametrize("module, arguments, words", [c[1:] for c in FIRST.values()],
                         ids=[c[0] for c in FIRST.values()])
def test_bad_input_through_python_m(bad, tmp_path, module, arguments, words):
    out, before = _setup(bad, tmp_path, arguments)
    target = "galsph.report" if module == "report" else f"galsph.plots.{module}"
    run = subprocess.run([PYTHON, "-m", target, *_argv(bad, arguments, out)],
                         capture_output=True, text=True, cwd=tmp_path,
                         env=dict(os.environ, MPLBACKEND="Agg"), timeout=120)
    _check(bad, out, before, run.returncode, run.stderr, words)
