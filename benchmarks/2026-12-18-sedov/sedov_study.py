"""The 3D Sedov-Taylor blast with block timesteps, with and without the wake-up (issue 20).

`galsph.experiments.sedov`: n^3 particles in the periodic unit box, E = 1, gamma = 5/3, standard
SPH (alpha = 1, beta = 2), dt_max = 0.01, to t = 0.05, on 2 threads, four ways:

  global       one global step (the reference: no block-step error);
  wake_L2      individual steps, the default limiter (neighbours' steps within a factor 4) with
               the wake-up;
  wake_L1      individual steps, neighbours' steps within a factor 2, with the wake-up;
  asleep_L2    individual steps, default limiter, no wake-up (the engine before issue 20).

Written: `sedov_study.csv` (per run and output time: energy error, shock radius against
Sedov's, the shell-averaged density's L1 distance from the self-similar profile and its peak,
particle updates, wall time) and `sedov_profiles.csv` (the shell-averaged density of each run at
t_end beside the analytic one), and `sedov_profiles.png`.

    .venv/bin/python benchmarks/2026-12-18-sedov/sedov_study.py [N_SIDE ...]
"""
import sys
import time
from pathlib import Path

import numba
import numpy as np
import pandas as pd

from galsph.experiments.sedov import (sedov_profile, sedov_radius, sedov_simulation,
                                      shell_density, shock_radius)

HERE = Path(__file__).parent
TIMES = (0.01, 0.02, 0.03, 0.05)
RUNS = {"global": {"timestepping": "global"}, "wake_L2": {}, "wake_L1": {"limiter_levels": 1},
        "asleep_L2": {"wake_up": False}}
EDGES = np.linspace(0.0, 0.5, 51)


def analytic_shells(t, edges=EDGES):
    """The self-similar density averaged over each shell (volume-weighted)."""
    sol = sedov_profile()
    big_r = sedov_radius(t)
    r = np.linspace(edges[0], edges[-1], 20001)
    rho = np.where(r < big_r, np.interp(r / big_r, sol["lambda"], sol["rho"]), 1.0)
    out = np.empty(edges.size - 1)
    for k in range(out.size):
        sel = (r >= edges[k]) & (r < edges[k + 1])
        out[k] = np.sum(rho[sel] * r[sel] ** 2) / np.sum(r[sel] ** 2)
    return out


def main(sides):
    numba.set_num_threads(2)
    rows, profiles = [], []
    for side in sides:
        for name, options in RUNS.items():
            sim = sedov_simulation(side, **options)
            sim.advance_to(0.0)
            e0 = sim.total_energy()
            start = time.perf_counter()
            for t in TIMES:
                sim.advance_to(t)
                prof = shell_density(sim, EDGES)
                exact = analytic_shells(t)
                inside = EDGES[1:] < 1.2 * sedov_radius(t)
                rows.append({"n": sim.n, "run": name, "t": t,
                             "energy_error": sim.total_energy() / e0 - 1.0,
                             "shock_radius": shock_radius(sim),
                             "shock_radius_over_sedov": shock_radius(sim) / sedov_radius(t),
                             "rho_l1_over_analytic": float(np.nansum(np.abs(prof - exact)[inside])
                                                           / np.sum(exact[inside])),
                             "rho_peak": float(np.nanmax(prof)),
                             "particle_updates": sim.particle_updates, "woken": sim.n_woken,
                             "wall_s": round(time.perf_counter() - start, 2)})
                print(rows[-1], flush=True)
            profiles.append(pd.DataFrame({"n": sim.n, "run": name, "t": TIMES[-1],
                                          "r_mid": 0.5 * (EDGES[1:] + EDGES[:-1]),
                                          "rho_sph": prof, "rho_analytic": exact}))
    pd.DataFrame(rows).to_csv(HERE / "sedov_study.csv", index=False)
    table = pd.concat(profiles)
    table.to_csv(HERE / "sedov_profiles.csv", index=False)
    plot(table)


def plot(table):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(6, 4))
    big = table[table.n == table.n.max()]
    first = big[big.run == "global"]
    ax.plot(first.r_mid, first.rho_analytic, "k-", lw=2, label="Sedov (self-similar)")
    for name, part in big.groupby("run", sort=False):
        ax.plot(part.r_mid, part.rho_sph, label=name)
    ax.set_xlabel("r")
    ax.set_ylabel("shell-averaged density")
    ax.set_title(f"Sedov blast, {big.n.iloc[0]} particles, t = {TIMES[-1]}")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(HERE / "sedov_profiles.png", dpi=120)


if __name__ == "__main__":
    main([int(s) for s in sys.argv[1:]] or [18, 32])
