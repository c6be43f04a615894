"""Engine benchmark: particle updates per second, time per pass, memory per particle.

    python -m galsph.bench --case {uniform,clumped} --n N --threads T --out FILE.csv
    python -m galsph.bench --grid --out FILE.csv      # the standard set, one process per row
    python -m galsph.bench --disk --n N --temperature T --threads T --out FILE.csv
    python -m galsph.bench --baseline REV [--rounds R] (--case ... | --disk ... | --grid) --out F
    python -m galsph.bench --scaling [--baseline REV] [--max-n N] [--cases uniform,disk] --out F
    python -m galsph.bench --scaling --plot-only --out FILE.csv   # redraw FILE.png from FILE.csv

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

The plain commands append one row to FILE.  The side-by-side and scaling commands below write FILE
whole (atomically: `FILE.partial` while they run, renamed when every row is in, so a killed run
never looks complete), with the leading columns `revision` ("baseline" or "current"), `commit`
(the commit that ran; for current, the working tree's, "-dirty" if it has changes) and `round`.

`--baseline REV` times the same case(s) with the engine at git revision REV (a sha, a tag, HEAD~3)
beside the working tree.  REV's committed `src/` is exported once with `git archive` into
`$GALSPH_BENCH_CACHE/<sha>/src` (default `~/.cache/galsph/bench`), and its own bench.py runs from
there (PYTHONPATH), so the options passed are the ones every bench.py has had.  Every row runs in
a fresh process; rounds alternate baseline, current, baseline, ... so that drifts of the
machine's speed fall on both.  It prints the median updates_per_s (s_per_myr for --disk) of each
revision and the median over rounds of the speed-up current/baseline.  The baseline rows'
`git_commit` is REV's sha (an export is no checkout, so its own bench.py cannot tell).

`--scaling` times microseconds per particle update against N (SCALING below, 1 and 2 threads;
the disk's updates are those of its individual timesteps), for both revisions with --baseline,
`--max-n` capping N, and draws FILE.png beside the CSV: log-log, one panel per case, one line per
revision and thread count.
"""
import argparse
import csv
import os
import platform
import resource
import shlex
import shutil
import subprocess
import sys
import tarfile
import tempfile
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
SCALING = {"uniform": (10_000, 30_000, 100_000, 300_000, 1_000_000, 2_000_000),
           "clumped": (10_000, 100_000, 1_000_000),
           "disk": (10_000, 30_000, 100_000, 300_000)}
SCALING_THREADS = (1, 2)
SIDE_COLUMNS = ("revision", "commit", "round")
SCALING_COLUMNS = SIDE_COLUMNS + ("case", "n", "threads", "us_per_update") + tuple(
    dict.fromkeys(c for c in COLUMNS + DISK_COLUMNS if c not in ("case", "n", "threads")))
CACHE_ENV = "GALSPH_BENCH_CACHE"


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


class _Parser(argparse.ArgumentParser):
    """Errors are one line on stderr and exit status 2."""

    def error(self, message):
        self.exit(2, f"error: {message}\n")


def _git(*args, **options):
    return subprocess.run(["git", *args], cwd=Path(__file__).resolve().parent,
                          capture_output=True, **options)


def resolve_revision(rev):
    """The full sha of git revision `rev` in the checkout that holds this package."""
    from .errors import InputError

    try:
        top = _git("rev-parse", "--show-toplevel", text=True)
        out = _git("rev-parse", "--verify", "--quiet", f"{rev}^{{commit}}", text=True)
    except OSError as exc:
        raise InputError(f"--baseline {rev}: cannot run git ({exc})") from None
    if top.returncode != 0:
        raise InputError(f"--baseline {rev}: galsph at {Path(__file__).resolve().parent} is "
                         "not in a git checkout")
    if rev.startswith("-") or out.returncode != 0:
        raise InputError(f"--baseline {rev}: not a commit of {top.stdout.strip()}")
    return out.stdout.strip()


def bench_cache():
    """Where exported revisions live: $GALSPH_BENCH_CACHE or ~/.cache/galsph/bench."""
    return Path(os.environ.get(CACHE_ENV) or Path.home() / ".cache" / "galsph" / "bench")


def export_revision(sha):
    """The `src` folder of commit `sha`, exported once with git archive into the cache (to a
    temporary folder, then renamed, so a half-written export is never reused)."""
    from .errors import InputError

    target = bench_cache() / sha
    if (target / "src" / "galsph").is_dir():
        return target / "src"
    target.parent.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(prefix=f".{sha}.", dir=target.parent))
    try:
        top = _git("rev-parse", "--show-toplevel", text=True, check=True).stdout.strip()
        archive = subprocess.run(["git", "archive", "--format=tar", sha, "src"], cwd=top,
                                 capture_output=True)
        if archive.returncode != 0:
            raise InputError(f"--baseline {sha}: git archive failed: "
                             f"{archive.stderr.decode().strip()}")
        (tmp / "archive.tar").write_bytes(archive.stdout)
        with tarfile.open(tmp / "archive.tar") as tar:
            tar.extractall(tmp, filter="data")
        (tmp / "archive.tar").unlink()
        if not (tmp / "src" / "galsph" / "bench.py").is_file():
            raise InputError(f"--baseline {sha}: that revision has no src/galsph/bench.py")
        try:
            os.replace(tmp, target)
        except OSError:  # another process exported it first
            if not (target / "src" / "galsph").is_dir():
                raise
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    return target / "src"


