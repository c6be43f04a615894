"""Snapshots in the formats other SPH codes read, and initial conditions from theirs.

- `write_gadget_hdf5`: GADGET/SWIFT-style HDF5 (`Header`, `Units`, `PartType0/Coordinates`,
  `Velocities`, `Masses`, `SmoothingLength`, `Density`, `ParticleIDs`; SWIFT's per-dataset unit
  attributes), in galsph's units: kpc, Msun, km/s (time unit kpc/(km/s), density Msun kpc^-3).
- `write_phantom`: a Phantom full dump (the Fortran-unformatted binary of Phantom's
  `readwrite_dumps`, as `sarracen.read_phantom` and splash read it), written here without
  sarracen, with udist = 1 kpc, umass = 1 Msun and utime = 1 kpc/(km/s) in cgs.
- `ics_from_phantom`: a Phantom dump read with sarracen (an optional dependency), converted
  from its udist/umass/utime to galsph's units, as the initial-conditions dataset `galsph ics`
  writes, so that `galsph disk --ics` runs it.

Phantom keeps one mass per particle type, not per particle: a snapshot whose masses differ is
refused.  Phantom's own code units set G = 1; galsph's (kpc, Msun, km/s) have
G = 4.30e-6, so a Phantom run with self-gravity from these dumps needs its units rescaled
(sarracen, splash and a hydro-only run read them as they are).
"""
import math
from pathlib import Path

import h5py
import numpy as np
import xarray as xr
import yaml

from . import units
from .errors import InputError
from .io import (DISK_SNAPSHOT_KINDS, atomic_write, provenance, read_dataset,
                 refuse_other_products)

FORMATS = ("gadget-hdf5", "phantom")
SNAPSHOT_VARIABLES = ("x", "y", "z", "vx", "vy", "vz", "mass", "h", "rho")
SNAPSHOT_KIND = "a disk snapshot (galsph disk, or galsph ics initial conditions)"
HFACT = 1.2  # rho = m (hfact / h)^3 (eq 2.7): the engine's and Phantom's default

# galsph's units in cgs: length kpc, mass Msun, velocity km/s, time kpc / (km/s)
UNIT_LENGTH_CM = units.KPC_CM
UNIT_MASS_G = units.MSUN_KG * 1e3
UNIT_VELOCITY_CM_S = 1e5
UNIT_TIME_S = UNIT_LENGTH_CM / UNIT_VELOCITY_CM_S
DENSITY_TO_CODE = {"Msun pc-3": 1.0 / units.MSUN_KPC3_IN_MSUN_PC3, "Msun kpc-3": 1.0,
                   "g cm-3": UNIT_LENGTH_CM ** 3 / UNIT_MASS_G}

# Phantom's dump layout: the capture pattern, and the eight kinds of header and array blocks
PHANTOM_MAGIC = (60769, 60878, 690706)
PHANTOM_IVERSION = 1
_KINDS = ("default_int", "int8", "int16", "int32", "int64", "default_real", "real4", "real8")
_DTYPES = {"default_int": "<i4", "int8": "<i1", "int16": "<i2", "int32": "<i4",
           "int64": "<i8", "default_real": "<f8", "real4": "<f4", "real8": "<f8"}


# --- reading a galsph snapshot ----------------------------------------------------------------

def find_snapshot(run_or_snapshot, time=None, flag="--time"):
    """The snapshot file `run_or_snapshot` names: itself if a file, else the last snapshot of
    that disk-run folder, or the one at `time` Myr; InputError (naming the option `flag` of
    the time) if there is none."""
    from .experiments.h2 import snapshot_series

    path = Path(run_or_snapshot)
    if path.is_dir():
        found = snapshot_series(path, flag=None)
        if time is None:
            return found[-1][1]
        for t, p in found:
            if math.isclose(t, time, rel_tol=1e-9, abs_tol=5e-3):
                return p
        have = ", ".join(f"{t:g}" for t, _ in found[:12]) + (", ..." if len(found) > 12 else "")
        raise InputError(f"{flag} {time:g}: {path} has no snapshot at {time:g} Myr "
                         f"(it has {have} Myr)")
    if time is not None:
        raise InputError(f"{flag} {time:g}: only for a run folder; {path} is a file")
    if not path.exists():
        raise InputError(f"no such file or folder: {path}")
    return path


