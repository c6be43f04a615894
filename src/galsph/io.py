"""Reading and writing: netCDF datasets and HDF5 checkpoints, atomically, with provenance.

A reader never sees a half-written file: everything is written to a temporary name in the target
folder and moved into place with `os.replace`.
"""
import contextlib
import datetime
import errno
import functools
import importlib.metadata
import logging
import os
import resource
import shlex
import shutil
import subprocess
import sys
import tempfile
import zlib
from pathlib import Path

import h5py
import numpy as np
import xarray as xr
import yaml

from . import __version__
from .errors import InputError

NETCDF_ENCODING = {"zlib": True, "complevel": 4, "shuffle": True}
_UMASK = os.umask(0)
os.umask(_UMASK)


def git_commit():
    """Commit of the galsph source tree, or 'unknown' outside a git checkout."""
    here = Path(__file__).resolve().parent
    try:
        out = subprocess.run(["git", "rev-parse", "HEAD"], cwd=here, capture_output=True,
                             text=True, timeout=10)
    except (OSError, subprocess.SubprocessError):
        return "unknown"
    if out.returncode != 0:
        return "unknown"
    dirty = subprocess.run(["git", "status", "--porcelain", "--untracked-files=no"], cwd=here,
                           capture_output=True, text=True, timeout=10).stdout.strip()
    return out.stdout.strip() + ("-dirty" if dirty else "")


SOFTWARE = ("numpy", "numba", "snakemake")


@functools.cache
def software_versions():
    """{"numpy_version": ..., "numba_version": ..., "snakemake_version": ...}: the installed
    versions of the packages whose behaviour an output depends on, read from the packages'
    metadata (no import: importing snakemake takes a second); "not installed" where absent."""
    versions = {}
    for name in SOFTWARE:
        try:
            versions[f"{name}_version"] = importlib.metadata.version(name)
        except importlib.metadata.PackageNotFoundError:
            versions[f"{name}_version"] = "not installed"
    return versions


def software_text():
    """The versions of software_versions as one phrase: `numpy 2.4.6 numba 0.68.1 ...`."""
    return " ".join(f"{name} {software_versions()[f'{name}_version']}" for name in SOFTWARE)


