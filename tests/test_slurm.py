"""profiles/slurm on a real SLURM: a single-node cluster (Debian's slurm-wlm) on loopback,
started here, runs one shock-tube sweep point through the profile and the
snakemake-executor-plugin-slurm; the result equals the stage function called directly.

Skipped, with the reason, only where SLURM cannot run: its daemons are not installed (`.ci/run`
installs them with apt-get where it can), this is not root (slurmd needs root) or the plugin is
not installed (the `test` and `cluster` extras install it)."""
import os
import shutil
import socket
import subprocess
import time

import numba
import pytest
import xarray as xr
import yaml

from galsph.experiments.shocktube import run_shocktube
from galsph.io import read_dataset
from snakemake_runs import REPO, snakemake

DAEMONS = ("munged", "slurmctld", "slurmd", "sbatch", "squeue", "scontrol", "sinfo")
RUN = "scheme~sph_lattice~unaligned_eos~isothermal_v0~1.0_resolution~4_t_end~0.2"
VOLATILE = {"created", "wall_time_s", "cpu_time_s"}


def _missing():
    missing = [d for d in DAEMONS if shutil.which(d) is None
               and not os.path.exists(f"/usr/sbin/{d}")]
    if missing:
        return f"SLURM not installed ({', '.join(missing)} missing; apt-get install slurm-wlm)"
    if os.geteuid() != 0:
        return "slurmd must run as root to start a single-node SLURM here"
    try:
        import snakemake_executor_plugin_slurm  # noqa: F401
    except ImportError:
        return ("snakemake-executor-plugin-slurm not installed "
                "(pip install -e '.[cluster]'; the test extra has it too)")
    return None


def _free_ports(n):
    socks = [socket.socket() for _ in range(n)]
    for s in socks:
        s.bind(("127.0.0.1", 0))
    ports = [s.getsockname()[1] for s in socks]
    for s in socks:
        s.close()
    return ports


def _exe(name):
    return shutil.which(name) or f"/usr/sbin/{name}"


@pytest.fixture(scope="module")
def cluster(tmp_path_factory):
    """A one-node SLURM cluster on 127.0.0.1 (configless: slurmd fetches slurm.conf from
    slurmctld, so the jobs see it too); yields its slurm.conf."""
    reason = _missing()
    if reason:
        pytest.skip(reason)
    base = tmp_path_factory.mktemp("slurm")
    for d in ("spool", "state", "log"):
        (base / d).mkdir()
    ctld_port, d_port = _free_ports(2)
    host = socket.gethostname().split(".")[0]
    conf = base / "slurm.conf"
    conf.write_text(f"""ClusterName=galsphtest
SlurmctldHost={host}(127.0.0.1)
SlurmctldPort={ctld_port}
SlurmdPort={d_port}
SlurmctldParameters=enable_configless
SlurmUser=root
AuthType=auth/munge
MpiDefault=none
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core_Memory
ReturnToService=2
MinJobAge=600
SlurmctldPidFile={base}/slurmctld.pid
SlurmdPidFile={base}/slurmd.pid
SlurmdSpoolDir={base}/spool
StateSaveLocation={base}/state
SlurmctldLogFile={base}/log/slurmctld.log
SlurmdLogFile={base}/log/slurmd.log
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
NodeName={host} NodeAddr=127.0.0.1 CPUs={os.cpu_count()} RealMemory=4000 State=UNKNOWN
PartitionName=galsph Nodes={host} Default=YES MaxTime=60 State=UP
""")
    env = {**os.environ, "SLURM_CONF": str(conf)}
    if subprocess.run(["pgrep", "-x", "munged"], capture_output=True).returncode != 0:
        os.makedirs("/run/munge", exist_ok=True)
        if not os.path.exists("/etc/munge/munge.key"):
            subprocess.run([_exe("mungekey"), "--create"], check=True)
        subprocess.run([_exe("munged"), "--force"], check=True, capture_output=True)
    subprocess.run([_exe("slurmctld"), "-f", str(conf)], check=True, env=env)
    subprocess.run([_exe("slurmd"), "--conf-server", f"127.0.0.1:{ctld_port}"], check=True,
                   env=env)
    try:
        for _ in range(60):
            state = subprocess.run(["sinfo", "-h", "-o", "%T"], capture_output=True, text=True,
                                   env=env).stdout.strip()
            if state == "idle":
                break
            time.sleep(1)
        else:
            pytest.fail(f"the test cluster's node never became idle (state {state!r}); "
                        f"see {base}/log")
        yield conf
    finally:
        subprocess.run(["scontrol", "shutdown"], env=env, capture_output=True)
        pid = base / "slurmd.pid"
        if pid.exists():
            subprocess.run(["kill", pid.read_text().strip()], capture_output=True)


def test_one_sweep_point_runs_through_the_slurm_profile(cluster, tmp_path, monkeypatch):
    profile = yaml.safe_load((REPO / "profiles" / "slurm" / "config.yaml").read_text())
    assert profile["executor"] == "slurm"
    profile["default-resources"].update(slurm_account="root", slurm_partition="galsph")
    # no accounting database here, so the job states come from squeue, polled quickly
    profile.update({"slurm-status-command": "squeue",
                    "slurm-init-seconds-before-status-checks": 1, "latency-wait": 5})
    (tmp_path / "profile").mkdir()
    (tmp_path / "profile" / "config.yaml").write_text(yaml.safe_dump(profile))
    monkeypatch.setenv("SLURM_CONF", str(cluster))
    work = tmp_path / "work"
    target = f"results/shocktube/smoke/{RUN}.nc"
    result = snakemake(work, REPO / "config" / "smoke.yaml", "--profile",
                       str(tmp_path / "profile"), "--jobs", "1", target, timeout=300)
    assert result.returncode == 0, result.stderr[-3000:]
    assert "has been submitted with SLURM jobid" in result.stderr
    ds = read_dataset(work / target)
    threads = yaml.safe_load((REPO / "config" / "smoke.yaml").read_text())["shocktube"]["threads"]
    try:
        direct = run_shocktube("sph", "unaligned", "isothermal", 1.0, 4, 0.2, threads=threads)
    finally:
        numba.set_num_threads(numba.config.NUMBA_NUM_THREADS)
    xr.testing.assert_allclose(ds, direct)
    assert ({k: v for k, v in ds.attrs.items() if k not in VOLATILE}
            == {k: v for k, v in direct.attrs.items() if k not in VOLATILE})
