"""Why Fig 2.7 (aSPH, unaligned, isothermal, v0 = 5, t_end = 4/v0) lets 13 layers through at
resolution 7 and 1 at resolutions 4-6.

    .venv/bin/python benchmarks/2026-12-21-ch2-failures/fig2_7/fig2_7.py [geometry|auto|big|flip|all]
                                                                         [--big]

geometry  the interface geometry of the initial lattice (no runs)        -> geometry.csv
auto      the Fig 2.7 runs, half_length="auto", resolutions 4-8 (9, 10 with --big) -> runs.csv
big       only the auto runs at resolutions 9 and 10
flip      same physics, only half_length changed so that 2 L n flips parity       -> runs.csv
Every run is threads=1.  runs.csv is appended per run (keyed by label), so parts can be rerun.
"""
import csv
import sys
import time
from pathlib import Path

import numpy as np

from galsph.experiments.shocktube import (clear_half_length, boundary_clear_time,
                                          run_shocktube_history, shocktube_lattice,
                                          shocktube_parameters, shock_state)

HERE = Path(__file__).resolve().parent
V0, T_END = 5.0, 0.8
P = shocktube_parameters("asph", "isothermal", T_END)
RHO1 = shock_state("isothermal", V0, P.gamma)["rho1"]


def auto_L(res):
    return clear_half_length("isothermal", V0, res, T_END, P.gamma, P.hfact)


def geometry(res, L):
    """Interface geometry of the unaligned lattice as built by shocktube_lattice."""
    d = 1.0 / res
    pos, lab = shocktube_lattice("unaligned", res, L)
    layer, stream = lab["layer"], lab["stream"]
    nx = int(layer.max()) + 1
    a = int(layer[stream == 1].max())    # front layer of the stream from x < 0
    b = int(layer[stream == -1].min())   # front layer of the stream from x > 0
    xa, xb = pos[layer == a, 0][0], pos[layer == b, 0][0]
    # (y, z) offset of layer b's sublattice relative to layer a's, modulo d
    ya = np.sort(pos[layer == a, 1])[0] % d
    yb = np.sort(pos[layer == b, 1])[0] % d
    za = np.sort(pos[layer == a, 2])[0] % d
    zb = np.sort(pos[layer == b, 2])[0] % d
    dy = min((yb - ya) % d, (ya - yb) % d) / d
    dz = min((zb - za) % d, (za - zb) % d) / d
    # periodicity: in each layer the y values (mod 2) must be evenly spaced by d, wrap included
    per_ok = True
    for k in (a, b):
        for c in (1, 2):
            v = np.unique(np.round(pos[layer == k, c] + 1.0, 12) % 2.0)
            gaps = np.diff(np.concatenate([v, [v[0] + 2.0]]))
            per_ok &= bool(np.allclose(gaps, d)) and v.size == 2 * res
    return {"resolution": res, "half_length": L, "n_layers": nx, "2Ln_parity": nx % 2 and "odd"
            or "even", "layers_stream+1": int((np.unique(layer[stream == 1])).size),
            "layers_stream-1": int((np.unique(layer[stream == -1])).size),
            "front_layer_+1": a, "front_layer_-1": b, "front_x_+1_over_d": xa / d,
            "front_x_-1_over_d": xb / d, "x_gap_over_d": (xb - xa) / d,
            "fronts_midplane_over_d": 0.5 * (xa + xb) / d, "yz_shift_over_d":
            f"{dy:.2f}/{dz:.2f}", "periodic_yz": per_ok,
            "boundary_clear_until": boundary_clear_time(L, "isothermal", V0, res, P.gamma,
                                                        P.hfact)}


def crossed_past(x, layer, stream, boundary, plane):
    """Layers (per stream) with more than half their particles past x = plane."""
    out = []
    for s in (1, -1):
        sel = (stream == s) & (boundary == 0)
        ls = np.unique(layer[sel])
        n = 0
        for k in ls:
            m = sel & (layer == k)
            n += (s * (x[m] - plane) > 0).mean() > 0.5
        out.append(int(n))
    return out


