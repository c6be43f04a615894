"""H2 post-processed over a disk run, and the single-parcel test (thesis Sections 5.1.1-5.1.2,
5.3.2; the model and its integration: galsph.chem.h2).

`post_process(run_dir, ...)`: the snapshot series of one `galsph disk` run -> a Dataset of the
H2 fraction f = 2 n(H2)/n_p of every particle at every snapshot (dims time x particle).  As in
Section 5.1.2, f = 0 everywhere at the first snapshot (a zoom re-simulation takes its particles'
fractions there from the run it came from: `initial`); each later snapshot advances every particle
from the previous one with the density and temperature of the current one and the column of the
previous one, N(H2) = n(H2) H (H the local disk scale height, galsph.chem.columns), unless the
options say otherwise.  A disk-mass factor F multiplies every particle mass and density (the runs
need not be redone: without self-gravity an isothermal run is unchanged by a change of mass
units, Section 5.3.2); a photodissociation factor G multiplies zeta_diss(0).  In a run with
sink particles (Chapter 7) a particle a sink has accreted is no longer gas: from the first
snapshot without it its fraction is NaN, and the totals are those of the gas left.

`run_parcel(...)`: one parcel at fixed n_p and T (Fig 5.1), its column either accumulated
behind a shock, N_H = n0 v0 t (pre-shock n0 = 1 cm^-3, v0 = 15 km/s as the thesis states; the
layer's length is then n0 v0 t / n_p), or over a fixed length.
"""
import logging
import math
import time as _time
from pathlib import Path

import numpy as np
import xarray as xr

from .. import units
from ..chem import columns as chem_columns
from ..chem import h2 as chem
from ..errors import InputError
from ..io import DATASET_KINDS, describe_dataset, provenance, refuse_other_products
from ..names import SNAPSHOT_PATTERN
from ..parallel import set_threads
from .disk import self_gravitating

log = logging.getLogger(__name__)

REQUIRED = ("x", "y", "z", "mass", "rho", "h", "temperature")
DENSITY_TO_G_CM3 = {"Msun pc-3": units.MSUN_PC3_IN_G_CM3, "g cm-3": 1.0,
                    "Msun kpc-3": units.MSUN_PC3_IN_G_CM3 * 1e-9}
PARCEL_COLUMNS = ("shock", "fixed")
SHOCK_N0 = 1.0  # cm^-3, Section 5.1.1
SHOCK_V0 = 15.0  # km/s
FIXED_LENGTH_PC = 10.0
TIME_ATOL = 1e-6  # Myr: two times within it are the same snapshot's


def h2_time_index(h2, t_myr):
    """Index of t (Myr) in an H2 dataset's `time` (to TIME_ATOL); InputError if absent."""
    times = np.asarray(h2["time"].values, dtype=float)
    k = np.flatnonzero(np.isclose(times, t_myr, rtol=0.0, atol=TIME_ATOL))
    if k.size == 0:
        have = f"{times.min():g}-{times.max():g} Myr" if times.size else "none"
        raise InputError(f"time {t_myr:g} Myr is not in the H2 dataset (it has {have})")
    return int(k[0])


def snapshot_series(run_dir, flag="--run-dir"):
    """[(time in Myr, path)] of the snapshots of a disk run folder, in time order; InputError
    (naming the option `flag`, if any) for a missing folder, none, or two at the same time."""
    run_dir = Path(run_dir)
    where = f"{flag} {run_dir}" if flag else str(run_dir)
    if not run_dir.is_dir():
        raise InputError(f"{where}: no such folder")
    found = []
    for p in run_dir.iterdir():
        m = SNAPSHOT_PATTERN.match(p.name)
        if m:
            found.append((float(m.group(1)), p))
    if not found:
        raise InputError(f"{where}: holds no snapshot_<t>Myr.nc files")
    found.sort()
    times = [t for t, _ in found]
    if len(set(times)) < len(times):
        raise InputError(f"{where}: two snapshots have the same time")
    return found


SNAPSHOT_KIND = DATASET_KINDS["disk"]