def row_options(spec, args):
    """The bench.py options of one row; only those that every revision's bench.py accepts."""
    case, n, threads = spec
    if case == "disk":
        extra = ["--integrator", args.integrator] if args.integrator != "leapfrog" else []
        return ["--disk", "--n", str(n), "--temperature", str(args.temperature), "--threads",
                str(threads), "--warm-myr", str(args.warm_myr), "--myr", str(args.myr), *extra]
    return ["--case", case, "--n", str(n), "--threads", str(threads),
            "--repeats", str(args.repeats)]


def run_row(revision, options):
    """Run `python -m galsph.bench OPTIONS` of one revision in a fresh process; its row."""
    from .io import read_csv

    label, commit, src = revision
    with tempfile.TemporaryDirectory(prefix="galsph-bench-") as tmp:
        out = Path(tmp) / "row.csv"
        path = os.pathsep.join(filter(None, [str(src), os.environ.get("PYTHONPATH")]))
        threads = options[options.index("--threads") + 1]
        env = dict(os.environ, PYTHONPATH=path, NUMBA_NUM_THREADS=threads)
        cmd = [sys.executable, "-m", "galsph.bench", *options, "--out", str(out)]
        print(f"{label} {commit[:12]}: {shlex.join(cmd[1:-2])}", flush=True)
        # cwd: a folder without a galsph package, so that PYTHONPATH decides which one runs
        done = subprocess.run(cmd, env=env, cwd=tmp)
        if done.returncode != 0:
            raise RuntimeError(f"{label} ({commit}) failed with status {done.returncode}: "
                               f"{shlex.join(cmd[1:-2])}")
        row = read_csv(out).iloc[-1].to_dict()
    if label == "baseline":
        row["git_commit"] = commit
    return row


def revisions(baseline):
    """(label, commit, src folder) of the baseline revision (if any) and the working tree."""
    from .io import git_commit

    current = ("current", git_commit(), Path(__file__).resolve().parents[1])
    if baseline is None:
        return [current]
    sha = resolve_revision(baseline)
    return [("baseline", sha, export_revision(sha)), current]


def run_rows(specs, revs, rounds, args, out, columns):
    """Every spec for `rounds` rounds of each revision, alternating; written to `out`.partial
    after each row and renamed to `out` at the end.  Returns the table."""
    import pandas as pd

    from .io import write_csv

    out = Path(out)
    partial = out.with_name(out.name + ".partial")
    rows = []
    total = len(specs) * rounds * len(revs)
    for spec in specs:
        for rnd in range(1, rounds + 1):
            for rev in revs:
                print(f"[{len(rows) + 1}/{total}] ", end="", flush=True)
                row = run_row(rev, row_options(spec, args))
                if spec[0] == "disk" and "case" in columns:
                    row["case"] = "disk"
                if "us_per_update" in columns:
                    row["us_per_update"] = 1e6 / row["updates_per_s"]
                rows.append({"revision": rev[0], "commit": rev[1], "round": rnd, **row})
                write_csv(pd.DataFrame(rows).reindex(columns=list(columns)), partial)
    os.replace(partial, out)
    return pd.DataFrame(rows).reindex(columns=list(columns))


def summarise(table, keys, metric):
    """Print, per row of the grid, each revision's median `metric` and the median over rounds
    of the speed-up current/baseline (of times: baseline/current)."""
    for key, group in table.groupby(list(keys), sort=False):
        by_rev = group.pivot_table(index="round", columns="revision", values=metric)
        medians = ", ".join(f"{rev} {by_rev[rev].median():.4g}" for rev in group.revision.unique())
        line = ("summary " + " ".join(f"{k}={v}" for k, v in zip(keys, key))
                + f": median {metric} {medians}")
        if {"baseline", "current"} <= set(by_rev):
            ratio = by_rev.current / by_rev.baseline
            if metric in ("s_per_myr", "us_per_update"):  # times: less is faster
                ratio = 1.0 / ratio
            line += f"; speed-up current/baseline {ratio.median():.3f}x (median of {len(ratio)})"
        print(line, flush=True)


def scaling_specs(cases, max_n):
    """The (case, n, threads) of the scaling grid, N capped at max_n."""
    return [(case, n, threads) for case in cases
            for n in dict.fromkeys(min(n, max_n or n) for n in SCALING[case])
            for threads in SCALING_THREADS]


