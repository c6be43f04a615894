"""Does the galactic field need to set the disk's hydrodynamic step?  (issue 13)

The 50 K disk of Chapter 4 at 1e5 particles (settled with the spiral ramp, as `galsph settle`
and `galsph ics` make it), run to 100 Myr three ways:

  total     force criterion dt = 0.25 sqrt(h/|a|) on the total acceleration (the disk's default
            until the hydro criterion replaced it);
  hydro     force_criterion="hydro": the same criterion on the SPH acceleration only (now the
            disk's default, `experiments.disk.FORCE_CRITERION`);
  leaf16    total with leaf_size 16: a change of the order of summation only, meant as
            the noise floor of round-off grown by the dynamics.  Measured: it matches `total`
            to ~1e-15 in every statistic, so over 100 Myr these statistics do not amplify
            round-off, and the differences of `hydro` (0.1-0.4%) are its own.

Run twice: `disk_timestep_study.csv` with the settling before the rings issue (one orbit of
linear ramp, one at full strength), `disk_timestep_study_quintic_settling.csv` with today's
(the quintic switch-on over 330 Myr).

Written: one CSV row per run (updates, wall time, L_z drift, Sigma(R) ring measure, density
percentiles, and the L1 difference of Sigma(R) from `total`).

    .venv/bin/python benchmarks/2026-12-18-amd-epyc-2vcpu/disk_timestep_study.py OUT.csv
"""
import sys
import time

import numba
import numpy as np
import pandas as pd

from galsph import units
from galsph.experiments.disk import angular_momentum_z, setup_disk
from galsph.experiments.disk_ics import make_disk_ics
from galsph.experiments.settle import run_settle

N, T_END, THREADS = 100_000, 100.0, 2
EDGES = np.arange(6.0, 9.5001, 0.1)  # 100 pc annuli (kpc)


def sigma_profile(sim):
    r = np.hypot(sim.x[:, 0], sim.x[:, 1])
    mass, _ = np.histogram(r, EDGES, weights=sim.mass)
    return mass / (np.pi * (EDGES[1:] ** 2 - EDGES[:-1] ** 2))


def main(out):
    numba.set_num_threads(THREADS)
    ics = make_disk_ics(run_settle(N, threads=THREADS), temperature=50.0, threads=THREADS)
    rows, profiles = [], {}
    for name, options in (("total", {"force_criterion": "total"}),
                          ("hydro", {"force_criterion": "hydro"}),
                          ("leaf16", {"force_criterion": "total", "leaf_size": 16})):
        sim, _ = setup_disk(ics, temperature=50.0, snapshot_every=T_END, **options)
        sim.advance_to(0.0)
        lz0 = angular_momentum_z(sim)
        start = time.perf_counter()
        sim.advance_to(T_END / units.KPC_PER_KMS_IN_MYR)
        wall = time.perf_counter() - start
        prof = sigma_profile(sim)
        profiles[name] = prof
        rho = sim.rho * units.MSUN_KPC3_IN_MSUN_PC3  # Msun pc^-3
        rows.append({"run": name, "n": sim.n, "t_myr": T_END,
                     "particle_updates": sim.particle_updates, "wall_s": round(wall, 1),
                     "lz_drift": angular_momentum_z(sim) / lz0 - 1.0,
                     "sigma_max_over_min": prof.max() / prof.min(),
                     "rho_p50_msun_pc3": np.percentile(rho, 50),
                     "rho_p90_msun_pc3": np.percentile(rho, 90),
                     "rho_p99_msun_pc3": np.percentile(rho, 99),
                     "bins": " ".join(str(int(c)) for c in sim.bin_histogram())})
        print(rows[-1], flush=True)
    for row in rows:
        row["sigma_l1_vs_total"] = float(np.sum(np.abs(profiles[row["run"]] - profiles["total"]))
                                         / np.sum(profiles["total"]))
    pd.DataFrame(rows).to_csv(out, index=False)


if __name__ == "__main__":
    main(sys.argv[1])
