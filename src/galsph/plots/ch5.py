"""Figures and tables of thesis Chapter 5 (H2 in the disk) drawn from galsph data.

fig5_1         Fig 5.1: eq 5.3 for one parcel, against n_p (T = 20 K) and T (n_p = 1400 cm^-3)
fig5_2         Fig 5.2: H2 fraction against density, 1/10 of the particles
fig5_3         Fig 5.3: H2 fraction against time for 6 particles starting close together
fig5_4         Fig 5.4: total H2 percentage against time, one line per temperature
fig5_5         Fig 5.5: maps, H2 column (red) over the total column, one per temperature
fig5_6         Fig 5.6: the same for the 50 K run at four scales
fig5_7         Fig 5.7: mean H2 and total density against azimuth at 7.5 kpc, two times
fig5_8         Fig 5.8: largest and final H2 mass against disk mass and photodissociation rate
fig5_9         Fig 5.9: arm and interarm H2 fraction against the same
fig5_10        Fig 5.10: maps at 1/10 the photodissociation rate, three times
h2_integration error against cost of the integration of eq 5.3 (ours, explicit Euler, reference)
h2_variants    total H2 against time for the model choices (dust, column length, column lag)
h2_resolution  the largest H2 fraction against particle number, with the thesis's
h2_summary     results/tables/h2_summary.csv: every number of Chapters 5-6 about H2, ours beside

Each figure is written with the CSV of what it plots (same name, .csv) and, where the thesis
quotes numbers, `<name>_numbers.csv` with ours beside them (figure, quantity, thesis, thesis_n,
galsph, galsph_n, units, note); the PNG metadata says which thesis figure it reproduces and at
what resolution.  `h2_summary` gathers the `_numbers.csv` files.  The H2 fraction of a particle
is f = 2 n(H2)/n_p, the mass fraction of its hydrogen in H2 (what the disk figures of the thesis
show: percentages of the disk mass, fractions up to 100%, Fig 6.6's "over 90%").  Fig 5.1 is
the exception: the thesis says it shows "the H2 number density relative to the total number of
hydrogen atoms", n(H2)/n_p, at most 1/2; we plot that, with 2 n(H2)/n_p on the right axis.

    python -m galsph.plots.ch5 PRODUCT --help
"""
import math
import sys
from pathlib import Path

import numpy as np
import pandas as pd

from .. import units
from ..errors import InputError
from .common import (NUMBER_COLUMNS, checked_numbers, checked_output, input_errors, read_input,
                     read_snapshot, read_table, pyplot as _plt, save_png as _save,
                     write_csv as _write_csv, labelled_paths, write_numbers)

DISK_MASS = 5e8  # Msun, Section 4.5
# map ranges (g cm^-2): the disk's mean column is ~4e-4 (2 Msun pc^-2, Section 4.5); the thesis
# quotes H2 columns of 5e-4 - 1e-2 g cm^-2 (Section 6.2.3)
TOTAL_RANGE = (1e-5, 3e-2)
H2_RANGE = (1e-5, 1e-2)
FIG5_6_REGIONS = [("i) 20 x 20 kpc", (-10.0, 10.0, -10.0, 10.0)),
                  ("ii) 10 x 10 kpc", (-10.0, 0.0, -10.0, 0.0)),
                  ("iii) 5 x 5 kpc", (-8.5, -3.5, -8.5, -3.5)),
                  ("iv) 3 x 3 kpc", (-6.5, -3.5, -6.5, -3.5))]
QUARTER = (-10.0, 0.0, -10.0, 0.0)
FIG5_10_REGION = (-6.5, -3.5, -6.5, -3.5)  # "the same time, region and scale as Fig 5.6 (iv)"
MAP_CELLS = 300


# --- plumbing ---------------------------------------------------------------------------------

# what the inputs must hold: an H2 result (--h2, --runs, --sweep: `galsph h2`), a parcel
# integration (--parcels: `galsph h2-parcel`) and a disk snapshot (--snapshots)
H2_VARIABLES = ("time", "particle", "h2_fraction")  # every use, and what each adds:
H2_USES = {"snapshot": ("disk_mass_factor",),  # snapshot_with_h2
           "fig6_4": ("disk_mass_factor", "h2_mass_fraction"),
           "fig5_10": ("disk_mass_factor", "photodissociation_factor"),
           # fig5_4, h2_resolution, h2_summary and fig6_6:
           "series": ("h2_mass_fraction",),
           "h2_variants": ("h2_mass_fraction", "column_length_median"),
           "sweep": ("h2_mass_fraction", "h2_mass", "gas_mass", "disk_mass_factor",
                     "photodissociation_factor")}  # sweep_table (Figs 5.8, 5.9)
PARCEL_VARIABLES = ("h2_over_np",)
SNAPSHOT_VARIABLES = ("particle", "x", "y", "z", "h", "mass", "rho", "temperature")


def load_h2(path, flag="--h2", use="snapshot"):
    """A `galsph h2` dataset with what `use` (a key of H2_USES, or None) reads; InputError
    (naming `flag`) unless it is one."""
    return read_input(flag, path, "h2", H2_VARIABLES + H2_USES.get(use, ()))


def load_parcel(path, flag="--parcels"):
    """A `galsph h2-parcel` dataset; InputError (naming `flag`) unless it is one."""
    return read_input(flag, path, "h2-parcel", PARCEL_VARIABLES)


def snapshot_with_h2(snapshot_path, h2, flag="--snapshots"):
    """The snapshot at `snapshot_path` in id order, with the H2 fraction `f` of its time from
    `h2`, rho in g cm^-3 (times the disk-mass factor) and mass in Msun (times the factor)."""
    from ..experiments.h2 import h2_time_index

    snap = read_snapshot(flag, snapshot_path, SNAPSHOT_VARIABLES, ("time",)).sortby("particle")
    t = float(snap.attrs.get("time", np.nan))
    k = h2_time_index(h2, t)
    if snap.sizes["particle"] != h2.sizes["particle"] or np.any(
            snap["particle"].values != h2["particle"].values):
        raise InputError(f"{snapshot_path}: its particles are not those of the H2 dataset")
    factor = float(h2["disk_mass_factor"])
    return {"t": t, "x": snap["x"].values, "y": snap["y"].values, "z": snap["z"].values,
            "h": snap["h"].values, "mass": snap["mass"].values * factor,
            "rho": snap["rho"].values * units.MSUN_PC3_IN_G_CM3 * factor,
            "temperature": snap["temperature"].values,
            "phase": snap["phase"].values if "phase" in snap else np.zeros(snap.sizes["particle"]),
            "f": h2["h2_fraction"].values[k].astype(np.float64),
            "ids": snap["particle"].values, "n": int(snap.sizes["particle"])}


def n_of(ds):
    return int(ds.attrs.get("n_particles", ds.sizes.get("particle", 0)))


def _fmt_n(n):
    return f"{n:.0e}".replace("e+0", "e") if n else "?"


# --- Fig 5.1: the single parcel ---------------------------------------------------------------