def _missing(ds):
    """What of REQUIRED (and the particle coordinate) dataset `ds` lacks."""
    missing = [v for v in REQUIRED if v not in ds]
    return missing + ([] if "particle" in ds.coords else ["the particle coordinate"])


def _not_a_snapshot(path, ds, missing):
    return InputError(f"{path} is not {SNAPSHOT_KIND}: it lacks {', '.join(missing)} "
                      f"(it looks like {describe_dataset(ds)})")


def check_series(series):
    """InputError unless every snapshot of `series` (snapshot_series) can be opened and holds
    the variables the post-processing reads (REQUIRED): checked on the files' headers, before
    anything is computed, so that a bad last snapshot does not stop a long run at its end."""
    for _, path in series:
        try:
            with xr.open_dataset(path, engine="netcdf4") as ds:
                missing = _missing(ds)
                if missing:
                    raise _not_a_snapshot(path, ds, missing)
                refuse_other_products(ds, path)
                rho_units = ds["rho"].attrs.get("units", "Msun pc-3")
                if rho_units not in DENSITY_TO_G_CM3:
                    raise InputError(f"{path}: rho in {rho_units!r}; expected one of "
                                     f"{', '.join(DENSITY_TO_G_CM3)}")
        except InputError:
            raise
        except Exception as exc:  # netCDF4 raises OSError, ValueError, RuntimeError...
            raise InputError(f"{path} is not a readable netCDF dataset ({exc})") from None


def _read_variables(path):
    """The variables of a snapshot that the post-processing needs, loaded (the velocities and
    the rest are skipped: reading is most of the cost); InputError if unreadable."""
    path = Path(path)
    if not path.is_file():
        raise InputError(f"no such file: {path}")
    try:
        with xr.open_dataset(path, engine="netcdf4") as ds:
            keep = [v for v in (*REQUIRED, "phase", "parent", "sink_mass") if v in ds]
            return ds[keep].load()
    except Exception as exc:  # netCDF4 raises OSError, ValueError, RuntimeError...
        raise InputError(f"{path} is not a readable netCDF dataset ({exc})") from None


def read_frame(path, ids=None):
    """The arrays of one snapshot, in particle-id order: x y z h (kpc), mass (Msun), rho (g cm-3),
    temperature (K), phase, ids; checked against `ids` (those of the previous frame): the same,
    or, where the snapshot holds sinks, those ids less the particles the sinks accreted."""
    ds = _read_variables(path)
    missing = _missing(ds)
    if missing:
        raise _not_a_snapshot(path, ds, missing)
    ds = ds.sortby("particle")
    rho_units = ds["rho"].attrs.get("units", "Msun pc-3")
    if rho_units not in DENSITY_TO_G_CM3:
        raise InputError(f"{path}: rho in {rho_units!r}; expected one of "
                         f"{', '.join(DENSITY_TO_G_CM3)}")
    frame = {v: ds[v].values.astype(np.float64) for v in REQUIRED}
    frame["rho"] = frame["rho"] * DENSITY_TO_G_CM3[rho_units]
    frame["ids"] = ds["particle"].values
    frame["phase"] = ds["phase"].values if "phase" in ds else np.zeros(ds.sizes["particle"],
                                                                     dtype=np.int8)
    frame["parent"] = ds["parent"].values if "parent" in ds else frame["ids"]
    frame["time"] = float(ds.attrs.get("time", np.nan))
    frame["config"] = str(ds.attrs.get("config", ""))
    if ids is not None and (frame["ids"].shape != ids.shape or np.any(frame["ids"] != ids)):
        kept = np.isin(frame["ids"], ids)
        if "sink_mass" not in ds or frame["ids"].size > ids.size or not kept.all():
            raise InputError(f"{path}: its particle ids differ from the previous snapshot's"
                             + ("" if "sink_mass" in ds else " (and it holds no sinks that "
                                "could have accreted the missing ones)"))
    for v in ("rho", "temperature", "h", "mass"):
        if np.any(~(frame[v] > 0)):
            raise InputError(f"{path}: {v} must be positive and finite for every particle")
    return frame