def read_snapshot(run_or_snapshot, time=None, flag="--time"):
    """The checked disk snapshot (or initial conditions) that `run_or_snapshot` names (see
    `find_snapshot`)."""
    path = find_snapshot(run_or_snapshot, time, flag)
    ds = read_dataset(path, SNAPSHOT_KIND, SNAPSHOT_VARIABLES)
    refuse_other_products(ds, path, DISK_SNAPSHOT_KINDS)
    rho_units = ds["rho"].attrs.get("units", "Msun pc-3")
    if rho_units not in DENSITY_TO_CODE:
        raise InputError(f"{path}: rho in {rho_units!r}; expected one of "
                         f"{', '.join(DENSITY_TO_CODE)}")
    for name in SNAPSHOT_VARIABLES:
        if ds[name].dims != ("particle",) or not np.all(np.isfinite(ds[name].values)):
            raise InputError(f"{path}: {name!r} is not a finite value per particle")
    if ds.sizes["particle"] < 1:
        raise InputError(f"{path}: the snapshot has no particles")
    return ds


def _arrays(ds):
    """The particle arrays in galsph's code units (kpc, km/s, Msun, Msun kpc^-3, Myr)."""
    rho_units = ds["rho"].attrs.get("units", "Msun pc-3")
    out = {name: ds[name].values.astype(np.float64) for name in SNAPSHOT_VARIABLES}
    out["rho"] = out["rho"] * DENSITY_TO_CODE[rho_units]
    out["ids"] = ds["particle"].values.astype(np.int64)
    out["time_myr"] = float(ds.attrs.get("time", 0.0))
    return out


# --- GADGET / SWIFT HDF5 ----------------------------------------------------------------------

# SWIFT's unit exponents (length, mass, time) of each PartType0 dataset
_GADGET_FIELDS = {"Coordinates": (1, 0, 0), "Velocities": (1, 0, -1), "Masses": (0, 1, 0),
                  "SmoothingLength": (1, 0, 0), "Density": (-3, 1, 0), "ParticleIDs": (0, 0, 0),
                  "Temperatures": (0, 0, 0), "InternalEnergies": (2, 0, -2)}
_GADGET_DESCRIPTIONS = {
    "Coordinates": "Co-moving positions of the particles (kpc)",
    "Velocities": "Peculiar velocities of the particles (km/s)",
    "Masses": "Masses of the particles (Msun)",
    "SmoothingLength": "Smoothing lengths of the particles (kernel support 2h, galsph's h)",
    "Density": "SPH densities of the particles (Msun kpc^-3)",
    "ParticleIDs": "Unique IDs of the particles (galsph's `particle` coordinate)",
    "Temperatures": "Gas temperatures (K)",
    "InternalEnergies": "Specific internal energies ((km/s)^2)",
}