SIGNIFICANT = 0.05  # n(H2)/n_p: "significant H2" (10% of the hydrogen nuclei in H2)
FIG5_1_LEFT = [(60.0, 20.0, "-"), (600.0, 20.0, ":"), (6000.0, 20.0, "--")]
FIG5_1_RIGHT = [(1400.0, 10.0, "-"), (1400.0, 100.0, ":"), (1400.0, 1000.0, "--")]


def _find_parcel(parcels, column, n_p, temperature):
    for ds in parcels:
        a = ds.attrs
        if (a["column"] == column and math.isclose(a["n_p"], n_p)
                and math.isclose(a["temperature"], temperature)):
            return ds
    raise InputError(f"no parcel with column={column}, n_p={n_p}, T={temperature}")


def crossing_time(t, y, level):
    """First time (linear interpolation) at which y reaches level; NaN if never."""
    above = np.flatnonzero(np.asarray(y) >= level)
    if above.size == 0:
        return float("nan")
    k = int(above[0])
    if k == 0:
        return float(t[0])
    return float(t[k - 1] + (level - y[k - 1]) * (t[k] - t[k - 1]) / (y[k] - y[k - 1]))


def fig5_1(parcels, out):
    """Fig 5.1 from `galsph h2-parcel` datasets: rows shock column (the reproduction) and fixed
    column, columns T = 20 K at three n_p and n_p = 1400 cm^-3 at three T."""
    plt = _plt()
    fig, axes = plt.subplots(2, 2, figsize=(10, 7.5), sharex=True, sharey=True)
    rows, numbers = [], []
    length = None
    for r, column in enumerate(("shock", "fixed")):
        for c, curves in enumerate((FIG5_1_LEFT, FIG5_1_RIGHT)):
            ax = axes[r, c]
            for n_p, temp, style in curves:
                ds = _find_parcel(parcels, column, n_p, temp)
                if column == "fixed":
                    length = ds.attrs["column_length_pc"]
                t = ds["time"].values
                y = ds["h2_over_np"].values
                label = f"n_p = {n_p:g} cm$^{{-3}}$" if c == 0 else f"T = {temp:g} K"
                ax.plot(t, y, style, color="k", label=label)
                t_half = crossing_time(t, y, SIGNIFICANT)
                numbers.append((column, n_p, temp, t_half, float(y[-1]),
                                float(ds.attrs.get("max_difference_from_reference", np.nan))))
                rows.append(pd.DataFrame({"column": column, "n_p": n_p, "temperature": temp,
                                          "time_myr": t, "h2_over_np": y,
                                          "h2_fraction": ds["h2_fraction"].values}))
            ax.set_ylim(0, 0.52)
            ax.legend(loc="lower right", fontsize=8)
            ttl = ("T = 20 K" if c == 0 else "n$_p$ = 1400 cm$^{-3}$")
            col = ("shock column N$_H$ = n$_0$ v$_0$ t" if column == "shock"
                   else f"fixed column length {length:g} pc")
            ax.set_title(f"{ttl}; {col}", fontsize=9)
            sec = ax.secondary_yaxis("right", functions=(lambda v: 2 * v, lambda v: v / 2))
            if c == 1:
                sec.set_ylabel("2 n(H$_2$) / n$_p$")
            if c == 0:
                ax.set_ylabel("n(H$_2$) / n$_p$")
            if r == 1:
                ax.set_xlabel("t [Myr]")
    fig.suptitle("Eq 5.3 for one parcel (cf. thesis Fig 5.1; top row: the shock column the "
                 "thesis implies)", fontsize=10)
    fig.tight_layout()
    out = Path(out)
    _save(fig, out, "thesis Fig 5.1",
          "Reproduces thesis Fig 5.1 (top row): n(H2)/n_p against time for one parcel from eq "
          "5.3 with the Draine & Bertoldi (1996) self-shielding, its column accumulated behind "
          "a shock of pre-shock density 1 cm^-3 and speed 15 km/s (N_H = n0 v0 t), as the "
          "thesis's naming of n0 and v0 implies. Bottom row: a fixed column length. Left: "
          "T = 20 K, n_p = 60 (solid), 600 (dotted), 6000 (dashed) cm^-3; right: n_p = 1400 "
          "cm^-3, T = 10, 100, 1000 K. No SPH; resolution: the integration step (see the CSV).")
    _write_csv(pd.concat(rows, ignore_index=True), out.with_suffix(".csv"))
    num = []
    for column in ("shock", "fixed"):
        sel = [x for x in numbers if x[0] == column]
        left = [x[3] for x in sel if x[2] == 20.0]
        right = [x[4] for x in sel if x[1] == 1400.0]
        num.append(("5.1", f"{column} column: time for significant H2 falls as n_p rises "
                    "(n_p = 60, 600, 6000; T = 20 K)", "yes", "", _ordered(left, falling=True),
                    "", "", f"times to n(H2)/n_p = {SIGNIFICANT}: "
                    + ", ".join(f"{v:.2f}" for v in left) + " Myr (nan: not reached)"))
        t_end = float(parcels[0]["time"].values[-1])
        num.append(("5.1", f"{column} column: H2 at {t_end:g} Myr rises with T (n_p = 1400; "
                    "T = 10, 100, 1000 K)", "yes", "", _ordered(right, falling=False), "", "",
                    "n(H2)/n_p at the end: " + ", ".join(f"{v:.4f}" for v in right)))
        num.append(("5.1", f"{column} column: largest difference from the reference solution",
                    "", "", f"{max(x[5] for x in sel):.2e}", "", "2n(H2)/n_p",
                    "scipy Radau, rtol 1e-10"))
    write_numbers(num, out)
    return pd.concat(rows, ignore_index=True)


def _ordered(values, falling):
    """"yes" if values fall (rise) strictly; a time never reached (NaN) counts as infinite."""
    v = np.asarray(values, dtype=float)
    v = np.where(np.isnan(v), np.inf, v)
    with np.errstate(invalid="ignore"):
        d = np.diff(v)
    return "yes" if (np.all(d < 0) if falling else np.all(d > 0)) else "no"


# --- maps ---------------------------------------------------------------------------------------

def h2_maps(frame, extent, cells=MAP_CELLS):
    """Total and H2 column (g cm^-2) of a frame over extent, with galsph.analysis.maps."""
    from ..analysis.maps import column_density

    cell = (extent[1] - extent[0]) / cells
    total = column_density(frame["x"], frame["y"], frame["mass"], frame["h"], extent, cell=cell)
    h2 = column_density(frame["x"], frame["y"], frame["mass"], frame["h"], extent, cell=cell,
                        weights=frame["f"])
    return total, h2


