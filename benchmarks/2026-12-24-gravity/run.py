"""Tree gravity: accuracy per theta against direct summation, and cost against N, side by side
with pytreegrav (pip install pytreegrav) at equal accuracy.

    python run.py accuracy --n 20000 --out accuracy.csv
    python run.py cost --max-n 1000000 --threads 2 --out cost.csv

accuracy: uniform, clumped and disk sets (tests/gravity/test_gravity.py builds the same), every
theta of THETAS for galsph (monopole + quadrupole) and pytreegrav (quadrupole on and off, its
softening = galsph's kernel support 2 soft): median and 99th percentile of
|a - a_direct| / |a_direct|, interactions per particle (galsph), seconds (warm).
cost: microseconds per particle (build + walk, warm, best of 3) against N for galsph at
theta = 0.5 and pytreegrav at the theta whose 99th-percentile error matches it (from
accuracy.csv, per set).
"""
import argparse
import csv
import sys
import time
from pathlib import Path

import numba
import numpy as np

from galsph import units
from galsph.gravity import direct_acceleration, tree_gravity

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "tests" / "gravity"))
from test_gravity import SETS  # noqa: E402  the test's particle sets

THETAS = [0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 1.0]
COST_N = [10000, 30000, 100000, 300000, 1000000]


def errors(acc, ref):
    e = np.linalg.norm(acc - ref, axis=1) / np.linalg.norm(ref, axis=1)
    return float(np.median(e)), float(np.percentile(e, 99))


def timed(fn, repeats=3):
    fn()
    best = np.inf
    for _ in range(repeats):
        t = time.perf_counter()
        out = fn()
        best = min(best, time.perf_counter() - t)
    return out, best


def pytreegrav_accel(pos, mass, soft, theta, quadrupole):
    from pytreegrav import Accel
    return Accel(pos, mass, 2.0 * soft, G=units.G, theta=theta, parallel=True,
                 method="tree", quadrupole=quadrupole)


def accuracy(n, out):
    rows = []
    for name, make in SETS.items():
        pos, mass, soft = make(n)
        ref = direct_acceleration(pos, mass, soft)
        for theta in THETAS:
            (acc, _, work), s = timed(lambda: tree_gravity(pos, mass, soft, theta))
            med, p99 = errors(acc, ref)
            rows.append({"set": name, "n": n, "code": "galsph", "theta": theta, "median": med,
                         "p99": p99, "interactions": float(np.mean(work)), "seconds": s})
            for quad in (True, False):
                acc, s = timed(lambda: pytreegrav_accel(pos, mass, soft, theta, quad))
                med, p99 = errors(acc, ref)
                rows.append({"set": name, "n": n,
                             "code": "pytreegrav" + ("-quadrupole" if quad else ""),
                             "theta": theta, "median": med, "p99": p99, "interactions": "",
                             "seconds": s})
            print(rows[-3:], flush=True)
    write(rows, out)


def matched_theta(table, name, code, target_p99):
    """The largest theta of `code` whose 99th percentile error is at most galsph's."""
    ok = [r for r in table if r["set"] == name and r["code"] == code
          and float(r["p99"]) <= target_p99]
    return max(float(r["theta"]) for r in ok) if ok else min(THETAS)


def cost(max_n, threads, accuracy_csv, out):
    numba.set_num_threads(threads)
    table = list(csv.DictReader(open(accuracy_csv)))
    rows = []
    for name in ("uniform", "disk"):
        ref = next(r for r in table if r["set"] == name and r["code"] == "galsph"
                   and float(r["theta"]) == 0.5)
        n = 10000
        while n <= max_n:
            pos, mass, soft = SETS[name](n)
            (_, _, work), s = timed(lambda: tree_gravity(pos, mass, soft, 0.5))
            rows.append({"set": name, "n": n, "threads": threads, "code": "galsph",
                         "theta": 0.5, "us_per_particle": 1e6 * s / n,
                         "interactions": float(np.mean(work))})
            for code in ("pytreegrav", "pytreegrav-quadrupole"):
                theta = matched_theta(table, name, code, float(ref["p99"]))
                _, s = timed(lambda: pytreegrav_accel(pos, mass, soft, theta,
                                                      code.endswith("quadrupole")))
                rows.append({"set": name, "n": n, "threads": threads, "code": code,
                             "theta": theta, "us_per_particle": 1e6 * s / n,
                             "interactions": ""})
            print(rows[-3:], flush=True)
            n = next((m for m in COST_N if m > n), max_n + 1)
    write(rows, out)


def write(rows, out):
    tmp = Path(str(out) + ".partial")
    with open(tmp, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    tmp.rename(out)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    sub = ap.add_subparsers(dest="what", required=True)
    a = sub.add_parser("accuracy")
    a.add_argument("--n", type=int, default=20000)
    a.add_argument("--out", required=True)
    c = sub.add_parser("cost")
    c.add_argument("--max-n", type=int, default=1000000)
    c.add_argument("--threads", type=int, default=2)
    c.add_argument("--accuracy", default=str(Path(__file__).with_name("accuracy.csv")))
    c.add_argument("--out", required=True)
    args = ap.parse_args()
    if args.what == "accuracy":
        accuracy(args.n, args.out)
    else:
        cost(args.max_n, args.threads, args.accuracy, args.out)


if __name__ == "__main__":
    main()
