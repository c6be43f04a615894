"""The SPH runs of a gas disk in the spiral potential (thesis Sections 4.5-4.6 and 6.1).

Isothermal gas between 5 and 10 kpc, evolved in the fixed potential of Section 4.3 (disk, halo,
four-armed Cox & Gomez spiral) without self-gravity, from initial conditions made by
`galsph ics`.  Every particle keeps its temperature: one for a single-phase run (10, 50, 100,
1000, 10^4 K), or 100 K and 10^4 K for the two-phase run of Section 6.1.  Sound speeds follow
from the temperatures with `units.sound_speed` (mean molecular weight `units.MU_GAS`).

Units: positions kpc, velocities km/s, masses Msun; the engine's time unit is kpc/(km/s)
(`units.KPC_PER_KMS_IN_MYR` Myr); snapshots give time in Myr and density in Msun pc^-3.
The thesis does not state its viscosity: we use its standard SPH code (alpha = 1, beta = 2).
"""
import csv
import logging
import math
import shutil
import time
from pathlib import Path

import numpy as np
import yaml

from .. import units
from ..analysis.pattern import snapshot_potential
from ..errors import InputError
from ..io import (Checkpointer, atomic_write, link_file, provenance, read_dataset, require,
                  remove_stale_temporaries, run_lock, snapshot_dataset, write_dataset)
from ..names import SNAPSHOT_GLOB, snapshot_name
from ..parallel import set_threads
from ..potentials import GalacticPotential, LiveStellarDisk
from ..sph import Simulation, SPHParameters
from ..sph.runner import run

log = logging.getLogger(__name__)

# the engine's density unit is Msun kpc^-3; snapshots store Msun pc^-3
DISK_UNITS = {"length": "kpc", "velocity": "km s-1", "mass": "Msun", "density": "Msun pc-3",
              "energy": "km2 s-2", "time": "Myr"}
DT_MAX_MYR = 2.0  # upper bound on the largest block step
# The step criterion 0.25 sqrt(h/|a|) takes the SPH acceleration alone: with the galactic field in
# |a| the field sets two thirds of the steps (0.5 Myr, ~450 per revolution) where the orbit needs
# no more than DT_MAX_MYR.  On the 50 K disk (1e5 particles, 100 Myr) that costs 33% fewer
# updates and changes Sigma(R), its max/min and the density percentiles by < 1%; the price is a
# drift of total L_z of ~1e-3 per orbit in an axisymmetric field, from pair forces between
# particles on different block steps (README, "disk timestep"; tests/sph/test_integrator.py).
FORCE_CRITERION = "hydro"
# The Courant condition's signal speed is Phantom's, c + beta max|mu| (Price et al. 2018), not
# Monaghan's (1989) c + h|div v| + 1.2 (alpha c + beta max|mu|), 2.2 c for this alpha = 1 gas at
# rest: on the 1e5-particle disks to 100 Myr 27% (50 K) and 41% (10^4 K) fewer updates, with
# Sigma(R) 0.4-0.6% (L1), the density percentiles < 0.5% and the velocity dispersions < 0.6%
# apart (README, "disk timestep"; benchmarks/2026-12-18-signal-speed).
SIGNAL_SPEED = "phantom"


class PotentialInEngineTime:
    """A potential taking t in Myr, seen by the engine, whose time unit is kpc/(km/s)."""

    def __init__(self, potential):
        self.potential = potential

    def acceleration(self, x, y, z, t):
        return self.potential.acceleration(x, y, z, t * units.KPC_PER_KMS_IN_MYR)

    def phi(self, x, y, z, t):
        return self.potential.phi(x, y, z, t * units.KPC_PER_KMS_IN_MYR)


def snapshot_times(t_end, every):
    """Output times in Myr: every `every` Myr from 0 to t_end (t_end included)."""
    n = int(round(t_end / every))
    if not math.isclose(n * every, t_end, rel_tol=1e-9) or n < 1:
        raise InputError(f"t_end={t_end} Myr is not a whole number of snapshot intervals "
                         f"({every} Myr)")
    return [k * every for k in range(n + 1)]


def snapshot_path(out_dir, t_myr):
    return Path(out_dir) / snapshot_name(t_myr)