def draw_h2_map(ax, frame, extent, cells=MAP_CELLS, title=""):
    """H2 column in red over the total column in grey (log scales TOTAL_RANGE, H2_RANGE);
    returns (total g cm^-2, H2 g cm^-2) maps."""
    total, h2 = h2_maps(frame, extent, cells)
    sig = total.g_cm2()
    sig2 = h2.g_cm2()
    lo, hi = np.log10(TOTAL_RANGE)
    grey = np.clip((np.log10(np.maximum(sig, 1e-30)) - lo) / (hi - lo), 0, 1)
    rgb = np.stack([grey] * 3, axis=-1)
    lo2, hi2 = np.log10(H2_RANGE)
    alpha = np.clip((np.log10(np.maximum(sig2, 1e-30)) - lo2) / (hi2 - lo2), 0, 1)[..., None]
    red = np.array([1.0, 0.05, 0.05])
    img = rgb * (1 - alpha) + red * alpha
    ax.imshow(img, origin="lower", extent=total.extent, interpolation="nearest")
    ax.set_xlabel("x [kpc]")
    ax.set_ylabel("y [kpc]")
    ax.set_title(title, fontsize=9)
    return sig, sig2


def _map_caption(what):
    return (f"{what} Column density (g cm^-2) of all gas in grey, log scale "
            f"{TOTAL_RANGE[0]:g}-{TOTAL_RANGE[1]:g}, and of H2 in red, opacity rising "
            f"logarithmically from {H2_RANGE[0]:g} to {H2_RANGE[1]:g} g cm^-2 "
            "(galsph.analysis.maps, SPH kernel integrated along z).")


def _map_rows(panels):
    rows = []
    for label, sig, sig2, extent in panels:
        rows.append({"panel": label, "x_min": extent[0], "x_max": extent[1],
                     "y_min": extent[2], "y_max": extent[3], "total_max_g_cm2": sig.max(),
                     "h2_max_g_cm2": sig2.max(),
                     "h2_mass_fraction_in_panel": sig2.sum() / sig.sum() if sig.sum() else 0,
                     "h2_cells_above_1e-3": int((sig2 > 1e-3).sum())})
    return pd.DataFrame(rows)


def fig5_5(items, out):
    """Fig 5.5: maps of a quarter of the disk, one per (label, frame)."""
    plt = _plt()
    n = len(items)
    fig, axes = plt.subplots(1, n, figsize=(4.0 * n, 4.3), squeeze=False)
    panels = []
    for ax, (label, frame) in zip(axes[0], items):
        sig, sig2 = draw_h2_map(ax, frame, QUARTER,
                                title=f"{label}, t = {frame['t']:g} Myr, N = {frame['n']:,}")
        panels.append((label, sig, sig2, QUARTER))
    fig.tight_layout()
    out = Path(out)
    n_part = items[0][1]["n"] if items else 0
    _save(fig, out, "thesis Fig 5.5",
          _map_caption(f"Reproduces thesis Fig 5.5 (a quarter of the disk at 10, 100, 1e3 and "
                       f"1e4 K) at N = {n_part} particles per run (thesis: 1e6)."))
    _write_csv(_map_rows(panels), out.with_suffix(".csv"))


def fig5_6(frame, out, regions=FIG5_6_REGIONS, figure="5.6", run_label="50 K"):
    """Fig 5.6 (and Fig 6.4): the maps of one frame at four scales."""
    plt = _plt()
    fig, axes = plt.subplots(2, 2, figsize=(9, 9))
    panels = []
    for ax, (label, extent) in zip(axes.ravel(), regions):
        sig, sig2 = draw_h2_map(ax, frame, extent, title=label)
        panels.append((label, sig, sig2, extent))
    fig.suptitle(f"{run_label}, t = {frame['t']:g} Myr, N = {frame['n']:,} "
                 f"(cf. thesis Fig {figure})", fontsize=10)
    fig.tight_layout()
    out = Path(out)
    _save(fig, out, f"thesis Fig {figure}",
          _map_caption(f"Reproduces thesis Fig {figure} ({run_label} run at "
                       f"{frame['t']:g} Myr, four scales) at N = {frame['n']} particles "
                       f"(thesis: {'4e6' if figure == '5.6' else '6e6'})."))
    _write_csv(_map_rows(panels), out.with_suffix(".csv"))


def fig5_10(frames, out, factor):
    """Fig 5.10: the 3 x 3 kpc region of Fig 5.6 (iv) at several times, photodissociation x
    factor."""
    plt = _plt()
    n = len(frames)
    fig, axes = plt.subplots(1, n, figsize=(4.0 * n, 4.3), squeeze=False)
    panels = []
    for i, (ax, frame) in enumerate(zip(axes[0], frames)):
        label = f"{'i' * (i + 1) if i < 3 else i + 1}) {frame['t']:g} Myr"
        sig, sig2 = draw_h2_map(ax, frame, FIG5_10_REGION, title=label)
        panels.append((label, sig, sig2, FIG5_10_REGION))
    fig.suptitle(f"Photodissociation x {factor:g}, N = {frames[0]['n']:,} "
                 "(cf. thesis Fig 5.10)", fontsize=10)
    fig.tight_layout()
    out = Path(out)
    _save(fig, out, "thesis Fig 5.10",
          _map_caption(f"Reproduces thesis Fig 5.10 (3 x 3 kpc, photodissociation rate x "
                       f"{factor:g}, at {', '.join(str(f['t']) for f in frames)} Myr) at "
                       f"N = {frames[0]['n']} particles (thesis: 4e6)."))
    _write_csv(_map_rows(panels), out.with_suffix(".csv"))


# --- Figs 5.2-5.4 -------------------------------------------------------------------------------

def fig5_2(frame, out, every=10):
    """Fig 5.2: f against rho (g cm^-3) for the particles whose id is a multiple of `every`."""
    from ..analysis.h2_regions import density_cutoff

    plt = _plt()
    sel = frame["ids"] % every == 0
    rho, f = frame["rho"][sel], frame["f"][sel]
    fig, ax = plt.subplots(figsize=(6, 4.5))
    ax.scatter(rho, f, s=1.5, c="k", marker=".", linewidths=0, rasterized=True)
    ax.axvline(1e-24, color="r", lw=0.8, ls=":", label=r"10$^{-24}$ g cm$^{-3}$ (thesis cut-off)")
    ax.set_xscale("log")
    ax.set_xlabel(r"$\rho$ [g cm$^{-3}$]")
    ax.set_ylabel(r"H$_2$ fraction 2n(H$_2$)/n$_p$")
    ax.set_ylim(-0.02, 1.02)
    ax.legend(fontsize=8, loc="upper left")
    ax.set_title(f"t = {frame['t']:g} Myr, {sel.sum():,} of {frame['n']:,} particles "
                 "(cf. thesis Fig 5.2)", fontsize=9)
    fig.tight_layout()
    out = Path(out)
    _save(fig, out, "thesis Fig 5.2",
          f"Reproduces thesis Fig 5.2: H2 fraction against density of 1/{every} of the particles "
          f"of the 50 K run at {frame['t']:g} Myr, N = {frame['n']} (thesis: 4e6, 4e5 shown).")
    _write_csv(pd.DataFrame({"particle": frame["ids"][sel], "rho_g_cm3": rho,
                             "h2_fraction": f}), out.with_suffix(".csv"))
    cut = density_cutoff(frame["rho"], frame["f"])
    write_numbers([("5.2", "density below which the gas is atomic", "1e-24", "4e6",
                     f"{cut:.2e}", frame["n"], "g cm-3",
                     "ours: 1st percentile of rho among particles with 2n(H2)/n_p > 0.01")], out)


