"""Chapter 2 tubes at a baseline revision and at the working tree, side by side in one run.

    python benchmarks/2026-12-21-floor-shortcut/side_by_side_tube.py BASELINE [--rounds R]

For each tube of TUBES and each round, runs the tube once with the baseline's engine (exported
by `galsph.bench.export_revision`) and once with this checkout's, alternating, each in a fresh
process on one thread after a warm-up run of the same tube (so numba compiles outside the
timing). Writes tubes_side_by_side.csv beside this script: the wall time of each run, the
median speed-up over rounds, and whether the final x, v, h, rho and alpha are bit-identical.
"""
import argparse
import csv
import os
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np

from galsph.bench import export_revision, resolve_revision

# (scheme, lattice, v0, resolution, t_end): Tables 2.1 and 2.4 and Fig 2.9, narrow box
TUBES = [("asph", "unaligned", 10, 8, 0.1), ("sph", "unaligned", 5, 8, 0.8),
         ("asph", "offset", 20, 8, 0.2), ("axsph", "unaligned", 20, 8, 0.2)]

ONE_RUN = r"""
import sys, time, numpy as np
from galsph.experiments.shocktube import setup_shocktube
from galsph.parallel import set_threads
set_threads(1)
scheme, lattice, v0, res, t_end, out = sys.argv[1:7]
args = (scheme, lattice, "isothermal", float(v0), int(res), float(t_end))
if out == "-":  # warm-up: compile with a short run
    args = args[:5] + (0.01,)
sim, _ = setup_shocktube(*args, half_length="auto", half_width=0.5)
t0 = time.perf_counter()
sim.advance_to(args[5])
wall = time.perf_counter() - t0
if out != "-":
    o = sim.sorted_by_id()
    np.savez(out, x=sim.x[o], v=sim.v[o], h=sim.h[o], rho=sim.rho[o], alpha=sim.alpha[o],
             wall=wall, updates=sim.particle_updates)
"""


def run(src, tube, out):
    env = dict(os.environ, PYTHONPATH=str(src), NUMBA_NUM_THREADS="1")
    with tempfile.TemporaryDirectory() as cwd:  # no galsph here: PYTHONPATH decides
        subprocess.run([sys.executable, "-c", ONE_RUN, *map(str, tube), out], env=env,
                       cwd=cwd, check=True)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("baseline")
    parser.add_argument("--rounds", type=int, default=2)
    args = parser.parse_args()
    sha = resolve_revision(args.baseline)
    revs = {"baseline": export_revision(sha),
            "current": Path(__file__).resolve().parents[2] / "src"}
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for tube in TUBES:
            for src in revs.values():
                run(src, tube, "-")
            walls = {k: [] for k in revs}
            for rnd in range(args.rounds):
                for label, src in revs.items():
                    out = f"{tmp}/{label}.npz"
                    run(src, tube, out)
                    walls[label].append(float(np.load(out)["wall"]))
                    print(tube, label, f"round {rnd + 1}: {walls[label][-1]:.2f} s", flush=True)
            a, b = np.load(f"{tmp}/baseline.npz"), np.load(f"{tmp}/current.npz")
            same = all(np.array_equal(a[k], b[k]) for k in ("x", "v", "h", "rho", "alpha"))
            ratios = [o / n for o, n in zip(walls["baseline"], walls["current"])]
            rows.append({"scheme": tube[0], "lattice": tube[1], "v0": tube[2],
                         "resolution": tube[3], "t_end": tube[4], "half_width": 0.5,
                         "particle_updates": int(b["updates"]), "baseline": sha[:12],
                         "wall_s_baseline": " ".join(f"{w:.2f}" for w in walls["baseline"]),
                         "wall_s_current": " ".join(f"{w:.2f}" for w in walls["current"]),
                         "speedup_median": round(float(np.median(ratios)), 3),
                         "bit_identical": same})
    out = Path(__file__).with_name("tubes_side_by_side.csv")
    with out.open("w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
