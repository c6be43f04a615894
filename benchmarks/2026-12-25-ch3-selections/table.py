"""Slope against N of every row of Table 3.1 on each shocked-gas rule, from `slopes.py`'s CSV:
the mean over seeds at each N asked for (± the standard error over seeds, or the fit error of
one seed) as markdown tables and a CSV.  The uniform scenes start from a lattice whatever the
seed, so only their seed 1 counts.

    python table.py SLOPES.csv OUT.csv
"""
import sys

import numpy as np
import pandas as pd

from galsph.experiments.chapter3 import TABLE_3_1, scene_spec

d = pd.read_csv(sys.argv[1])
d = d[np.isclose(d.time, [scene_spec(s)["t_measure"] for s in d.scene])]
d = d[(d.seed == 1) | ~d.scene.str.contains("uniform")]
d["n_nominal"] = d.n_asked
thesis = {r[0]: r[6] for r in TABLE_3_1}
rows = []
for (run, rule, n), g in d.groupby(["run", "selection", "n_nominal"]):
    scene = g.scene.iloc[0]
    ok = g.alpha.notna()
    k = int(ok.sum())
    mean = g.alpha[ok].mean() if k else np.nan
    err = g.alpha[ok].std(ddof=1) / np.sqrt(k) if k > 1 else (g.fit_error[ok].mean() if k else np.nan)
    rows.append({"run": run, "scene": scene, "selection": rule, "n_nominal": n, "n_seeds": len(g),
                 "n_fitted": k, "alpha": mean, "error": err,
                 "seed_std": g.alpha[ok].std(ddof=1) if k > 1 else np.nan,
                 "fit_lo": g.fit_lo.mean(), "fit_hi": g.fit_hi.mean(),
                 "alpha_thesis": thesis.get(scene, np.nan)})
t = pd.DataFrame(rows)
t.to_csv(sys.argv[2], index=False, float_format="%.4g")
order = [r[0] for r in TABLE_3_1]
ns = sorted(t.n_nominal.unique())
for rule in ("energy", "dense", "density"):
    print(f"\n{rule}\n\n| run | thesis | " + " | ".join(f"{n:.2g}" for n in ns) + " |")
    print("|---" * (len(ns) + 2) + "|")
    for run in sorted(t.run.unique(), key=lambda r: (order.index(t[t.run == r].scene.iloc[0]), r)):
        g = t[(t.run == run) & (t.selection == rule)].set_index("n_nominal")
        if g.empty:
            continue
        scene = g.scene.iloc[0]
        cells = []
        for n in ns:
            if n not in g.index:
                cells.append("")
            elif np.isnan(g.alpha[n]):
                cells.append(f"flat ({g.fit_lo[n]:.2f}-{g.fit_hi[n]:.2f})")
            else:
                seeds = (f" ({int(g.n_fitted[n])} of {int(g.n_seeds[n])} seeds)"
                         if g.n_seeds[n] > 1 else "")
                cells.append(f"{g.alpha[n]:.2f} ± {g.error[n]:.2f}{seeds}")
        print(f"| {run} | {thesis[scene]} | " + " | ".join(cells) + " |")
