"""The x-profile of a sp-uniform run at t = 0.3 (issue 16): for bins 1/24 of the gas's x-range,
the particle count, the energy rule's shocked fraction, the median and largest density, and the
median and spread of v_x.  Usage: profile.py RUN_DIR..."""
import sys

import numpy as np

from galsph.experiments.chapter3 import read_snapshot, shocked_gas

for run in sys.argv[1:]:
    ini, ds = read_snapshot(f"{run}/t0.000.nc"), read_snapshot(f"{run}/t0.300.nc")
    shocked, _ = shocked_gas(ini, ds)
    x, vx, rho = ds.x.values, ds.vx.values, ds.rho.values
    print(f"{run}: {x.size} particles, {x.min():.3f} < x < {x.max():.3f} at t = 0.3")
    bins = np.linspace(np.floor(x.min()), np.ceil(x.max()), 25)
    which = np.digitize(x, bins) - 1
    for b in range(24):
        m = which == b
        if m.any():
            print(f"  x {0.5 * (bins[b] + bins[b + 1]):5.2f}  N {m.sum():6d}  shocked "
                  f"{shocked[m].mean():.2f}  rho median {np.median(rho[m]):6.2f} max "
                  f"{rho[m].max():6.1f}  v_x median {np.median(vx[m]):6.2f} spread "
                  f"{vx[m].std():5.2f}")
