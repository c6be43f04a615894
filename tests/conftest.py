"""Fixtures shared by the workflow tests, and how pytest-xdist shares the tests out."""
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


@pytest.hookimpl(tryfirst=True)
def pytest_collection_modifyitems(config, items):
    """Under `pytest -n N --dist loadgroup` (the README's test command), a test file runs on one
    worker, so its module fixtures are built once, and every test of the smoke workflow runs on
    the same one, so the session fixture `smoke_workflow` runs the workflow once."""
    for item in items:
        group = ("smoke_workflow" if "smoke_workflow" in getattr(item, "fixturenames", ())
                 else item.nodeid.split("::")[0])
        item.add_marker(pytest.mark.xdist_group(group))
