"""The physics the thesis's runs left out (Section 7.2; issue 17): self-gravitating disks
(Fig 7.1), the one that collapses into sink particles, and gas in the potential of a live
stellar disk (Fig 7.2).

    python -m galsph.plots.ch7 fig7_1 --snapshots GRAVITY.nc [PLAIN.nc] --out fig7_1.png
    python -m galsph.plots.ch7 collapse --runs results/disk/G1e9 ... --out gravity_collapse.png
    python -m galsph.plots.ch7 fig7_2 --gas GAS.nc --stars STARS.nc [--compare FIXED.nc]
        --out fig7_2.png
    python -m galsph.plots.ch7 spiral_modes --gas-run DIR --stars-run DIR [--compare-run DIR]
        --out fig7_2_modes.png

fig7_1: the column density of the self-gravitating disk (thesis: 2e9 Msun of 10^4 K gas, "very
similar to Figure 4.4d"), beside the same gas without self-gravity at the same time if given
(Fig 4.4d's run), and Toomre's Q(R) of each (`galsph.analysis.toomre`).  Writes the PNG, the
CSV of its map cells and fig7_1_numbers.csv: Q(R) and the ring/arm measures of both
(`analysis.radial_profile`: the m = 4 amplitude and Sigma(R)'s radial max/min) and the mass in
sinks, which the maps draw as red circles.

collapse: for disks of several masses run with self-gravity and sinks, the mass in sinks (the
collapsed gas) against time, and Q(R) of each at its first snapshot.  Writes the PNG, its CSV
(one row per run and snapshot) and gravity_collapse_toomre.csv.

fig7_2: the column density of two-phase gas run in the potential of a live stellar disk
(`galsph stellar-disk`, `galsph disk --stellar-disk`; the thesis: "a time-dependent spiral
potential taken from an N-body calculation"), the stars' surface density at the same time and,
if given, the two-phase gas of the fixed spiral potential (Fig 6.1's run) beside them.  Writes
the PNG, the CSV of its gas map cells and fig7_2_numbers.csv: the arm count, pitch angle,
ring-mean Fourier amplitude and arm/interarm contrast of each panel (`analysis.spiral_modes`,
5-10 kpc), beside what the thesis says of them.

spiral_modes: the same measures against time for every snapshot of the stars, the gas in them
and the gas of the fixed potential.  Writes the PNG and its CSV (one row per component and
snapshot).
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


def run_snapshots(run_dir, flag="--runs"):
    paths = sorted(Path(run_dir).glob(SNAPSHOT_GLOB))
    if not paths:
        raise InputError(f"{flag}: {run_dir} holds no disk snapshots")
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


SPIRAL_BAND = (5.0, 10.0)  # kpc: the gas disk of Sections 4.5, 6.1
STAR_SMOOTHING = 0.2  # kpc: the stars' maps spread each star over twice its softening
STAR_RANGE = (3.0, 3e3)  # Msun pc^-2, the colour scale of the stars' maps
COMPONENTS = {"stars": "stars (live disk)", "gas": "gas in the live disk",
              "fixed": "gas in the fixed spiral"}


def thesis_says(component, quantity):
    """What the thesis gives for a Fig 7.2 measure: the fixed spiral's own arm number and
    pitch; of the live disk's arms only that they are "fairly long, regular" (Section 7.2)."""
    if component == "fixed":
        return {"m_dominant": "4", "pitch_deg": "15"}.get(quantity, "")
    if quantity == "m_dominant":
        return "'fairly long, regular spiral arms', 'more typical of spiral galaxies'"
    return ""


def _spiral_row(ds, component, band=SPIRAL_BAND):
    from ..analysis.spiral_modes import spiral_summary

    row = {"component": component, "time_myr": float(ds.attrs["time"]),
           "n_particles": int(ds.sizes["particle"])}
    row.update(spiral_summary(ds["x"].values, ds["y"].values, ds["mass"].values, *band))
    row["A_dominant"] = row[f"A{row['m_dominant']}"]
    return row


def read_stars(flag, path):
    from ..io import read_dataset

    try:
        return read_dataset(path, "a stellar-disk snapshot (galsph stellar-disk)",
                            ("x", "y", "mass"), ("time", "softening_kpc"))
    except InputError as err:
        raise InputError(f"{flag}: {err}") from None


