"""Slope of every curve of `measure.sh`'s tables on each shocked-gas rule, over the workflow's
fit range with its step rule (analysis.dispersion.fit_range) and without it (jump = inf).

    python slopes.py DISPERSION_DIR OUT.csv
"""
import re
import sys
from pathlib import Path

import numpy as np
import pandas as pd

from galsph.analysis.dispersion import fit_range, fit_slope

rows = []
for path in sorted(Path(sys.argv[1]).glob("*.csv")):
    d = pd.read_csv(path, comment="#")
    d = d[d.component == "x"]
    # the run folder's name, <scene>[variant]_n<N>_s<seed>
    label, n_asked = re.match(r"^(.*)_n(\d+)_s\d+$", path.stem).groups()
    for (scene, seed, n, t, rule), c in d.groupby(["scene", "seed", "n_particles", "time",
                                                   "selection"]):
        c = c.sort_values("size")
        r, s, h = c["size"].values, c["sigma"].values, float(c.h_shocked.iloc[0])
        row = {"run": label, "scene": scene, "seed": seed, "n_asked": int(n_asked),
               "n_particles": n, "time": t, "selection": rule,
               "n_shocked": int(c.n_shocked.iloc[0]), "h_shocked": h}
        for tag, jump in (("", 1.0), ("_no_step_rule", np.inf)):
            lo, hi = fit_range(r, s, h, jump=jump)
            alpha, err, k = fit_slope(r, s, lo, hi)
            row.update({f"fit_lo{tag}": lo, f"fit_hi{tag}": hi, f"alpha{tag}": alpha,
                        f"fit_error{tag}": err, f"fit_points{tag}": k})
        rows.append(row)
out = pd.DataFrame(rows).sort_values(["run", "selection", "n_asked", "seed"])
out.to_csv(sys.argv[2], index=False, float_format="%.4g")
print(out.round(3).to_string(index=False))
