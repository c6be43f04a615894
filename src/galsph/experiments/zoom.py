"""Zoom re-simulation of a section of a disk run (thesis Section 7.2, Fig 7.3).

"Taking a section of a global model and repeating at higher resolution": the particles that lie
in a square section (all z) of a disk run at time T, plus a buffer, are traced back to the run's
snapshot at T0 (their Lagrangian region), split K ways there (`ics.split`), and the whole disk
is run again from T0 to T with the mixed particle set, in the same potential, with the same
engine, viscosity and timestepping as the global run, so that the coarse gas around the section
still feeds it.  The run writes what `galsph disk` writes, with two more variables per
particle: `refinement` (1 coarse, K refined) and `parent` (the id of the particle of the global
run a child came from; a coarse particle's own id).

Contamination: coarse particles that enter the section by T carry K times a fine particle's
mass.  `zoom_report.csv` gives the coarse mass fraction inside the section at T; above
CONTAMINATION_LIMIT the run is reported as failed (a wider `buffer` is the cure).  The report
also gives the particle masses and counts and the wall time of the zoom beside that of the
global run over the same interval (`interval_wall_s`): the cost of the zoom's resolution.
"""
import csv
import logging
import math
from pathlib import Path

import numpy as np
import pandas as pd
import xarray as xr
import yaml

from ..analysis.pattern import snapshot_potential
from ..errors import InputError, SimulationError
from ..export import DENSITY_TO_CODE, read_snapshot
from ..io import atomic_write, csv_header
from ..ics.split import split_particles
from .disk import run_disk

log = logging.getLogger(__name__)

# The largest coarse mass fraction allowed inside the section at T.  One coarse particle weighs
# K fine ones (80 for Fig 7.3), more than a 30-particle cloud of the thesis's catalogues
# (Section 6.2), so the clouds are only trusted where coarse particles are rare; 1% of the
# section's mass keeps the section's mass budget (and its H2 fraction) within 1% of an
# uncontaminated one, below the precision the thesis quotes.
CONTAMINATION_LIMIT = 0.01
# the buffer around the section, as a fraction of its side, when none is given
BUFFER_FRACTION = 0.5
# what a zoom adds to the snapshot variables of a disk run
ZOOM_VARIABLES = ("refinement", "parent")
REPORT_NAME = "zoom_report.csv"
# the frames of a section's centre (`in_section`)
FRAMES = ("snapshot", "pattern")


def in_section(ds, centre, half, frame="snapshot"):
    """Whether the particles of snapshot `ds` lie in the square of half-side `half` about
    `centre` (kpc), all z: in the snapshot's own (inertial) frame, or in the frame that rotates
    with the spiral pattern (`analysis.pattern`, the frame of the map figures)."""
    if frame == "pattern":
        from ..analysis.pattern import pattern_positions

        x, y = pattern_positions(ds)
    else:
        x, y = ds.x.values, ds.y.values
    return (np.abs(x - centre[0]) <= half) & (np.abs(y - centre[1]) <= half)


def run_config(snapshot, where):
    """The configuration a disk run recorded in its snapshots; InputError if it is not one."""
    try:
        config = yaml.safe_load(str(snapshot.attrs.get("config", ""))) or {}
    except yaml.YAMLError:
        config = {}
    if not isinstance(config, dict) or config.get("experiment") != "disk":
        raise InputError(f"{where}: not a snapshot of a `galsph disk` run (its `config` "
                         "attribute names no disk experiment)")
    return config


