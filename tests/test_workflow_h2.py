"""The H2 rules: each sweep point is its own target (changing one point reruns that point and
what reads it, nothing else), a model change reruns every point, and a workflow output equals
the stage function called directly.  A synthetic disk run stands in for `galsph disk`."""
import os

import pytest
import xarray as xr
import yaml

from galsph.chem.synthetic import write_synthetic_run
from galsph.experiments.h2 import post_process
from galsph.io import read_dataset

from snakemake_runs import REPO, planned, snakemake

FIG = "results/figures/fig5_8.png"


def point(F, G=1.0):
    return f"results/h2/syn/disk_mass_factor~{float(F)}_photodissociation_factor~{float(G)}.nc"


def write_config(path, masses=(0.1, 1, 10), dust=True):
    config = yaml.safe_load((REPO / "config" / "smoke.yaml").read_text())
    config["ics"]["sets"] = [{"name": "syn", "n": 300, "temperature": 50}]
    config["disk"]["runs"] = [{"name": "syn", "ics": "syn", "temperature": 50, "t_end": 20,
                               "snapshot_every": 10}]
    config["zoom"] = {"runs": []}
    config["gravity"] = {}
    config["stellar_disk"] = {}
    config["h2"] = {
        "threads": 1, "model": {"dust": dust}, "runs": ["syn"],
        "sweeps": [{"name": "s", "run": "syn", "disk_mass_factor": list(masses),
                    "photodissociation_factor": [1]}],
        "variants": {"runs": ["syn"], "list": [{"name": "no-dust", "dust": False}]},
        "resolution_runs": ["syn"], "resolution_t_max": 20,
        "parcel": {"t_end": 1, "output_every": 0.5, "step": 0.1},
        "figures": {"single_run": "syn", "two_phase_run": "syn", "fig5_3_run": "syn",
                    "fig5_4_runs": ["syn"], "fig5_5_runs": ["syn"], "fig5_2_time": 20,
                    "fig5_5_time": 20, "fig5_6_time": 20, "fig5_7_times": [10, 20],
                    "fig5_10_times": [10, 20], "fig6_4_time": 20, "fig6_5_time": 20}}
    path.write_text(yaml.safe_dump(config))
    return path


@pytest.fixture(scope="module")
def workdir(tmp_path_factory):
    wd = tmp_path_factory.mktemp("h2wf")
    # the upstream of the disk run exists and is older than its snapshots: nothing to redo
    for name in ("results/settle/n300_arms4.nc", "results/ics/syn.nc"):
        (wd / name).parent.mkdir(parents=True, exist_ok=True)
        (wd / name).touch()
        os.utime(wd / name, (1e9, 1e9))
    write_synthetic_run(wd / "results/disk/syn", n=300, t_end=20.0, every=10.0)
    config = write_config(wd / "config.yaml")
    result = snakemake(wd, config, FIG, "--cores", "2")
    assert result.returncode == 0, result.stderr[-3000:]
    return wd


def test_the_sweep_points_were_built(workdir):
    for F in (0.1, 1, 10):
        assert (workdir / point(F)).is_file()
    assert (workdir / FIG).is_file()
    up_to_date = snakemake(workdir, workdir / "config.yaml", FIG, "-n")
    assert up_to_date.returncode == 0 and planned(up_to_date) == {}, up_to_date.stdout


def test_changing_one_point_reruns_that_point_only(workdir, tmp_path):
    config = write_config(tmp_path / "changed.yaml", masses=(0.1, 1, 20))
    result = snakemake(workdir, config, FIG, "-n")
    assert result.returncode == 0, result.stderr[-3000:]
    jobs = planned(result)
    assert set(jobs) == {"h2", "fig5_8"}, jobs
    assert jobs["h2"] == [point(20)]
    assert set(jobs["fig5_8"]) == {FIG, FIG.replace(".png", ".csv"),
                                   FIG.replace(".png", "_numbers.csv")}


def test_adding_a_point_plans_only_the_new_point(workdir, tmp_path):
    config = write_config(tmp_path / "added.yaml", masses=(0.1, 1, 3, 10))
    jobs = planned(snakemake(workdir, config, FIG, "-n"))
    assert jobs.get("h2") == [point(3)] and set(jobs) == {"h2", "fig5_8"}


def test_changing_the_model_reruns_every_point(workdir, tmp_path):
    config = write_config(tmp_path / "nodust.yaml", dust=False)
    jobs = planned(snakemake(workdir, config, FIG, "-n"))
    assert sorted(jobs["h2"]) == sorted(point(F) for F in (0.1, 1, 10))


def test_workflow_output_equals_the_stage_function(workdir):
    ran = read_dataset(workdir / point(10))
    direct = post_process(workdir / "results/disk/syn", 10.0, 1.0)
    xr.testing.assert_allclose(ran[["h2_fraction", "h2_mass", "h2_mass_fraction"]],
                               direct[["h2_fraction", "h2_mass", "h2_mass_fraction"]])
    volatile = {"created", "wall_time_s", "cost_per_particle_snapshot_s", "config", "run_dir",
                "git_commit"}
    stable = {k: v for k, v in ran.attrs.items() if k not in volatile}
    assert stable == {k: v for k, v in direct.attrs.items() if k not in volatile}
