"""Fixtures shared by the workflow tests."""
import os

import pytest

from snakemake_runs import REPO, snakemake


@pytest.fixture(scope="session", autouse=True)
def slurm_conf_stub(tmp_path_factory):
    """Where SLURM is installed but no controller runs, snakemake-executor-plugin-slurm's import
    (in every `snakemake` call) waits 9 s on `scontrol show config`; a stub SLURM_CONF makes
    scontrol fail at once. tests/test_slurm.py points SLURM_CONF at its own cluster."""
    if "SLURM_CONF" in os.environ:
        yield
        return
    stub = tmp_path_factory.mktemp("slurm_stub") / "slurm.conf"
    stub.write_text("ClusterName=none\n")
    os.environ["SLURM_CONF"] = str(stub)
    yield
    del os.environ["SLURM_CONF"]


@pytest.fixture(scope="session")
def smoke_workflow(tmp_path_factory):
    """A work folder where the whole smoke workflow (config/smoke.yaml: every product and the
    report) has run once; tests read it or dry-run against it, never change it."""
    workdir = tmp_path_factory.mktemp("smoke_workflow")
    result = snakemake(workdir, REPO / "config" / "smoke.yaml", "--cores", "2", timeout=1800)
    assert result.returncode == 0, result.stderr[-5000:]
    return workdir