def temperatures(ics, temperature, two_phase):
    """Per-particle temperatures (K): one for all, or the two phases stored in the ICs."""
    if (temperature is None) == (not two_phase):
        raise InputError("give either a temperature or --two-phase")
    if two_phase:
        if "temperature" not in ics:
            raise InputError("--two-phase needs initial conditions with a `temperature` per "
                             "particle (galsph ics --two-phase)")
        t = ics["temperature"].values.astype(np.float64)
        if np.unique(t).size < 2:
            raise InputError("--two-phase: the initial conditions hold a single temperature")
    else:
        if not (math.isfinite(temperature) and temperature > 0):
            raise InputError(f"temperature={temperature!r}: must be a positive number of K")
        t = np.full(ics.sizes["particle"], float(temperature))
    return t


# what setup_disk reads from initial conditions (galsph ics output); `galsph disk` and
# `run_disk` also need the `potential` attribute, the one they were settled in
ICS_KIND = "disk initial conditions (galsph ics)"
ICS_VARIABLES = ("particle", "x", "y", "z", "vx", "vy", "vz", "mass")


def setup_disk(ics, temperature=None, two_phase=False, snapshot_every=10.0, potential=None,
               **sph_options):
    """The Simulation of a disk run from an initial-conditions Dataset (galsph ics output)."""
    require(ics, "the initial conditions", ICS_KIND, ICS_VARIABLES)
    temp = temperatures(ics, temperature, two_phase)
    steps = math.ceil(snapshot_every / DT_MAX_MYR - 1e-9)
    options = {"scheme": "sph", "alpha": 1.0, "integrator": "leapfrog",
               "force_criterion": FORCE_CRITERION, "signal_speed": SIGNAL_SPEED}
    options.update({k: v for k, v in sph_options.items() if v is not None})
    try:
        params = SPHParameters(ndim=3, eos="isothermal",
                               dt_max=snapshot_every / steps / units.KPC_PER_KMS_IN_MYR,
                               **options)
    except (TypeError, ValueError) as exc:
        raise InputError(str(exc)) from None
    x = np.stack([ics[a].values for a in ("x", "y", "z")], axis=1)
    v = np.stack([ics[a].values for a in ("vx", "vy", "vz")], axis=1)
    h = ics["h"].values if "h" in ics else None
    pot = potential if potential is not None else GalacticPotential()
    t0 = float(ics.attrs.get("time", 0.0)) / units.KPC_PER_KMS_IN_MYR
    try:
        return Simulation(x, v, ics["mass"].values, params, h=h, cs=units.sound_speed(temp),
                          ids=ics["particle"].values, external=PotentialInEngineTime(pot),
                          t0=t0), temp
    except ValueError as exc:
        raise InputError(str(exc)) from None


def sink_density(n_cm3):
    """A number density of H atoms (cm^-3) as the engine's mass density (Msun kpc^-3)."""
    return float(units.number_density_to_msun_pc3(n_cm3)) / units.MSUN_KPC3_IN_MSUN_PC3


def self_gravitating(config):
    """Whether a run's `config` attribute (YAML, as `run_disk` writes it into every snapshot)
    records self-gravity."""
    try:
        sph = (yaml.safe_load(config) or {}).get("sph") or {}
    except (yaml.YAMLError, AttributeError):
        return False
    return isinstance(sph, dict) and sph.get("gravitational_constant") is not None


def angular_momentum_z(sim):
    """Total L_z = sum m (x v_y - y v_x) in Msun kpc km/s (negative: clockwise rotation), of the
    gas and the sinks (their orbits and spins)."""
    lz = float(np.sum(sim.mass * (sim.x[:, 0] * sim.v[:, 1] - sim.x[:, 1] * sim.v[:, 0])))
    return lz + sim.sinks.angular_momentum_z() if sim.sinks is not None else lz


# a run log row warns when the numerical drift of L_z or of the momentum (what the external
# field gave the gas taken out) exceeds these fractions of |L_z| and of sum m|v| at the start
LZ_DRIFT_BOUND = 1e-2
MOMENTUM_DRIFT_BOUND = 1e-2
# the total mass may change by round-off where sinks add up the gas they take
MASS_ROUND_OFF = 1e-12


def health_reference(sim):
    """The totals at the start of a run that `run_health` compares with."""
    return {"mass": sim.total_mass(), "momentum": sim.total_momentum(),
            "lz": angular_momentum_z(sim),
            "momentum_scale": float(np.sum(sim.mass * np.linalg.norm(sim.v, axis=1)))}