def _check_factor(name, value):
    if not (isinstance(value, (int, float, np.number)) and math.isfinite(value) and value > 0):
        raise InputError(f"{name}={value!r}: must be a positive number")
    return float(value)


def h2_options(column="scale-height", substeps=1, column_time="previous",
               scale_height_cell=0.25, scale_height_fraction=chem_columns.SCALE_HEIGHT_FRACTION,
               scale_height_min_particles=16):
    """The post-processing options, checked; returns a dict."""
    if column not in chem_columns.COLUMN_MODELS:
        raise InputError(f"column={column!r}: choose one of "
                         f"{', '.join(chem_columns.COLUMN_MODELS)}")
    if column_time not in chem.COLUMN_TIMES:
        raise InputError(f"column_time={column_time!r}: choose one of "
                         f"{', '.join(chem.COLUMN_TIMES)}")
    if not (isinstance(substeps, (int, np.integer)) and substeps >= 1):
        raise InputError(f"substeps={substeps!r}: must be an integer >= 1")
    if not (math.isfinite(scale_height_cell) and scale_height_cell > 0):
        raise InputError(f"scale_height_cell={scale_height_cell!r}: must be > 0 kpc")
    if not 0 < scale_height_fraction < 1:
        raise InputError(f"scale_height_fraction={scale_height_fraction!r}: must lie in (0, 1)")
    if not (isinstance(scale_height_min_particles, (int, np.integer))
            and scale_height_min_particles >= 1):
        raise InputError(f"scale_height_min_particles={scale_height_min_particles!r}: must be "
                         "an integer >= 1")
    return {"column": column, "substeps": int(substeps), "column_time": column_time,
            "scale_height_cell": float(scale_height_cell),
            "scale_height_fraction": float(scale_height_fraction),
            "scale_height_min_particles": int(scale_height_min_particles)}


def frame_column_length(frame, options):
    """Column length (cm) of every particle of a frame."""
    if options["column"] == "scale-height":
        length = chem_columns.local_scale_height(
            frame["x"], frame["y"], frame["z"], frame["mass"], cell=options["scale_height_cell"],
            fraction=options["scale_height_fraction"],
            min_particles=options["scale_height_min_particles"])
    else:
        length = chem_columns.smoothing_length_column(frame["h"])
    return length * units.KPC_CM


def initial_fractions(initial, t0, parents, factor_m, factor_g, options, params):
    """The H2 fraction at t0 of each particle, from `initial`, the post-processing of the run a
    zoom re-simulation (`experiments.zoom`) came from: the fraction of its `parents` (a
    particle's own id if it was not split).  InputError unless `initial` was made with the
    same factors, model and column options and has a frame at t0 and every parent."""
    where = "--initial"
    if not ({"h2_fraction", "time", "particle"} <= set(initial.variables)):
        raise InputError(f"{where}: not the output of galsph h2")
    for name, value in (("disk_mass_factor", factor_m), ("photodissociation_factor", factor_g)):
        if name in initial.coords and not math.isclose(float(initial[name]), value):
            raise InputError(f"{where}: made with {name} {float(initial[name]):g}, this run "
                             f"{value:g}")
    wanted = {**{k: v for k, v in params.as_dict().items() if k != "photodissociation_factor"},
              **options}
    for name, value in wanted.items():
        have = initial.attrs.get(name)
        if have is not None and not (int(value) if isinstance(value, bool) else value) == have:
            raise InputError(f"{where}: made with {name} = {have}, this run {value}")
    times = initial["time"].values
    k = np.flatnonzero(np.isclose(times, t0, rtol=0.0, atol=1e-6))
    if k.size == 0:
        raise InputError(f"{where}: has no frame at {t0:g} Myr, the first snapshot here")
    ids = initial["particle"].values
    order = np.argsort(ids)
    pos = np.searchsorted(ids[order], parents)
    pos = np.minimum(pos, ids.size - 1)
    if not np.array_equal(ids[order][pos], parents):
        raise InputError(f"{where}: lacks particles this run came from (not its global run?)")
    return initial["h2_fraction"].values[k[0]][order][pos].astype(np.float64)