def plot_scaling(table, path):
    """Log-log microseconds per particle update against N: one panel per case, one line per
    (revision, threads), medians over rounds."""
    from .plots.common import pyplot, save_png

    plt = pyplot()
    cases = [c for c in SCALING if c in set(table.case)]
    fig, axes = plt.subplots(1, len(cases), figsize=(4.2 * len(cases), 3.6), squeeze=False,
                             sharey=True)
    median = table.groupby(["case", "revision", "threads", "n"]).us_per_update.median()
    for ax, case in zip(axes[0], cases):
        for (rev, threads), line in median[case].groupby(level=[0, 1]):
            ax.plot(line.index.get_level_values("n"), line.values,
                    "o--" if rev == "baseline" else "o-", color=f"C{int(threads) - 1}",
                    label=f"{rev}, {threads} thread{'s' if threads > 1 else ''}")
        ax.set(xscale="log", yscale="log", xlabel="N (particles)", title=case)
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=8)
    axes[0][0].set_ylabel("time per particle update (µs)")
    commits = ", ".join(f"{r} {c[:12]}" for r, c in table.groupby("revision").commit.first()
                        .items())
    fig.suptitle(f"galsph engine scaling ({commits})", fontsize=9)
    fig.tight_layout()
    save_png(fig, path, "galsph engine scaling", "Microseconds per particle update (one "
             "density and one force evaluation) against N, per case, revision and thread "
             f"count, medians over rounds; {commits}; CPU {table.cpu.iloc[0]}.")


def _side_by_side(args, cases, revs, out):
    """--scaling, or --baseline with --case, --disk or --grid: each row in its own process."""
    if args.scaling:
        specs = scaling_specs(cases, args.max_n)
        table = run_rows(specs, revs, args.rounds or 1, args, out, SCALING_COLUMNS)
        plot_scaling(table, out.with_suffix(".png"))
        summarise(table, ("case", "n", "threads"), "us_per_update")
        print(f"wrote {out} and {out.with_suffix('.png')}")
        return 0
    if args.disk:
        specs, columns, keys = [("disk", args.n, args.threads)], DISK_COLUMNS, (
            "n", "temperature", "threads")
    else:
        specs = GRID if args.grid else [(args.case, args.n, args.threads)]
        columns, keys = COLUMNS, ("case", "n", "threads")
    table = run_rows(specs, revs, args.rounds or 3, args, out, SIDE_COLUMNS + columns)
    summarise(table, keys, "s_per_myr" if args.disk else "updates_per_s")
    print(f"wrote {out}")
    return 0


def main(argv=None):
    parser = _Parser(prog="python -m galsph.bench", description=__doc__,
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
    parser.add_argument("--out", required=True,
                        help="CSV file to append rows to (--baseline, --scaling: to write)")
    parser.add_argument("--baseline", metavar="REV",
                        help="also time the engine at git revision REV, side by side")
    parser.add_argument("--rounds", type=int,
                        help="rounds of each row and revision (default 3; --scaling: 1)")
    parser.add_argument("--scaling", action="store_true",
                        help="time per particle update against N; draws the .png beside --out")
    parser.add_argument("--cases", default=",".join(SCALING),
                        help="--scaling: comma-separated cases (default: all)")
    parser.add_argument("--max-n", type=int, help="--scaling: cap N at this")
    parser.add_argument("--plot-only", action="store_true",
                        help="redraw the scaling .png from an existing --out CSV")
    args = parser.parse_args(argv)
    if args.n < 100:
        parser.error(f"--n {args.n}: use at least 100 particles")
    if args.max_n is not None and args.max_n < 100:
        parser.error(f"--max-n {args.max_n}: use at least 100 particles")
    if args.threads < 1 or args.repeats < 1 or (args.rounds is not None and args.rounds < 1):
        parser.error("--threads, --repeats and --rounds must be >= 1")
    args.scaling = args.scaling or args.plot_only
    cases = args.cases.split(",")
    if not set(cases) <= set(SCALING):
        parser.error(f"--cases {args.cases}: choose from {', '.join(SCALING)}")
    disk = args.disk or (args.scaling and "disk" in cases)
    if disk and not (args.temperature > 0 and args.myr > 0 and args.warm_myr >= 0):
        parser.error("--temperature and --myr must be > 0, --warm-myr >= 0")
    if sum((args.grid, args.disk, args.scaling)) > 1:
        parser.error("choose one of --grid, --disk and --scaling")
    if args.rounds is not None and not (args.baseline or args.scaling):
        parser.error("--rounds needs --baseline or --scaling")
    out = Path(args.out)
    if args.plot_only:
        from .io import read_csv

        if not out.is_file():
            parser.error(f"--out {out}: no such CSV to plot")
        plot_scaling(read_csv(out), out.with_suffix(".png"))
        print(f"wrote {out.with_suffix('.png')}")
        return 0
    if args.scaling or args.baseline:
        from .errors import InputError

        try:
            revs = revisions(args.baseline)
        except InputError as err:
            parser.error(str(err))
        try:
            return _side_by_side(args, cases, revs, out)
        except RuntimeError as err:  # a row's process failed (its output is above)
            print(f"error: {err}", file=sys.stderr)
            return 1
    if args.grid:
        for case, n, threads in GRID:
            cmd = [sys.executable, "-m", "galsph.bench", "--case", case, "--n", str(n),
                   "--threads", str(threads), "--repeats", str(args.repeats), "--out", args.out]
            print(" ".join(cmd[1:]), flush=True)
            subprocess.run(cmd, check=True, env=dict(os.environ))
        return 0
    if args.disk:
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