def write_gadget_hdf5(ds, path):
    """Write snapshot `ds` as a GADGET/SWIFT-style HDF5 file (gas as PartType0), atomically."""
    a = _arrays(ds)
    n = a["x"].size
    pos = np.stack([a["x"], a["y"], a["z"]], axis=1)
    fields = {"Coordinates": pos, "Velocities": np.stack([a["vx"], a["vy"], a["vz"]], axis=1),
              "Masses": a["mass"], "SmoothingLength": a["h"], "Density": a["rho"],
              "ParticleIDs": a["ids"].astype(np.uint64)}
    if "temperature" in ds:
        fields["Temperatures"] = ds["temperature"].values.astype(np.float64)
    if "u" in ds:
        fields["InternalEnergies"] = ds["u"].values.astype(np.float64)
    numpart = np.array([n, 0, 0, 0, 0, 0], dtype=np.uint32)
    extent = float(np.max(np.abs(pos))) if n else 1.0
    header = {
        "NumPart_ThisFile": numpart, "NumPart_Total": numpart,
        "NumPart_Total_HighWord": np.zeros(6, dtype=np.uint32),
        "MassTable": np.zeros(6, dtype=np.float64),
        "Time": a["time_myr"] / units.KPC_PER_KMS_IN_MYR,
        "Redshift": 0.0, "BoxSize": 2.0 * extent, "NumFilesPerSnapshot": 1, "Dimension": 3,
        "Omega0": 0.0, "OmegaLambda": 0.0, "HubbleParam": 1.0,
        "Flag_Sfr": 0, "Flag_Cooling": 0, "Flag_StellarAge": 0, "Flag_Metals": 0,
        "Flag_Feedback": 0, "Flag_DoublePrecision": 1, "Flag_Entropy_ICs": 0,
        "Time_in_Myr": a["time_myr"], "Code": "galsph",
        "Comment": "positions centred on the galaxy (-BoxSize/2 to BoxSize/2); not periodic",
    }
    unit_attrs = {"UnitLength_in_cm": UNIT_LENGTH_CM, "UnitMass_in_g": UNIT_MASS_G,
                  "UnitVelocity_in_cm_per_s": UNIT_VELOCITY_CM_S, "UnitTime_in_s": UNIT_TIME_S,
                  "UnitCurrent_in_cgs": 1.0, "UnitTemp_in_cgs": 1.0}
    with atomic_write(path) as tmp, h5py.File(tmp, "w") as f:
        hdr = f.create_group("Header")
        for key, value in header.items():  # strings as fixed-length ASCII, as SWIFT's
            hdr.attrs[key] = np.bytes_(value) if isinstance(value, str) else value
        grp = f.create_group("Units")
        for key, value in unit_attrs.items():
            grp.attrs[key] = value
        grp = f.create_group("PartType0")
        for name, data in fields.items():
            d = grp.create_dataset(name, data=data, compression="gzip", compression_opts=4,
                                   shuffle=True)
            el, em, et = _GADGET_FIELDS[name]
            d.attrs["U_L exponent"], d.attrs["U_M exponent"], d.attrs["U_t exponent"] = \
                float(el), float(em), float(et)
            d.attrs["U_I exponent"], d.attrs["U_T exponent"] = 0.0, \
                1.0 if name == "Temperatures" else 0.0
            d.attrs["a-scale exponent"], d.attrs["h-scale exponent"] = 0.0, 0.0
            d.attrs["Conversion factor to CGS (not including cosmological corrections)"] = (
                UNIT_LENGTH_CM ** el * UNIT_MASS_G ** em * UNIT_TIME_S ** et)
            d.attrs["Description"] = np.bytes_(_GADGET_DESCRIPTIONS[name])
        f.attrs["galsph_provenance"] = np.bytes_(yaml.safe_dump(
            {k: str(v) for k, v in ds.attrs.items() if k in ("galsph_version", "git_commit",
                                                             "created", "experiment")}))
    return Path(path)


# --- Phantom dumps ----------------------------------------------------------------------------

def _record(f, payload):
    """One Fortran unformatted sequential record: 4-byte length, the bytes, the length."""
    size = np.array([len(payload)], dtype="<i4").tobytes()
    f.write(size + payload + size)


def _tag(name):
    return name.ljust(16)[:16].encode("ascii")


