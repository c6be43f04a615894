"""The H2 figures of thesis Chapter 6 (the two-phase disk, Section 6.2).

fig6_4   Fig 6.4: H2 column (red) over the total column, the two-phase run at four scales
fig6_5   Fig 6.5: mean density of the 1e4 K gas, the 100 K gas (HI + H2) and H2 against azimuth
fig6_6   Fig 6.6: typical time gas spends above each H2 fraction, single and two-phase runs

Conventions as galsph.plots.ch5 (its helpers are used here): f = 2 n(H2)/n_p, a CSV of what
each figure plots, `_numbers.csv` with the thesis's numbers beside ours.

    python -m galsph.plots.ch6_h2 PRODUCT --help
"""
import sys
from pathlib import Path

import numpy as np
import pandas as pd

from . import ch5
from .common import (checked_output, input_errors, labelled_paths, pyplot, save_png,
                     write_csv, write_numbers)

THRESHOLDS = np.round(np.arange(0.05, 0.951, 0.05), 2)
COLD_BELOW = 1000.0  # K: the cold phase of Section 6.1 is 100 K, the warm 1e4 K


def cold_gas(frame):
    """The cold (100 K) particles of a two-phase frame, by temperature."""
    return frame["temperature"] < COLD_BELOW


def fig6_4(frame, h2, out):
    """Fig 6.4 (the maps of fig5_6 for the two-phase run) and the numbers of Section 6.2."""
    ch5.fig5_6(frame, out, figure="6.4", run_label="two-phase")
    cold = cold_gas(frame)
    m, f = frame["mass"], frame["f"]
    frac = h2["h2_mass_fraction"].values
    t = h2["time"].values
    n = frame["n"]
    total_now = float(np.sum(m * f) / np.sum(m))
    cold_now = float(np.sum(m[cold] * f[cold]) / np.sum(m[cold])) if cold.any() else np.nan
    f_end = h2["h2_fraction"].values[-1].astype(float)  # at the last time, t[-1]
    mass_end = m  # masses do not change
    cold_end = float(np.sum(mass_end[cold] * f_end[cold]) / np.sum(mass_end[cold])) \
        if cold.any() else np.nan
    rows = [("6.4", f"H2 fraction of all gas at {frame['t']:g} Myr", "0.12", "6e6",
             f"{total_now:.4f}", n, "1", ""),
            ("6.4", f"H2 mass at {frame['t']:g} Myr", "1.2e8", "6e6",
             f"{float(np.sum(m * f)):.3g}", n, "Msun", "disk of 1e9 Msun"),
            ("6.4", f"H2 fraction of the cold (100 K) gas at {frame['t']:g} Myr", "0.24", "6e6",
             f"{cold_now:.4f}", n, "1", ""),
            ("6.4", f"H2 fraction of all gas at the end ({t[-1]:g} Myr)", "~0.25 (converging)",
             "6e6", f"{frac[-1]:.4f}", n, "1", "thesis run to 300 Myr"),
            ("6.4", f"H2 fraction of the cold gas at the end ({t[-1]:g} Myr)", "~0.5", "6e6",
             f"{cold_end:.4f}", n, "1", ""),
            ("6.4", "H2 mass rises to the end of the run", "yes", "6e6",
             "yes" if frac[-1] >= 0.999 * frac.max() else "no", n, "", "")]
    write_numbers(rows, out)


def fig6_5(frame, out):
    """Fig 6.5: segment means at 7.5 kpc of the warm gas, the cold gas and the H2 density."""
    from ..analysis.h2_regions import arm_interarm, azimuthal_profile

    plt = pyplot()
    cold = cold_gas(frame)
    rho, f = frame["rho"], frame["f"]
    r = np.hypot(frame["x"], frame["y"])
    ring = np.abs(r - 7.5) <= 0.1
    # segment means over all ring particles of each phase's density (zero for the other phase),
    # so that the three curves add up like the thesis's: warm + cold = total
    prof = azimuthal_profile(frame["x"], frame["y"],
                             {"rho_warm_g_cm3": np.where(cold, 0.0, rho),
                              "rho_cold_g_cm3": np.where(cold, rho, 0.0),
                              "rho_h2_g_cm3": rho * f})
    fig, ax = plt.subplots(figsize=(7, 3.8))
    ax.semilogy(prof.theta_deg, prof.rho_warm_g_cm3, "k:", label=r"10$^4$ K gas")
    ax.semilogy(prof.theta_deg, prof.rho_cold_g_cm3, "k--", label=r"100 K gas (HI + H$_2$)")
    ax.semilogy(prof.theta_deg, prof.rho_h2_g_cm3, "k-", label=r"H$_2$")
    ax.set_xlabel(r"$\theta$ [degrees, in the direction of flow]")
    ax.set_ylabel(r"$\rho$ [g cm$^{-3}$]")
    ax.legend(fontsize=8)
    ax.set_title(f"Two-phase run, t = {frame['t']:g} Myr, ring 7.5 +- 0.1 kpc, N = "
                 f"{frame['n']:,} (cf. thesis Fig 6.5)", fontsize=9)
    fig.tight_layout()
    out = Path(out)
    save_png(fig, out, "thesis Fig 6.5",
              "Reproduces thesis Fig 6.5: mean density of the 1e4 K gas (dotted), the 100 K gas "
              "(dashed, HI + H2) and H2 (solid) in 100 segments of the ring 7.4 < r < 7.6 kpc, "
              f"two-phase run at {frame['t']:g} Myr, N = {frame['n']} (thesis: 6e6). Segment "
              "means over all particles of the segment (the other phase counting zero).")
    prof.insert(0, "time_myr", frame["t"])
    write_csv(prof, out.with_suffix(".csv"))
    sel = ring & cold
    num = []
    if sel.any():
        cold_ring = arm_interarm(frame["x"][sel], frame["y"][sel], rho[sel], frame["mass"][sel],
                                 f[sel], r_min=7.4, r_max=7.6, dr=0.2)
        # interarm H2 density relative to the cold gas: segments in the interarm of the cold gas
        from ..analysis.h2_regions import arm_segments

        cell, in_arm = arm_segments(frame["x"][sel], frame["y"][sel], rho[sel], 7.4, 7.6, 0.2)
        inter = (cell >= 0) & ~in_arm
        ratio = float(np.sum((rho * f)[sel][inter]) / np.sum(rho[sel][inter])) \
            if inter.any() else np.nan
        n = frame["n"]
        num = [("6.5", "H2 fraction of the cold gas in the arms (ring)", "1/3", "6e6",
                f"{cold_ring['arm_h2_fraction']:.3f}", n, "1",
                "arm: segments where the cold gas is denser than its ring mean"),
               ("6.5", "H2 fraction of the cold gas between the arms (ring)", "1/5", "6e6",
                f"{cold_ring['interarm_h2_fraction']:.3f}", n, "1", ""),
               ("6.5", "interarm H2 density / cold (HI + H2) density (ring)", "1/10", "6e6",
                f"{ratio:.3f}", n, "1", "density-weighted")]
    write_numbers(num, out)