def provenance(config):
    """Attributes every output carries: the configuration that made it, the galsph version and
    commit, the numpy, numba and snakemake versions and when it was made."""
    return {"config": yaml.safe_dump(_plain(config), sort_keys=True),
            "galsph_version": __version__, "git_commit": git_commit(), **software_versions(),
            "created": datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds")}


def command_line():
    """The command that is running, as a user would type it: `galsph clumps --h2 ...` or
    `python -m galsph.plots.ch4 fig4_5 ...` (recorded in every CSV and PNG)."""
    prog = Path(sys.argv[0]) if sys.argv and sys.argv[0] else Path("python")
    if prog.name == "__main__.py" or prog.suffix == ".py":
        parts = prog.with_suffix("").parts
        # the package's own folder is the last one named galsph (a checkout may be too)
        top = len(parts) - 1 - parts[::-1].index("galsph") if "galsph" in parts else -1
        module = ".".join(parts[top:])
        head = ["python", "-m", module.removesuffix(".__main__")]
    else:
        head = [prog.name]
    return shlex.join(head + list(sys.argv[1:]))


def csv_header():
    """The comment lines that open every CSV galsph writes: version, commit, time, the numpy,
    numba and snakemake versions and the command (with every option) that made it."""
    p = provenance({})
    return (f"# galsph {p['galsph_version']} commit {p['git_commit']} created {p['created']} "
            f"with {software_text()}\n"
            f"# made by: {command_line()}\n")


def write_csv(frame, path):
    """Write a table atomically as CSV, opened by the provenance comment lines of csv_header;
    read it back with read_csv (or pandas.read_csv(path, comment="#"))."""
    with atomic_write(path) as tmp:
        with open(tmp, "w", newline="") as f:
            f.write(csv_header())
            frame.to_csv(f, index=False, float_format="%.6g")


def read_csv(path, **options):
    """A CSV written by write_csv (or any CSV): pandas.read_csv skipping `#` comment lines."""
    import pandas as pd

    return pd.read_csv(path, comment="#", **options)


def read_table(flag, path, columns=(), **options):
    """The CSV table at `path` (option `flag`) as a DataFrame; InputError naming the flag and
    the file if it is missing, unreadable, empty or lacks one of `columns`."""
    import pandas as pd

    path = Path(path)
    if not path.is_file():
        raise InputError(f"{flag}: no such file: {path}")
    try:
        frame = read_csv(path, **options)
    except (OSError, UnicodeDecodeError, pd.errors.ParserError, pd.errors.EmptyDataError) as exc:
        reason = " ".join(str(exc).split())
        raise InputError(f"{flag}: {path} is not a readable CSV table ({reason})") from None
    missing = [c for c in columns if c not in frame.columns]
    if missing:
        have = ", ".join(map(str, frame.columns[:8])) or "none"
        raise InputError(f"{flag}: {path} lacks the column{'s' if len(missing) > 1 else ''} "
                         f"{', '.join(missing)} (it has {have})")
    return frame



def _plain(value):
    """Config values as plain Python types for YAML."""
    if isinstance(value, dict):
        return {str(k): _plain(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_plain(v) for v in value]
    if isinstance(value, np.generic):
        return value.item()
    return value


@contextlib.contextmanager
def atomic_write(path):
    """Yield a temporary path beside `path`; move it into place only if the block succeeds."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    os.close(fd)
    tmp = Path(tmp)
    os.chmod(tmp, 0o666 & ~_UMASK)  # mkstemp makes it 0600; outputs get the usual mode
    try:
        yield tmp
        os.replace(tmp, path)
    except (OSError, RuntimeError) as exc:
        raise write_error(path, exc) from exc
    finally:
        tmp.unlink(missing_ok=True)


def write_error(path, exc):
    """An OSError saying why `path` could not be written.  netCDF4 and HDF5 report a failed
    write as 'NetCDF: HDF error' or 'Can't write data' and lose the system's reason, so this
    looks for the usual ones: a file-size limit (`ulimit -f`) or a full disk."""
    limit = resource.getrlimit(resource.RLIMIT_FSIZE)[0]
    free = shutil.disk_usage(Path(path).parent).free
    if getattr(exc, "errno", None) in (errno.EFBIG, errno.ENOSPC, errno.EDQUOT):
        reason = os.strerror(exc.errno)
    elif limit != resource.RLIM_INFINITY:
        reason = f"File too large? (files are limited to {limit} bytes by ulimit -f; {exc})"
    elif free < 64 * 2 ** 20:
        reason = f"No space left on device? ({free} bytes free; {exc})"
    else:
        reason = str(exc)
    return OSError(f"cannot write {path}: {reason}".replace("\n", " "))


def link_file(source, target, replace):
    """Hard-link `source` to `target` (a copy where links are not possible); an existing
    `target` is replaced or, with replace=False, kept.  The long runs keep a link of each
    output they deliver in `checkpoints/delivered/`, so that a resumed run restores the
    outputs Snakemake deleted before running the job again."""
    target = Path(target)
    if target.exists():
        if not replace:
            return
        target.unlink()
    target.parent.mkdir(parents=True, exist_ok=True)
    try:
        os.link(source, target)
    except OSError:
        shutil.copy2(source, target)


def remove_stale_temporaries(folder):
    """Remove the temporary files that `atomic_write` leaves in `folder` when its process is
    killed in mid-write; call it only while holding the folder's `run_lock`."""
    for tmp in Path(folder).glob(".*.tmp"):
        tmp.unlink(missing_ok=True)


CF_CONVENTIONS = "CF-1.10"


def cf_dataset(ds):
    """`ds` (a shallow copy) with the CF metadata every galsph netCDF carries: the global
    `Conventions` attribute, and a `time` coordinate with `standard_name` time, `axis` T and
    `units`.  A dataset with a `time` variable keeps it (metadata added where missing); a
    snapshot, whose time is its `time` attribute (in `time_units`), gains a scalar `time`
    coordinate of the same value.  read_dataset drops both again (the scalar coordinate and
    `Conventions`), so that galsph reads back the dataset it wrote.  No variable's values or
    name change."""
    ds = ds.copy(deep=False)
    ds.attrs = {"Conventions": CF_CONVENTIONS, **{k: v for k, v in ds.attrs.items()
                                                  if k != "Conventions"}}
    if ("time" not in ds.variables and "time" not in ds.dims
            and isinstance(ds.attrs.get("time"), (int, float, np.integer, np.floating))):
        ds = ds.assign_coords(time=((), float(ds.attrs["time"]),
                                    {"units": str(ds.attrs.get("time_units", "1")),
                                     "long_name": "simulation time"}))
    if "time" in ds.variables:
        t = ds["time"].attrs
        t.setdefault("standard_name", "time")
        t.setdefault("axis", "T")
        t.setdefault("long_name", "time")
        if "units" not in t and "units" not in ds["time"].encoding:
            t["units"] = str(ds.attrs.get("time_units", "1"))
    return ds


def write_dataset(ds, path):
    """Write an xarray Dataset to netCDF4 (compressed) atomically, with the CF metadata of
    cf_dataset."""
    ds = cf_dataset(ds)
    encoding = {name: dict(NETCDF_ENCODING) for name in ds.data_vars}
    with atomic_write(path) as tmp:
        ds.to_netcdf(tmp, engine="netcdf4", encoding=encoding)
    return Path(path)


def read_dataset(path, expected=None, variables=(), attrs=()):
    """Open a netCDF dataset fully into memory; InputError if missing or unreadable, or (with
    `expected`, what the caller needs, in words) if it lacks any of `variables` or `attrs`."""
    path = Path(path)
    if not path.is_file():
        raise InputError(f"no such file: {path}")
    try:
        with xr.open_dataset(path, engine="netcdf4") as ds:
            ds = ds.load()
    except Exception as exc:  # netCDF4 raises OSError, ValueError, RuntimeError...
        raise InputError(f"{path} is not a readable netCDF dataset ({exc})") from None
    if ("time" in ds.coords and ds["time"].ndim == 0 and "time" in ds.attrs
            and ds["time"].values.dtype.kind == "f"
            and float(ds["time"].values) == ds.attrs["time"]):
        ds = ds.drop_vars("time")  # the CF copy of the `time` attribute (cf_dataset)
    if ds.attrs.get("Conventions") == CF_CONVENTIONS:  # a property of the file, added again
        del ds.attrs["Conventions"]                    # by write_dataset
    if expected is not None:
        require(ds, path, expected, variables, attrs)
    return ds


# what each galsph dataset is, by its `experiment` attribute
DATASET_KINDS = {
    "disk_ics": "disk initial conditions (galsph ics)",
    "settle": "a settled test-particle disk (galsph settle)",
    "disk": "a disk snapshot (galsph disk)",
    "h2": "an H2 post-processing result (galsph h2)",
    "h2-parcel": "an H2 parcel integration (galsph h2-parcel)",
    "clumps": "a cloud catalogue (galsph clumps)",
    "shocktube": "a shock-tube result (galsph shocktube)",
    "chapter3": "a Chapter 3 snapshot (galsph ch3-run)",
    "synthetic-disk": "a synthetic disk (galsph.chem.synthetic)",
    "stellar-disk": "a stellar-disk snapshot (galsph stellar-disk)",
}


# the galsph products that may stand for a disk snapshot (a file without an `experiment`
# attribute is taken on its variables alone)
DISK_SNAPSHOT_KINDS = ("disk", "disk_ics", "synthetic-disk")


def refuse_other_products(ds, path, kinds=DISK_SNAPSHOT_KINDS):
    """InputError if dataset `ds` (read from `path`) was written by a galsph stage whose
    product is not one of `kinds`: a shock-tube or Chapter 3 snapshot has much the same
    variables as a disk snapshot, so its `experiment` attribute tells them apart."""
    kind = str(ds.attrs.get("experiment", ""))
    if kind in DATASET_KINDS and kind not in kinds:
        raise InputError(f"{path} is not {DATASET_KINDS[kinds[0]]} (it is {DATASET_KINDS[kind]})")


def describe_dataset(ds):
    """What a dataset looks like, in words: the galsph product that wrote it, or its variables."""
    kind = DATASET_KINDS.get(str(ds.attrs.get("experiment", "")))
    if kind is not None:
        return kind
    names = sorted(map(str, ds.data_vars))
    shown = ", ".join(names[:6]) + (", ..." if len(names) > 6 else "")
    return f"a netCDF file with variables {shown}" if names else "a netCDF file with no variables"


def require(ds, path, expected, variables=(), attrs=()):
    """InputError unless dataset `ds` (read from `path`) has the variables and attributes that
    the caller will read: the message names what is missing and what the file looks like."""
    missing = [f"variable {v!r}" for v in variables if v not in ds.variables]
    missing += [f"attribute {a!r}" for a in attrs if a not in ds.attrs]
    if missing:
        raise InputError(f"{path} is not {expected}: it lacks {', '.join(missing)} "
                         f"(it looks like {describe_dataset(ds)})")


def probe_writable(path):
    """InputError unless files can be created where `path` (a file or a folder, existing or to
    be made) will go: a temporary file is created and removed in the nearest existing folder
    at or above it, so that an unwritable output fails before the computation, not after."""
    path = Path(path).absolute()
    folder = path if path.is_dir() else path.parent
    while not folder.exists():
        folder = folder.parent
    if not folder.is_dir():
        raise InputError(f"{path}: {folder} is not a folder")
    try:
        fd, tmp = tempfile.mkstemp(prefix=".galsph-probe.", dir=folder)
        os.close(fd)
        os.unlink(tmp)
    except OSError as exc:
        raise InputError(f"{path}: cannot create files under {folder} ({exc.strerror})") from None


def as_dataset(ds_or_path, what):
    """`ds_or_path` itself if it is a Dataset, else the dataset read from that path;
    InputError (naming `what`) for anything else."""
    if isinstance(ds_or_path, xr.Dataset):
        return ds_or_path
    if isinstance(ds_or_path, (str, Path)):
        return read_dataset(ds_or_path)
    raise InputError(f"{what}: expected a Dataset or a path, got {type(ds_or_path).__name__}")


def write_checkpoint(path, arrays, attrs):
    """Write arrays and scalar/string attributes to an HDF5 checkpoint atomically, each array
    with the CRC-32 of its bytes (checked by read_checkpoint)."""
    with atomic_write(path) as tmp, h5py.File(tmp, "w") as f:
        for name, arr in arrays.items():
            arr = np.ascontiguousarray(arr)
            f.create_dataset(name, data=arr).attrs["crc32"] = zlib.crc32(arr)
        for key, value in attrs.items():
            f.attrs[key] = value
    return Path(path)


def read_checkpoint(path):
    """(arrays, attrs) of a checkpoint; InputError if missing, unreadable or corrupt (an array
    whose bytes do not match the CRC-32 written with it)."""
    path = Path(path)
    if not path.is_file():
        raise InputError(f"no such checkpoint: {path}")
    try:
        with h5py.File(path, "r") as f:
            arrays = {}
            for name in f:
                arrays[name] = arr = np.ascontiguousarray(f[name][()])
                crc = f[name].attrs.get("crc32")  # absent in checkpoints older than the CRCs
                if crc is not None and zlib.crc32(arr) != int(crc):
                    raise ValueError(f"the bytes of {name!r} do not match their CRC-32")
            attrs = {k: (v.decode() if isinstance(v, bytes) else v) for k, v in f.attrs.items()}
    except Exception as exc:
        raise InputError(f"{path} is not a readable checkpoint ({exc})") from None
    return arrays, attrs


def checkpoint_attrs(path):
    """The attributes of a checkpoint, without reading its arrays."""
    try:
        with h5py.File(path, "r") as f:
            return {k: (v.decode() if isinstance(v, bytes) else v) for k, v in f.attrs.items()}
    except Exception as exc:
        raise InputError(f"{path} is not a readable checkpoint ({exc})") from None


# the folders whose lock this process holds
_HELD_LOCKS = set()


@contextlib.contextmanager
def run_lock(directory):
    """Hold an exclusive lock on `directory` (created if needed) while the block runs.

    A second process asking for the same folder gets InputError at once, naming the holder's
    pid, instead of interleaving its writes with the first; the same process may nest the lock.
    The lock is `flock` on `directory/lock`, so the kernel drops it when the holder dies
    (a killed run never leaves a stale lock); the file is removed when the block ends.  On a
    filesystem that cannot lock (some network mounts) the run goes on with a warning.
    """
    import fcntl

    directory = Path(directory).absolute()
    if directory in _HELD_LOCKS:  # held by this process already (run_disk, then run)
        yield
        return
    directory.mkdir(parents=True, exist_ok=True)
    path = directory / "lock"
    while True:
        f = open(path, "a+")
        try:
            fcntl.flock(f, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            f.seek(0)
            holder = f.read().strip() or "unknown"
            f.close()
            raise InputError(f"{directory} is in use by another galsph run (pid {holder}); "
                             "wait for it to end or stop it") from None
        except OSError as exc:  # a filesystem without locks (some network mounts)
            logging.getLogger(__name__).warning(
                "cannot lock %s (%s): running without protection against a second process",
                path, exc.strerror)
            break
        try:  # the holder before us may have removed the file between our open and lock
            if os.stat(path).st_ino == os.fstat(f.fileno()).st_ino:
                break
        except FileNotFoundError:
            pass
        f.close()
    f.truncate(0)
    f.write(f"{os.getpid()}\n")
    f.flush()
    _HELD_LOCKS.add(directory)
    try:
        yield
    finally:
        _HELD_LOCKS.discard(directory)
        path.unlink(missing_ok=True)
        f.close()


class Checkpointer:
    """Numbered checkpoints `<prefix>_<n>.h5` in a folder, keeping the last `keep`."""

    def __init__(self, directory, prefix="checkpoint", keep=2):
        self.directory = Path(directory)
        self.prefix = prefix
        self.keep = keep

    def paths(self):
        found = []
        for p in self.directory.glob(f"{self.prefix}_*.h5"):
            stem = p.stem[len(self.prefix) + 1:]
            if stem.isdigit():
                found.append((int(stem), p))
        return [p for _, p in sorted(found)]

    def latest(self):
        paths = self.paths()
        return paths[-1] if paths else None

    def next_path(self):
        paths = self.paths()
        number = int(paths[-1].stem[len(self.prefix) + 1:]) + 1 if paths else 0
        return self.directory / f"{self.prefix}_{number:06d}.h5"

    def prune(self):
        """Delete all but the last `keep` checkpoints."""
        for old in self.paths()[:-self.keep]:
            old.unlink(missing_ok=True)

    def save(self, arrays, attrs):
        path = write_checkpoint(self.next_path(), arrays, attrs)
        self.prune()
        return path

    def clear(self):
        for p in self.paths():
            p.unlink(missing_ok=True)


def snapshot_dataset(sim, units, attrs, extra=None):
    """A Simulation's particles as an xarray Dataset on dimension `particle`, in id order.

    `units` maps length, velocity, mass, density, energy (specific) and time to udunits strings;
    `extra` adds variables: name -> (per-particle array in id order, units, long_name).  A run
    with sinks adds them as sink_* variables on dimension `sink` (`galsph.sph.sinks`).
    """
    order = sim.sorted_by_id()
    ids = sim.id[order]
    spec = {
        "x": (sim.x[:, 0], units["length"], "x position"),
        "y": (sim.x[:, 1], units["length"], "y position"),
        "z": (sim.x[:, 2], units["length"], "z position"),
        "vx": (sim.v[:, 0], units["velocity"], "x velocity"),
        "vy": (sim.v[:, 1], units["velocity"], "y velocity"),
        "vz": (sim.v[:, 2], units["velocity"], "z velocity"),
        "mass": (sim.mass, units["mass"], "particle mass"),
        "rho": (sim.rho, units["density"], "SPH density (eq 2.5)"),
        "h": (sim.h, units["length"], "smoothing length"),
        "alpha": (sim.alpha, "1", "artificial viscosity parameter alpha"),
    }
    if sim.params.eos == "adiabatic":
        spec["u"] = (sim.u, units["energy"], "specific internal energy")
    data_vars = {name: ("particle", np.asarray(arr)[order], {"units": u, "long_name": ln})
                 for name, (arr, u, ln) in spec.items()}
    for name, (arr, u, ln) in (extra or {}).items():
        data_vars[name] = ("particle", np.asarray(arr), {"units": u, "long_name": ln})
    ds = xr.Dataset(data_vars, coords={"particle": ("particle", ids,
                                                    {"long_name": "particle id", "units": "1"})})
    sinks = getattr(sim, "sinks", None)
    if sinks is not None:  # the sink particles, on their own dimension (empty before the first)
        sink_spec = {
            "sink_x": (sinks.x[:, 0], units["length"], "sink x position"),
            "sink_y": (sinks.x[:, 1], units["length"], "sink y position"),
            "sink_z": (sinks.x[:, 2], units["length"], "sink z position"),
            "sink_vx": (sinks.v[:, 0], units["velocity"], "sink x velocity"),
            "sink_vy": (sinks.v[:, 1], units["velocity"], "sink y velocity"),
            "sink_vz": (sinks.v[:, 2], units["velocity"], "sink z velocity"),
            "sink_mass": (sinks.mass, units["mass"], "sink mass (the gas it took)"),
            "sink_spin_z": (sinks.spin[:, 2], f"{units['mass']} {units['length']} "
                            f"{units['velocity']}", "sink spin angular momentum, z"),
            "sink_t_form": (sinks.t_form, units["time"], "time the sink formed"),
            "sink_n_accreted": (sinks.n_accreted, "1", "gas particles the sink took"),
        }
        for name, (arr, u, ln) in sink_spec.items():
            ds[name] = ("sink", np.asarray(arr), {"units": u, "long_name": ln})
        ds = ds.assign_coords(sink=("sink", sinks.id, {"long_name": "sink id", "units": "1"}))
    ds.attrs.update({"time": sim.time, "time_units": units["time"]})
    ds.attrs.update(attrs)
    return ds
