"""Slopes of the runs of run.sh and seeds.sh (and the default workflow's 1e4 runs copied beside them) with
the fit range of analysis.dispersion.fit_range and with the old one (2 h to 0.5), and every
curve's local slope against r and r/h.  Usage: analyse.py DISPERSION_DIR OUT_DIR"""
import sys
from pathlib import Path

import pandas as pd

from galsph.analysis.dispersion import fit_slope, local_slopes
from galsph.plots import ch3

src, out = Path(sys.argv[1]), Path(sys.argv[2])
fits, local = [], []
for f in sorted(src.glob("*.csv")):
    d = pd.read_csv(f, comment="#")
    scene = d.scene.iloc[0]
    c = ch3._curve(d, scene).sort_values("size")
    h = float(c.h_shocked.iloc[0])
    r, s = c["size"].values, c["sigma"].values
    a, e, n, lo, hi = ch3.run_slope(c)
    old = fit_slope(r, s, 2 * h, 0.5)
    thesis = {row[0]: row[6] for row in ch3.TABLE_3_1}.get(scene)
    fits.append({"scene": scene, "seed": int(c.seed.iloc[0]),
                 "n_particles": int(c.n_particles.iloc[0]), "h_shocked": h,
                 "fit_lo": lo, "fit_hi": hi, "fit_points": n, "slope": a, "fit_error": e,
                 "slope_2h_to_0.5": old[0], "points_2h_to_0.5": old[2],
                 "sigma_plateau": s[-1], "alpha_thesis": thesis})
    local.append(pd.DataFrame({"scene": scene, "seed": int(c.seed.iloc[0]),
                               "n_particles": int(c.n_particles.iloc[0]),
                               "size": r, "r_over_h": r / h, "sigma": s,
                               "local_slope": local_slopes(r, s)}))
fits = pd.DataFrame(fits).sort_values(["scene", "n_particles", "seed"])
fits.to_csv(out / "fit_range_slopes.csv", index=False, float_format="%.4g")
pd.concat(local).to_csv(out / "local_slopes.csv", index=False, float_format="%.4g")
print(fits.to_string(index=False, float_format=lambda v: f"{v:.3g}"))
