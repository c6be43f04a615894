"""Fixtures shared by the workflow tests."""
import pytest

from snakemake_runs import REPO, snakemake


@pytest.fixture(scope="session")
def smoke_workflow(tmp_path_factory):
    """A work folder where the whole smoke workflow (config/smoke.yaml: every product and the
    report) has run once; tests read it or dry-run against it, never change it."""
    workdir = tmp_path_factory.mktemp("smoke_workflow")
    result = snakemake(workdir, REPO / "config" / "smoke.yaml", "--cores", "2", timeout=1800)
    assert result.returncode == 0, result.stderr[-5000:]
    return workdir
