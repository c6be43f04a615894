"""The arm flag of the catalogues before (the potential's trough half, d8fac7c) and after
(the gas's arm half, 745e5df), for the clouds of > 30 particles of the default's catalogues.
Run in the default's work folder: python arm_flag_before_after.py OUT.csv"""
import sys

import numpy as np
import pandas as pd
import xarray as xr
from galsph.analysis.pattern import snapshot_potential
ARM_AZIMUTHS = 360


def old_flags(potential, x, y, t_myr):
    spiral = potential.spiral
    r = np.hypot(x, y)
    phi = spiral.phi(x, y, np.zeros_like(x), t_myr)
    az = 2.0 * np.pi * (np.arange(ARM_AZIMUTHS) + 0.5) / ARM_AZIMUTHS
    rx = (r[:, None] * np.cos(az)[None, :]).ravel(); ry = (r[:, None] * np.sin(az)[None, :]).ravel()
    ring = spiral.phi(rx, ry, np.zeros_like(rx), t_myr).reshape(r.size, ARM_AZIMUTHS)
    return np.asarray(phi < ring.mean(axis=1)) & np.isfinite(phi)


rows = []
for cat, snap, t in [("results/clumps/T50/cf1_t100.csv", "results/disk/T50/snapshot_0100.00Myr.nc", 100),
                     ("results/clumps/T50/cf2_t100.csv", "results/disk/T50/snapshot_0100.00Myr.nc", 100),
                     ("results/clumps/two-phase/cf2_t200.csv", "results/disk/two-phase/snapshot_0200.00Myr.nc", 200),
                     ("results/clumps/two-phase-section/cf1_t100.csv", "results/disk/two-phase-section/snapshot_0100.00Myr.nc", 100),
                     ("results/clumps/T50-section/cf1_t100.csv", "results/disk/T50-section/snapshot_0100.00Myr.nc", 100)]:
    c = pd.read_csv(cat, comment="#"); c = c[c.n_particles > 30]
    pot = snapshot_potential(xr.open_dataset(snap))
    old = old_flags(pot, c.x_centre.values, c.y_centre.values, t)
    rows.append({"catalogue": cat, "clouds_over_30": len(c), "arm_gas": int(c.arm.astype(bool).sum()),
                 "arm_potential_trough": int(old.sum())})
table = pd.DataFrame(rows)
table.to_csv(sys.argv[1], index=False)
print(table.to_string(index=False))
