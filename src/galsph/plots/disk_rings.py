"""Rings or arms: the ring diagnostic of every disk run, beside Phantom's (issue 21).

    python -m galsph.plots.disk_rings --snapshots results/disk/*/snapshot_*.nc \
        --out results/figures/disk_rings.png

For each run (the folder of its snapshots) and snapshot time, the measures of
`galsph.analysis.radial_profile` (Sigma(R) in 100 pc annuli: its radial max/min over 6-9.5 kpc,
the depth of the gap between its two highest peaks, the m = 4 amplitude, the segment masses
along the 7.4-7.6 kpc ring). A run of 4-armed 50 K gas in a potential that Phantom's reference
also ran (printed or corotation11; `galsph.potentials.NAMED_POTENTIALS`) is drawn beside
Phantom's curve for that potential, and its Sigma(R) at the reference's times beside
Phantom's. Writes the PNG and a CSV of every number drawn (`source` galsph or phantom).
"""
import sys
from pathlib import Path

import numpy as np
import pandas as pd

from ..analysis.radial_profile import METRICS, phantom_reference, ring_metrics, \
    surface_density_profile
from ..errors import InputError
from .common import checked_output, input_errors, pyplot, read_snapshot, save_png, write_csv

SNAPSHOT_VARIABLES = ("x", "y", "mass")  # what a snapshot (--snapshots) must hold

PHANTOM_TEMPERATURE = 50.0  # K
PROFILE_TIMES = (160.0, 200.0, 260.0)  # Myr, Sigma(R) panels (where a run reaches them)


def snapshot_rings(path):
    """(row, (R, Sigma)) of one disk snapshot: the ring measures with the run's name, time,
    temperature, number of arms and potential variant."""
    from ..analysis.pattern import snapshot_potential, snapshot_time
    from ..potentials import potential_name

    ds = read_snapshot("--snapshots", path, SNAPSHOT_VARIABLES)
    pot = snapshot_potential(ds)
    x, y, mass = ds["x"].values, ds["y"].values, ds["mass"].values
    row = {"source": "galsph", "run": Path(path).parent.name,
           "time_myr": round(snapshot_time(ds), 6),
           "n_particles": int(ds.sizes["particle"]),
           "temperature_k": (np.nan if int(ds.attrs.get("two_phase", 0))
                             else float(ds.attrs.get("temperature_k", np.nan))),
           "two_phase": int(ds.attrs.get("two_phase", 0)),
           "n_arms": pot.spiral.n_arms if pot.spiral is not None else 0,
           "potential": potential_name(pot) or "other",
           **ring_metrics(x, y, mass)}
    return row, surface_density_profile(x, y, mass)


def matches_phantom(row):
    """Whether the run is the scene Phantom ran: 4 arms, 50 K, a named potential."""
    return (row["n_arms"] == 4 and not row["two_phase"]
            and row["temperature_k"] == PHANTOM_TEMPERATURE
            and row["potential"] in ("printed", "corotation11"))


def rings_table(paths):
    """(table, profiles): one row per snapshot and Phantom time; profiles[(source, run, t)] =
    (R, Sigma)."""
    rows, profiles = [], {}
    for path in paths:  # a missing file stops the table before any snapshot is measured
        if not Path(path).is_file():
            raise InputError(f"--snapshots: no such file: {path}")
    for path in paths:
        row, prof = snapshot_rings(path)
        rows.append(row)
        profiles[("galsph", row["run"], row["time_myr"])] = prof
    table = pd.DataFrame(rows)
    metrics, sigma = phantom_reference()
    wanted = sorted(set(table.loc[table.apply(matches_phantom, axis=1), "potential"])
                    if len(table) else [])
    for pot in wanted:
        ref = metrics[metrics["potential"] == pot]
        for _, r in ref.iterrows():
            rows.append({"source": "phantom", "run": f"phantom-{pot}", "time_myr": r["time_myr"],
                         "n_particles": 100000, "temperature_k": PHANTOM_TEMPERATURE,
                         "two_phase": 0, "n_arms": 4, "potential": pot,
                         **{k: r[k] for k in METRICS}})
        for t, prof in sigma[sigma["potential"] == pot].groupby("time_myr"):
            profiles[("phantom", f"phantom-{pot}", float(t))] = (
                prof["R_kpc"].to_numpy(), prof["sigma_msun_pc2"].to_numpy())
    table = pd.DataFrame(rows).sort_values(["source", "run", "time_myr"], kind="stable")
    return table.reset_index(drop=True), profiles