def fig5_3(h2, first, out, point=None, n_tracks=6):
    """Fig 5.3: f(t) of the `n_tracks` particles nearest `point` (kpc) in the first frame.

    The thesis: "The particles are initially chosen from similar positions in the disk", not
    which.  With point None, the start of the particle that becomes the most molecular of the
    run (largest f at any snapshot) and its nearest neighbours at t = 0.
    """
    plt = _plt()
    how = "given point"
    if point is None:
        best = int(np.argmax(h2["h2_fraction"].values.max(axis=0)))
        point = (float(first["x"][best]), float(first["y"][best]))
        how = "the start of the most molecular particle"
    d = np.hypot(first["x"] - point[0], first["y"] - point[1])
    pick = np.argsort(d)[:n_tracks]
    t = h2["time"].values
    fig, ax = plt.subplots(figsize=(6, 4.5))
    table = {"time_myr": t}
    styles = ["-", "--", ":", "-.", (0, (5, 1)), (0, (3, 1, 1, 1, 1, 1))]
    for j, i in enumerate(pick):
        f = h2["h2_fraction"].values[:, i].astype(float)
        pid = int(first["ids"][i])
        ax.plot(t, f, color="k", ls=styles[j % len(styles)], lw=1, label=f"particle {pid}")
        table[f"particle_{pid}"] = f
    ax.set_xlabel("t [Myr]")
    ax.set_ylabel(r"H$_2$ fraction 2n(H$_2$)/n$_p$")
    ax.set_ylim(-0.02, 1.02)
    ax.legend(fontsize=7)
    dt = float(np.median(np.diff(t))) if t.size > 1 else 0.0
    ax.set_title(f"{n_tracks} particles starting near ({point[0]:.2f}, {point[1]:.2f}) kpc, "
                 f"snapshots every {dt:g} Myr (cf. thesis Fig 5.3)", fontsize=9)
    fig.tight_layout()
    out = Path(out)
    _save(fig, out, "thesis Fig 5.3",
          f"Reproduces thesis Fig 5.3: H2 fraction against time of {n_tracks} particles of the "
          f"50 K run that start within {d[pick].max():.3f} kpc of ({point[0]:.3f}, "
          f"{point[1]:.3f}) kpc ({how}); "
          f"N = {first['n']} (thesis: 4e6), snapshots every {dt:g} Myr.")
    _write_csv(pd.DataFrame(table), out.with_suffix(".csv"))
    peaks = [float(np.max(table[k])) for k in table if k != "time_myr"]
    write_numbers([("5.3", "H2 fraction the tracked particles reach in the arms", "~0.5",
                     "4e6", f"{np.median(peaks):.2f}", first["n"], "1",
                     "ours: median over the particles of their largest fraction "
                     f"({', '.join(f'{p:.2f}' for p in peaks)})")], out)


def fig5_4(items, out):
    """Fig 5.4: 100 x H2 mass / gas mass against time, one line per (label, h2 dataset)."""
    plt = _plt()
    fig, ax = plt.subplots(figsize=(6, 4.5))
    styles = ["-", ":", "--", "-.", (0, (5, 1))]
    rows = []
    for j, (label, ds) in enumerate(items):
        t = ds["time"].values
        pct = 100 * ds["h2_mass_fraction"].values
        ax.plot(t, pct, color="k", ls=styles[j % len(styles)], label=f"{label} (N = {n_of(ds):,})")
        rows.append(pd.DataFrame({"run": label, "n_particles": n_of(ds), "time_myr": t,
                                  "h2_percent": pct}))
    ax.set_xlabel("t [Myr]")
    ax.set_ylabel(r"H$_2$ [% of the gas mass]")
    ax.legend(fontsize=8)
    ax.set_title("Total H$_2$ against time (cf. thesis Fig 5.4)", fontsize=9)
    fig.tight_layout()
    out = Path(out)
    _save(fig, out, "thesis Fig 5.4",
          "Reproduces thesis Fig 5.4: percentage of the gas mass in H2 against time for the "
          f"runs {', '.join(l for l, _ in items)} at N = "
          f"{', '.join(str(n_of(d)) for _, d in items)} (thesis: 1e6; 4e6 at 50 K).")
    _write_csv(pd.concat(rows, ignore_index=True), out.with_suffix(".csv"))


# --- Fig 5.7 ------------------------------------------------------------------------------------

def fig5_7(frames, out):
    """Fig 5.7: segment means of f rho (H2) and rho against azimuth at 7.5 kpc."""
    from ..analysis.h2_regions import arm_interarm, azimuthal_profile

    plt = _plt()
    fig, axes = plt.subplots(len(frames), 1, figsize=(7, 3.2 * len(frames)), squeeze=False)
    rows, num = [], []
    for ax, frame in zip(axes[:, 0], frames):
        prof = azimuthal_profile(frame["x"], frame["y"],
                                 {"rho_g_cm3": frame["rho"], "rho_h2_g_cm3": frame["rho"]
                                  * frame["f"]})
        ax.semilogy(prof["theta_deg"], prof["rho_h2_g_cm3"], "k-", label=r"H$_2$")
        ax.semilogy(prof["theta_deg"], prof["rho_g_cm3"], "k:", label="total")
        ax.set_ylabel(r"$\rho$ [g cm$^{-3}$]")
        ax.set_title(f"t = {frame['t']:g} Myr, ring 7.5 +- 0.1 kpc, 100 segments", fontsize=9)
        ax.legend(fontsize=8)
        prof.insert(0, "time_myr", frame["t"])
        rows.append(prof)
        ring = arm_interarm(frame["x"], frame["y"], frame["rho"], frame["mass"], frame["f"],
                            r_min=7.4, r_max=7.6, dr=0.2)
        t = frame["t"]
        early, late = math.isclose(t, 100.0), math.isclose(t, 290.0)
        num += [("5.7", f"H2 fraction of the ring gas at {t:g} Myr", "0.13" if early else "",
                 "4e6", f"{ring['rings_h2_fraction']:.3f}", frame["n"], "1", ""),
                ("5.7", f"fraction of the ring gas in the arms at {t:g} Myr",
                 "0.7" if early else "", "4e6", f"{ring['arm_mass_fraction']:.2f}",
                 frame["n"], "1", "arm: segments denser than the ring mean"),
                ("5.7", f"H2 fraction of the arm gas in the ring at {t:g} Myr",
                 "0.2" if early else "", "4e6", f"{ring['arm_h2_fraction']:.3f}", frame["n"],
                 "1", ""),
                ("5.7", f"arm / interarm mean H2 density in the ring at {t:g} Myr",
                 "100-1000" if late else "", "4e6", f"{ring['h2_density_ratio']:.3g}",
                 frame["n"], "1", "thesis: after 290 Myr"),
                ("5.7", f"arm / interarm mean total density in the ring at {t:g} Myr",
                 "~50" if late else "", "4e6", f"{ring['total_density_ratio']:.3g}",
                 frame["n"], "1", "thesis: after 290 Myr")]
    axes[-1, 0].set_xlabel(r"$\theta$ [degrees, in the direction of flow]")
    fig.suptitle(f"Mean H$_2$ and total density against azimuth, N = {frames[0]['n']:,} "
                 "(cf. thesis Fig 5.7)", fontsize=10)
    fig.tight_layout()
    out = Path(out)
    _save(fig, out, "thesis Fig 5.7",
          "Reproduces thesis Fig 5.7: mean H2 (solid) and total (dotted) density of the "
          "particles in 100 azimuthal segments of the ring 7.4 < r < 7.6 kpc of the 50 K run at "
          f"{', '.join(str(f['t']) for f in frames)} Myr, N = {frames[0]['n']} (thesis: 4e6).")
    _write_csv(pd.concat(rows, ignore_index=True), out.with_suffix(".csv"))
    write_numbers(num, out)


