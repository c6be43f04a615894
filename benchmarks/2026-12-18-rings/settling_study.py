"""Issue 21: which part of the settled initial conditions winds the cold disk into rings?

Each variant settles 1e5 test particles (seed 1) with one switch-on law, ramp and settling
time, builds 50 K initial conditions from them (galsph ics defaults unless stated) and runs
the SPH disk to T_END Myr (the engine's defaults), then measures Sigma(R) and the ring
measures of galsph.analysis.radial_profile every 20 Myr, the columns of Phantom's
metrics.csv. Two CSVs beside this script: settled.csv (the test particles at t = 0: radial
rms/mean of Sigma, s.d. of v_R before the dispersion) and metrics.csv (per variant and time).

    python benchmarks/2026-12-18-rings/settling_study.py [VARIANT ...] [--t-end 260]
    python benchmarks/2026-12-18-rings/settling_study.py --orbits    # orbits.csv, ~1 minute

--orbits asks whether rings of test particles settle at all: 256 particles on one circular
orbit (6, 7, 7.5, 9 kpc) through each switch-on (ending at t = 0), then 200 Myr more at full
strength; their R against arm phase at t = 0 (a 6-harmonic fit) is the orbit they trace, and
its largest rms change over the next 200 Myr says whether that orbit is steady (a settled,
closed orbit: ~0) or not.

Runs in results/studies/rings/<variant>/ (a run that exists is reused).
"""
import argparse
import csv
import sys
from pathlib import Path

import numpy as np

from galsph.analysis.radial_profile import METRICS, ring_metrics
from galsph.experiments.disk import run_disk, snapshot_path
from galsph.experiments.disk_ics import make_disk_ics
from galsph.experiments.settle import run_settle
from galsph.io import read_dataset, write_dataset
from galsph.potentials import GalacticPotential, named_potential

HERE = Path(__file__).parent
OUT = Path("results/studies/rings")
TWO_ORBITS = 2 * float(GalacticPotential().orbital_period(7.5))  # 386.9 Myr
COROTATION11 = named_potential("corotation11")  # orbital period 216.3 Myr at 7.5 kpc
# name: (switch-on law, ramp Myr, settling time Myr, ics options, potential overrides)
VARIANTS = {
    "linear194-full194": ("linear", 194.0, TWO_ORBITS, {}, {}),  # main before issue 21
    "instant-full388": ("linear", 0.0, 388.0, {}, {}),          # the thesis's words
    "none": ("linear", 0.0, 0.0, {}, {}),                       # circular orbits
    "linear314-full16": ("linear", 314.0, 330.0, {}, {}),       # the lead
    "linear388-full0": ("linear", 388.0, 388.0, {}, {}),
    "quintic314-full16": ("quintic", 314.0, 330.0, {}, {}),     # Phantom's
    "quintic194-full16": ("quintic", 194.0, 210.0, {}, {}),
    "quintic388-full16": ("quintic", 388.0, 404.0, {}, {}),
    "quintic314-full194": ("quintic", 314.0, 508.0, {}, {}),
    "linear194-full194-nodisp": ("linear", 194.0, TWO_ORBITS, {"dispersion": 0.0}, {}),
    "quintic387-full0": ("quintic", TWO_ORBITS, TWO_ORBITS, {}, {}),
    "quintic330-full0": ("quintic", 330.0, 330.0, {}, {}),  # the new default
    "quintic330-full0-nodisp": ("quintic", 330.0, 330.0, {"dispersion": 0.0}, {}),
    "corotation11-linear216-full216": ("linear", 216.3, 432.6, {}, COROTATION11),  # old default
    "corotation11-quintic330-full0": ("quintic", 330.0, 330.0, {}, COROTATION11),
    "corotation11-quintic314-full16": ("quintic", 314.0, 330.0, {}, COROTATION11),
}
EVERY = 20.0


def settled_stats(ds):
    x, y, vx, vy = (ds[k].values for k in ("x", "y", "vx", "vy"))
    r = np.hypot(x, y)
    vr = (x * vx + y * vy) / r
    m = ring_metrics(x, y, np.ones_like(x))
    return {"sd_vR": float(vr.std()), "radial_rms_over_mean_6_9p5":
            m["radial_rms_over_mean_6_9p5"], "radial_max_over_min_6_9p5":
            m["radial_max_over_min_6_9p5"], "A4_6_9p5": m["A4_6_9p5"]}


