"""Faults during a run, through the `galsph disk` command: killed at any moment (also in the
middle of a checkpoint or a snapshot write), a full disk, a truncated or corrupt checkpoint,
two processes on one run folder, and a resume on another thread count.  Each resumed run must
end identical, snapshot for snapshot, to one that was never interrupted.
benchmarks/2026-12-18-faults/kill_trials.py repeats the kill at random moments."""
import os
import resource
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
import xarray as xr
import yaml

from galsph.experiments.chapter3 import scene_potential
from galsph.io import read_checkpoint, read_dataset, write_dataset
from galsph.potentials import GalacticPotential, SinusoidalPotential

sys.path.insert(0, str(Path(__file__).parent / "experiments"))
from test_disk import tiny_ics  # noqa: E402

GALSPH = Path(sys.executable).parent / "galsph"
# 4000 particles for 12 Myr: about a second of simulation, a checkpoint at every sync point
RUN = ["--temperature", "1000", "--t-end", "12", "--snapshot-every", "2",
       "--checkpoint-every", "0.01"]


def command(ics, out, threads):
    return [str(GALSPH), "disk", "--ics", str(ics), "--out-dir", str(out), "--threads",
            str(threads), *RUN]


def start(ics, out, threads=1, **options):
    return subprocess.Popen(command(ics, out, threads), stdout=subprocess.DEVNULL,
                            stderr=subprocess.PIPE, text=True, **options)


def finish(ics, out, threads=2, **options):
    return subprocess.run(command(ics, out, threads), capture_output=True, text=True,
                          timeout=300, **options)


@pytest.fixture(scope="module")
def ics(tmp_path_factory):
    path = tmp_path_factory.mktemp("faults") / "ics.nc"
    ds = tiny_ics(4000)
    ds.attrs.update(experiment="disk_ics", potential=yaml.safe_dump(
        GalacticPotential().parameters(), sort_keys=True))
    write_dataset(ds, path)
    return path


@pytest.fixture(scope="module")
def straight(ics, tmp_path_factory):
    """The run never interrupted, on 2 threads."""
    out = tmp_path_factory.mktemp("straight") / "run"
    result = finish(ics, out)
    assert result.returncode == 0, result.stderr
    return out


def kill_when(proc, folder, pattern, count=1, timeout=120.0):
    """SIGKILL `proc` as soon as `count` files matching `pattern` exist in `folder`; returns
    whether they appeared before the process ended."""
    deadline = time.monotonic() + timeout
    seen = False
    while proc.poll() is None and time.monotonic() < deadline:
        try:
            seen = len([e for e in os.scandir(folder) if Path(e.name).match(pattern)]) >= count
        except FileNotFoundError:
            seen = False
        if seen:
            break
    proc.kill()
    proc.wait()
    return seen


def assert_nothing_partial(out):
    """Every file under its final name reads back whole."""
    for snap in out.glob("snapshot_*.nc"):
        assert read_dataset(snap).sizes["particle"] == 4000
    for ckpt in (out / "checkpoints").glob("checkpoint_*.h5"):
        read_checkpoint(ckpt)  # raises on a truncated file or a CRC mismatch


def assert_same_run(a, b):
    names = sorted(p.name for p in a.glob("snapshot_*.nc"))
    assert names == sorted(p.name for p in b.glob("snapshot_*.nc")) and len(names) == 7
    for name in names:
        xr.testing.assert_equal(read_dataset(a / name), read_dataset(b / name))
    log_a = np.genfromtxt(a / "run_log.csv", delimiter=",", names=True, dtype=None,
                          encoding=None)
    log_b = np.genfromtxt(b / "run_log.csv", delimiter=",", names=True, dtype=None,
                          encoding=None)
    assert np.array_equal(log_a["time_myr"], log_b["time_myr"])  # one row per snapshot
    for column in ("lz_total", "lz_external", "lz_drift", "momentum_drift", "mass_total"):
        assert np.array_equal(log_a[column], log_b[column]), column
    assert not list(b.rglob(".*.tmp")) and not (b / "checkpoints").exists()