def fig7_2(gas, stars, out, compare=None):
    """Fig 7.2: the maps and the numbers (module docstring)."""
    from matplotlib.colors import LogNorm

    from ..analysis.maps import column_density
    from .common import write_numbers
    from .disk import Snap, map_panel, map_rows, render

    live = Snap(gas, read_snapshot("--gas", gas, SNAPSHOT_VARIABLES))
    if live.ds.attrs.get("potential_class") != "LiveStellarDisk":
        raise InputError(f"--gas: {gas} is not from a run in a live stellar disk "
                         "(galsph disk --stellar-disk)")
    star_ds = read_stars("--stars", stars)
    if abs(float(star_ds.attrs["time"]) - live.time) > 1e-6:
        raise InputError(f"--stars: {stars} is at {star_ds.attrs['time']:g} Myr, the gas at "
                         f"{live.time:g}")
    fixed = Snap(compare, read_snapshot("--compare", compare, SNAPSHOT_VARIABLES)) \
        if compare else None
    plt = pyplot()
    n = 3 if fixed else 2
    fig, axes = plt.subplots(1, n, figsize=(4.6 * n, 4.4), layout="constrained")
    cmap = render(live, FULL_DISK)
    im = map_panel(axes[0], cmap, f"a) two-phase gas, live stellar disk, {live.time:g} Myr")
    rows = [map_rows(cmap, 0, live)]
    smap = column_density(star_ds["x"].values, star_ds["y"].values, star_ds["mass"].values,
                          np.full(star_ds.sizes["particle"], STAR_SMOOTHING), FULL_DISK,
                          shape=(200, 200))
    ims = axes[1].imshow(np.where(smap.sigma > 0, smap.sigma, np.nan), origin="lower",
                         extent=smap.extent, cmap="magma", norm=LogNorm(*STAR_RANGE))
    axes[1].set_aspect("equal")
    axes[1].set_xlabel("x [kpc]")
    axes[1].set_title(f"b) the stars, {star_ds.sizes['particle']:,} particles", fontsize=9)
    fig.colorbar(ims, ax=axes[1], label=r"stars [M$_\odot$ pc$^{-2}$]", shrink=0.8)
    measured = [_spiral_row(star_ds, "stars"), _spiral_row(live.ds, "gas")]
    if fixed:
        cmap_f = render(fixed, FULL_DISK)
        map_panel(axes[2], cmap_f, f"c) two-phase gas, fixed spiral ({fixed.run}), "
                  f"{fixed.time:g} Myr")
        rows.append(map_rows(cmap_f, 2, fixed))
        measured.append(_spiral_row(fixed.ds, "fixed"))
    fig.colorbar(im, ax=[axes[0]] + ([axes[2]] if fixed else []),
                 label=r"gas column density [g cm$^{-2}$]", shrink=0.8)
    save_png(fig, out, "thesis Fig 7.2",
             "Reproduces thesis Fig 7.2: two-phase gas (50% 100 K, 50% 10^4 K) in the "
             "time-dependent potential of a live stellar disk (galsph stellar-disk, in the "
             "thesis an N-body calculation of Sellwood & Carlberg 1984), the stars' surface "
             "density at the same time" + (", and the same gas in the fixed spiral potential "
                                           "of Fig 6.1" if fixed else "") + ". Gas maps on "
             "the colour scale of Fig 4.4 (inertial frame for the live disk, pattern frame "
             "for the fixed spiral).")
    write_csv(pd.concat(rows, ignore_index=True), Path(out).with_suffix(".csv"))
    numbers = [{"figure": "fig7_2", "quantity": f"{quantity} ({row['component']})",
                "thesis": thesis_says(row["component"], quantity), "thesis_n": "",
                "galsph": row[quantity], "galsph_n": row["n_particles"], "units": unit,
                "note": f"{SPIRAL_BAND[0]:g}-{SPIRAL_BAND[1]:g} kpc, "
                        f"galsph.analysis.spiral_modes; {COMPONENTS[row['component']]}"}
               for row in measured
               for quantity, unit in (("m_dominant", "1"), ("pitch_deg", "degree"),
                                      ("A_dominant", "1"), ("contrast", "1"))]
    write_numbers(numbers, out)
    return pd.DataFrame(measured)


