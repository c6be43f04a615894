"""Is the deep interpenetration of Table 2.1 at v0 >= 5 (resolution 8, offset lattice) a
time-integration error?  aSPH and SPH at v0 = 10 to 4/v0 in the narrow box (|y|, |z| < 0.5),
with the default Courant factor and block steps, a third of the Courant factor, and one global
step.  If particles jumped past each other within a step, the layer count and the penetration
distance would fall with the step.  Usage: python penetration_dt.py OUT.csv (one thread).
"""
import sys
import time

import pandas as pd

from galsph.experiments.chapter2 import _layers_at
from galsph.experiments.shocktube import run_shocktube_history
from galsph.sph import SPHParameters

default_courant = SPHParameters().courant
rows = []
for scheme in ("sph", "asph"):
    for label, opts in (("default", {}),
                        ("courant/3", {"courant": default_courant / 3}),
                        ("global step", {"timestepping": "global"}),
                        ("global, courant/3", {"timestepping": "global",
                                               "courant": default_courant / 3})):
        t0 = time.process_time()
        snap, hist = run_shocktube_history(scheme, "offset", "isothermal", 10.0, 8, 0.4,
                                           threads=1, half_length="auto", half_width=0.5,
                                           on_guard="record", **opts)
        row = {"scheme": scheme, "stepping": label, "courant": opts.get("courant",
               default_courant), "cpu_s": time.process_time() - t0,
               "updates": int(hist.particle_updates.values[-1]),
               "status": hist.attrs["status"]}
        for k in (2, 4):
            row[f"layers_t{k}"] = _layers_at(hist, k)[0]
        row["distance_t4"] = float(hist.penetration_distance.values[-1].max())
        rows.append(row)
        print(row, flush=True)
pd.DataFrame(rows).to_csv(sys.argv[1], index=False)
