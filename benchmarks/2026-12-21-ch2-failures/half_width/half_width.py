"""Tables 2.1 and 2.4 at resolution 8 on a box of |y|, |z| < w for w = 1 (the thesis's) and 1/2.

Every lattice of Fig 2.1 repeats with period d (or 2d) in y and z, so the narrower periodic box
holds the same lattice, a quarter of the particles.  This asks whether the layer counts and the
penetration distances are the same.  Usage: python half_width.py LATTICE HALF_WIDTH OUT.csv
[SCHEMES, comma-separated] (one thread; run two at a time on the 2-vCPU VM).
"""
import sys
import time

import pandas as pd

import galsph.experiments.shocktube as st
from galsph.experiments.chapter2 import _layers_at

lattice, width, out = sys.argv[1], float(sys.argv[2]), sys.argv[3]
schemes = sys.argv[4].split(",") if len(sys.argv) > 4 else ("sph", "xsph", "asph", "axsph")
rows = []
for scheme in schemes:
    for v0 in (1, 2, 5, 10, 20):
        t0 = time.process_time()
        snap, hist = st.run_shocktube_history(scheme, lattice, "isothermal", float(v0), 8,
                                              4.0 / v0, threads=1, half_length="auto",
                                              half_width=width, on_guard="record")
        hist.attrs["v0"] = float(v0)
        row = {"lattice": lattice, "half_width": width, "scheme": scheme, "v0": v0,
               "n": snap.sizes["particle"], "cpu_s": time.process_time() - t0,
               "status": hist.attrs.get("status", "completed")}
        for k in (2, 4):
            row[f"layers_t{k}"] = _layers_at(hist, k)[0]
        row["distance_t4"] = float(hist.penetration_distance.values[-1].max())
        row["rho_shock_t4"] = float(hist.rho_shock.values[-1])
        rows.append(row)
        print(row, flush=True)
pd.DataFrame(rows).to_csv(out, index=False)