def post_process(run_dir, disk_mass_factor=1.0, photodissociation_factor=1.0, params=None,
                 threads=None, progress=False, initial=None, **options):
    """H2 fraction of every particle of a disk run at every snapshot (see the module docstring).

    `params` (galsph.chem.h2.H2Parameters) sets the constants of eqs 5.3-5.4 (its own
    photodissociation factor is replaced by `photodissociation_factor`); `options` are those of
    `h2_options`.  `initial` (a Dataset of this function, or its path) starts a zoom
    re-simulation from the H2 of the run it came from (`initial_fractions`) instead of 0.
    Returns a Dataset: h2_fraction (time, particle; NaN once a sink has accreted the
    particle), h2_mass, gas_mass, h2_mass_fraction, column_length_median (time), temperature
    (particle, at its last snapshot as gas), scalar coordinates disk_mass_factor and
    photodissociation_factor, and every parameter as an attribute.
    """
    import dataclasses

    factor_m = _check_factor("disk_mass_factor", disk_mass_factor)
    factor_g = _check_factor("photodissociation_factor", photodissociation_factor)
    options = h2_options(**options)
    params = dataclasses.replace(params or chem.H2Parameters(),
                                 photodissociation_factor=factor_g)
    set_threads(threads)
    series = snapshot_series(run_dir)
    check_series(series)
    start = _time.perf_counter()
    p = params.as_array()
    mode = chem.COLUMN_MODES[options["column_time"]]
    times = np.array([t for t, _ in series])
    frames = iter(series)
    bar = None
    if progress:
        from tqdm import tqdm

        bar = tqdm(total=len(series), unit="snapshot", desc=f"h2 {Path(run_dir).name}")
    _, first_path = next(frames)
    prev = read_frame(first_path)
    if factor_m != 1.0 and self_gravitating(prev["config"]):
        raise InputError(f"disk_mass_factor={factor_m:g}: {run_dir} ran with self-gravity, so "
                         "its gas moves as its mass makes it; another disk mass needs its own "
                         "run (galsph disk --disk-mass)")
    ids = prev["ids"]
    n = ids.shape[0]
    f = np.zeros(n)
    initial_source = ""
    if initial is not None:
        if isinstance(initial, (str, Path)):
            initial_source = str(initial)
            initial = _read_initial(initial)
        f = initial_fractions(initial, times[0], prev["parent"], factor_m, factor_g, options,
                              params)
    out = np.zeros((len(series), n), dtype=np.float32)
    out[0] = f
    prev_np = chem.number_density(prev["rho"] * factor_m)
    prev_len = frame_column_length(prev, options)
    length_median = [float(np.median(prev_len)) / units.PC_CM]
    mass = prev["mass"] * factor_m
    h2_mass = [float(np.sum(mass * f))]
    gas_mass = [float(mass.sum())]
    if bar is not None:
        bar.update(1)
    alive = np.arange(n)  # positions in `ids` of the particles still gas
    temperature = prev["temperature"].copy()
    for k, (t_now, path) in enumerate(frames, start=1):
        now = read_frame(path, ids[alive])
        if now["ids"].size < alive.size:  # accreted by sinks since the previous snapshot
            left = np.searchsorted(ids[alive], now["ids"])
            alive = alive[left]
            f, prev_np, prev_len = f[left], prev_np[left], prev_len[left]
            prev = {**prev, "temperature": prev["temperature"][left]}
        now_np = chem.number_density(now["rho"] * factor_m)
        now_len = frame_column_length(now, options)
        dt = (t_now - times[k - 1]) * units.MYR_S
        f = chem.advance_frame(f, prev_np, now_np, prev["temperature"], now["temperature"],
                               prev_len, now_len, dt, options["substeps"], p, mode)
        if alive.size < n:
            out[k] = np.nan
            out[k, alive] = f
        else:
            out[k] = f
        temperature[alive] = now["temperature"]
        mass = now["mass"] * factor_m
        h2_mass.append(float(np.sum(mass * f)))
        gas_mass.append(float(mass.sum()))
        length_median.append(float(np.median(now_len)) / units.PC_CM)
        prev, prev_np, prev_len = now, now_np, now_len
        if bar is not None:
            bar.update(1)
    if bar is not None:
        bar.close()
    wall = _time.perf_counter() - start
    h2_mass = np.array(h2_mass)
    gas_mass = np.array(gas_mass)
    config = {"experiment": "h2", "thesis_section": "5.1.2", "run_dir": str(run_dir),
              "disk_mass_factor": factor_m, "photodissociation_factor": factor_g,
              **params.as_dict(), **options,
              **({"initial": initial_source or "a dataset"} if initial is not None else {})}
    attrs = {"experiment": "h2", "thesis_section": "5.1.2", "run": Path(run_dir).name,
             "n_particles": n, "n_snapshots": len(series), "wall_time_s": wall,
             "cost_per_particle_snapshot_s": wall / (n * max(len(series) - 1, 1)),
             "run_config": prev["config"],
             **{k: (int(v) if isinstance(v, bool) else v) for k, v in params.as_dict().items()
                if k != "photodissociation_factor"},
             **options, **provenance(config)}
    ds = xr.Dataset(
        {"h2_fraction": (("time", "particle"), out,
                         {"units": "1", "long_name": "fraction of hydrogen nuclei in H2, "
                          "2 n(H2)/n_p (the H2 mass fraction of the hydrogen)"}),
         "h2_mass": ("time", h2_mass, {"units": "Msun", "long_name": "total H2 mass"}),
         "gas_mass": ("time", gas_mass, {"units": "Msun",
                                         "long_name": "total gas mass (times the disk-mass "
                                         "factor)"}),
         "h2_mass_fraction": ("time", h2_mass / gas_mass,
                              {"units": "1", "long_name": "H2 mass / gas mass"}),
         "column_length_median": ("time", np.array(length_median),
                                  {"units": "pc", "long_name": f"median column length "
                                   f"({options['column']})"}),
         "temperature": ("particle", temperature,
                         {"units": "K", "long_name": "gas temperature (last snapshot as gas)"})},
        coords={"time": ("time", times, {"units": "Myr", "long_name": "time"}),
                "particle": ("particle", ids, {"units": "1", "long_name": "particle id"}),
                "disk_mass_factor": ((), factor_m, {"units": "1", "long_name":
                                                    "factor on every particle mass and density"}),
                "photodissociation_factor": ((), factor_g, {"units": "1", "long_name":
                                                            "factor on zeta_diss(0)"})},
        attrs=attrs)
    log.info("h2 %s: %d particles x %d snapshots in %.1f s; H2 fraction at the end %.4f",
             Path(run_dir).name, n, len(series), wall, ds["h2_mass_fraction"].values[-1])
    return ds