def spiral_modes(gas_run, stars_run, out, compare_run=None):
    """The spiral measures against time (module docstring)."""
    from ..names import STAR_SNAPSHOT_GLOB

    stars = sorted(Path(stars_run).glob(STAR_SNAPSHOT_GLOB))
    if not stars:
        raise InputError(f"--stars-run: {stars_run} holds no stellar-disk snapshots")
    series = [("stars", stars, read_stars), ("gas", run_snapshots(gas_run, "--gas-run"), None)]
    if compare_run:
        series.append(("fixed", run_snapshots(compare_run, "--compare-run"), None))
    rows = []
    for component, paths, reader in series:
        for path in paths:
            ds = (reader("--stars-run", path) if reader else
                  read_snapshot("--gas-run", path, SNAPSHOT_VARIABLES))
            rows.append(_spiral_row(ds, component))
    table = pd.DataFrame(rows)
    plt = pyplot()
    fig, axes = plt.subplots(2, 2, figsize=(10, 6.5), layout="constrained", sharex=True)
    for component, g in table.groupby("component", sort=False):
        style = {"stars": "o-", "gas": "s-", "fixed": "^--"}[component]
        kw = {"ms": 3, "label": COMPONENTS[component]}
        axes[0, 0].plot(g["time_myr"], g["A_dominant"], style, **kw)
        axes[0, 1].plot(g["time_myr"], g["m_dominant"], style, **kw)
        axes[1, 0].plot(g["time_myr"], g["pitch_deg"], style, **kw)
        axes[1, 1].plot(g["time_myr"], g["contrast"], style, **kw)
    for ax, text in zip(axes.ravel(), ("ring-mean Fourier amplitude of the dominant m",
                                       "dominant arm number m (2-12)",
                                       "pitch angle of m [deg] (> 0 trailing)",
                                       "arm/interarm contrast (sector quartiles)")):
        ax.set_ylabel(text, fontsize=8)
    for ax in axes[1]:
        ax.set_xlabel("t (Myr)")
    axes[1, 1].set_yscale("log")
    axes[0, 0].legend(fontsize=7)
    save_png(fig, out, "spiral structure against time (Fig 7.2)",
             f"Spiral structure at {SPIRAL_BAND[0]:g}-{SPIRAL_BAND[1]:g} kpc against time "
             "(galsph.analysis.spiral_modes): the live stellar disk, the two-phase gas in its "
             "potential and the gas in the fixed 4-armed spiral of Fig 6.1.")
    write_csv(table, Path(out).with_suffix(".csv"))
    return table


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
    p = sub.add_parser("fig7_2", help="thesis Fig 7.2")
    p.add_argument("--gas", required=True, metavar="SNAPSHOT.nc",
                   help="a snapshot of gas run in a live stellar disk (galsph disk "
                   "--stellar-disk)")
    p.add_argument("--stars", required=True, metavar="STARS.nc",
                   help="the stellar disk's snapshot at the same time")
    p.add_argument("--compare", metavar="SNAPSHOT.nc",
                   help="the two-phase gas of the fixed spiral potential (Fig 6.1's run)")
    p.add_argument("--out", required=True, metavar="PNG")
    p = sub.add_parser("spiral_modes", help="arm number, pitch and contrast against time")
    p.add_argument("--gas-run", required=True, metavar="RUN_DIR")
    p.add_argument("--stars-run", required=True, metavar="RUN_DIR")
    p.add_argument("--compare-run", metavar="RUN_DIR")
    p.add_argument("--out", required=True, metavar="PNG")
    args = parser.parse_args(argv)
    checked_output(parser, args.out, ".png")
    with input_errors(parser):
        if args.what == "fig7_1":
            if len(args.snapshots) > 2:
                raise InputError("--snapshots: one or two snapshots")
            fig7_1(args.snapshots, args.out)
        elif args.what == "fig7_2":
            fig7_2(args.gas, args.stars, args.out, args.compare)
        elif args.what == "spiral_modes":
            spiral_modes(args.gas_run, args.stars_run, args.out, args.compare_run)
        else:
            collapse(args.runs, args.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