# --- Figs 5.8, 5.9: the sweeps ------------------------------------------------------------------

def sweep_table(datasets, final_frames=None):
    """One row per sweep point: factors, largest and final H2 mass and fraction, and with
    `final_frames` (the final snapshot frame of each, same order) the arm/interarm numbers."""
    from ..analysis.h2_regions import arm_interarm

    rows = []
    for j, ds in enumerate(datasets):
        frac = ds["h2_mass_fraction"].values
        mass = ds["h2_mass"].values
        row = {"disk_mass_factor": float(ds["disk_mass_factor"]),
               "photodissociation_factor": float(ds["photodissociation_factor"]),
               "n_particles": n_of(ds), "gas_mass_msun": float(ds["gas_mass"].values[-1]),
               "max_h2_mass_msun": float(mass.max()), "final_h2_mass_msun": float(mass[-1]),
               "max_h2_fraction": float(frac.max()), "final_h2_fraction": float(frac[-1]),
               "t_end_myr": float(ds["time"].values[-1])}
        if final_frames is not None:
            fr = final_frames[j]
            row.update(arm_interarm(fr["x"], fr["y"], fr["rho"], fr["mass"], fr["f"]))
        rows.append(row)
    return pd.DataFrame(rows).sort_values(["disk_mass_factor", "photodissociation_factor"])


def _axis_lines(table, axis, other):
    """Rows along `axis` at other factor == 1 (the thesis's lines) and the other values."""
    fixed = [v for v in sorted(table[other].unique())]
    return {v: table[np.isclose(table[other], v)].sort_values(axis) for v in fixed}


def _sweep_axes(table, solid, dotted):
    """Two panels, `solid` and `dotted` columns against disk mass (left) and photodissociation
    rate (right); black where the other factor is 1, grey otherwise. `solid` and `dotted` are
    (column, label(other, value)) pairs. Returns (fig, axes)."""
    plt = _plt()
    fig, axes = plt.subplots(1, 2, figsize=(10, 4.2), sharey=True)
    for ax, axis, other, xlabel, scale in (
            (axes[0], "disk_mass_factor", "photodissociation_factor", r"disk mass [M$_\odot$]",
             DISK_MASS),
            (axes[1], "photodissociation_factor", "disk_mass_factor",
             r"photodissociation rate / $\zeta_{diss}(0)$", 1.0)):
        for v, sub in _axis_lines(table, axis, other).items():
            main = math.isclose(v, 1.0)
            kw = {"color": "k" if main else "0.6", "lw": 1.5 if main else 0.8}
            for (column, label), style, marker in ((solid, "-", "o"), (dotted, ":", "s")):
                ax.loglog(sub[axis] * scale, sub[column], style, marker=marker, ms=3,
                          label=label(other.split("_")[0], v) if main else None, **kw)
        ax.set_xlabel(xlabel)
        ax.legend(fontsize=7)
    return fig, axes


def fig5_8(table, out):
    fig, axes = _sweep_axes(table,
                            ("max_h2_mass_msun", lambda other, v: f"max ({other} x {v:g})"),
                            ("final_h2_mass_msun", lambda other, v: f"final ({other} x {v:g})"))
    axes[0].set_ylabel(r"H$_2$ mass [M$_\odot$]")
    n = int(table["n_particles"].iloc[0])
    fig.suptitle(f"H$_2$ mass against disk mass and photodissociation rate, N = {n:,} "
                 "(grey: the other factor not 1; cf. thesis Fig 5.8)", fontsize=10)
    fig.tight_layout()
    out = Path(out)
    _save(fig, out, "thesis Fig 5.8",
          "Reproduces thesis Fig 5.8: the largest (solid) and final (dotted) H2 mass of the 50 K "
          "run post-processed with the disk mass (left; 5e8 Msun x factor) and the "
          f"photodissociation rate (right) scaled, N = {n} (thesis: 4e6).")
    _write_csv(table, out.with_suffix(".csv"))
    rows = []
    for F, G, thesis_mass, thesis_frac in ((10.0, 1.0, "1.4e9", "0.28"),
                                          (1.0, 0.1, "1.25e8", "0.25"),
                                          (1.0, 1.0, "6.5e7", "0.13")):
        sel = table[np.isclose(table.disk_mass_factor, F)
                    & np.isclose(table.photodissociation_factor, G)]
        if sel.empty:
            continue
        r = sel.iloc[0]
        rows.append(("5.8", f"largest H2 mass, disk mass x {F:g}, photodissociation x {G:g}",
                     thesis_mass, "4e6", f"{r.max_h2_mass_msun:.3g}", n, "Msun", ""))
        rows.append(("5.8", f"largest H2 fraction, disk mass x {F:g}, photodissociation x {G:g}",
                     thesis_frac, "4e6", f"{r.max_h2_fraction:.3f}", n, "1", ""))
        rows.append(("5.8", f"H2 mass still rising at the end, disk mass x {F:g}, "
                     f"photodissociation x {G:g}", "yes" if (F, G) != (1.0, 1.0) else "no",
                     "4e6", "yes" if r.final_h2_mass_msun >= 0.999 * r.max_h2_mass_msun
                     else "no", n, "", "Section 5.3.2; single phase peaks near 100 Myr"))
    write_numbers(rows, out)