def fig6_6(items, out, thresholds=THRESHOLDS):
    """Fig 6.6: mean time above each H2 fraction, one line per (label, h2 dataset)."""
    from ..analysis.h2_regions import time_above

    plt = pyplot()
    fig, ax = plt.subplots(figsize=(6, 4.5))
    tables, num = [], []
    thesis = {"single": {0.5: "~40", 0.9: "~5"}, "two-phase": {0.5: "~60", 0.9: "~10"}}
    for (label, ds), style in zip(items, ("k:", "k-", "k--", "k-.")):
        t = ds["time"].values
        table = time_above(ds["h2_fraction"].values, t, thresholds)
        table.insert(0, "run", label)
        table.insert(1, "n_particles", ch5.n_of(ds))
        table.insert(2, "snapshot_every_myr", float(np.median(np.diff(t))))
        tables.append(table)
        ax.plot(100 * table.threshold, table.mean_time_myr, style, marker="o", ms=3,
                label=f"{label} (N = {ch5.n_of(ds):,})")
        kind = "two-phase" if "two" in label else "single"
        for q in (0.5, 0.9):
            row = table[np.isclose(table.threshold, q)]
            if not row.empty:
                num.append(("6.6", f"mean time above {q:.0%} H2, {label}", thesis[kind][q],
                            "6e6" if kind == "two-phase" else "4e6",
                            f"{float(row.mean_time_myr.iloc[0]):.1f}", ch5.n_of(ds), "Myr",
                            f"snapshots every {float(np.median(np.diff(t))):g} Myr; mean "
                            f"episode {float(row.mean_episode_myr.iloc[0]):.1f} Myr"))
    ax.set_xlabel(r"H$_2$ fraction exceeded [%]")
    ax.set_ylabel("mean time above it [Myr]")
    ax.legend(fontsize=8)
    ax.set_title("Typical time spent above each H$_2$ fraction (cf. thesis Fig 6.6)",
                 fontsize=9)
    fig.tight_layout()
    out = Path(out)
    save_png(fig, out, "thesis Fig 6.6",
              "Reproduces thesis Fig 6.6: for each H2 fraction, the mean over the particles that "
              "exceed it of the total time they spend above it; runs "
              f"{', '.join(l for l, _ in items)} at N = "
              f"{', '.join(str(ch5.n_of(d)) for _, d in items)} (thesis: 4e6 and 6e6).")
    write_csv(pd.concat(tables, ignore_index=True), out.with_suffix(".csv"))
    write_numbers(num, out)


def main(argv=None):
    from .common import Parser

    parser = Parser(prog="python -m galsph.plots.ch6_h2",
                     description="The H2 figures of thesis Chapter 6.")
    sub = parser.add_subparsers(dest="what", required=True)
    for name in ("fig6_4", "fig6_5"):
        p = sub.add_parser(name)
        p.add_argument("--h2", required=True, metavar="H2.nc")
        p.add_argument("--snapshots", nargs=1, required=True, metavar="SNAPSHOT.nc")
    p = sub.add_parser("fig6_6")
    p.add_argument("--runs", nargs="+", required=True, metavar="LABEL=H2.nc")
    for action in sub.choices.values():
        action.add_argument("--out", required=True, metavar="PNG")
    args = parser.parse_args(argv)
    checked_output(parser, args.out, ".png")
    with input_errors(parser):
        if args.what == "fig6_6":
            fig6_6([(label, ch5.load_h2(path, "--runs", "series"))
                    for label, path in labelled_paths(args.runs, parser, "--runs")], args.out)
        else:
            h2 = ch5.load_h2(args.h2, use="fig6_4" if args.what == "fig6_4" else "snapshot")
            frame = ch5.snapshot_with_h2(args.snapshots[0], h2)
            if args.what == "fig6_4":
                fig6_4(frame, h2, args.out)
            else:
                fig6_5(frame, args.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
