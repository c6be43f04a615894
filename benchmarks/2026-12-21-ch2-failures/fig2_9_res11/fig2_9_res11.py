"""Fig 2.9 at the thesis's resolution 11 (isothermal Mach 20, t = 0.25, unaligned lattice, the
narrow box |y|, |z| < 0.5, the tubes' neighbour floor): how robust is the plateau density?
SPH and XSPH on the perfect lattice and with every initial position moved by a random 1e-6 d
(two seeds).  Two measures against eq 2.19: the smoothed density along y = z = 0 over the
middle half of the slab (`profile_numbers`, what Fig 2.9 plots), and the median SPH density of
the particles inside it.  Usage: python fig2_9_res11.py OUT.csv (one thread).
"""
import sys
import time

import numpy as np
import pandas as pd

import galsph.experiments.shocktube as st
from galsph.analysis.shocks import shock_state
from galsph.experiments.chapter2 import profile_numbers

lattice = st.shocktube_lattice
rows = []
for scheme in ("sph", "xsph"):
    for seed in (None, 1, 2):
        def placed(lat, resolution, half_length, half_width, seed=seed):
            pos, labels = lattice(lat, resolution, half_length, half_width)
            if seed is not None:
                rng = np.random.default_rng(seed)
                pos = pos + rng.uniform(-1e-6, 1e-6, pos.shape) / resolution
            return pos, labels

        st.shocktube_lattice = placed
        t0 = time.process_time()
        ds = st.run_shocktube(scheme, "unaligned", "isothermal", 10.0, 11, 0.25, threads=1,
                              half_width=0.5)
        line = profile_numbers([ds], "fig2.9").iloc[0]
        state = shock_state("isothermal", 10.0)
        inside = (np.abs(ds.x.values) < 0.5 * state["v_shock"] * 0.25) & (ds.boundary == 0)
        row = {"scheme": scheme, "seed": "perfect" if seed is None else seed,
               "cpu_s": time.process_time() - t0, "line_plateau_over_analytic": line.rho_ratio,
               "particles_in_slab": int(inside.sum()),
               "median_rho_over_analytic": float(np.median(ds.rho.values[inside]))
               / state["rho1"], "alpha_max": line.alpha_max}
        rows.append(row)
        print(row, flush=True)
pd.DataFrame(rows).to_csv(sys.argv[1], index=False)
