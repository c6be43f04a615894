"""Self-gravitating disks (thesis Section 7.2, Fig 7.1; issue 17): the disk with its own gravity
and the one that collapses into sink particles.

    python -m galsph.plots.ch7 fig7_1 --snapshots GRAVITY.nc [PLAIN.nc] --out fig7_1.png
    python -m galsph.plots.ch7 collapse --runs results/disk/G1e9 ... --out gravity_collapse.png

fig7_1: the column density of the self-gravitating disk (thesis: 2e9 Msun of 10^4 K gas, "very
similar to Figure 4.4d"), beside the same gas without self-gravity at the same time if given
(Fig 4.4d's run), and Toomre's Q(R) of each (`galsph.analysis.toomre`).  Writes the PNG, the
CSV of its map cells and fig7_1_numbers.csv: Q(R) and the ring/arm measures of both
(`analysis.radial_profile`: the m = 4 amplitude and Sigma(R)'s radial max/min) and the mass in
sinks, which the maps draw as red circles.

collapse: for disks of several masses run with self-gravity and sinks, the mass in sinks (the
collapsed gas) against time, and Q(R) of each at its first snapshot.  Writes the PNG, its CSV
(one row per run and snapshot) and gravity_collapse_toomre.csv.
"""
import sys
from pathlib import Path

import numpy as np
import pandas as pd

from .. import units
from ..analysis.pattern import pattern_omega, snapshot_potential, snapshot_time, to_pattern_frame
from ..analysis.radial_profile import ring_metrics
from ..analysis.toomre import toomre_profile
from ..errors import InputError
from ..experiments.disk import self_gravitating
from ..names import SNAPSHOT_GLOB
from .common import input_errors, pyplot, read_snapshot, save_png, write_csv

SNAPSHOT_VARIABLES = ("x", "y", "z", "vx", "vy", "vz", "mass", "h", "temperature")
FULL_DISK = (-10.0, 10.0, -10.0, 10.0)


def sink_mass(ds):
    """Mass in sinks of a snapshot (0 for a run without them), Msun."""
    return float(ds["sink_mass"].sum()) if "sink_mass" in ds else 0.0


def disk_mass(ds):
    """Gas plus sinks, Msun."""
    return float(ds["mass"].sum()) + sink_mass(ds)


def sink_positions(ds):
    """Pattern-frame x, y (kpc) and mass (Msun) of a snapshot's sinks (empty without them),
    in the frame of the maps (`plots.disk.render`)."""
    if "sink_mass" not in ds or ds.sizes.get("sink", 0) == 0:
        return np.empty(0), np.empty(0), np.empty(0)
    x, y = ds["sink_x"].values, ds["sink_y"].values
    spiral = snapshot_potential(ds).spiral
    if spiral is not None:
        x, y = to_pattern_frame(x, y, snapshot_time(ds), pattern_omega(spiral))
    return x, y, ds["sink_mass"].values


def draw_sinks(ax, ds):
    """The sinks of a snapshot as red circles on its map, area by mass."""
    x, y, m = sink_positions(ds)
    if m.size:
        ax.scatter(x, y, s=2 + 30 * m / m.max(), facecolors="none",
                   edgecolors="tab:red", linewidths=0.7, label=f"{m.size} sinks")
        ax.legend(fontsize=7, loc="upper right")


def snapshot_toomre(ds):
    """Q(R) of a snapshot (`toomre_profile`) as a frame."""
    return pd.DataFrame(toomre_profile(
        ds["x"].values, ds["y"].values, ds["vx"].values, ds["vy"].values, ds["mass"].values,
        units.sound_speed(ds["temperature"].values), snapshot_potential(ds)))


def label(path, ds):
    gravity = "self-gravity" if self_gravitating(ds.attrs.get("config", "")) else "no self-gravity"
    return (f"{Path(path).parent.name}: {disk_mass(ds):.2g} Msun, {gravity}, "
            f"{float(ds.attrs['time']):g} Myr")


def fig7_1(paths, out):
    """Fig 7.1: the maps, Q(R) and the numbers (module docstring)."""
    from .disk import Snap, map_panel, map_rows, render

    snaps = [Snap(p, read_snapshot("--snapshots", p, SNAPSHOT_VARIABLES)) for p in paths]
    if not self_gravitating(snaps[0].ds.attrs.get("config", "")):
        raise InputError(f"--snapshots: {paths[0]} is not from a run with self-gravity")
    plt = pyplot()
    fig, axes = plt.subplots(1, len(snaps) + 1, figsize=(4.6 * (len(snaps) + 1), 4.4),
                             layout="constrained")
    rows, numbers = [], []
    im = None
    for k, snap in enumerate(snaps):
        cmap = render(snap, FULL_DISK)
        im = map_panel(axes[k], cmap, f"{'ab'[k]}) {label(snap.path, snap.ds)}")
        draw_sinks(axes[k], snap.ds)
        rows.append(map_rows(cmap, k, snap))
        q = snapshot_toomre(snap.ds)
        axes[-1].plot(q["r_kpc"], q["q_thermal"], label=f"{'ab'[k]}) thermal")
        axes[-1].plot(q["r_kpc"], q["q_effective"], "--", label=f"{'ab'[k]}) with $\\sigma_R$")
        ring = ring_metrics(snap.ds["x"].values, snap.ds["y"].values, snap.ds["mass"].values)
        common = {"panel": "ab"[k], "run": snap.run, "time_myr": snap.time,
                  "n_particles": snap.n, "disk_mass_msun": disk_mass(snap.ds),
                  "self_gravity": self_gravitating(snap.ds.attrs.get("config", ""))}
        numbers.append(pd.DataFrame({**common, "quantity": ["A4_6_9p5",
                                                            "radial_max_over_min_6_9p5",
                                                            "sink_mass_msun"],
                                     "r_kpc": np.nan,
                                     "value": [ring["A4_6_9p5"],
                                               ring["radial_max_over_min_6_9p5"],
                                               sink_mass(snap.ds)]}))
        for col in ("q_thermal", "q_effective", "sigma_msun_pc2"):
            numbers.append(pd.DataFrame({**common, "quantity": col, "r_kpc": q["r_kpc"],
                                         "value": q[col]}))
    axes[-1].axhline(1.0, color="0.5", lw=0.8)
    axes[-1].set_yscale("log")
    axes[-1].set_xlabel("R (kpc)")
    axes[-1].set_ylabel("Toomre Q of the gas")
    axes[-1].legend(fontsize=7)
    fig.colorbar(im, ax=list(axes[:-1]), label=r"column density [g cm$^{-2}$]", shrink=0.8)
    save_png(fig, out, "thesis Fig 7.1",
             "Reproduces thesis Fig 7.1: column density (pattern frame) of the disk with "
             "self-gravity (thesis: 2e9 Msun of 10^4 K gas, 'very similar to Figure 4.4d'), "
             "beside the same gas without it, and Toomre's Q = c kappa / (pi G Sigma) of each "
             "(galsph.analysis.toomre).")
    write_csv(pd.concat(rows, ignore_index=True), Path(out).with_suffix(".csv"))
    write_csv(pd.concat(numbers, ignore_index=True),
              Path(out).with_name(Path(out).stem + "_numbers.csv"))


