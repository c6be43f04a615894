"""Is the Courant condition tighter than the disks need?  (issue 13)

The engine's Courant condition uses Monaghan's (1989) signal speed,
v_sig = c + h|div v| + 1.2 (alpha c + beta max|mu|), which for gas at rest and alpha = 1 is 2.2 c;
Phantom's (Price et al. 2018) is c + beta max|mu| (alpha^AV = 1), the same C = 0.3.  The 10^4 K
disk is Courant-limited, so the choice sets half its cost.  Each case is run both ways:

  tube_M2, tube_M20, tube_M40   isothermal colliding flows (thesis Section 2.3, sph, unaligned
                                lattice, 6 particles per unit length, alpha = 1, t = 1, 0.5,
                                0.25): shocked density against the jump conditions (eqs
                                2.19-2.20), shock position against v_shock t, the velocity
                                scatter of the shocked gas (post-shock ringing), updates;
  disk_50K, disk_1e4K           the Chapter 4 disks at 1e5 particles (settled as `galsph settle`
                                and `galsph ics` make them) to 100 Myr: updates, wall time, L_z
                                drift, Sigma(R) (L1 difference from monaghan1989, max/min), the
                                density percentiles, and the velocity dispersion.

    .venv/bin/python benchmarks/2026-12-18-signal-speed/signal_speed_study.py OUT.csv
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
from galsph.experiments.shocktube import isothermal_shock_speed, run_shocktube_history

N, T_END, THREADS = 100_000, 100.0, 2
EDGES = np.arange(6.0, 9.5001, 0.1)  # 100 pc annuli (kpc)
SIGNALS = ("monaghan1989", "phantom")


def tube_row(v0, t_end, signal):
    start = time.perf_counter()
    ds, hist = run_shocktube_history("sph", "unaligned", "isothermal", v0, 6, t_end,
                                     samples=1, half_length="auto", threads=THREADS,
                                     signal_speed=signal)
    wall = time.perf_counter() - start
    vs = isothermal_shock_speed(v0)
    x, rho, vx = ds.x.values, ds.rho.values, ds.vx.values
    free = ds.boundary.values == 0
    rho1 = 1.0 + v0 / vs
    plateau = free & (np.abs(x) < 0.5 * vs * t_end)
    # the shock front: the outermost free particle on each side above the mean of the two states
    # (none where the shocked layer is thinner than the kernel and never reaches it)
    high = free & (rho > 0.5 * (1.0 + rho1))
    front = 0.5 * (x[high].max() - x[high].min()) if high.any() else np.nan
    return {"case": f"tube_M{2 * v0:g}", "signal_speed": signal,
            "particle_updates": int(hist.particle_updates.values[-1]), "wall_s": round(wall, 1),
            "rho_shock_over_analytic": rho[plateau].mean() / rho1,
            "rho_shock_scatter": rho[plateau].std() / rho1,
            "vx_shock_rms_over_v0": np.sqrt(np.mean(vx[plateau] ** 2)) / v0,
            "front_over_vshock_t": front / (vs * t_end)}


def sigma_profile(sim):
    r = np.hypot(sim.x[:, 0], sim.x[:, 1])
    mass, _ = np.histogram(r, EDGES, weights=sim.mass)
    return mass / (np.pi * (EDGES[1:] ** 2 - EDGES[:-1] ** 2))


def disk_rows(temperature, ics):
    rows, profiles = [], {}
    for signal in SIGNALS:
        sim, _ = setup_disk(ics, temperature=temperature, snapshot_every=T_END,
                            signal_speed=signal)
        sim.advance_to(0.0)
        lz0 = angular_momentum_z(sim)
        start = time.perf_counter()
        sim.advance_to(T_END / units.KPC_PER_KMS_IN_MYR)
        wall = time.perf_counter() - start
        prof = profiles[signal] = sigma_profile(sim)
        rho = sim.rho * units.MSUN_KPC3_IN_MSUN_PC3  # Msun pc^-3
        r = np.hypot(sim.x[:, 0], sim.x[:, 1])
        vphi = (sim.x[:, 0] * sim.v[:, 1] - sim.x[:, 1] * sim.v[:, 0]) / r
        vr = (sim.x[:, 0] * sim.v[:, 0] + sim.x[:, 1] * sim.v[:, 1]) / r
        rows.append({"case": f"disk_{temperature:g}K", "signal_speed": signal,
                     "particle_updates": sim.particle_updates, "wall_s": round(wall, 1),
                     "s_per_myr": round(wall / T_END, 3),
                     "lz_drift": angular_momentum_z(sim) / lz0 - 1.0,
                     "sigma_max_over_min": prof.max() / prof.min(),
                     "rho_p50_msun_pc3": np.percentile(rho, 50),
                     "rho_p90_msun_pc3": np.percentile(rho, 90),
                     "rho_p99_msun_pc3": np.percentile(rho, 99),
                     "sigma_vz_kms": float(np.std(sim.v[:, 2])),
                     "sigma_vr_kms": float(np.std(vr)),
                     "vphi_mean_kms": float(np.mean(vphi)),
                     "bins": " ".join(str(int(c)) for c in sim.bin_histogram())})
        print(rows[-1], flush=True)
    for row in rows:
        row["sigma_l1_vs_monaghan1989"] = float(
            np.sum(np.abs(profiles[row["signal_speed"]] - profiles["monaghan1989"]))
            / np.sum(profiles["monaghan1989"]))
    return rows


def main(out):
    numba.set_num_threads(THREADS)
    rows = []
    for v0, t_end in ((1.0, 1.0), (10.0, 0.5), (20.0, 0.25)):
        for signal in SIGNALS:
            rows.append(tube_row(v0, t_end, signal))
            print(rows[-1], flush=True)
    settled = run_settle(N, threads=THREADS)
    for temperature in (50.0, 1e4):
        rows += disk_rows(temperature, make_disk_ics(settled, temperature=temperature,
                                                     threads=THREADS))
    pd.DataFrame(rows).to_csv(out, index=False)


if __name__ == "__main__":
    main(sys.argv[1])
