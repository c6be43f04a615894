"""Atomic, validated reading and writing."""
import os
import stat

import numpy as np
import pandas as pd
import pytest
import xarray as xr
import yaml

from galsph import __version__
from galsph.errors import InputError
from galsph.io import (Checkpointer, provenance, read_checkpoint, read_csv, read_dataset,
                       write_csv, write_dataset)


def test_dataset_round_trip(tmp_path):
    ds = xr.Dataset({"rho": ("particle", np.arange(5.0), {"units": "1", "long_name": "density"})},
                    coords={"particle": np.arange(5)}, attrs={"time": 1.5})
    path = write_dataset(ds, tmp_path / "sub" / "snap.nc")
    back = read_dataset(path)
    xr.testing.assert_identical(ds, back)
    assert back.rho.encoding["zlib"] and back.rho.encoding["shuffle"]
    assert list(tmp_path.joinpath("sub").iterdir()) == [path]  # no temporary left behind


def test_outputs_get_the_umask_mode_not_mkstemps_0600(tmp_path):
    old = os.umask(0o022)
    os.umask(old)
    path = write_dataset(xr.Dataset({"a": ("x", np.zeros(2))}), tmp_path / "a.nc")
    assert stat.S_IMODE(path.stat().st_mode) == 0o666 & ~old


def test_csv_opens_with_its_provenance_and_reads_back(tmp_path):
    frame = pd.DataFrame({"run": ["T50", "T10"], "value": [1.5, 2.25]})
    write_csv(frame, tmp_path / "t.csv")
    lines = (tmp_path / "t.csv").read_text().splitlines()
    assert lines[0].startswith(f"# galsph {__version__} commit ") and " created " in lines[0]
    assert f" with numpy {np.__version__} numba " in lines[0] and " snakemake " in lines[0]
    assert lines[1].startswith("# made by: ")
    assert lines[2] == "run,value"
    pd.testing.assert_frame_equal(read_csv(tmp_path / "t.csv"), frame)


def test_provenance_names_the_config_and_the_software_versions():
    import importlib.metadata

    import numba

    p = provenance({"disk": {"n": 10}})
    assert yaml.safe_load(p["config"]) == {"disk": {"n": 10}}
    assert p["galsph_version"] == __version__ and p["git_commit"]
    assert p["numpy_version"] == np.__version__ and p["numba_version"] == numba.__version__
    assert p["snakemake_version"] == importlib.metadata.version("snakemake")  # a dependency


def test_failed_write_leaves_nothing(tmp_path):
    ds = xr.Dataset({"bad": ("x", np.array([object()], dtype=object))})
    with pytest.raises(Exception):
        write_dataset(ds, tmp_path / "snap.nc")
    assert list(tmp_path.iterdir()) == []


def test_missing_and_corrupt_files_are_input_errors(tmp_path):
    with pytest.raises(InputError, match="no such file"):
        read_dataset(tmp_path / "absent.nc")
    corrupt = tmp_path / "corrupt.nc"
    corrupt.write_bytes(b"CDF\x01 this is not netCDF")
    with pytest.raises(InputError, match="not a readable netCDF"):
        read_dataset(corrupt)
    with pytest.raises(InputError, match="not a readable checkpoint"):
        read_checkpoint(corrupt)


def test_checkpointer_keeps_the_last_two(tmp_path):
    ck = Checkpointer(tmp_path, keep=2)
    for k in range(4):
        ck.save({"a": np.full(3, k)}, {"step": k})
    paths = ck.paths()
    assert len(paths) == 2 and paths[-1] == ck.latest()
    arrays, attrs = read_checkpoint(ck.latest())
    assert attrs["step"] == 3 and np.all(arrays["a"] == 3)


def test_command_line_names_the_module_inside_a_checkout_called_galsph(monkeypatch):
    from galsph.io import command_line

    monkeypatch.setattr("sys.argv", ["/home/u/galsph/src/galsph/plots/ch4.py", "fig4_5",
                                     "--out", "a b.png"])
    assert command_line() == "python -m galsph.plots.ch4 fig4_5 --out 'a b.png'"
    monkeypatch.setattr("sys.argv", ["/venv/bin/galsph", "disk", "--t-end", "100"])
    assert command_line() == "galsph disk --t-end 100"


def test_run_lock_refuses_another_process_and_nests_in_this_one(tmp_path):
    import subprocess
    import sys

    from galsph.io import run_lock

    folder = tmp_path / "run"
    other = [sys.executable, "-c", "import sys; from galsph.io import run_lock\n"
             "with run_lock(sys.argv[1]): pass", str(folder)]
    with run_lock(folder):
        with run_lock(folder):  # the same process may take it again (run_disk, then run)
            assert (folder / "lock").read_text() == f"{os.getpid()}\n"
        result = subprocess.run(other, capture_output=True, text=True)
        assert result.returncode != 0
        assert f"is in use by another galsph run (pid {os.getpid()})" in result.stderr
    assert not (folder / "lock").exists()
    assert subprocess.run(other).returncode == 0  # free again


def test_run_lock_goes_on_where_the_filesystem_cannot_lock(tmp_path, monkeypatch, caplog):
    import errno
    import fcntl

    from galsph.io import run_lock

    def no_locks(f, how):
        raise OSError(errno.ENOLCK, os.strerror(errno.ENOLCK))
    monkeypatch.setattr(fcntl, "flock", no_locks)
    with caplog.at_level("WARNING"), run_lock(tmp_path / "run"):
        assert (tmp_path / "run" / "lock").exists()
    assert "running without protection against a second process" in caplog.text


def test_checkpoint_checksum_and_describe(tmp_path):
    from galsph.io import describe_dataset, require, write_checkpoint

    path = write_checkpoint(tmp_path / "c.h5", {"x": np.arange(1000.0)}, {"tick": 3})
    arrays, attrs = read_checkpoint(path)
    assert np.array_equal(arrays["x"], np.arange(1000.0)) and attrs["tick"] == 3
    raw = bytearray(path.read_bytes())
    at = bytes(raw).find(np.arange(1000.0).tobytes()[8:40])
    raw[at + 3] ^= 1
    path.write_bytes(bytes(raw))
    with pytest.raises(InputError, match="do not match their CRC-32"):
        read_checkpoint(path)
    ds = xr.Dataset({"h2_fraction": ("particle", np.zeros(3))}, attrs={"experiment": "h2"})
    assert describe_dataset(ds) == "an H2 post-processing result (galsph h2)"
    with pytest.raises(InputError, match=r"x.nc is not a disk snapshot: it lacks variable 'x', "
                       r"attribute 'time' \(it looks like an H2 post-processing result"):
        require(ds, "x.nc", "a disk snapshot", ("x", "h2_fraction"), ("time",))