def zoom_ics(coarse_t0, final, centre, size, factor, buffer, frame="snapshot"):
    """Initial conditions at T0 for the zoom: the particles of `coarse_t0` (the global run's
    snapshot at T0) that are in the section of side `size` about `centre` plus `buffer` in
    `final` (its snapshot at T; `frame` as in `in_section`) are split `factor` ways, the
    others kept.

    Returns the Dataset (in id order, children with new ids after the largest) and the number
    of parents split.
    """
    half = 0.5 * size
    if not np.any(in_section(final, centre, half, frame)):
        raise InputError(f"--centre {centre[0]:g} {centre[1]:g} --size {size:g}: the section "
                         "holds no gas at --time (outside the disk?)")
    chosen = final.particle.values[in_section(final, centre, half + buffer, frame)]
    ids = coarse_t0.particle.values
    split = np.isin(ids, chosen)
    if not split.any():
        raise InputError("the section's particles are absent from the snapshot at --start")
    pos = np.stack([coarse_t0[a].values for a in ("x", "y", "z")], axis=1)
    vel = np.stack([coarse_t0[a].values for a in ("vx", "vy", "vz")], axis=1)
    rho = coarse_t0.rho.values * DENSITY_TO_CODE[coarse_t0.rho.attrs.get("units", "Msun pc-3")]
    cx, cv, cm, ch, parent_row = split_particles(pos[split], vel[split],
                                                 coarse_t0.mass.values[split], rho[split],
                                                 coarse_t0.h.values[split], factor)
    keep = ~split
    n_child = cm.size
    child_ids = ids.max() + 1 + np.arange(n_child, dtype=ids.dtype)
    parents = ids[split][parent_row]

    def both(values, child):
        return np.concatenate([values[keep], child])

    data = {a: both(pos[:, k], cx[:, k]) for k, a in enumerate(("x", "y", "z"))}
    data.update({a: both(vel[:, k], cv[:, k]) for k, a in enumerate(("vx", "vy", "vz"))})
    data["mass"] = both(coarse_t0.mass.values, cm)
    data["h"] = both(coarse_t0.h.values, ch)
    for name in ("temperature", "phase"):
        if name in coarse_t0:
            values = coarse_t0[name].values
            data[name] = both(values, values[split][parent_row])
    data["refinement"] = both(np.ones(ids.size, dtype=np.int32),
                              np.full(n_child, factor, dtype=np.int32))
    data["parent"] = both(ids, parents)
    particle = both(ids, child_ids)
    described = {"refinement": ("1", "mass refinement: 1 coarse, K a child of a particle split "
                                "K ways"),
                 "parent": ("1", "id of the global run's particle this one is or came from")}
    ds = xr.Dataset({name: ("particle", values, {"units": described[name][0],
                                                 "long_name": described[name][1]}
                            if name in described else coarse_t0[name].attrs
                            if name in coarse_t0 else {})
                     for name, values in data.items()},
                    coords={"particle": ("particle", particle, coarse_t0.particle.attrs)})
    ds = ds.sortby("particle")
    run_config(coarse_t0, "--start")  # a disk run's snapshot
    potential = snapshot_potential(coarse_t0, "--start")
    ds.attrs.update({"time": float(coarse_t0.attrs["time"]),
                     "potential_class": potential.class_name,
                     "potential": yaml.safe_dump(potential.parameters(), sort_keys=True)})
    return ds, int(split.sum())


def contamination(snapshot, centre, size, frame="snapshot"):
    """(coarse mass fraction, fine particles, coarse particles) inside the section."""
    inside = in_section(snapshot, centre, 0.5 * size, frame)
    m = snapshot.mass.values[inside]
    coarse = snapshot.refinement.values[inside] == 1
    total = math.fsum(m)
    return (math.fsum(m[coarse]) / total if total > 0 else 0.0, int((~coarse).sum()),
            int(coarse.sum()))


def interval_wall_s(run_dir, start, time):
    """Wall time (s) a run spent evolving from `start` to `time` (Myr): the sum over its
    `run_log.csv` rows of each snapshot interval's cost (`wall_per_myr_s` times the interval);
    NaN when the log is missing or does not cover the interval."""
    path = Path(run_dir) / "run_log.csv"
    try:
        log_table = pd.read_csv(path, comment="#", usecols=["time_myr", "wall_per_myr_s"])
    except (OSError, ValueError, pd.errors.ParserError):
        return math.nan
    t = log_table.time_myr.to_numpy(float)
    cost = log_table.wall_per_myr_s.to_numpy(float)
    eps = 1e-6
    if not (np.any(np.abs(t - start) < eps) and np.any(np.abs(t - time) < eps)):
        return math.nan
    order = np.argsort(t, kind="stable")
    t, cost = t[order], cost[order]
    inside = (t > start + eps) & (t < time + eps)
    dt = np.diff(t, prepend=t[0])
    return float(np.sum(cost[inside] * dt[inside]))