def _read_initial(path):
    """The H2 dataset `path` (galsph h2 output), loaded; InputError if unreadable."""
    try:
        with xr.open_dataset(path, engine="netcdf4") as ds:
            return ds.load()
    except Exception as exc:  # netCDF4 raises OSError, ValueError, RuntimeError...
        raise InputError(f"--initial {path}: not a readable netCDF dataset ({exc})") from None


# --- the single parcel (Fig 5.1) --------------------------------------------------------------

def parcel_length_cm(times_myr, n_p, column, column_length_pc=FIXED_LENGTH_PC, n0=SHOCK_N0,
                     v0=SHOCK_V0):
    """Column length (cm) of the parcel at each time: n0 v0 t / n_p (shock) or fixed."""
    t = np.asarray(times_myr, dtype=np.float64)
    if column == "shock":
        return n0 * v0 * 1e5 * t * units.MYR_S / n_p
    if column == "fixed":
        return np.full_like(t, column_length_pc * units.PC_CM)
    raise InputError(f"column={column!r}: choose one of {', '.join(PARCEL_COLUMNS)}")


def run_parcel(n_p, temperature, t_end, column, column_length_pc=FIXED_LENGTH_PC, n0=SHOCK_N0,
               v0=SHOCK_V0, params=None, output_every=0.1, step=1e-3,
               method="exponential-midpoint", reference=True):
    """One parcel from f = 0 at t = 0 to t_end Myr (Fig 5.1; see the module docstring).

    Integrated with `method` (galsph.chem.h2.integrate_track) in steps of `step` Myr, written
    every `output_every` Myr; with `reference`, also the scipy Radau solution and the largest
    difference between the two.  Returns a Dataset on dimension time: h2_fraction
    (2 n(H2)/n_p), h2_over_np (n(H2)/n_p, at most 1/2, the quantity the thesis says Fig 5.1
    plots), column_h2, column_h, f_shield.
    """
    for name, value in (("n_p", n_p), ("temperature", temperature), ("t_end", t_end),
                        ("output_every", output_every), ("step", step), ("n0", n0), ("v0", v0),
                        ("column_length_pc", column_length_pc)):
        if not (isinstance(value, (int, float, np.number)) and math.isfinite(value)
                and value > 0):
            raise InputError(f"{name}={value!r}: must be a positive number")
    if column not in PARCEL_COLUMNS:
        raise InputError(f"column={column!r}: choose one of {', '.join(PARCEL_COLUMNS)}")
    if method == "reference" or method not in chem.METHODS:
        raise InputError(f"method={method!r}: choose exponential, exponential-current, "
                         "exponential-midpoint or euler")
    params = params or chem.H2Parameters()
    n_out = int(round(t_end / output_every))
    if n_out < 1 or not math.isclose(n_out * output_every, t_end, rel_tol=1e-9):
        raise InputError(f"t_end={t_end} Myr is not a whole number of output intervals "
                         f"({output_every} Myr)")
    steps = max(1, int(math.ceil(output_every / step - 1e-9)))
    times = np.linspace(0.0, t_end, n_out + 1)
    length = parcel_length_cm(times, n_p, column, column_length_pc, n0, v0)
    start = _time.perf_counter()
    f = chem.integrate_track(times, n_p, temperature, length, params, method=method,
                             steps=steps)
    wall = _time.perf_counter() - start
    column_h = n_p * length
    column_h2 = 0.5 * f * column_h
    p = params.as_array()
    shield = np.array([chem.self_shielding(c, p[3], p[4]) for c in column_h2])
    data = {"h2_fraction": ("time", f, {"units": "1", "long_name": "2 n(H2)/n_p"}),
            "h2_over_np": ("time", 0.5 * f, {"units": "1", "long_name": "n(H2)/n_p"}),
            "column_h2": ("time", column_h2, {"units": "cm-2", "long_name": "N(H2)"}),
            "column_h": ("time", column_h, {"units": "cm-2",
                                            "long_name": "N_H, column of H nuclei"}),
            "f_shield": ("time", shield, {"units": "1",
                                          "long_name": "self-shielding factor (eq 5.4)"})}
    attrs = {}
    if reference:
        ref = chem.integrate_track(times, n_p, temperature, length, params, method="reference")
        data["h2_fraction_reference"] = ("time", ref, {"units": "1", "long_name":
                                                       "2 n(H2)/n_p, scipy Radau, rtol 1e-10"})
        attrs["max_difference_from_reference"] = float(np.max(np.abs(f - ref)))
    config = {"experiment": "h2-parcel", "thesis_figure": "5.1", "n_p": float(n_p),
              "temperature": float(temperature), "t_end": float(t_end), "column": column,
              "column_length_pc": float(column_length_pc), "n0": float(n0), "v0": float(v0),
              "output_every": float(output_every), "step": float(step), "method": method,
              **params.as_dict()}
    attrs.update({"experiment": "h2-parcel", "thesis_figure": "5.1", "n_p": float(n_p),
                  "temperature": float(temperature), "column": column,
                  "column_length_pc": float(column_length_pc), "n0": float(n0),
                  "v0": float(v0), "method": method, "steps_per_output": steps,
                  "wall_time_s": wall, "dust": int(params.dust),
                  "photodissociation_factor": params.photodissociation_factor,
                  **provenance(config)})
    return xr.Dataset(data, coords={"time": ("time", times, {"units": "Myr",
                                                             "long_name": "time"})},
                      attrs=attrs)