def run_health(sim, start):
    """The run log's health columns at a sync point, and the warnings they raise.

    mass_total (gas plus sinks) is summed exactly (math.fsum) and must not change (by more than
    round-off, 1e-12, where sinks have taken gas).  L_z and the momentum change
    physically by what the potential gives the gas (the spiral's torque: `external_impulse`);
    what is left, over |L_z| and sum m|v| at the start, is the integration's drift (block
    steps break the pairwise cancellation of the SPH forces).  Also the spread of h and the
    deepest timestep bin (and its step in Myr).
    """
    impulse = sim.external_impulse()
    mass = sim.total_mass()
    lz_drift = ((angular_momentum_z(sim) - start["lz"] - impulse[3]) / abs(start["lz"])
                if start["lz"] else 0.0)
    p_drift = float(np.linalg.norm(sim.total_momentum() - start["momentum"] - impulse[:3])
                    / start["momentum_scale"]) if start["momentum_scale"] else 0.0
    deepest = int(sim.bin.max())
    row = {"mass_total": mass, "lz_external": float(impulse[3]), "lz_drift": lz_drift,
           "momentum_drift": p_drift, "h_ratio": float(sim.h.max() / sim.h.min()),
           "deepest_bin": deepest,
           "dt_min_myr": sim.params.dt_max / 2 ** deepest * units.KPC_PER_KMS_IN_MYR}
    warnings = []
    if abs(mass - start["mass"]) > MASS_ROUND_OFF * start["mass"]:
        warnings.append(f"total mass changed from {start['mass']!r} to {mass!r} Msun")
    if abs(lz_drift) > LZ_DRIFT_BOUND:
        warnings.append(f"L_z drift {lz_drift:.3g} exceeds {LZ_DRIFT_BOUND:g} of |L_z|")
    if p_drift > MOMENTUM_DRIFT_BOUND:
        warnings.append(f"momentum drift {p_drift:.3g} exceeds {MOMENTUM_DRIFT_BOUND:g} of "
                        "sum m|v|")
    row["warnings"] = "; ".join(warnings)
    return row