@pytest.mark.parametrize("pattern", [".checkpoint_*.tmp", ".snapshot_*.tmp"])
def test_killed_while_writing_resumes_identical(ics, straight, tmp_path, pattern):
    """Killed in the middle of a checkpoint (or snapshot) write on 1 thread, resumed on 2."""
    out = tmp_path / "run"
    folder = out / "checkpoints" if pattern.startswith(".checkpoint") else out
    assert kill_when(start(ics, out), folder, pattern), "the write was not caught"
    assert list(folder.glob(pattern))  # the temporary file the kill left behind
    assert_nothing_partial(out)
    result = finish(ics, out)
    assert result.returncode == 0, result.stderr
    assert_same_run(straight, out)


def test_newest_checkpoint_truncated_falls_back(ics, straight, tmp_path):
    out = tmp_path / "run"
    assert kill_when(start(ics, out), out / "checkpoints", "checkpoint_*.h5", count=2)
    older, newest = sorted((out / "checkpoints").glob("checkpoint_*.h5"))[-2:]
    newest.write_bytes(newest.read_bytes()[:5000])
    result = finish(ics, out)
    assert result.returncode == 0, result.stderr
    assert f"{newest} is not a readable checkpoint" in result.stderr
    assert "trying the checkpoint before it" in result.stderr
    assert f"resuming from {older}" in result.stderr
    assert_same_run(straight, out)


def test_no_readable_checkpoint_is_refused(ics, tmp_path):
    out = tmp_path / "run"
    assert kill_when(start(ics, out), out / "checkpoints", "checkpoint_*.h5", count=2)
    for ckpt in (out / "checkpoints").glob("checkpoint_*.h5"):
        ckpt.write_bytes(b"")
    # the killed run's lock file stays (the kernel released its lock); the refusal removes it
    (out / "checkpoints" / "lock").unlink()
    before = sorted(map(str, out.rglob("*")))
    result = finish(ics, out)
    assert result.returncode == 2
    assert result.stderr.splitlines()[-1].startswith("galsph: error: no checkpoint in")
    assert "Traceback" not in result.stderr
    assert sorted(map(str, out.rglob("*"))) == before  # nothing moved, nothing written


def test_corrupt_bytes_are_caught_by_the_checksum(ics, tmp_path):
    """A checkpoint whose data changed on disk (not truncated: HDF5 reads it fine) is refused."""
    out = tmp_path / "run"
    assert kill_when(start(ics, out), out / "checkpoints", "checkpoint_*.h5", count=1)
    ckpt = sorted((out / "checkpoints").glob("checkpoint_*.h5"))[-1]
    arrays, _ = read_checkpoint(ckpt)
    raw = bytearray(ckpt.read_bytes())
    at = bytes(raw).find(np.ascontiguousarray(arrays["x"]).tobytes()[:64])
    assert at > 0
    raw[at + 100] ^= 0x10
    ckpt.write_bytes(bytes(raw))
    with pytest.raises(Exception, match="do not match their CRC-32"):
        read_checkpoint(ckpt)


def test_full_disk_fails_in_one_line_and_resumes(ics, straight, tmp_path):
    """With files limited to 100 kB (as on a full disk, writes fail with EFBIG) the resumed run
    stops with one line at its first write, its checkpoints untouched; with room it resumes."""
    out = tmp_path / "run"
    assert kill_when(start(ics, out), out / "checkpoints", "checkpoint_*.h5", count=1)
    ckpts = {p: p.read_bytes() for p in (out / "checkpoints").glob("checkpoint_*.h5")}

    def small_files():
        resource.setrlimit(resource.RLIMIT_FSIZE, (100_000, 100_000))

    result = finish(ics, out, preexec_fn=small_files)
    assert result.returncode == 1, result.stderr
    last = result.stderr.splitlines()[-1]
    assert last.startswith("galsph: error:") and "File too large" in last, result.stderr
    assert "Traceback" not in result.stderr
    assert {p: p.read_bytes() for p in (out / "checkpoints").glob("checkpoint_*.h5")} == ckpts
    assert not list(out.rglob(".*.tmp"))  # the failed write cleaned up after itself
    result = finish(ics, out)
    assert result.returncode == 0, result.stderr
    assert_same_run(straight, out)


