"""Benchmark of the H2 post-processing: cost per particle-snapshot.

    python -m galsph.chem.bench --out results/bench/h2.csv                 # the standard set
    python -m galsph.chem.bench --n 100000 --threads 1 2 --out FILE.csv
    python -m galsph.chem.bench --sweep-run results/disk/T50 --out FILE.csv # a 3 x 3 sweep

Rows (appended to the CSV):
  kernel       galsph.chem.h2.advance_frame on N particles (one frame pair, random densities
               spanning 1e-3 - 10 Msun pc^-3), for each column_time and number of sub-steps;
  scale_height galsph.chem.columns.local_scale_height of one frame of N particles;
  pipeline     galsph.experiments.h2.post_process of a synthetic series (galsph.chem.synthetic)
               of N particles x `--frames` snapshots: reading, column lengths, integration;
  sweep        post_process of a real run at the nine points disk mass x {0.1, 1, 10},
               photodissociation x {0.1, 1, 10}, one after the other in one process.
Each is timed after a warm-up call (numba compilation excluded), best of `--repeats`.  The
unit is seconds per particle-snapshot (one particle advanced over one snapshot interval).
"""
import argparse
import csv
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from .. import __version__, units
from ..bench import cpu_name

COLUMNS = ("case", "n", "frames", "threads", "column_time", "substeps", "seconds",
           "s_per_particle_snapshot", "cpu", "galsph_version")




def _best(fn, repeats):
    fn()
    best = np.inf
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - t0)
    return best


def kernel_rows(n, threads, repeats=3):
    import numba

    from . import columns as chem_columns
    from . import h2 as chem

    numba.set_num_threads(threads)
    rng = np.random.default_rng(1)
    rho = 10 ** rng.uniform(-3, 1, (2, n)) * units.MSUN_PC3_IN_G_CM3
    n_p = chem.number_density(rho)
    temp = np.full(n, 50.0)
    length = 10 ** rng.uniform(1, 2, (2, n)) * units.PC_CM
    f = rng.uniform(0, 1, n)
    p = chem.H2Parameters().as_array()
    rows = []
    for column_time in chem.COLUMN_TIMES:
        for substeps in (1, 10):
            sec = _best(lambda: chem.advance_frame(f, n_p[0], n_p[1], temp, temp, length[0],
                                                   length[1], 10 * units.MYR_S, substeps, p,
                                                   chem.COLUMN_MODES[column_time]), repeats)
            rows.append({"case": "kernel", "n": n, "frames": 2, "threads": threads,
                         "column_time": column_time, "substeps": substeps, "seconds": sec,
                         "s_per_particle_snapshot": sec / n})
    r = np.sqrt(rng.uniform(25, 100, n))
    th = rng.uniform(0, 2 * np.pi, n)
    z = 0.1 * rng.standard_normal(n)
    sec = _best(lambda: chem_columns.local_scale_height(r * np.cos(th), r * np.sin(th), z,
                                                        np.ones(n)), repeats)
    rows.append({"case": "scale_height", "n": n, "frames": 1, "threads": threads,
                 "column_time": "", "substeps": "", "seconds": sec,
                 "s_per_particle_snapshot": sec / n})
    return rows


def pipeline_rows(n, frames, threads, repeats=1):
    import numba

    from ..experiments.h2 import post_process
    from .synthetic import write_synthetic_run

    numba.set_num_threads(threads)
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        write_synthetic_run(tmp, n=n, t_end=10.0 * (frames - 1), every=10.0)
        for column_time in ("previous", "current"):
            sec = _best(lambda: post_process(tmp, column_time=column_time), repeats)
            rows.append({"case": "pipeline", "n": n, "frames": frames, "threads": threads,
                         "column_time": column_time, "substeps": 1, "seconds": sec,
                         "s_per_particle_snapshot": sec / (n * (frames - 1))})
    return rows


def sweep_rows(run_dir, threads):
    import numba

    from ..experiments.h2 import post_process, snapshot_series

    numba.set_num_threads(threads)
    frames = len(snapshot_series(run_dir))
    post_process(run_dir)  # warm-up (compilation, file cache)
    t0 = time.perf_counter()
    n = 0
    for F in (0.1, 1.0, 10.0):
        for G in (0.1, 1.0, 10.0):
            n = post_process(run_dir, F, G).sizes["particle"]
    sec = time.perf_counter() - t0
    return [{"case": f"sweep 3x3 {Path(run_dir).name}", "n": n, "frames": frames,
             "threads": threads, "column_time": "previous", "substeps": 1, "seconds": sec,
             "s_per_particle_snapshot": sec / (9 * n * (frames - 1))}]


def append_rows(path, rows):
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    new = not path.exists()
    with path.open("a", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=COLUMNS)
        if new:
            writer.writeheader()
        for row in rows:
            writer.writerow({**{k: "" for k in COLUMNS}, **row, "cpu": cpu_name(),
                             "galsph_version": __version__})


def main(argv=None):
    parser = argparse.ArgumentParser(prog="python -m galsph.chem.bench",
                                     description=__doc__.splitlines()[0])
    parser.add_argument("--n", type=int, nargs="+", default=[10_000, 100_000])
    parser.add_argument("--threads", type=int, nargs="+", default=[1, 2])
    parser.add_argument("--frames", type=int, default=11,
                        help="snapshots of the synthetic pipeline series (default 11)")
    parser.add_argument("--no-pipeline", action="store_true")
    parser.add_argument("--sweep-run", metavar="RUN_DIR", help="time a 3 x 3 sweep of this run")
    parser.add_argument("--out", required=True, metavar="CSV")
    args = parser.parse_args(argv)
    import numba

    for t in args.threads:
        if not 1 <= t <= numba.config.NUMBA_NUM_THREADS:
            parser.error(f"--threads {t}: must lie in 1..{numba.config.NUMBA_NUM_THREADS}")
    for n in args.n:
        for t in args.threads:
            rows = kernel_rows(n, t)
            if not args.no_pipeline:
                rows += pipeline_rows(n, args.frames, t)
            append_rows(args.out, rows)
            for r in rows:
                print(f"{r['case']:>12} n={n} threads={t} {r['column_time']:>8} "
                      f"sub={r['substeps']}: {r['s_per_particle_snapshot']:.3e} s per "
                      "particle-snapshot", flush=True)
    if args.sweep_run:
        rows = sweep_rows(args.sweep_run, max(args.threads))
        append_rows(args.out, rows)
        print(f"sweep: {rows[0]['seconds']:.1f} s for 9 points", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