def plot_rings(table, profiles, out):
    """The figure: three measures against time for every run (Phantom dashed), then Sigma(R)
    of the runs that match Phantom's at PROFILE_TIMES."""
    plt = pyplot()
    fig, axes = plt.subplots(2, 3, figsize=(15, 8.5))
    measures = (("radial_max_over_min_6_9p5", "radial max/min of $\\Sigma(R)$, 6-9.5 kpc"),
                ("gap_depth", "deepest gap / lower peak"),
                ("A4_6_9p5", "m = 4 amplitude $A_4$, 6-9.5 kpc"))
    runs = [r for r in dict.fromkeys(table["run"]) if not r.startswith("phantom-")]
    cmap = plt.get_cmap("tab20")
    colour = {r: cmap(i % cmap.N) for i, r in enumerate(runs)}
    colour.update({"phantom-printed": "k", "phantom-corotation11": "0.55"})
    for ax, (col, label) in zip(axes[0], measures):
        for run, g in table.groupby("run", sort=False):
            phantom = run.startswith("phantom-")
            ax.plot(g["time_myr"], g[col], ls="--" if phantom else "-", lw=2 if phantom else 1.2,
                    color=colour[run], label=run)
        ax.set_xlabel("t (Myr)")
        ax.set_ylabel(label)
    axes[0, 0].legend(fontsize=7, ncol=2)
    matched = table[(table["source"] == "galsph") & table.apply(matches_phantom, axis=1)]
    for ax, t in zip(axes[1], PROFILE_TIMES):
        for run in dict.fromkeys(matched["run"]):
            pot = matched.loc[matched["run"] == run, "potential"].iloc[0]
            for key, style in ((("galsph", run, t), "-"), (("phantom", f"phantom-{pot}", t), "--")):
                if key in profiles:
                    r, s = profiles[key]
                    ax.plot(r, s, style, color=colour[key[1]], lw=1.2, label=key[1])
        ax.set_title(f"t = {t:g} Myr")
        ax.set_xlabel("R (kpc)")
        ax.set_ylabel("$\\Sigma$ (M$_\\odot$ pc$^{-2}$)")
        ax.set_xlim(5, 10)
        handles, labels = ax.get_legend_handles_labels()
        if handles:
            uniq = dict(zip(labels, handles))
            ax.legend(uniq.values(), uniq.keys(), fontsize=7)
    fig.suptitle("Rings or arms: Sigma(R) of every disk run (solid) and Phantom's on the same "
                 "potential (dashed)")
    fig.tight_layout()
    save_png(fig, out, "disk rings diagnostic",
             "Ring measures of Sigma(R) in 100 pc annuli for every disk run against time, and "
             "Phantom's for the 50 K disk on the printed and corotation-11 potentials; Sigma(R) "
             "of the 50 K runs beside Phantom's. Measures: galsph.analysis.radial_profile.")


def main(argv=None):
    from .common import Parser

    parser = Parser(prog="python -m galsph.plots.disk_rings", description=__doc__.split("\n")[0])
    parser.add_argument("--snapshots", nargs="+", required=True, metavar="SNAPSHOT.nc",
                        help="disk snapshots of any runs (the run is the snapshot's folder)")
    parser.add_argument("--out", required=True, metavar="PNG")
    args = parser.parse_args(argv)
    checked_output(parser, args.out, ".png")
    with input_errors(parser):
        table, profiles = rings_table(args.snapshots)
    plot_rings(table, profiles, args.out)
    write_csv(table, Path(args.out).with_suffix(".csv"))
    return 0


if __name__ == "__main__":
    sys.exit(main())
