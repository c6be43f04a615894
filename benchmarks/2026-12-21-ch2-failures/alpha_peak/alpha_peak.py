"""Where the largest alpha of the variable-alpha tubes comes from (issue 15, Figs 2.5-2.6).

For each run, at every evaluation, the particle with the largest alpha: its alpha, its density
against the inflow's, whether it has crossed x = 0 into the opposing stream, and its depth.
Under pure compression -div v = d ln(rho)/dt, so with no decay eq 2.12 gives at most
alpha* + ln(rho/rho0); alpha above that bound was fed by convergence that did not compress the
particle (streams passing through each other, or oscillation rectified by max(-div v, 0)).

    .venv/bin/python benchmarks/2026-12-21-ch2-failures/alpha_peak/alpha_peak.py [--res 4]
"""
import argparse
import pathlib

import numpy as np
import pandas as pd

from galsph.analysis.penetration import layer_depth
from galsph.experiments.shocktube import setup_shocktube
from galsph.parallel import set_threads
from galsph.sph.runner import run

HERE = pathlib.Path(__file__).parent


def trace(scheme, lattice, v0, res, t_end_v0, **opts):
    sim, lab = setup_shocktube(scheme, lattice, "isothermal", v0, res, t_end_v0 / v0,
                               half_length="auto", **opts)
    depth = layer_depth(lab["layer"], lab["stream"])
    free = lab["boundary"] == 0
    rows = []

    def record(t):
        order = sim.sorted_by_id()
        a = sim.alpha[order]
        a = np.where(free, a, -np.inf)
        i = int(np.argmax(a))
        rho = sim.rho[order]
        x = sim.x[order, 0]
        rows.append({"scheme": scheme, "lattice": lattice, "v0": v0, "resolution": res,
                     "t_v0": t * v0, "alpha_max": a[i], "rho_over_rho0": rho[i],
                     "bound": opts.get("alpha_star", 0.1) + np.log(max(rho[i], 1.0)),
                     "rho_max": rho[free].max(), "crossed": bool(lab["stream"][i] * x[i] > 0),
                     "depth": int(depth[i]), "x": x[i],
                     "divv": sim.divv[order][i], "h": sim.h[order][i]})

    run(lambda: sim, {}, t_end_v0 / v0, progress=record)
    return pd.DataFrame(rows)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--res", type=int, default=4)
    args = ap.parse_args()
    set_threads(1)
    frames = []
    for v0, tv in ((1, 4), (2, 4), (5, 4), (10, 4), (20, 8)):
        for scheme in ("asph", "axsph"):
            df = trace(scheme, "offset", float(v0), args.res, tv)
            frames.append(df)
            pk = df.loc[df.alpha_max.idxmax()]
            print(f"{scheme:5s} v0={v0:2d} peak alpha {pk.alpha_max:6.2f} at t v0={pk.t_v0:.2f} "
                  f"rho/rho0 {pk.rho_over_rho0:8.1f} bound {pk.bound:5.2f} crossed {pk.crossed} "
                  f"depth {pk.depth} rho_max {df.rho_max.max():.0f}", flush=True)
    out = pd.concat(frames, ignore_index=True)
    peaks = out.loc[out.groupby(["scheme", "v0"]).alpha_max.idxmax()]
    peaks.to_csv(HERE / f"alpha_peaks_res{args.res}.csv", index=False)
    # the cause: the same Mach 40 run with block steps without wake-up, and with one global step
    rows = []
    for tv in (4, 8):
        for label, opts in (("block steps, wake-up (default)", {}),
                            ("block steps, no wake-up", {"wake_up": False}),
                            ("global step", {"timestepping": "global"})):
            df = trace("asph", "offset", 20.0, args.res, tv, **opts)
            pk = df.loc[df.alpha_max.idxmax()]
            rows.append({"t_end_v0": tv, "stepping": label, "alpha_peak": pk.alpha_max,
                         "t_v0_of_peak": pk.t_v0, "rho_over_rho0_of_peak": pk.rho_over_rho0,
                         "depth_of_peak": pk.depth, "crossed": pk.crossed,
                         "compression_bound": 0.1 + np.log(402.0), "thesis_peak": 3.5})
            print(rows[-1], flush=True)
    pd.DataFrame(rows).to_csv(HERE / f"wake_up_res{args.res}.csv", index=False)


if __name__ == "__main__":
    main()