def run_one(label, res, L):
    g = geometry(res, auto_L(res) if L == "auto" else L)
    cpu = time.process_time()
    snap, hist = run_shocktube_history("asph", "unaligned", "isothermal", V0, res, T_END,
                                       half_length=L, threads=1, samples=100)
    cpu = time.process_time() - cpu
    t = hist["time"].values
    i2 = int(np.argmin(abs(t - 2.0 / V0)))
    lay = hist["layers"].values
    x = snap["x"].values
    layer, stream, bnd = (snap[k].values for k in ("layer", "stream", "boundary"))
    d = 1.0 / res
    mid = g["fronts_midplane_over_d"] * d
    past_mid = crossed_past(x, layer, stream, bnd, mid)
    # the contact plane: the x that splits the two streams' free particles so that as many of
    # stream +1 lie beyond it as of stream -1 lie before it (the mixing, if any, is symmetric)
    free = bnd == 0
    xs = np.sort(x[free])
    lo, hi = -2 * d, 2 * d
    for _ in range(60):
        c = 0.5 * (lo + hi)
        f = np.sum((stream == 1) & free & (x > c)) - np.sum((stream == -1) & free & (x < c))
        lo, hi = (c, hi) if f > 0 else (lo, c)
    rho_end = float(hist["rho_shock"].values[-1])
    # median x (in units of d) and crossed fraction of the 16 front layers of each stream
    frac = hist["crossed_fraction"].values[-1]
    half = (int(layer.max()) + 1) // 2
    depth = np.where(stream > 0, half - 1 - layer, layer - half)
    profile = [{"label": label, "stream": s, "depth": k,
                "median_x_over_d": float(np.median(x[(stream == s) & (depth == k)]) / d),
                "crossed_fraction": float(frac[row, k])}
               for row, s in enumerate((1, -1)) for k in range(16)]
    write(HERE / "layers.csv", profile, key="label")
    return profile, {"label": label, "resolution": res, "half_length": g["half_length"],
            "n_layers": g["n_layers"], "2Ln_parity": g["2Ln_parity"],
            "fronts_midplane_over_d": g["fronts_midplane_over_d"],
            "layers_2v0_(+1/-1)": f"{lay[i2, 0]}/{lay[i2, 1]}",
            "layers_4v0_(+1/-1)": f"{lay[-1, 0]}/{lay[-1, 1]}",
            "layers_4v0": int(lay[-1].max()),
            "layers_past_midplane_4v0_(+1/-1)": f"{past_mid[0]}/{past_mid[1]}",
            "contact_x_over_d_4v0": c / d, "rho_shock_4v0": rho_end,
            # stream -1 layers that stop between the contact (midplane) and x = 0, at the
            # shocked spacing d rho0 / rho1: |midplane| / d * rho1 (analytic rho1, eq 2.17)
            "predicted_extra_layers": abs(g["fronts_midplane_over_d"]) * RHO1,
            "alpha_max_4v0": float(hist["alpha_max"].values[-1]),
            "pen_dist_4v0_max": float(hist["penetration_distance"].values[-1].max()),
            "boundary_clear_until": g["boundary_clear_until"], "n_particles":
            int(snap.attrs["n_particles"]), "cpu_s": round(cpu, 1)}


def write(path, rows, key=None):
    old = []
    if key and path.exists():
        with open(path) as f:
            old = [r for r in csv.DictReader(f) if r[key] not in {str(x[key]) for x in rows}]
    rows = old + rows
    fields = list(dict.fromkeys(k for r in rows for k in r))
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=fields)
        w.writeheader()
        w.writerows(rows)


def main():
    what = sys.argv[1] if len(sys.argv) > 1 else "all"
    big = "--big" in sys.argv
    if what in ("geometry", "all"):
        rows = [geometry(r, auto_L(r)) for r in range(4, 13)]
        # the half-lengths of the flip runs
        rows += [geometry(7, 6.0), geometry(7, 6.5), geometry(6, 73 / 12), geometry(5, 6.1)]
        write(HERE / "geometry.csv", rows)
        for r in rows:
            print(r)
    runs = []
    if what in ("auto", "all"):
        runs += [(f"auto_r{r}", r, "auto") for r in (4, 5, 6, 7, 8) + ((9, 10) if big else ())]
    if what == "big":
        runs += [(f"auto_r{r}", r, "auto") for r in (9, 10)]
    if what in ("flip", "all"):
        # 7: L = 6.0 (84 layers, even) and 6.5 (91, odd); 6: L = 73/12 (73 layers, odd)
        runs += [("flip_r7_L6.0", 7, 6.0), ("flip_r7_L6.5", 7, 6.5),
                 ("flip_r6_L73/12", 6, 73 / 12)]
    for label, r, L in runs:
        profile, row = run_one(label, r, L)
        print(row, flush=True)
        write(HERE / "runs.csv", [row], key="label")


if __name__ == "__main__":
    main()