def run_snapshots(run_dir):
    paths = sorted(Path(run_dir).glob(SNAPSHOT_GLOB))
    if not paths:
        raise InputError(f"--runs: {run_dir} holds no disk snapshots")
    return paths


def collapse(run_dirs, out):
    """The sink mass against time of each run and Q(R) at its start (module docstring)."""
    rows, profiles = [], []
    for run in run_dirs:
        for k, path in enumerate(run_snapshots(run)):
            ds = read_snapshot("--runs", path, SNAPSHOT_VARIABLES)
            if k == 0:
                if not self_gravitating(ds.attrs.get("config", "")):
                    raise InputError(f"--runs: {run} did not run with self-gravity")
                q = snapshot_toomre(ds)
                q.insert(0, "run", Path(run).name)
                q.insert(1, "disk_mass_msun", disk_mass(ds))
                profiles.append(q)
            rows.append({"run": Path(run).name, "disk_mass_msun": disk_mass(ds),
                         "time_myr": float(ds.attrs["time"]), "n_gas": int(ds.sizes["particle"]),
                         "n_sinks": int(ds.sizes.get("sink", 0)), "sink_mass_msun": sink_mass(ds),
                         "sink_fraction": sink_mass(ds) / disk_mass(ds)})
    table = pd.DataFrame(rows)
    toomre = pd.concat(profiles, ignore_index=True)
    plt = pyplot()
    fig, (ax, axq) = plt.subplots(1, 2, figsize=(10, 4.2), layout="constrained")
    for run, g in table.groupby("run", sort=False):
        mass = g["disk_mass_msun"].iloc[0]
        ax.plot(g["time_myr"], g["sink_fraction"], marker="o", ms=3,
                label=f"{run} ({mass:.2g} Msun)")
        q = toomre[toomre["run"] == run]
        axq.plot(q["r_kpc"], q["q_thermal"], label=f"{run}")
    ax.set_xlabel("t (Myr)")
    ax.set_ylabel("fraction of the gas in sinks")
    ax.legend(fontsize=7)
    axq.axhline(1.0, color="0.5", lw=0.8)
    axq.set_yscale("log")
    axq.set_xlabel("R (kpc)")
    axq.set_ylabel("Toomre Q of the gas at the start")
    save_png(fig, out, "collapse of self-gravitating disks",
             "Mass in sink particles (Bate, Bonnell & Price 1995) against time for disks of "
             "several masses with self-gravity (thesis Section 7.2: at 5e9 Msun 'the gas "
             "collapses rapidly in the spiral arms'), and the thermal Toomre Q of each at the "
             "start.")
    write_csv(table, Path(out).with_suffix(".csv"))
    write_csv(toomre, Path(out).with_name(Path(out).stem + "_toomre.csv"))
    return table, toomre


def main(argv=None):
    from .common import Parser, checked_output

    parser = Parser(prog="python -m galsph.plots.ch7", description=__doc__.split("\n")[0])
    sub = parser.add_subparsers(dest="what", required=True)
    p = sub.add_parser("fig7_1", help="thesis Fig 7.1")
    p.add_argument("--snapshots", nargs="+", required=True, metavar="SNAPSHOT.nc",
                   help="the self-gravitating disk's snapshot, then (optional) the same gas "
                   "without self-gravity")
    p.add_argument("--out", required=True, metavar="PNG")
    p = sub.add_parser("collapse", help="sink mass against time for several disk masses")
    p.add_argument("--runs", nargs="+", required=True, metavar="RUN_DIR",
                   help="folders of disk runs with self-gravity (and sinks)")
    p.add_argument("--out", required=True, metavar="PNG")
    args = parser.parse_args(argv)
    checked_output(parser, args.out, ".png")
    with input_errors(parser):
        if args.what == "fig7_1":
            if len(args.snapshots) > 2:
                raise InputError("--snapshots: one or two snapshots")
            fig7_1(args.snapshots, args.out)
        else:
            collapse(args.runs, args.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