def test_second_process_on_the_same_folder_is_refused(ics, straight, tmp_path):
    out = tmp_path / "run"
    first = start(ics, out)
    lock = out / "checkpoints" / "lock"
    deadline = time.monotonic() + 120
    # the lock file appears at open(), before flock and the pid are in it: wait for the pid
    while (not (lock.exists() and lock.read_text().strip()) and first.poll() is None
           and time.monotonic() < deadline):
        time.sleep(0.001)
    first.send_signal(signal.SIGSTOP)  # hold the first run while the second tries
    try:
        second = finish(ics, out)
    finally:
        first.send_signal(signal.SIGCONT)
    assert second.returncode == 2
    lines = second.stderr.splitlines()
    assert len(lines) == 1 and lines[0].startswith("galsph: error:"), second.stderr
    assert f"is in use by another galsph run (pid {first.pid})" in lines[0]
    assert first.wait(timeout=300) == 0
    assert_same_run(straight, out)


def test_ch3_run_refuses_a_folder_in_use_and_keeps_its_checkpoints(tmp_path):
    """`galsph ch3-run` locks its `.NAME.partial` folder: a second run on the same --out-dir
    is refused in one line, and the folder (a resumable run's checkpoints) is left as it was."""
    from galsph.io import run_lock

    partial = tmp_path / ".run.partial"
    (partial / "checkpoints").mkdir(parents=True)
    (partial / "checkpoints" / "checkpoint_000000.h5").write_bytes(b"state")
    with run_lock(partial):
        result = subprocess.run(
            [str(GALSPH), "ch3-run", "--scene", "sp-uniform", "--n", "1000", "--out-dir",
             str(tmp_path / "run")], capture_output=True, text=True, timeout=300)
    assert result.returncode == 2
    lines = result.stderr.splitlines()
    assert len(lines) == 1 and f"is in use by another galsph run (pid {os.getpid()})" in lines[0]
    assert (partial / "checkpoints" / "checkpoint_000000.h5").read_bytes() == b"state"
    assert not (tmp_path / "run").exists()


def test_ch3_run_killed_resumes_identical(tmp_path):
    """`galsph ch3-run` killed once it has a checkpoint (on 2 threads) and started again (on 1)
    ends with the snapshots of a run never interrupted."""
    def ch3(out, threads):
        return [str(GALSPH), "ch3-run", "--scene", "sp-uniform", "--n", "1000", "--out-dir",
                str(out), "--threads", str(threads), "--checkpoint-every", "0.01"]

    straight = subprocess.run(ch3(tmp_path / "a", 2), capture_output=True, text=True,
                              timeout=300)
    assert straight.returncode == 0, straight.stderr
    proc = subprocess.Popen(ch3(tmp_path / "b", 2), stdout=subprocess.DEVNULL,
                            stderr=subprocess.DEVNULL)
    partial = tmp_path / ".b.partial"
    assert kill_when(proc, partial / "checkpoints", "checkpoint_*.h5")
    for snap in partial.glob("t*.nc"):
        read_dataset(snap)  # every snapshot under its final name is whole
    resumed = subprocess.run(ch3(tmp_path / "b", 1), capture_output=True, text=True,
                             timeout=300)
    assert resumed.returncode == 0, resumed.stderr
    assert "resuming from" in resumed.stderr
    names = sorted(p.name for p in (tmp_path / "a").glob("t*.nc"))
    assert len(names) == 5 and names == sorted(p.name for p in (tmp_path / "b").glob("t*.nc"))
    # each snapshot records its potential's class and parameters, which rebuild it
    attrs = read_dataset(tmp_path / "a" / names[0]).attrs
    assert attrs["potential_class"] == "SinusoidalPotential"
    assert scene_potential(attrs).parameters() == SinusoidalPotential(theta=0.0).parameters()
    for name in names:
        xr.testing.assert_equal(read_dataset(tmp_path / "a" / name),
                                read_dataset(tmp_path / "b" / name))
    assert not partial.exists()


def test_shocktube_refuses_a_checkpoint_folder_in_use(tmp_path):
    from galsph.io import run_lock

    with run_lock(tmp_path / "ck"):
        result = subprocess.run(
            [str(GALSPH), "shocktube", "--scheme", "sph", "--lattice", "unaligned", "--eos",
             "isothermal", "--v0", "1", "--resolution", "4", "--t-end", "0.2", "--out",
             str(tmp_path / "run.nc"), "--checkpoint-dir", str(tmp_path / "ck")],
            capture_output=True, text=True, timeout=300)
    assert result.returncode == 2
    lines = result.stderr.splitlines()
    assert len(lines) == 1 and "is in use by another galsph run" in lines[0], result.stderr
    assert not (tmp_path / "run.nc").exists()
