"""The Snakemake workflow: the DAG of every config, lint, and a smoke run checked against the
stage function called directly."""
import itertools
import re
import subprocess
import sys
from pathlib import Path

import numba
import pytest
import xarray as xr
import yaml

from galsph.experiments.shocktube import run_shocktube
from galsph.io import read_dataset

REPO = Path(__file__).resolve().parents[1]
SNAKEMAKE = Path(sys.executable).parent / "snakemake"
VOLATILE = {"created", "wall_time_s", "cpu_time_s"}  # attributes that differ between two runs


def snakemake(*args, workdir, timeout=600):
    return subprocess.run([str(SNAKEMAKE), "-s", str(REPO / "Snakefile"), "-d", str(workdir),
                           *args], capture_output=True, text=True, timeout=timeout)


def sweep_runs(configfile, name=None):
    """The runs of every shock-tube sweep of a config (or of the sweep `name`): one dict per
    combination of values."""
    sweeps = yaml.safe_load(configfile.read_text())["shocktube"]["sweeps"]
    runs = []
    for sweep in sweeps:
        if name is not None and sweep["name"] != name:
            continue
        keys = [k for k in sweep if k != "name"]
        runs += [dict(zip(keys, values)) for values in itertools.product(*map(sweep.get, keys))]
    return runs


@pytest.mark.parametrize("name", ["config", "smoke", "thesis"])
def test_dry_run_builds_every_run(tmp_path, name):
    configfile = REPO / "config" / f"{name}.yaml"
    result = snakemake("-n", "--configfile", str(configfile), workdir=tmp_path, timeout=120)
    assert result.returncode == 0, result.stderr
    jobs = re.search(r"^shocktube\s+(\d+)$", result.stdout, re.M)
    assert jobs and int(jobs.group(1)) == len(sweep_runs(configfile))


@pytest.mark.parametrize("name", ["smoke", "thesis"])
def test_dry_run_of_a_profile_merged_over_the_default(tmp_path, name):
    """As the README runs them from the repository: the profile merged over config/config.yaml
    (its lists replace the default's, its mappings merge key by key), so a key the default
    sets and the profile does not (clumps.section_runs) must still name one of its runs."""
    (tmp_path / "config").mkdir()
    (tmp_path / "config" / "config.yaml").write_text((REPO / "config" / "config.yaml").read_text())
    result = snakemake("-n", "--configfile", str(REPO / "config" / f"{name}.yaml"),
                       workdir=tmp_path, timeout=120)
    assert result.returncode == 0, result.stdout + result.stderr


def test_lint(tmp_path):
    result = snakemake("--lint", "--configfile", str(REPO / "config" / "config.yaml"),
                       workdir=tmp_path, timeout=120)
    assert not re.findall(r"^\s+\* (.+?):$", result.stderr, re.M), result.stderr
    assert result.returncode == 0, result.stderr


def run_of(attrs):
    """(scheme, lattice, eos, v0, resolution, t_end) of a run, from a sweep or a dataset."""
    return (attrs["scheme"], attrs["lattice"], attrs["eos"], float(attrs["v0"]),
            int(attrs["resolution"]), float(attrs["t_end"]))


def test_smoke_run_matches_direct_call(smoke_workflow):
    """The runs of the `smoke` sweep (in the shared smoke run of tests/conftest.py) equal the
    stage function called directly (the Chapter 2 sweeps of smoke.yaml are tested in
    test_workflow_chapter2.py)."""
    configfile = REPO / "config" / "smoke.yaml"
    runs = sweep_runs(configfile, "smoke")
    outputs = sorted((smoke_workflow / "results" / "shocktube" / "smoke").glob("*.nc"))
    assert len(outputs) == len(runs)
    threads = yaml.safe_load(configfile.read_text())["shocktube"]["threads"]
    stable = lambda attrs: {k: v for k, v in attrs.items() if k not in VOLATILE}  # noqa: E731
    done = []
    try:
        for path in outputs:
            ds = read_dataset(path)
            done.append(run_of(ds.attrs))
            direct = run_shocktube(*done[-1], threads=threads)
            xr.testing.assert_allclose(ds, direct)
            assert stable(ds.attrs) == stable(direct.attrs)
    finally:
        numba.set_num_threads(numba.config.NUMBA_NUM_THREADS)
    assert sorted(done) == sorted(map(run_of, runs))


def test_every_rule_declares_threads_resources_log_and_benchmark():
    """Every rule that runs a command (all but `all` and the manifest's named targets), and
    its conda environment, workflow/envs/galsph.yaml."""
    missing = []
    for path in sorted((REPO / "workflow" / "rules").glob("*.smk")):
        text = path.read_text()
        starts = list(re.finditer(r"^\s*rule ?(\w*):", text, re.M))
        for k, m in enumerate(starts):
            body = text[m.end():starts[k + 1].start() if k + 1 < len(starts) else len(text)]
            if "shell:" not in body:
                continue
            lacks = [d for d in ("threads:", "resources:", "log:", "benchmark:") if d not in body]
            if not re.search(r'^\s*conda:\s*\n\s*"\.\./envs/galsph\.yaml"$', body, re.M):
                lacks.append('conda: "../envs/galsph.yaml"')
            if lacks:
                missing.append(f"{path.name}: rule {m.group(1)} lacks {', '.join(lacks)}")
    assert not missing, "\n".join(missing)


def test_the_conda_environment_has_the_dependencies_and_their_lower_bounds():
    """workflow/envs/galsph.yaml: every dependency of pyproject.toml that it lists from
    conda-forge has pyproject's lower bound, all but snakemake are there (pip installs it, with
    galsph, from the checkout: `-e ../..`, the repository root seen from .snakemake/conda/)."""
    import tomllib

    env = yaml.safe_load((REPO / "workflow" / "envs" / "galsph.yaml").read_text())
    assert env["channels"][0] == "conda-forge"
    conda = {re.split(r"[<>=]", d)[0].lower(): d for d in env["dependencies"]
             if isinstance(d, str)}
    assert conda["python"] == "python>=3.11"
    pip = next(d["pip"] for d in env["dependencies"] if isinstance(d, dict))
    assert pip == ["-e ../.."]
    deps = tomllib.loads((REPO / "pyproject.toml").read_text())["project"]["dependencies"]
    renamed = {"matplotlib": "matplotlib-base"}
    for dep in deps:
        name, bound = re.match(r"([A-Za-z0-9_-]+)(.*)", dep).groups()
        if name == "snakemake":
            continue
        name = renamed.get(name, name).lower()
        assert conda.get(name) == f"{name}{bound}", (dep, conda.get(name))