def _write_phantom_file(f, header, arrays, identifier):
    """A Phantom dump of one MPI block: `header` maps each kind of _KINDS to a list of
    (tag, value); `arrays` each kind to a list of (tag, per-particle array); the sink block
    (Phantom's second block) is empty."""
    i1, i2, i3 = PHANTOM_MAGIC
    _record(f, np.array([i1], "<i4").tobytes() + np.array([float(i2)], "<f8").tobytes()
            + np.array([i2, PHANTOM_IVERSION, i3], "<i4").tobytes())
    _record(f, identifier.ljust(100)[:100].encode("ascii"))
    for kind in _KINDS:
        entries = header.get(kind, [])
        _record(f, np.array([len(entries)], "<i4").tobytes())
        if entries:
            _record(f, b"".join(_tag(t) for t, _ in entries))
            _record(f, np.array([v for _, v in entries], _DTYPES[kind]).tobytes())
    n = {len(a) for entries in arrays.values() for _, a in entries}
    if len(n) != 1:
        raise ValueError("the Phantom arrays differ in length")
    n = n.pop()
    _record(f, np.array([2], "<i4").tobytes())  # two blocks: the particles and the sinks
    counts = np.array([len(arrays.get(kind, [])) for kind in _KINDS], "<i4")
    _record(f, np.array([n], "<i8").tobytes() + counts.tobytes())
    _record(f, np.array([0], "<i8").tobytes() + np.zeros(8, "<i4").tobytes())
    for kind in _KINDS:
        for tag, values in arrays.get(kind, []):
            _record(f, _tag(tag))
            _record(f, np.ascontiguousarray(values, dtype=_DTYPES[kind]).tobytes())


def write_phantom(ds, path):
    """Write snapshot `ds` as a Phantom full dump (gas particles; units kpc, Msun,
    kpc/(km/s)), atomically.  Extra arrays: `iorig` (galsph's particle ids), `temperature`
    (K) and `phase` where the snapshot has them, `u` for an adiabatic run."""
    a = _arrays(ds)
    n = a["x"].size
    mass = a["mass"]
    if not np.allclose(mass, mass[0], rtol=1e-12, atol=0.0):
        raise InputError("a Phantom dump holds one mass per particle type: this snapshot's "
                         f"masses range from {mass.min():.6g} to {mass.max():.6g} Msun")
    temperature = ds["temperature"].values.astype(np.float64) if "temperature" in ds else None
    polyk = 0.0  # isothermal sound speed squared, (km/s)^2, where one temperature holds
    if temperature is not None and np.unique(temperature).size == 1:
        polyk = float(units.sound_speed(temperature[0])) ** 2
    gamma = 1.0 if "u" not in ds else 5.0 / 3.0
    header = {
        "default_int": [("nparttot", n), ("ntypes", 1), ("npartoftype", n), ("nblocks", 1),
                        ("nptmass", 0), ("ndustlarge", 0), ("ndustsmall", 0)],
        "int64": [("nparttot", n), ("npartoftype", n)],
        "default_real": [("time", a["time_myr"] / units.KPC_PER_KMS_IN_MYR), ("dtmax", 0.0),
                         ("gamma", gamma), ("rhozero", 0.0), ("RK2", 0.0), ("hfact", HFACT),
                         ("tolh", 1e-4), ("C_cour", 0.3), ("C_force", 0.25), ("alpha", 1.0),
                         ("alphau", 0.0), ("alphaB", 0.0), ("polyk", polyk), ("polyk2", 0.0),
                         ("qfacdisc", 0.75), ("massoftype", float(mass[0]))],
        "real8": [("udist", UNIT_LENGTH_CM), ("umass", UNIT_MASS_G), ("utime", UNIT_TIME_S),
                  ("umagfd", 1.0)],
    }
    arrays = {
        "int64": [("iorig", a["ids"])],
        "default_real": [("x", a["x"]), ("y", a["y"]), ("z", a["z"]), ("vx", a["vx"]),
                         ("vy", a["vy"]), ("vz", a["vz"])],
        "real4": [("h", a["h"])],
    }
    if "u" in ds:
        arrays["default_real"].append(("u", ds["u"].values))
    if temperature is not None:
        arrays["default_real"].append(("temperature", temperature))
    if "phase" in ds:
        arrays["int8"] = [("phase", ds["phase"].values.astype(np.int8))]
    with atomic_write(path) as tmp, open(tmp, "wb") as f:
        _write_phantom_file(f, header, arrays,
                            "FT:galsph export (Phantom full dump, units kpc Msun km/s)")
    return Path(path)