def run_variant(name, t_end, threads):
    law, ramp, t_settle, ics_opts, pot = VARIANTS[name]
    out = OUT / name
    out.mkdir(parents=True, exist_ok=True)
    settled_file = out / "settled.nc"
    if not settled_file.exists():
        ds = run_settle(100000, seed=1, t_settle=t_settle, spiral_ramp=min(ramp, t_settle),
                        switch_on=law, potential=pot or None, threads=threads)
        write_dataset(ds, settled_file)
    settled = read_dataset(settled_file)
    stats = settled_stats(settled)
    ics = make_disk_ics(settled, temperature=50.0, threads=threads, **ics_opts)
    if not snapshot_path(out, t_end).exists():
        run_disk(ics, out, t_end, snapshot_every=EVERY, temperature=50.0, threads=threads)
    rows = []
    for t in np.arange(0.0, t_end + 1e-9, EVERY):
        snap = read_dataset(snapshot_path(out, t))
        m = ring_metrics(snap["x"].values, snap["y"].values, snap["mass"].values)
        rows.append({"variant": name, "time_myr": t, **{k: m[k] for k in METRICS},
                     "radial_rms_over_mean_6_9p5": m["radial_rms_over_mean_6_9p5"]})
    return stats, rows


def _orbit_curve(pot, pos, t, harmonics=6, samples=64):
    """R (kpc) against arm phase of particles at `pos` (N, 3) at time t: a Fourier fit."""
    r = np.hypot(pos[:, 0], pos[:, 1])
    psi = pot.spiral.n_arms * (np.arctan2(pos[:, 1], pos[:, 0])
                               - pot.spiral.minimum_azimuths(r, t)[:, 0])

    def basis(a):
        return np.column_stack([np.ones(a.size)] + [f(k * a) for k in range(1, harmonics + 1)
                                                    for f in (np.cos, np.sin)])
    coef, *_ = np.linalg.lstsq(basis(psi), r, rcond=None)
    return basis(np.linspace(0, 2 * np.pi, samples, endpoint=False)) @ coef


def orbit_steadiness(law, ramp, radius, n=256, after=200.0, every=25.0):
    """(largest rms change of the traced orbit over `after` Myr, its peak-to-peak in R), kpc."""
    from galsph.ics.disk import circular_velocities
    from galsph.potentials.orbits import integrate_orbits

    pot = GalacticPotential()
    phi = np.linspace(0, 2 * np.pi, n, endpoint=False)
    x, y = radius * np.cos(phi), radius * np.sin(phi)
    vx, vy = circular_velocities(pot, x, y)
    pos, vel = np.stack([x, y, 0 * x], 1), np.stack([vx, vy, 0 * x], 1)
    pos, vel = integrate_orbits(pot, pos, vel, -ramp, 0.0, 0.5, spiral_ramp=ramp,
                                switch_on_law=law)
    start = _orbit_curve(pot, pos, 0.0)
    change, t = 0.0, 0.0
    while t < after - 1e-9:
        pos, vel = integrate_orbits(pot, pos, vel, t, t + every, 0.5)
        t += every
        change = max(change, float(np.sqrt(np.mean((_orbit_curve(pot, pos, t) - start) ** 2))))
    return change, float(np.ptp(start))


def orbits_table():
    rows = []
    for radius in (6.0, 7.0, 7.5, 9.0):
        for law, ramp in (("linear", 1e-6), ("linear", 194.0), ("linear", 314.0),
                          ("quintic", 194.0), ("quintic", 330.0)):
            change, ptp = orbit_steadiness(law, ramp, radius)
            rows.append({"radius_kpc": radius, "switch_on": law, "ramp_myr": round(ramp, 3),
                         "orbit_change_rms_kpc": change, "orbit_R_peak_to_peak_kpc": ptp})
            print(rows[-1], flush=True)
    with open(HERE / "orbits.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("variants", nargs="*", default=list(VARIANTS))
    p.add_argument("--t-end", type=float, default=260.0)
    p.add_argument("--threads", type=int, default=2)
    p.add_argument("--orbits", action="store_true", help="only the orbit steadiness table")
    args = p.parse_args(argv)
    if args.orbits:
        return orbits_table()
    for name in args.variants:
        if name not in VARIANTS:
            p.error(f"unknown variant {name!r}; known: {', '.join(VARIANTS)}")
    for name in args.variants:
        stats, rows = run_variant(name, args.t_end, args.threads)
        _append(HERE / "settled.csv", {"variant": name, **stats}, "variant", name)
        for row in rows:
            _append(HERE / "metrics.csv", row, ("variant", "time_myr"), (name, row["time_myr"]))
        last = {r["time_myr"]: r for r in rows}
        print(name, {k: round(v, 3) for k, v in stats.items()},
              [(t, round(last[t]["radial_max_over_min_6_9p5"], 2), round(last[t]["gap_depth"], 2))
               for t in (100.0, 160.0, 200.0, 260.0) if t in last], flush=True)


def _append(path, row, key, value):
    """Write `row` into the CSV at `path`, replacing an earlier row with the same key."""
    rows = []
    if path.exists():
        with open(path, newline="") as f:
            rows = list(csv.DictReader(f))
    keys = (key,) if isinstance(key, str) else key
    vals = (value,) if isinstance(key, str) else value
    rows = [r for r in rows if tuple(r[k] for k in keys) != tuple(str(v) for v in vals)]
    rows.append({k: str(v) for k, v in row.items()})
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(row))
        w.writeheader()
        w.writerows(rows)


if __name__ == "__main__":
    sys.exit(main())