def fig5_9(table, out):
    fig, axes = _sweep_axes(table, ("arm_h2_fraction", lambda other, v: "arm"),
                            ("interarm_h2_fraction", lambda other, v: "interarm"))
    axes[0].set_ylabel(r"H$_2$ fraction (end of the run)")
    n = int(table["n_particles"].iloc[0])
    fig.suptitle(f"Arm and interarm H$_2$ fraction, N = {n:,} (grey: the other factor not 1; "
                 "cf. thesis Fig 5.9)", fontsize=10)
    fig.tight_layout()
    out = Path(out)
    _save(fig, out, "thesis Fig 5.9",
          "Reproduces thesis Fig 5.9: H2 mass fraction of the arm (solid) and interarm (dotted) "
          "gas at the end of the 50 K run against disk mass and photodissociation rate; arm: "
          "azimuthal segments (100 per 200 pc ring, 5.5-9.5 kpc) denser than their ring's mean; "
          f"N = {n} (thesis: 4e6).")
    _write_csv(table, out.with_suffix(".csv"))
    rows = []
    for F, G, arm, inter, ratio in ((10.0, 1.0, "~1", "0.1", "100"),
                                   (1.0, 0.1, "", "0.25", "70"),
                                   (1.0, 1.0, "", "", "1e3")):
        sel = table[np.isclose(table.disk_mass_factor, F)
                    & np.isclose(table.photodissociation_factor, G)]
        if sel.empty:
            continue
        r = sel.iloc[0]
        label = f"disk mass x {F:g}, photodissociation x {G:g}"
        rows += [("5.9", f"arm H2 fraction at the end, {label}", arm, "4e6",
                  f"{r.arm_h2_fraction:.3f}", n, "1", ""),
                 ("5.9", f"interarm H2 fraction at the end, {label}", inter, "4e6",
                  f"{r.interarm_h2_fraction:.3g}", n, "1", ""),
                 ("5.9", f"arm / interarm H2 density ratio, {label}", ratio, "4e6",
                  f"{r.h2_density_ratio:.3g}", n, "1",
                  "means of segment means; Section 5.5 quotes ~5 for the low rate")]
    write_numbers(rows, out)


# --- studies beyond the thesis ------------------------------------------------------------------

def integration_study(case="shock", steps_list=None, euler_steps=None):
    """Error against cost of the integration of eq 5.3 for one parcel.

    Cases: "shock" (n_p = 600 cm^-3, T = 20 K, the shock column of Fig 5.1, frames every 1 Myr
    to 30 Myr) and "arm" (a disk-like passage: n_p from 1 to 300 cm^-3 and back as a Gaussian in
    time of 15 Myr, T = 50 K, column length 100 pc, frames every 10 Myr to 200 Myr).  For each
    number of steps per frame interval: the largest |f - f_ref| over the frames, the number of
    evaluations of the dissociation rate and the wall time.  Reference: Radau, rtol 1e-10.
    """
    import time as _t

    from ..chem import h2 as chem

    if case == "shock":
        times = np.linspace(0.0, 30.0, 31)
        n_p = np.full_like(times, 600.0)
        temp = np.full_like(times, 20.0)
        length = 1.0 * 15e5 * times * units.MYR_S / 600.0
    elif case == "arm":
        times = np.linspace(0.0, 200.0, 21)
        n_p = 1.0 + 299.0 * np.exp(-0.5 * ((times - 100.0) / 15.0) ** 2)
        temp = np.full_like(times, 50.0)
        length = np.full_like(times, 100.0 * units.PC_CM)
    else:
        raise InputError(f"case={case!r}: shock or arm")
    steps_list = steps_list or [1, 2, 4, 8, 16, 32, 64, 128, 256, 1024, 4096]
    euler_steps = euler_steps or [10, 100, 1000, 3000, 10000, 30000, 100000, 300000]
    ref = chem.integrate_track(times, n_p, temp, length, method="reference")
    rows = []
    for method, grid in (("exponential", steps_list), ("exponential-current", steps_list),
                         ("exponential-midpoint", steps_list), ("euler", euler_steps)):
        chem.integrate_track(times, n_p, temp, length, method=method, steps=1)  # compile
        for s in grid:
            t0 = _t.perf_counter()
            with np.errstate(all="ignore"):
                f = chem.integrate_track(times, n_p, temp, length, method=method, steps=s)
            wall = _t.perf_counter() - t0
            err = float(np.max(np.abs(f - ref))) if np.all(np.isfinite(f)) else float("inf")
            per_step = {"exponential-current": 44, "exponential-midpoint": 2}.get(method, 1)
            evals = s * (times.size - 1) * per_step
            rows.append({"case": case, "method": method, "steps_per_frame": s,
                         "dt_myr": float(np.diff(times)[0] / s), "rate_evaluations": evals,
                         "wall_s": wall, "max_error": err,
                         "bounded": bool(np.all(np.isfinite(f)) and f.min() >= -1e-12
                                         and f.max() <= 1 + 1e-12)})
    return pd.DataFrame(rows)


def h2_integration(out):
    plt = _plt()
    table = pd.concat([integration_study("shock"), integration_study("arm")], ignore_index=True)
    fig, axes = plt.subplots(1, 2, figsize=(10, 4.2))
    names = {"exponential": "exact exponential, column of the step start (thesis with 1 step)",
             "exponential-current": "exact exponential, self-consistent column",
             "exponential-midpoint": "exponential midpoint rule (2nd order)",
             "euler": "explicit Euler"}
    marks = {"exponential": "o-", "exponential-current": "s-", "exponential-midpoint": "d-",
             "euler": "x--"}
    for ax, case in zip(axes, ("shock", "arm")):
        sub = table[table.case == case]
        for method in names:
            m = sub[sub.method == method]
            err = np.where(np.isfinite(m.max_error), np.minimum(m.max_error, 10.0), 10.0)
            ax.loglog(m.rate_evaluations, err, marks[method], ms=4, label=names[method])
        ax.axhline(1.0, color="0.7", lw=0.6)
        ax.set_xlabel("evaluations of the dissociation rate")
        ax.set_title({"shock": "Fig 5.1 parcel (n_p = 600, 20 K, shock column), 1 Myr frames",
                      "arm": "arm passage (n_p 1 -> 300 -> 1, 50 K, 100 pc), 10 Myr frames"}[case],
                     fontsize=8)
    axes[0].set_ylabel("largest |f - f_ref| (f = 2n(H$_2$)/n$_p$; 10 = unbounded)")
    axes[0].legend(fontsize=7)
    fig.tight_layout()
    out = Path(out)
    _save(fig, out, "H2 integration: error against cost",
          "Error of f = 2n(H2)/n_p against the number of rate evaluations for the exact "
          "exponential update (column of each step's start, or self-consistent) and explicit "
          "Euler, against scipy Radau (rtol 1e-10). Not a thesis figure: the method check of "
          "issue 5. Errors of unbounded (overflowing) runs are drawn at 10.")
    _write_csv(table, out.with_suffix(".csv"))
    rows = []
    for (case, method), sub in table.groupby(["case", "method"], sort=False):
        ok = sub[sub.max_error < 1e-3]
        first = sub.iloc[0]
        rows.append(("", f"{case}: {method}, error at {int(first.steps_per_frame)} step(s) per "
                     "frame", "", "", f"{first.max_error:.3g}", "", "2n(H2)/n_p",
                     "inf: unbounded" if not first.bounded else ""))
        rows.append(("", f"{case}: {method}, fewest rate evaluations for an error below 1e-3",
                     "", "", f"{int(ok.rate_evaluations.min())}" if len(ok) else "not reached",
                     "", "", f"{int(ok.steps_per_frame.min())} steps per frame" if len(ok)
                     else ""))
    write_numbers(rows, out)
    return table


def _at(ds, t):
    """100 x the H2 mass fraction of ds at time t (NaN if ds has no snapshot then)."""
    k = np.flatnonzero(np.isclose(ds["time"].values, t, atol=1e-6))
    return float(100 * ds["h2_mass_fraction"].values[k[0]]) if k.size else float("nan")