def export(run_or_snapshot, fmt, out, time=None):
    """Read the snapshot `run_or_snapshot` names (see find_snapshot) and write it to `out` in
    format `fmt` (one of FORMATS); returns (out, the snapshot's path).  Every check comes
    before the output is opened (write_phantom refuses unequal masses first)."""
    if fmt not in FORMATS:
        raise InputError(f"--format {fmt}: unknown (use one of {', '.join(FORMATS)})")
    source = find_snapshot(run_or_snapshot, time)
    if source.absolute() == Path(out).absolute():
        raise InputError(f"--out {out}: would overwrite the snapshot it exports")
    ds = read_snapshot(source)
    (write_gadget_hdf5 if fmt == "gadget-hdf5" else write_phantom)(ds, out)
    return Path(out), source


# --- initial conditions from a Phantom dump ---------------------------------------------------

def read_phantom_dump(path):
    """The gas particles of a Phantom dump as a sarracen DataFrame (its `params` the header);
    InputError if sarracen is missing or the file is not a Phantom dump galsph can use."""
    try:
        import sarracen
    except ImportError as exc:  # sarracen 1.4 also imports scikit-learn without requiring it
        raise InputError(f"--from-phantom needs sarracen, which cannot be imported ({exc}; "
                         "pip install sarracen scikit-learn)") from None
    path = Path(path)
    if not path.is_file():
        raise InputError(f"no such file: {path}")
    try:
        frames = sarracen.read_phantom(str(path), separate_types="sinks")
    except Exception as exc:  # AssertionError, ValueError, struct errors...
        reason = " ".join(str(exc).split()) or type(exc).__name__
        raise InputError(f"{path} is not a readable Phantom dump ({reason})") from None
    if isinstance(frames, list):
        raise InputError(f"{path}: the dump holds {len(frames[1])} sink particles, which galsph "
                         "cannot run")
    sdf = frames
    if "itype" in sdf.columns and sdf["itype"].nunique() > 1:
        raise InputError(f"{path}: the dump holds several particle types "
                         f"({sorted(map(int, sdf['itype'].unique()))}); galsph runs gas alone")
    missing = [c for c in ("x", "y", "z", "vx", "vy", "vz", "h") if c not in sdf.columns]
    missing += [p for p in ("massoftype", "udist", "umass", "utime") if p not in sdf.params]
    if missing:
        raise InputError(f"{path}: the Phantom dump lacks {', '.join(missing)}")
    if len(sdf) < 2:
        raise InputError(f"{path}: the dump has fewer than two gas particles")
    return sdf