def run_disk(ics, out_dir, t_end, snapshot_every=10.0, temperature=None, two_phase=False,
             potential_options=None, threads=None, progress=False, checkpoint_every=600.0,
             carry=(), zoom=None, disk_mass=None, sink_density_cm3=None, sink_radius_pc=None,
             stellar_disk=None, **sph_options):
    """Run a disk from the time of `ics` (0 if it has none) to `t_end` Myr, writing a snapshot
    every `snapshot_every` Myr into `out_dir`.

    `ics` is a Dataset or the path of one; the potential is the one stored with it (its
    `potential` attribute, as written by `galsph ics`; an InputError if it has none) unless
    `potential_options` are given.  Writes `snapshot_<t>Myr.nc` (variables of the
    snapshot schema plus `temperature` and `phase`, in DISK_UNITS), `run_log.csv`
    (one row per snapshot: wall time per Myr, evaluations, time spent in each pass since the
    start or resume, timestep-bin histogram, neighbour statistics, total L_z, and the
    `run_health` columns, a row whose drift passes its bound warning in `warnings`) and checkpoints
    in `out_dir/checkpoints`, from which a killed run resumes (removed, with their folder, when
    the run completes).  Every snapshot written is also linked into `checkpoints/delivered/`,
    so that a resumed run restores the snapshots from before its checkpoint even when they
    were deleted meanwhile (Snakemake deletes a job's outputs before running it again).
    `carry` names per-particle variables of the initial conditions (in id order) copied into
    every snapshot; `zoom` (a mapping) is recorded in the configuration of a zoom
    re-simulation (`experiments.zoom`).  `disk_mass` (Msun) rescales the particle masses of
    the initial conditions to that total (with self-gravity the disk mass is no longer a free
    rescaling after the run, as it is without: Toomre's Q falls as 1/Sigma).
    `stellar_disk` (the folder of a `galsph stellar-disk` run) puts the gas in that live disk's
    potential (`potentials.live.LiveStellarDisk`: its rigid part plus the stars' pull, Fig 7.2)
    instead of the one stored with the initial conditions; the stars' run must span the gas's.
    `sink_density_cm3` (H atoms per cm^3) and `sink_radius_pc` turn on sink particles
    (`galsph.sph.sinks`; they need self-gravity, `gravitational_constant`); the threshold must
    lie above the gas's mean density at the start.  Returns the snapshot paths.
    """
    set_threads(threads)
    if not (snapshot_every > 0 and t_end > 0):
        raise InputError("t_end and snapshot_every must be positive (Myr)")
    if not isinstance(ics, (str, Path)):
        ics_ds = ics
    else:
        ics_ds = read_dataset(ics)
    t_start = float(ics_ds.attrs.get("time", 0.0))
    if disk_mass is not None:
        if not (math.isfinite(disk_mass) and disk_mass > 0):
            raise InputError(f"disk_mass={disk_mass!r}: must be a positive number of Msun")
        ics_ds = ics_ds.copy()
        ics_ds["mass"] = ics_ds["mass"] * (disk_mass / float(ics_ds["mass"].sum()))
    if not t_end > t_start:
        raise InputError(f"t_end={t_end} Myr: must be after the initial conditions' time "
                         f"{t_start:g} Myr")
    times = [t_start + t for t in snapshot_times(t_end - t_start, snapshot_every)]
    missing = [name for name in carry if name not in ics_ds]
    if missing:
        raise InputError(f"the initial conditions lack {', '.join(missing)}")
    if stellar_disk is not None:
        if potential_options is not None:
            raise InputError("give either potential options or a stellar disk")
        try:
            pot = LiveStellarDisk(stellar_disk)
        except ValueError as exc:
            raise InputError(f"stellar disk: {exc}") from None
        if not (pot.times[0] <= t_start and t_end <= pot.times[-1]):
            raise InputError(f"the stellar disk {stellar_disk} spans {pot.times[0]:g}-"
                             f"{pot.times[-1]:g} Myr, not the gas's {t_start:g}-{t_end:g} Myr")
        potential_options = pot.parameters()
    else:
        if potential_options is None:  # the potential the initial conditions were settled in
            potential_options = snapshot_potential(ics_ds, "the initial conditions").parameters()
        try:
            pot = GalacticPotential(**potential_options)
        except (TypeError, ValueError) as exc:
            raise InputError(f"potential: {exc}") from None
    if sink_density_cm3 is not None:
        if sink_radius_pc is None:
            raise InputError("sinks need an accretion radius (sink_radius_pc)")
        sph_options.update(sink_density=sink_density(sink_density_cm3),
                           sink_radius=sink_radius_pc * 1e-3)
    initial, temp = setup_disk(ics_ds, temperature, two_phase, snapshot_every, pot, **sph_options)
    if sink_density_cm3 is not None:
        mean = float(np.mean(initial.mass * (initial.params.hfact / initial.hb) ** 3))
        if not initial.params.sink_density > mean:
            raise InputError(f"sink density {sink_density_cm3:g} cm^-3 is not above the gas's "
                             f"mean density at the start, {mean / sink_density(1.0):.3g} cm^-3")
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    config = {"experiment": "disk", "thesis_section": "4.5", "t_end_myr": float(t_end),
              "snapshot_every_myr": float(snapshot_every),
              "temperature_k": None if two_phase else float(temperature),
              "two_phase": bool(two_phase), "potential": dict(potential_options),
              "sph": initial.params.as_dict(), "mu": units.MU_GAS,
              "ics_config": str(ics_ds.attrs.get("config", "")), "n_particles": initial.n}
    if disk_mass is not None:
        config["disk_mass_msun"] = float(disk_mass)
    if zoom is not None:
        config["zoom"] = dict(zoom)
    prov = provenance(config)
    with run_lock(out_dir / "checkpoints"):
        _run_disk_locked(initial, config, prov, out_dir, times, temperature, two_phase, temp,
                         ics_ds, pot, progress, checkpoint_every, health_reference(initial),
                         carry)
    shutil.rmtree(out_dir / "checkpoints", ignore_errors=True)
    return [snapshot_path(out_dir, t) for t in times]


