"""Density distribution and sinks of every snapshot of the given disk runs, one CSV row each.

Usage: python densities.py RUN_DIR [RUN_DIR ...] > densities.csv
Columns: run, N, t (Myr), the largest density and the mass-weighted 50th/90th/99th/99.9th
percentiles (Msun pc^-3; 1 Msun pc^-3 is 31.8 H atoms cm^-3, galsph.units with mu = 14/11, so the
sink threshold of 30 cm^-3 is 0.94 Msun pc^-3), the mass
fractions above 1 and 10 Msun pc^-3, the smallest h (pc) and the sinks' count and mass.
"""
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import xarray as xr


def weighted_percentiles(values, weights, q):
    order = np.argsort(values)
    cdf = np.cumsum(weights[order]) / weights.sum()
    return np.interp(np.asarray(q) / 100.0, cdf, values[order])


rows = []
for run in sys.argv[1:]:
    for path in sorted(Path(run).glob("snapshot_*Myr.nc")):
        with xr.open_dataset(path) as ds:
            rho, m, h = ds["rho"].values, ds["mass"].values, ds["h"].values
            sink_m = ds["sink_mass"].values if "sink_mass" in ds else np.empty(0)
            total = m.sum() + sink_m.sum()
            p50, p90, p99, p999 = weighted_percentiles(rho, m, [50, 90, 99, 99.9])
            rows.append({"run": Path(run).name, "n_gas": int(m.size), "time_myr": ds.attrs["time"],
                         "rho_max": rho.max(), "rho_p50": p50, "rho_p90": p90, "rho_p99": p99,
                         "rho_p999": p999, "frac_above_1": m[rho > 1].sum() / total,
                         "frac_above_10": m[rho > 10].sum() / total, "h_min_pc": 1e3 * h.min(),
                         "n_sinks": sink_m.size, "sink_fraction": sink_m.sum() / total})
pd.DataFrame(rows).to_csv(sys.stdout, index=False, float_format="%.5g")
