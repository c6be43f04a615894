"""The live stellar disk's call: the pull of a stellar disk's tree at gas positions that are not
in it (`GravityTree.at_points`), against N, 2 threads; microseconds per point, warm, best of 3.

    python points.py --out points.csv
"""
import argparse
import csv
import time

import numba
import numpy as np

from galsph.gravity import GravityTree


def exponential_disk(n, seed, scale_height):
    rng = np.random.default_rng(seed)
    r = rng.gamma(2.0, 3.0, n)
    r = r[r < 15.0]
    phi = rng.uniform(0.0, 2.0 * np.pi, r.size)
    z = rng.laplace(0.0, scale_height, r.size)
    return np.column_stack([r * np.cos(phi), r * np.sin(phi), z])


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", required=True)
    args = ap.parse_args()
    numba.set_num_threads(2)
    rows = []
    for n_stars, n_gas in ((50000, 100000), (500000, 1000000)):
        stars = exponential_disk(n_stars, 1, 0.3)
        gas = exponential_disk(n_gas, 2, 0.1)
        tree = GravityTree(stars, np.full(len(stars), 3e10 / len(stars)), 0.1)
        tree.at_points(gas, 0.1, 0.5)
        best = np.inf
        for _ in range(3):
            t = time.perf_counter()
            tree.at_points(gas, 0.1, 0.5)
            best = min(best, time.perf_counter() - t)
        rows.append({"stars": len(stars), "points": len(gas), "threads": 2, "theta": 0.5,
                     "us_per_point": 1e6 * best / len(gas)})
        print(rows[-1], flush=True)
    with open(args.out, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)


if __name__ == "__main__":
    main()
