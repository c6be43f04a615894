"""Is the narrow box's higher SPH count on the unaligned lattice at v0 = 20 (Table 2.4,
resolution 8: 12 layers at 4/v0 against the thesis box's 9) the box, or the round-off seed?
Both boxes again with every initial position moved by a random 1e-6 d (two seeds): if the
count follows the box, not the seed, the narrow box changes the result.
Usage: python jitter.py HALF_WIDTH OUT.csv [LATTICE V0 SCHEME] (default unaligned 20 sph; one
thread).
"""
import sys
import time

import numpy as np
import pandas as pd

import galsph.experiments.shocktube as st
from galsph.experiments.chapter2 import _layers_at

width, out = float(sys.argv[1]), sys.argv[2]
kind, v0, scheme = (sys.argv[3], float(sys.argv[4]), sys.argv[5]) if len(sys.argv) > 3 else (
    "unaligned", 20.0, "sph")
lattice = st.shocktube_lattice
rows = []
for seed in (1, 2):
    def jittered(lat, resolution, half_length, half_width, seed=seed):
        pos, labels = lattice(lat, resolution, half_length, half_width)
        rng = np.random.default_rng(seed)
        return pos + rng.uniform(-1e-6, 1e-6, pos.shape) / resolution, labels

    st.shocktube_lattice = jittered
    t0 = time.process_time()
    snap, hist = st.run_shocktube_history(scheme, kind, "isothermal", v0, 8, 4.0 / v0,
                                          threads=1, half_length="auto", half_width=width)
    row = {"lattice": kind, "scheme": scheme, "v0": v0, "half_width": width, "seed": seed,
           "cpu_s": time.process_time() - t0, "layers_t2": _layers_at(hist, 2)[0],
           "layers_t4": _layers_at(hist, 4)[0],
           "distance_t4": float(hist.penetration_distance.values[-1].max())}
    rows.append(row)
    print(row, flush=True)
pd.DataFrame(rows).to_csv(out, index=False)