def _run_disk_locked(initial, config, prov, out_dir, times, temperature, two_phase, temp,
                     ics_ds, pot, progress, checkpoint_every, start, carry):
    """The body of `run_disk`, with the run folder locked; `start`: the `health_reference`
    of the initial conditions."""
    phase = ics_ds["phase"].values if "phase" in ics_ds else np.zeros(initial.n, dtype=np.int8)
    log_path = out_dir / "run_log.csv"
    delivered = out_dir / "checkpoints" / "delivered"
    for folder in (out_dir, out_dir / "checkpoints", delivered):
        remove_stale_temporaries(folder)  # left by a run killed while it wrote
    if Checkpointer(out_dir / "checkpoints").latest() is None:
        log_path.unlink(missing_ok=True)  # a fresh start, not a resume: a fresh log
        shutil.rmtree(delivered, ignore_errors=True)
    else:
        for kept in sorted(delivered.glob(SNAPSHOT_GLOB)):
            link_file(kept, out_dir / kept.name, replace=False)
    wall_start = time.perf_counter()
    last = {"wall": wall_start, "t": float(times[0])}
    bar = None
    if progress:
        from tqdm import tqdm

        bar = tqdm(initial=float(times[0]), total=float(times[-1]), unit="Myr",
                   desc=f"disk {temperature or 'two-phase'} K",
                   bar_format="{l_bar}{bar}| {n:.1f}/{total:.1f} Myr [{elapsed}<{remaining}]")

    def report(t_code):
        bar.update(t_code * units.KPC_PER_KMS_IN_MYR - bar.n)

    def write_snapshot(sim):
        t_myr = sim.time * units.KPC_PER_KMS_IN_MYR
        stats = sim.neighbour_stats()
        left = np.isin(ics_ds["particle"].values, sim.id)  # all but the gas sinks have taken
        attrs = {"experiment": "disk", "thesis_section": "4.5", "n_particles": sim.n,
                 "temperature_k": -1.0 if two_phase else float(temperature),
                 "two_phase": int(two_phase), "potential_class": pot.class_name,
                 "lz_total": angular_momentum_z(sim),
                 "neighbours_mean": stats["mean"], "neighbours_min": stats["min"],
                 "neighbours_max": stats["max"], **prov}
        extra = {"temperature": (temp[left], "K", "gas temperature (fixed, isothermal)"),
                 "phase": (phase[left], "1", "two-phase run: 0 cold, 1 warm (as in the ICs); "
                           "0 in a single-phase run"),
                 **{name: (ics_ds[name].values[left], ics_ds[name].attrs.get("units", "1"),
                           ics_ds[name].attrs.get("long_name", name)) for name in carry}}
        ds = snapshot_dataset(sim, DISK_UNITS, attrs, extra=extra)
        ds["rho"] = ds["rho"] * units.MSUN_KPC3_IN_MSUN_PC3
        ds["rho"].attrs.update(units="Msun pc-3", long_name="SPH density (eq 2.5)")
        ds.attrs["time"] = t_myr
        if "sink_t_form" in ds:
            ds["sink_t_form"] = ds["sink_t_form"] * units.KPC_PER_KMS_IN_MYR
            ds["sink_t_form"].attrs.update(units="Myr", long_name="time the sink formed")
        path = snapshot_path(out_dir, t_myr)
        write_dataset(ds, path)
        link_file(path, delivered / path.name, replace=True)
        now = time.perf_counter()
        row = {"time_myr": round(t_myr, 6), "wall_s": round(now - wall_start, 3),
               "wall_per_myr_s": round((now - last["wall"]) / max(t_myr - last["t"], 1e-12), 4)
               if t_myr > last["t"] else 0.0,
               "n_evaluations": sim.n_evaluations, "particle_updates": sim.particle_updates,
               "lz_total": angular_momentum_z(sim), "neighbours_mean": round(stats["mean"], 2),
               "neighbours_min": stats["min"], "neighbours_max": stats["max"],
               **{f"t_{k}_s": round(v, 3) for k, v in sim.timers.items()},
               "bins": " ".join(str(int(c)) for c in sim.bin_histogram()),
               **run_health(sim, start)}
        last.update(wall=now, t=t_myr)
        append_log_row(log_path, row)
        if row["warnings"]:
            log.warning("t = %.2f Myr: %s", t_myr, row["warnings"])
        log.info("t = %.2f Myr: %s", t_myr, {k: row[k] for k in ("wall_per_myr_s", "bins")})

    code_times = [t / units.KPC_PER_KMS_IN_MYR for t in times]
    try:
        run(lambda: initial, config, code_times[-1], output_times=code_times[:-1],
            on_output=write_snapshot, checkpoint_dir=out_dir / "checkpoints",
            checkpoint_every=checkpoint_every, progress=report if bar else None,
            external=PotentialInEngineTime(pot))
    finally:
        if bar is not None:
            bar.close()


def append_log_row(path, row):
    """Add `row` (a dict) to the run log at `path`, written whole and atomically, dropping the
    rows at or after its time: those were written by an attempt killed before its next
    checkpoint, and the resumed run writes them again.  A log that cannot be parsed is
    started afresh, with a warning."""
    kept = []
    if path.exists():
        try:
            with path.open(newline="") as f:
                old = list(csv.DictReader(f))
            kept = [r for r in old if float(r["time_myr"]) < row["time_myr"]]
        except (OSError, ValueError, KeyError, TypeError, csv.Error) as exc:
            log.warning("%s cannot be read (%s); starting the run log afresh", path, exc)
            kept = []
    with atomic_write(path) as tmp, tmp.open("w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=list(row), extrasaction="ignore")
        writer.writeheader()
        writer.writerows(kept)
        writer.writerow(row)
