"""Engine benchmark: particle updates per second, time per pass, memory per particle.

    python -m galsph.bench --case {uniform,clumped} --n N --threads T --out FILE.csv
    python -m galsph.bench --grid --out FILE.csv      # the standard set, one process per row
    python -m galsph.bench --disk --n N --temperature T --threads T --out FILE.csv

One "particle update" is one density and one force evaluation of one particle.  Each row times
`--repeats` evaluations of every particle (global timestep) after a warm-up evaluation, so numba
compilation and the first h iteration are excluded.

Cases, both 3D isothermal (c_s = 1) in a periodic unit box with hfact = 1.2 (~57 neighbours):
  uniform  a cubic lattice jittered by 5% of the spacing, random velocities of 0.1 c_s;
  clumped  half the particles in 8 compact Gaussian clumps (radius 3e-4 of the box, so h spans
           ~three orders of magnitude), the rest uniform, at rest.

Peak memory per particle is the growth of the process's peak resident set, after the warm-up,
divided by N; the CSV also records the machine and the galsph version.

`--disk` times the disk runs of thesis Chapter 4 instead: N test particles settled in the
spiral potential, 3D initial conditions at temperature T (`galsph settle`, `galsph ics`), a
`--warm-myr` start (default 10 Myr, so the spiral shocks have formed) and then `--myr` timed
Myr (default 10): wall time per simulated Myr, the time of each pass, the particle updates per
particle per Myr and the occupancy of the timestep bins.
"""
import argparse
import csv
import os
import platform
import resource
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

CASES = ("uniform", "clumped")
COLUMNS = ("case", "n", "threads", "repeats", "neighbours_mean", "h_ratio", "updates_per_s",
           "bytes_per_particle", "t_neighbours_s", "t_density_s", "t_force_s", "t_integrate_s",
           "t_evaluation_s", "cpu", "galsph_version", "git_commit")
DISK_COLUMNS = ("n", "temperature", "threads", "integrator", "warm_myr", "myr", "s_per_myr",
                "updates_per_particle_per_myr", "updates_per_s", "bytes_per_particle",
                "t_neighbours_s", "t_density_s", "t_force_s", "t_integrate_s", "rebuilds",
                "bins", "cpu", "galsph_version", "git_commit")
GRID = [("uniform", 10_000, 1), ("uniform", 10_000, 2), ("uniform", 100_000, 1),
        ("uniform", 100_000, 2), ("uniform", 1_000_000, 1), ("uniform", 1_000_000, 2),
        ("clumped", 100_000, 1), ("clumped", 100_000, 2)]


def make_particles(case, n, seed=1):
    """Positions, velocities and masses of a benchmark case (about n particles)."""
    rng = np.random.default_rng(seed)
    if case == "uniform":
        side = max(2, round(n ** (1.0 / 3.0)))
        g = (np.arange(side) + 0.5) / side
        x = np.stack(np.meshgrid(g, g, g, indexing="ij"), axis=-1).reshape(-1, 3)
        x = (x + rng.normal(scale=0.05 / side, size=x.shape)) % 1.0
        v = rng.normal(scale=0.1, size=x.shape)
    elif case == "clumped":
        n_clumped = n // 2
        centres = rng.random((8, 3))
        which = rng.integers(0, 8, n_clumped)
        clumps = (centres[which] + rng.normal(scale=3e-4, size=(n_clumped, 3))) % 1.0
        x = np.concatenate([clumps, rng.random((n - n_clumped, 3))])
        v = np.zeros_like(x)
    else:
        raise ValueError(f"unknown case {case!r}: choose from {', '.join(CASES)}")
    return x, v, np.full(x.shape[0], 1.0 / x.shape[0])


def cpu_name():
    """The CPU model, for the benchmark CSVs."""
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or platform.machine()


def run_case(case, n, threads, repeats=5):
    """Benchmark one case; returns a dict with the COLUMNS."""
    import numba

    from . import __version__
    from .io import git_commit
    from .sph import Box, Simulation, SPHParameters

    numba.set_num_threads(threads)
    box = Box(("periodic",) * 3, (0.0, 0.0, 0.0), (1.0, 1.0, 1.0))
    params = SPHParameters(scheme="asph", timestepping="global", integrator="leapfrog",
                           dt_max=1.0)
    # warm-up on a small box so that compilation does not count in time or memory
    xs, vs, ms = make_particles("uniform", 1000)
    warm = Simulation(xs, vs, ms, params, box=box, cs=1.0)
    warm.advance_to(0.0)
    warm.evaluate(int(warm.next_eval.min()))
    del warm
    base_rss = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024

    x, v, m = make_particles(case, n)
    sim = Simulation(x, v, m, params, box=box, cs=1.0)
    sim.advance_to(0.0)
    for key in sim.timers:
        sim.timers[key] = 0.0
    updates0 = sim.particle_updates
    start = time.perf_counter()
    for _ in range(repeats):
        sim.evaluate(int(sim.next_eval.min()))
    wall = time.perf_counter() - start
    peak_rss = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024
    updates = sim.particle_updates - updates0
    return {"case": case, "n": sim.n, "threads": threads, "repeats": repeats,
            "neighbours_mean": round(sim.neighbour_stats()["mean"], 2),
            "h_ratio": round(float(sim.h.max() / sim.h.min()), 1),
            "updates_per_s": round(updates / wall), "bytes_per_particle":
            round(max(peak_rss - base_rss, 0) / sim.n), **{
                f"t_{key}_s": round(val / repeats, 5) for key, val in sim.timers.items()},
            "t_evaluation_s": round(wall / repeats, 5), "cpu": cpu_name(),
            "galsph_version": __version__, "git_commit": git_commit()}