def h2_variants(items, out, reference_label=None, compare_at=100.0):
    """Total H2 percentage against time for each (label, h2 dataset), labels "run:variant":
    the model choices, each compared with its own run's "run:default" (at `compare_at` Myr and
    at the peak), and each run's default with the first run's (the snapshot cadence)."""
    plt = _plt()
    fig, axes = plt.subplots(1, 2, figsize=(12, 4.6))
    rows, num = [], []
    by = dict(items)
    runs = list(dict.fromkeys(label.split(":")[0] for label, _ in items))
    variants = list(dict.fromkeys(label.split(":", 1)[-1] for label, _ in items))
    colours = plt.get_cmap("tab10")
    first = reference_label or f"{runs[0]}:default"
    for label, ds in items:
        run, variant = (label.split(":", 1) + ["default"])[:2] if ":" in label else (label,
                                                                                     "default")
        t = ds["time"].values
        pct = 100 * ds["h2_mass_fraction"].values
        style = ["-", "--", ":", "-."][runs.index(run) % 4]
        dt = float(np.median(np.diff(t))) if t.size > 1 else 0.0
        for ax in axes:
            ax.plot(t, pct, ls=style, color=colours(variants.index(variant) % 10), lw=1.2,
                    label=f"{variant}, {run} ({dt:g} Myr snapshots)")
        rows.append(pd.DataFrame({"variant": label, "time_myr": t, "h2_percent": pct,
                                  "column_length_median_pc": ds["column_length_median"].values}))
        num.append(("", f"H2 percentage at {compare_at:g} Myr, {label}", "", "",
                    f"{_at(ds, compare_at):.4f}", n_of(ds), "%", f"largest {pct.max():.3f} at "
                    f"{t[int(np.argmax(pct))]:g} Myr"))
        base = by.get(f"{run}:default")
        if base is not None and variant != "default":
            b = _at(base, compare_at)
            ratio = _at(ds, compare_at) / b if b > 0 else float("nan")
            peak = pct.max() / (100 * base["h2_mass_fraction"].values.max())
            num.append(("", f"{variant} / default, run {run}", "", "",
                        f"{ratio:.3f} at {compare_at:g} Myr; {peak:.3f} at the peak", n_of(ds),
                        "1", "ratio of the H2 percentages"))
        if variant == "default" and label != first and first in by:
            b = _at(by[first], compare_at)
            num.append(("", f"{label} / {first} (snapshot cadence)", "", "",
                        f"{_at(ds, compare_at) / b if b > 0 else float('nan'):.3f} at "
                        f"{compare_at:g} Myr", n_of(ds), "1", "same run, other snapshots"))
    for ax in axes:
        ax.set_xlabel("t [Myr]")
    axes[0].set_ylabel(r"H$_2$ [% of the gas mass]")
    axes[1].set_yscale("log")
    axes[1].set_ylim(1e-3, None)
    axes[1].legend(fontsize=6, ncol=2)
    n = n_of(items[0][1])
    fig.suptitle(f"Model choices of the H$_2$ post-processing, 50 K run, N = {n:,} "
                 "(right: log scale)", fontsize=10)
    fig.tight_layout()
    out = Path(out)
    _save(fig, out, "H2 model variants",
          "Total H2 percentage against time of the 50 K run under the model choices of issue 5: "
          "dust attenuation on/off, column length (local scale height or smoothing length), "
          "the previous-frame column against the self-consistent one, sub-steps, the midpoint "
          f"rule, and snapshot cadence (line style). Not a thesis figure. N = {n}.")
    _write_csv(pd.concat(rows, ignore_index=True), out.with_suffix(".csv"))
    write_numbers(num, out)


def h2_resolution(items, out, t_max=100.0):
    """Largest H2 fraction up to t_max against N, each (label, h2 dataset), thesis beside."""
    plt = _plt()
    rows = []
    for label, ds in items:
        t = ds["time"].values
        sel = t <= t_max + 1e-6
        frac = ds["h2_mass_fraction"].values[sel]
        rows.append({"run": label, "n_particles": n_of(ds), "max_h2_fraction": float(frac.max()),
                     "h2_fraction_at_t_max": float(frac[-1]), "t_max_myr": float(t[sel][-1])})
    table = pd.DataFrame(rows).sort_values("n_particles")
    fig, ax = plt.subplots(figsize=(6, 4.5))
    ax.semilogx(table.n_particles, 100 * table.max_h2_fraction, "ko-",
                label=f"galsph 50 K, largest up to {t_max:g} Myr")
    ax.semilogx(table.n_particles, 100 * table.h2_fraction_at_t_max, "ks:",
                label=f"galsph 50 K at {t_max:g} Myr")
    ax.plot([4e6], [13.0], "r*", ms=10, label="thesis 50 K, 4e6 (largest)")
    ax.errorbar([1e6], [7.5], yerr=[[1.5], [1.5]], fmt="r_", capsize=4,
                label="thesis 10-100 K, 1e6 (6-9%)")
    ax.set_xlabel("particles N")
    ax.set_ylabel(r"H$_2$ [% of the gas mass]")
    ax.set_xlim(min(table.n_particles.min() / 2, 1e4), 1e7)
    ax.legend(fontsize=7)
    ax.set_title("H$_2$ fraction against resolution (thesis Sections 5.2, 5.5)", fontsize=9)
    fig.tight_layout()
    out = Path(out)
    _save(fig, out, "H2 fraction against N",
          "Largest H2 mass fraction of the 50 K run up to t_max and at t_max against particle "
          "number, with the thesis's 13% at 4e6 and 6-9% at 1e6 (Section 5.2: the fraction "
          "rises with resolution).")
    _write_csv(table, out.with_suffix(".csv"))
    write_numbers([("5.2", f"largest H2 fraction up to {t_max:g} Myr, 50 K, N = "
                     f"{int(r.n_particles)}", "0.13", "4e6", f"{r.max_h2_fraction:.4f}",
                     int(r.n_particles), "1", "the fraction rises with N (Section 5.5)")
                    for r in table.itertuples()], out)


def run_numbers(items):
    """Rows for the H2 fraction of each run (Section 5.2 and 6.2): (label, h2 dataset)."""
    thesis = {"T10": ("0.06-0.09, slightly below 100 K", "1e6"),
              "T50": ("0.13", "4e6"), "T100": ("0.06-0.09", "1e6"),
              "T1000": ("0.01-0.02", "1e6"), "T10000": ("~0", "1e6")}
    rows = []
    for label, ds in items:
        frac = ds["h2_mass_fraction"].values
        t = ds["time"].values
        k = int(np.argmax(frac))
        th, thn = thesis.get(label, ("", ""))
        rows.append(("5.4", f"largest H2 fraction, run {label}", th, thn, f"{frac[k]:.4f}",
                     n_of(ds), "1", f"at {t[k]:g} Myr; run to {t[-1]:g} Myr"))
        if label == "T50":
            rows.append(("5.4", "largest H2 mass, run T50", "6.5e7", "4e6",
                         f"{float(ds['h2_mass'].values.max()):.3g}", n_of(ds), "Msun", ""))
    by = dict(items)
    if "T10" in by and "T100" in by:
        rows.append(("5.4", "less H2 at 10 K than at 100 K", "yes", "1e6",
                     "yes" if by["T10"]["h2_mass_fraction"].max()
                     < by["T100"]["h2_mass_fraction"].max() else "no",
                     n_of(by["T10"]), "", "largest fractions"))
    return rows


