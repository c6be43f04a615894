"""Figs 2.8-2.11 (unaligned lattice, four schemes) at resolution 8 in the thesis's box
(|y|, |z| < 1) and in the narrow one (< 0.5): the relative L1 error of the smoothed density
along y = z = 0 (analysis.shocks.l1_density_error, the quantity of the speed charts) and the
plateau density, per box.  Usage: python profiles.py HALF_WIDTH OUT.csv (one thread).
"""
import sys
import time

import numpy as np
import pandas as pd

from galsph.analysis.shocks import l1_density_error, shock_state, smoothed_profile
from galsph.experiments.shocktube import run_shocktube

FIGURES = {  # name: (eos, v0, t_end, window of the L1 error)
    "fig2.8": ("isothermal", 1.0, 1.0, 1.25), "fig2.9": ("isothermal", 10.0, 0.25, 0.25),
    "fig2.10": ("adiabatic", 1.0, 1.0, 1.25), "fig2.11": ("adiabatic", 10.0, 0.1, 0.25)}
width, out = float(sys.argv[1]), sys.argv[2]
rows = []
for fig, (eos, v0, t_end, window) in FIGURES.items():
    for scheme in ("sph", "xsph", "asph", "axsph"):
        t0 = time.process_time()
        ds = run_shocktube(scheme, "unaligned", eos, v0, 8, t_end, threads=1, half_width=width)
        state = shock_state(eos, v0, ds.attrs["sph_gamma"])
        x = np.linspace(-0.5, 0.5, 201) * state["v_shock"] * ds.attrs["sound_speed"] * t_end
        plateau = np.median(smoothed_profile(ds, x, names=())["rho"]) / state["rho1"]
        row = {"figure": fig, "scheme": scheme, "half_width": width, "n": ds.sizes["particle"],
               "cpu_s": time.process_time() - t0, "l1": l1_density_error(ds, window),
               "plateau_over_analytic": plateau}
        rows.append(row)
        print(row, flush=True)
pd.DataFrame(rows).to_csv(out, index=False)