def zoom(run_dir, time, start, centre, size, factor, out_dir, buffer=None, snapshot_every=None,
         frame="snapshot", threads=None, progress=False, checkpoint_every=600.0):
    """Re-run the section of side `size` (kpc) about `centre` (x, y kpc at `time`, in the
    snapshot's frame or the spiral pattern's: `in_section`) of the disk run in `run_dir`, split
    `factor` ways from its snapshot at `start` to `time` (Myr), into `out_dir`; see the module
    docstring.

    Returns the zoom's snapshot paths.  InputError for bad input (before anything is written);
    SimulationError when the section is contaminated by coarse gas at `time` (the snapshots and
    `zoom_report.csv` are then written, the report saying so).
    """
    factor_int = int(factor) if float(factor).is_integer() else None
    if factor_int is None or factor_int < 2:
        raise InputError(f"--factor {factor}: must be a whole number of at least 2")
    for flag, value in (("--time", time), ("--start", start), ("--size", size)):
        if not math.isfinite(value):
            raise InputError(f"{flag} {value}: must be a finite number")
    if not size > 0:
        raise InputError(f"--size {size:g}: must be positive (kpc)")
    if not start < time:
        raise InputError(f"--start {start:g}: must be before --time {time:g} Myr")
    buffer = BUFFER_FRACTION * size if buffer is None else float(buffer)
    if not (math.isfinite(buffer) and buffer >= 0):
        raise InputError(f"--buffer {buffer:g}: must be zero or positive (kpc)")
    if frame not in FRAMES:
        raise InputError(f"--frame {frame}: choose from {', '.join(FRAMES)}")
    if Path(out_dir).resolve() == Path(run_dir).resolve():
        raise InputError("--out-dir: must not be the --run-dir of the global run")
    final = read_snapshot(run_dir, time)
    first = read_snapshot(run_dir, start, flag="--start")
    config = run_config(final, f"--run-dir {run_dir}")
    every = float(config["snapshot_every_myr"]) if snapshot_every is None else snapshot_every
    ics, n_split = zoom_ics(first, final, centre, size, factor_int, buffer, frame)
    log.info("zoom: %d of %d particles split %d ways (%d particles in all)", n_split,
             first.sizes["particle"], factor_int, ics.sizes["particle"])
    sph = {k: v for k, v in config["sph"].items() if k not in ("ndim", "eos", "dt_max")}
    spec = {"run_dir": str(run_dir), "time_myr": float(time), "start_myr": float(start),
            "centre_kpc": [float(c) for c in centre], "size_kpc": float(size),
            "frame": frame, "factor": factor_int, "buffer_kpc": buffer,
            "parents_split": n_split}
    two_phase = bool(config.get("two_phase"))
    paths = run_disk(ics, out_dir, time, snapshot_every=every,
                     temperature=None if two_phase else config["temperature_k"],
                     two_phase=two_phase,
                     threads=threads, progress=progress, checkpoint_every=checkpoint_every,
                     carry=ZOOM_VARIABLES, zoom=spec, **sph)
    with xr.open_dataset(paths[-1]) as snap:
        fraction, n_fine, n_coarse = contamination(snap.load(), centre, size, frame)
    refined = ics.refinement.values == factor_int
    row = {"time_myr": float(time), "start_myr": float(start), "factor": factor_int,
           "coarse_mass_fraction": fraction,
           "fine_in_section": n_fine, "coarse_in_section": n_coarse,
           "limit": CONTAMINATION_LIMIT, "passed": fraction <= CONTAMINATION_LIMIT,
           "parents_split": n_split, "n_particles": ics.sizes["particle"],
           "n_particles_global": first.sizes["particle"],
           "fine_particle_mass_msun": float(np.median(ics.mass.values[refined])),
           "coarse_particle_mass_msun": float(np.median(first.mass.values)),
           "wall_s": interval_wall_s(out_dir, start, time),
           "global_wall_s": interval_wall_s(run_dir, start, time)}
    report = Path(out_dir) / REPORT_NAME
    with atomic_write(report) as tmp, tmp.open("w", newline="") as f:
        f.write(csv_header())
        f.write("# the coarse (unsplit) particles' share of the mass inside the section at "
                "--time; the particle masses (median, Msun); the wall time (s) of the zoom "
                "and of its global run from --start to --time (run_log.csv)\n")
        writer = csv.DictWriter(f, fieldnames=list(row))
        writer.writeheader()
        writer.writerow(row)
    if not row["passed"]:
        raise SimulationError(
            f"the section is contaminated: coarse particles carry {fraction:.3g} of its mass "
            f"at {time:g} Myr (limit {CONTAMINATION_LIMIT:g}); widen --buffer (now "
            f"{buffer:g} kpc); see {report}")
    return paths