def run_disk_case(n, temperature, threads, integrator="leapfrog", warm_myr=10.0, myr=10.0):
    """Benchmark a disk run (see the module docstring); returns a dict with DISK_COLUMNS."""
    import numba

    from . import __version__, units
    from .experiments.disk import setup_disk
    from .experiments.disk_ics import make_disk_ics
    from .experiments.settle import run_settle
    from .io import git_commit

    numba.set_num_threads(threads)
    ics = make_disk_ics(run_settle(n, threads=threads), temperature=temperature,
                        threads=threads)
    every = warm_myr + myr
    sim, _ = setup_disk(ics, temperature=temperature, snapshot_every=every,
                        integrator=integrator)
    steps = round(every / (sim.params.dt_max * units.KPC_PER_KMS_IN_MYR))
    warm_steps = max(1, round(steps * warm_myr / every))
    sim.advance_to(warm_steps * sim.params.dt_max)
    base_rss = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024
    for key in sim.timers:
        sim.timers[key] = 0.0
    updates0, rebuilds0, t0 = sim.particle_updates, sim.n_rebuilds, sim.time
    start = time.perf_counter()
    sim.advance_to(steps * sim.params.dt_max)
    wall = time.perf_counter() - start
    timed_myr = (sim.time - t0) * units.KPC_PER_KMS_IN_MYR
    updates = sim.particle_updates - updates0
    peak_rss = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024
    return {"n": sim.n, "temperature": temperature, "threads": threads,
            "integrator": integrator, "warm_myr": round(warm_myr, 3),
            "myr": round(timed_myr, 3), "s_per_myr": round(wall / timed_myr, 4),
            "updates_per_particle_per_myr": round(updates / sim.n / timed_myr, 3),
            "updates_per_s": round(updates / wall),
            "bytes_per_particle": round(max(peak_rss - base_rss, 0) / sim.n),
            **{f"t_{key}_s": round(val / timed_myr, 4) for key, val in sim.timers.items()},
            "rebuilds": sim.n_rebuilds - rebuilds0,
            "bins": " ".join(str(int(c)) for c in sim.bin_histogram()),
            "cpu": cpu_name(), "galsph_version": __version__, "git_commit": git_commit()}


def append_row(path, row, columns=COLUMNS):
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    new = not path.exists() or path.stat().st_size == 0
    with path.open("a", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=columns)
        if new:
            writer.writeheader()
        writer.writerow(row)


def main(argv=None):
    parser = argparse.ArgumentParser(prog="python -m galsph.bench", description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--case", choices=CASES, default="uniform")
    parser.add_argument("--n", type=int, default=100_000, help="particle number (approximate)")
    parser.add_argument("--threads", type=int, default=1)
    parser.add_argument("--repeats", type=int, default=5, help="timed evaluations")
    parser.add_argument("--grid", action="store_true",
                        help="run the standard grid of cases, each in its own process")
    parser.add_argument("--disk", action="store_true",
                        help="time a disk run of Chapter 4 instead (per-pass times are per Myr)")
    parser.add_argument("--temperature", type=float, default=50.0, help="disk gas (K)")
    parser.add_argument("--integrator", choices=("leapfrog", "rk2"), default="leapfrog")
    parser.add_argument("--warm-myr", type=float, default=10.0, help="untimed start (Myr)")
    parser.add_argument("--myr", type=float, default=10.0, help="timed disk run (Myr)")
    parser.add_argument("--out", required=True, help="CSV file to append rows to")
    args = parser.parse_args(argv)
    if args.n < 100:
        parser.error(f"--n {args.n}: use at least 100 particles")
    if args.threads < 1 or args.repeats < 1:
        parser.error("--threads and --repeats must be >= 1")
    if args.grid:
        for case, n, threads in GRID:
            cmd = [sys.executable, "-m", "galsph.bench", "--case", case, "--n", str(n),
                   "--threads", str(threads), "--repeats", str(args.repeats), "--out", args.out]
            print(" ".join(cmd[1:]), flush=True)
            subprocess.run(cmd, check=True, env=dict(os.environ))
        return 0
    if args.disk:
        if not (args.temperature > 0 and args.myr > 0 and args.warm_myr >= 0):
            parser.error("--temperature and --myr must be > 0, --warm-myr >= 0")
        row = run_disk_case(args.n, args.temperature, args.threads, args.integrator,
                            args.warm_myr, args.myr)
        append_row(args.out, row, DISK_COLUMNS)
        print(", ".join(f"{k}={row[k]}" for k in DISK_COLUMNS[:16]))
        return 0
    row = run_case(args.case, args.n, args.threads, args.repeats)
    append_row(args.out, row)
    print(", ".join(f"{k}={row[k]}" for k in COLUMNS[:13]))
    return 0


if __name__ == "__main__":
    sys.exit(main())