def h2_summary(numbers_files, h2_runs, out):
    """results/tables/h2_summary.csv: the `_numbers.csv` files and the runs' fractions."""
    frames = [pd.DataFrame(run_numbers(h2_runs), columns=NUMBER_COLUMNS)]
    for path in numbers_files:
        frames.append(read_table("--numbers", path, dtype=str, keep_default_na=False))
    table = pd.concat(frames, ignore_index=True)
    _write_csv(table, out)
    return table


# --- command line -------------------------------------------------------------------------------

CSV_PRODUCTS = ("h2_summary",)  # the others draw a PNG (and write the CSV they plot beside it)


def _frames(snapshots, h2):
    return [snapshot_with_h2(p, h2) for p in snapshots]


def main(argv=None):
    """Command line: one product per call (see the module docstring)."""
    from .common import Parser

    parser = Parser(prog="python -m galsph.plots.ch5",
                     description="Figures and tables of thesis Chapter 5 (H2).")
    sub = parser.add_subparsers(dest="what", required=True)
    p = sub.add_parser("fig5_1")
    p.add_argument("--parcels", nargs="+", required=True, metavar="PARCEL.nc")
    for name in ("fig5_2", "fig5_6", "fig5_7"):
        p = sub.add_parser(name)
        p.add_argument("--h2", required=True, metavar="H2.nc")
        p.add_argument("--snapshots", nargs="+", required=True, metavar="SNAPSHOT.nc")
    p = sub.add_parser("fig5_3")
    p.add_argument("--h2", required=True, metavar="H2.nc")
    p.add_argument("--snapshots", nargs=1, required=True, metavar="FIRST_SNAPSHOT.nc")
    p.add_argument("--point", nargs=2, type=float, default=None, metavar=("X", "Y"),
                   help="start near this point (kpc; default: where the most molecular "
                   "particle starts)")
    p = sub.add_parser("fig5_4")
    p.add_argument("--runs", nargs="+", required=True, metavar="LABEL=H2.nc")
    p = sub.add_parser("fig5_5")
    p.add_argument("--runs", nargs="+", required=True, metavar="LABEL=H2.nc")
    p.add_argument("--snapshots", nargs="+", required=True, metavar="SNAPSHOT.nc",
                   help="one per run, same order")
    for name in ("fig5_8", "fig5_9"):
        p = sub.add_parser(name)
        p.add_argument("--sweep", nargs="+", required=True, metavar="H2.nc")
        if name == "fig5_9":
            p.add_argument("--snapshots", nargs=1, required=True, metavar="FINAL_SNAPSHOT.nc")
    p = sub.add_parser("fig5_10")
    p.add_argument("--h2", required=True, metavar="H2.nc")
    p.add_argument("--snapshots", nargs="+", required=True, metavar="SNAPSHOT.nc")
    sub.add_parser("h2_integration")
    p = sub.add_parser("h2_variants")
    p.add_argument("--runs", nargs="+", required=True, metavar="LABEL=H2.nc")
    p.add_argument("--reference", default=None, metavar="LABEL",
                   help="the label the others are compared with (default: the first)")
    p = sub.add_parser("h2_resolution")
    p.add_argument("--runs", nargs="+", required=True, metavar="LABEL=H2.nc")
    p.add_argument("--t-max", type=float, default=100.0, metavar="MYR")
    p = sub.add_parser("h2_summary")
    p.add_argument("--numbers", nargs="*", default=[], metavar="NUMBERS.csv")
    p.add_argument("--runs", nargs="+", required=True, metavar="LABEL=H2.nc")
    for action in sub.choices.values():
        action.add_argument("--out", required=True, metavar="PNG or CSV")
    args = parser.parse_args(argv)
    checked_output(parser, args.out, ".csv" if args.what in CSV_PRODUCTS else ".png")
    checked_numbers(parser, [("--point", getattr(args, "point", None), None, True),
                             ("--t-max", getattr(args, "t_max", None), 0, True)])
    with input_errors(parser):
        for path in getattr(args, "numbers", []):
            read_table("--numbers", path)
        _dispatch(args, parser)
    return 0


def _dispatch(args, parser):
    what = args.what
    if what == "fig5_1":
        fig5_1([load_parcel(p) for p in args.parcels], args.out)
    elif what in ("fig5_2", "fig5_6", "fig5_7", "fig5_10"):
        h2 = load_h2(args.h2, use="fig5_10" if what == "fig5_10" else "snapshot")
        frames = _frames(args.snapshots, h2)
        if what == "fig5_2":
            fig5_2(frames[0], args.out)
        elif what == "fig5_6":
            fig5_6(frames[0], args.out)
        elif what == "fig5_7":
            fig5_7(frames, args.out)
        else:
            fig5_10(frames, args.out, float(h2["photodissociation_factor"]))
    elif what == "fig5_3":
        h2 = load_h2(args.h2)
        fig5_3(h2, snapshot_with_h2(args.snapshots[0], h2), args.out,
               tuple(args.point) if args.point else None)
    elif what in ("fig5_4", "h2_variants", "h2_resolution", "h2_summary"):
        runs = labelled_paths(args.runs, parser, "--runs")
        if what == "h2_variants" and args.reference is not None and \
                args.reference not in [label for label, _ in runs]:
            parser.error(f"--reference {args.reference}: not a label of --runs "
                         f"({', '.join(label for label, _ in runs)})")
        items = [(label, load_h2(path, "--runs", what if what == "h2_variants" else "series"))
                 for label, path in runs]
        if what == "fig5_4":
            fig5_4(items, args.out)
        elif what == "h2_variants":
            h2_variants(items, args.out, args.reference)
        elif what == "h2_resolution":
            h2_resolution(items, args.out, args.t_max)
        else:
            h2_summary(args.numbers, items, args.out)
    elif what == "fig5_5":
        runs = labelled_paths(args.runs, parser, "--runs")
        if len(runs) != len(args.snapshots):
            parser.error("fig5_5: give one snapshot per run")
        items = []
        for (label, path), snap in zip(runs, args.snapshots):
            items.append((label, snapshot_with_h2(snap, load_h2(path, "--runs"))))
        fig5_5(items, args.out)
    elif what in ("fig5_8", "fig5_9"):
        sweep = [load_h2(p, "--sweep", "sweep") for p in args.sweep]
        finals = None
        if what == "fig5_9":
            finals = [snapshot_with_h2(args.snapshots[0], ds) for ds in sweep]
        table = sweep_table(sweep, finals)
        (fig5_8 if what == "fig5_8" else fig5_9)(table, args.out)
    elif what == "h2_integration":
        h2_integration(args.out)


if __name__ == "__main__":
    sys.exit(main())