def ics_from_phantom(path, potential="{}", temperature=None):
    """Disk initial conditions (the dataset `galsph ics` writes: experiment `disk_ics`, the
    variables ICS_VARIABLES plus h, rho and, where known, temperature and phase) from the
    Phantom dump at `path`, converted from its udist, umass, utime to kpc, Msun, km/s.

    `potential`: the YAML mapping of GalacticPotential options stored as the `potential`
    attribute (`{}`: the thesis's potential).  `temperature` (K) sets every particle's;
    otherwise the dump's `temperature` array, else its isothermal `polyk` (mu = MU_GAS)."""
    from .potentials import GalacticPotential

    try:
        options = yaml.safe_load(potential) if isinstance(potential, str) else potential
    except yaml.YAMLError as exc:
        raise InputError(f"--potential: not YAML ({' '.join(str(exc).split())})") from None
    options = {} if options is None else options
    if not isinstance(options, dict):
        raise InputError(f"--potential {potential!r}: expected a YAML mapping of options")
    try:
        GalacticPotential(**options)
    except (TypeError, ValueError) as exc:
        raise InputError(f"--potential: {exc}") from None
    sdf = read_phantom_dump(path)
    p = sdf.params
    to_kpc = float(p["udist"]) / UNIT_LENGTH_CM
    to_msun = float(p["umass"]) / UNIT_MASS_G
    to_kms = float(p["udist"]) / float(p["utime"]) / UNIT_VELOCITY_CM_S
    to_myr = float(p["utime"]) / units.MYR_S
    n = len(sdf)
    x, y, z = (sdf[c].to_numpy(np.float64) * to_kpc for c in ("x", "y", "z"))
    vx, vy, vz = (sdf[c].to_numpy(np.float64) * to_kms for c in ("vx", "vy", "vz"))
    h = sdf["h"].to_numpy(np.float64) * to_kpc
    mass = np.full(n, float(p["massoftype"]) * to_msun)
    hfact = float(p.get("hfact", HFACT))
    rho = mass * (hfact / h) ** 3 * units.MSUN_KPC3_IN_MSUN_PC3
    ids = sdf["iorig"].to_numpy(np.int64) if "iorig" in sdf.columns else np.arange(n)
    if np.unique(ids).size != n:
        ids = np.arange(n)
    for name, arr in (("positions", x), ("velocities", vx), ("h", h), ("mass", mass)):
        if not np.all(np.isfinite(arr)):
            raise InputError(f"{path}: the dump's {name} are not all finite")
    data = {}
    if temperature is not None:
        if not (math.isfinite(temperature) and temperature > 0):
            raise InputError(f"--temperature {temperature}: must be a positive number of K")
        temp = np.full(n, float(temperature))
    elif "temperature" in sdf.columns:
        temp = sdf["temperature"].to_numpy(np.float64)
    elif float(p.get("polyk", 0.0)) > 0:
        cs2 = float(p["polyk"]) * to_kms ** 2  # (km/s)^2
        temp = np.full(n, cs2 * 1e6 * units.MU_GAS * units.M_H_KG / units.K_B_SI)
    else:
        temp = None
    if temp is not None:
        data["temperature"] = ("particle", temp, {"units": "K", "long_name": "gas temperature "
                                                  "(isothermal, kept by each particle)"})
        if "phase" in sdf.columns and temperature is None:
            phase = sdf["phase"].to_numpy(np.int8)
        else:
            phase = (temp > temp.min()).astype(np.int8) if np.unique(temp).size == 2 \
                else np.zeros(n, np.int8)
        data["phase"] = ("particle", phase, {"units": "1", "long_name": "thermal phase",
                                             "flag_values": np.array([0, 1], dtype=np.int8),
                                             "flag_meanings": "cold warm"})
    spec = {"x": (x, "kpc", "x position"), "y": (y, "kpc", "y position"),
            "z": (z, "kpc", "z position"), "vx": (vx, "km s-1", "x velocity"),
            "vy": (vy, "km s-1", "y velocity"), "vz": (vz, "km s-1", "z velocity"),
            "mass": (mass, "Msun", "particle mass"),
            "h": (h, "kpc", "smoothing length (from the Phantom dump)"),
            "rho": (rho, "Msun pc-3", "density mass (hfact/h)^3 (eq 2.7)")}
    data.update({k: ("particle", v, {"units": u, "long_name": ln})
                 for k, (v, u, ln) in spec.items()})
    t_myr = float(p.get("time", 0.0)) * to_myr
    two_phase = temp is not None and np.unique(temp).size == 2
    config = {"experiment": "disk_ics", "from_phantom": str(path), "potential": options,
              "temperature": None if temperature is None else float(temperature)}
    attrs = {"experiment": "disk_ics", "thesis_section": "6.1" if two_phase else "4.5",
             "time": t_myr, "time_units": "Myr", "n_particles": int(n),
             "two_phase": int(two_phase), "disk_mass": float(mass.sum()),
             "disk_mass_units": "Msun", "hfact": hfact,
             "potential_class": "GalacticPotential",
             "potential": yaml.safe_dump(options, sort_keys=True),
             "source": f"Phantom dump {Path(path).name} ({str(p.get('file_identifier', ''))})"}
    attrs.update(provenance(config))
    order = np.argsort(ids, kind="stable")
    ds = xr.Dataset(data, coords={"particle": ("particle", ids, {"long_name": "particle id",
                                                                  "units": "1"})}, attrs=attrs)
    return ds.isel(particle=order)
