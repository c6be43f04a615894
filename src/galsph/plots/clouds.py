"""The molecular cloud figures and table of thesis Sections 6.2.1-6.2.3 from `galsph clumps`
catalogues.

fig6_7          Fig 6.7: a 1.2 x 1.2 kpc section of the two-phase disk (CF1, 100 Myr): left, the
                100 K particles in dark blue with the particles of each clump in colours; right,
                the column density with H2 in red (as galsph.plots.ch5.draw_h2_map)
fig6_8          Fig 6.8: the same for the single-phase (50 K) run, all particles in dark blue
fig6_9          Fig 6.9: 0.75 mass_h2 against r_34 of the clumps in a quarter of the disk,
                two-phase crosses, single-phase circles, > 30 and 10-30 particles in different
                colours, the dashed line Sigma = 4 Msun pc^-2 (M = 4 pi r^2); the fit M ~ r^k
fig6_11         Fig 6.11: the clumps (> 30 particles) over the whole two-phase disk, arm and
                interarm in different colours
clumps_summary  results/tables/clumps_summary.csv: every cloud number the thesis quotes
                (Sections 5.4, 6.2.1-6.2.3) beside ours, with the number of clumps behind each
clumps_resolution  results/tables/clumps_resolution.csv: the catalogue numbers against the
                particle mass (the same run at several N), beside the thesis's 167 Msun
                particles (30 particles = 5000 Msun of hydrogen)
zoom_convergence  results/figures/zoom_convergence.png: the clouds of one section against
                particle mass, from its global run and zooms of it at several factors, with
                the particle mass from which each number has converged and the wall times

Each figure is written with the CSV of what it plots (same name, .csv) and `<name>_numbers.csv`
(figure, quantity, thesis, thesis_n, galsph, galsph_n, units, note). Positions are those of the
snapshot (the frame of the catalogue). A clump is "resolved" with more than `min_particles`
member particles (thesis: 30, a hydrogen mass of 5000 Msun); it lies in a region when its centre
(x_centre, y_centre) does. Bad input: one line on stderr, exit status 2, nothing written.

    python -m galsph.plots.clouds PRODUCT --help
"""
import math
import re
import sys
from pathlib import Path

import numpy as np
import pandas as pd

from ..errors import InputError
from .ch5 import draw_h2_map, load_h2, snapshot_with_h2
from .cloud_spectra import THESIS_SLOPES, region_fit
from .common import (checked_numbers, input_errors, read_input, read_snapshot, read_table,
                     pyplot as _plt, save_png as _save, write_csv as _write_csv, write_numbers)

T_SPLIT = 1000.0  # K: the cold (100 K) phase below, the warm (10^4 K) above (as plots.ch6)
SIGMA_THRESHOLD = 4.0  # Msun pc^-2: the finders' threshold (Section 6.2.2), the dashed line
MIN_PLOTTED = 10  # Fig 6.9 plots clumps of 10-30 and > 30 particles
MASS_FRACTION = 0.75  # Fig 6.9: 3/4 of the mass within r_34
THESIS_PARTICLE_MSUN = 5000.0 / 30.0  # "30 particles (... 5000 Msun)", Section 6.2.1
RESOLUTION_COLUMNS = ["run", "method", "time_myr", "n_disk_particles", "particle_msun",
                      "cut_msun", "thesis_particle_msun", "thesis_cut_msun", "n_clumps",
                      "n_10_to_cut", "n_above_cut", "largest_h2_msun", "largest_n_particles",
                      "total_h2_msun", "above_cut_h2_msun"]
SUMMARY_COLUMNS = ["quantity", "thesis", "thesis_n", "galsph", "galsph_n", "run", "method",
                   "time_myr", "particle_msun", "note"]


# --- loading ------------------------------------------------------------------------------------

# what the inputs must hold: a catalogue (--catalogue(s), --two-phase, --single, --lv) and a
# disk snapshot (--snapshot)
CATALOGUE_VARIABLES = ("mass_h2", "x_centre", "y_centre")
SNAPSHOT_VARIABLES = ("particle", "x", "y", "mass", "h")


def load_catalogue(path, flag="--catalogue"):
    """A `galsph clumps` catalogue; InputError (naming `flag`) unless it is one."""
    ds = read_input(flag, path, "clumps", CATALOGUE_VARIABLES,
                    expected="a galsph clumps catalogue")
    ds.attrs["path"] = str(path)
    return ds


def catalogue_run(ds):
    """The run of a catalogue: its `run` attribute, else the name of its folder."""
    run = str(ds.attrs.get("run", ""))
    return run or Path(ds.attrs.get("path", "")).parent.name


def load_frame(snapshot, h2=None, flag="--snapshot"):
    """The snapshot in id order as a dict (x, y, mass, h, temperature, ids, t, and the H2
    fraction f when an H2 dataset is given)."""
    if h2 is not None:
        return snapshot_with_h2(snapshot, h2, flag)
    snap = read_snapshot(flag, snapshot, SNAPSHOT_VARIABLES)
    if "particle" not in snap.dims:
        raise InputError(f"{flag}: {snapshot} is not a disk snapshot (no dimension `particle`)")
    snap = snap.sortby("particle")
    n = snap.sizes["particle"]
    return {"t": float(snap.attrs.get("time", np.nan)), "x": snap["x"].values,
            "y": snap["y"].values, "mass": snap["mass"].values, "h": snap["h"].values,
            "temperature": snap["temperature"].values if "temperature" in snap
            else np.zeros(n), "ids": snap["particle"].values, "n": n}


def _check_time(cat, frame):
    t = float(cat.attrs.get("time_myr", np.nan))
    if not np.isclose(t, frame["t"], atol=1e-6):
        raise InputError(f"{cat.attrs.get('path')}: catalogue at {t:g} Myr, snapshot at "
                         f"{frame['t']:g} Myr")


def members_of(cat, ids):
    """The clump label (0: none) of each particle id of `ids`, from the catalogue's
    member_clump."""
    if "member_clump" not in cat:
        raise InputError(f"{cat.attrs.get('path')}: has no member_clump")
    series = pd.Series(cat["member_clump"].values, index=cat["particle"].values)
    missing = ~np.isin(ids, series.index.values)
    if missing.all():
        raise InputError(f"{cat.attrs.get('path')}: none of its particles are the snapshot's")
    return series.reindex(ids, fill_value=0).values.astype(np.int64)


def clump_frame(cat):
    """The per-clump variables as a DataFrame (column `label`)."""
    names = [v for v in cat.data_vars if cat[v].dims == ("clump",)]
    frame = cat[names].to_dataframe().reset_index().rename(columns={"clump": "label"})
    return frame


def inside(frame, extent, x="x_centre", y="y_centre"):
    return ((frame[x] >= extent[0]) & (frame[x] < extent[1]) & (frame[y] >= extent[2])
            & (frame[y] < extent[3]))


def _check_extent(extent, flag="--extent"):
    e = [float(v) for v in extent]
    if len(e) != 4 or not all(math.isfinite(v) for v in e) or e[1] <= e[0] or e[3] <= e[2]:
        raise InputError(f"{flag} {' '.join(f'{v:g}' for v in e)}: needs finite XMIN < XMAX "
                         "and YMIN < YMAX")
    return tuple(e)


# --- mass against radius (Fig 6.9) --------------------------------------------------------------

def sigma_line(r_pc, sigma=SIGMA_THRESHOLD):
    """The mass (Msun) of a disk of radius r (pc) at surface density sigma (Msun pc^-2):
    M = sigma pi r^2 (the dashed line of Fig 6.9, sigma = 4)."""
    return sigma * math.pi * np.asarray(r_pc, dtype=float) ** 2


def fit_mass_radius(r_pc, mass):
    """Least-squares fit of log M = k log r + log A over the clumps with finite positive r and
    M. Returns {k, k_err, A, n, sigma}: sigma (Msun pc^-2) is the surface density implied at
    k = 2, the geometric mean of M / (pi r^2) (the thesis's "M ~ r^2 ... constant surface
    densities of ~8 Msun pc^-2")."""
    r = np.asarray(r_pc, dtype=float)
    m = np.asarray(mass, dtype=float)
    ok = np.isfinite(r) & np.isfinite(m) & (r > 0) & (m > 0)
    n = int(ok.sum())
    out = {"k": np.nan, "k_err": np.nan, "A": np.nan, "n": n, "sigma": np.nan}
    if n >= 1:
        out["sigma"] = float(np.exp(np.mean(np.log(m[ok] / (math.pi * r[ok] ** 2)))))
    if n >= 3 and np.ptp(np.log(r[ok])) > 0:
        lr, lm = np.log(r[ok]), np.log(m[ok])
        (k, c), cov = np.polyfit(lr, lm, 1, cov=True) if n > 3 else (np.polyfit(lr, lm, 1),
                                                                      np.full((2, 2), np.nan))
        out.update(k=float(k), k_err=float(np.sqrt(cov[0, 0])), A=float(np.exp(c)))
    return out


def fig6_9_table(cat, label, extent, min_particles=30):
    """The clumps of a catalogue plotted in Fig 6.9: centre in `extent`, at least 10 members;
    columns run, label, n_particles, resolved (> min_particles), mass_plotted (0.75 mass_h2),
    r_34_pc, mass_h2."""
    c = clump_frame(cat)
    c = c[inside(c, extent) & (c["n_particles"] >= MIN_PLOTTED)]
    return pd.DataFrame({"run": label, "label": c["label"].values,
                         "n_particles": c["n_particles"].values,
                         "resolved": (c["n_particles"] > min_particles).values,
                         "mass_plotted": MASS_FRACTION * c["mass_h2"].values,
                         "r_34_pc": c["r_34_pc"].values, "mass_h2": c["mass_h2"].values})


def fig6_9(two_phase, single, out, extent=(-10.0, 0.0, -10.0, 0.0), min_particles=30):
    """Fig 6.9: 0.75 M_H2 against r_34 of the clumps of both runs in the quarter `extent`."""
    extent = _check_extent(extent)
    tables = [fig6_9_table(two_phase, "two-phase", extent, min_particles),
              fig6_9_table(single, "single-phase", extent, min_particles)]
    table = pd.concat(tables, ignore_index=True)
    plt = _plt()
    fig, ax = plt.subplots(figsize=(6.4, 5.4), layout="constrained")
    styles = {("two-phase", True): ("x", "red", f"two-phase, > {min_particles} particles"),
              ("two-phase", False): ("x", "green", f"two-phase, 10-{min_particles} particles"),
              ("single-phase", True): ("o", "darkblue",
                                       f"single-phase, > {min_particles} particles"),
              ("single-phase", False): ("o", "cyan", f"single-phase, 10-{min_particles} "
                                        "particles")}
    for (run, resolved), (marker, colour, text) in styles.items():
        sel = table[(table["run"] == run) & (table["resolved"] == resolved)]
        if len(sel):
            paint = {"color": colour} if marker == "x" else {"facecolors": "none",
                                                             "edgecolors": colour}
            ax.scatter(sel["r_34_pc"], sel["mass_plotted"], marker=marker, s=18,
                       linewidths=0.8, label=f"{text} ({len(sel)})", **paint)
    good = table[(table["r_34_pc"] > 0) & (table["mass_plotted"] > 0)]
    r_lo = max(float(good["r_34_pc"].min()) / 2, 1.0) if len(good) else 5.0
    r_hi = float(good["r_34_pc"].max()) * 2 if len(good) else 500.0
    r = np.geomspace(r_lo, r_hi, 50)
    ax.plot(r, sigma_line(r), "k--", lw=1, label=rf"$\Sigma$ = {SIGMA_THRESHOLD:g} "
            r"M$_\odot$ pc$^{-2}$")
    rows = []
    fits = {}
    for run in ("two-phase", "single-phase", "both"):
        sel = table[table["resolved"] & ((table["run"] == run) if run != "both" else True)]
        fits[run] = fit_mass_radius(sel["r_34_pc"], sel["mass_plotted"])
    if np.isfinite(fits["both"]["k"]):
        f = fits["both"]
        ax.plot(r, f["A"] * r ** f["k"], ":", color="grey", lw=1,
                label=rf"fit M $\propto$ r$^{{{f['k']:.2f}}}$")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("r$_{3/4}$ [pc]")
    ax.set_ylabel(r"3/4 M$_{H_2}$ [M$_\odot$]")
    ax.legend(fontsize=7, loc="upper left")
    ax.set_title(f"CF1 clumps, {extent[0]:g} < x < {extent[1]:g}, {extent[2]:g} < y < "
                 f"{extent[3]:g} kpc", fontsize=9)
    for run, cat, thesis_total in (("two-phase", two_phase, 1.4e7),
                                   ("single-phase", single, 5.7e6)):
        sel = table[table["run"] == run]
        res = sel[sel["resolved"]]
        t = float(cat.attrs.get("time_myr", np.nan))
        rows += [
            ("6.9", f"{run}: clumps in the quarter, > {min_particles} particles", "", "",
             len(res), len(res), "1", f"t = {t:g} Myr"),
            ("6.9", f"{run}: clumps in the quarter, 10-{min_particles} particles", "", "",
             len(sel) - len(res), len(sel) - len(res), "1", ""),
            ("6.9", f"{run}: total H2 mass of the plotted clumps", thesis_total, "",
             float(sel["mass_h2"].sum()), len(sel), "Msun", "full (not 3/4) clump masses"),
            ("6.9", f"{run}: fit M ~ r^k, exponent k (> {min_particles} particles)", 2.0, "",
             fits[run]["k"], fits[run]["n"], "1", f"+- {fits[run]['k_err']:.2g}"),
            ("6.9", f"{run}: surface density 3/4 M / (pi r_34^2) (geometric mean)", 8.0, "",
             fits[run]["sigma"], fits[run]["n"], "Msun pc-2", "the thesis's ~8 from M ~ r^2"),
        ]
    n_two = int(table[(table["run"] == "two-phase")].shape[0])
    n_one = int(table[(table["run"] == "single-phase")].shape[0])
    rows += [
        ("6.9", "both: fit M ~ r^k, exponent k", 2.0, "", fits["both"]["k"], fits["both"]["n"],
         "1", f"+- {fits['both']['k_err']:.2g}"),
        ("6.9", "both: implied surface density", 8.0, "", fits["both"]["sigma"],
         fits["both"]["n"], "Msun pc-2", ""),
        ("6.9", "single-phase / two-phase clumps in the quarter", "< 1/3", "",
         n_one / n_two if n_two else np.nan, n_one + n_two, "1", "clumps of >= 10 particles"),
    ]
    description = (
        "Reproduces thesis Fig 6.9: 3/4 of the H2 mass against the radius holding 3/4 of it "
        f"(r_34) of the CF1 clumps with centres in {extent[0]:g} < x < {extent[1]:g}, "
        f"{extent[2]:g} < y < {extent[3]:g} kpc, two-phase (crosses) and single-phase "
        f"(circles), > {min_particles} and 10-{min_particles} particles; dashed: Sigma = 4 "
        "Msun pc^-2 (M = 4 pi r^2); dotted: the least-squares fit M ~ r^k of the resolved "
        f"clumps. Runs: {catalogue_run(two_phase)}, {catalogue_run(single)} "
        f"({_fmt_n(two_phase)}, {_fmt_n(single)} particles; thesis 6e6, 4e6).")
    _save(fig, out, "thesis Fig 6.9", description)
    _write_csv(table, Path(out).with_suffix(".csv"))
    write_numbers(rows, out)
    return table, fits


def _fmt_n(cat):
    n = int(cat.attrs.get("n_particles", 0))
    return f"{n:.0e}".replace("e+0", "e") if n else "?"


# --- sections and the disk (Figs 6.7, 6.8, 6.11) ------------------------------------------------

def _cold(frame, two_phase):
    if not two_phase:
        return np.ones(frame["n"], dtype=bool)
    return frame["temperature"] < T_SPLIT


def section_figure(cat, frame, out, extent, min_particles=30, two_phase=True, figure="6.7"):
    """Figs 6.7 / 6.8: the particles of a section with the resolved clumps' members in
    colours (left) and the column density with H2 in red (right)."""
    extent = _check_extent(extent)
    _check_time(cat, frame)
    member = members_of(cat, frame["ids"])
    clumps = clump_frame(cat)
    resolved = clumps[clumps["n_particles"] > min_particles]
    x, y = frame["x"], frame["y"]
    box = (x >= extent[0]) & (x < extent[1]) & (y >= extent[2]) & (y < extent[3])
    cold = _cold(frame, two_phase)
    shown_labels = np.intersect1d(np.unique(member[box]), resolved["label"].values)
    in_section = resolved[inside(resolved, extent)]
    plt = _plt()
    fig, axes = plt.subplots(1, 2, figsize=(11, 5.4), layout="constrained")
    ax = axes[0]
    base = box & cold
    ax.scatter(x[base], y[base], s=0.6, color="navy", linewidths=0, rasterized=True)
    cmap = plt.get_cmap("tab20")
    for k, lab in enumerate(shown_labels):
        sel = box & (member == lab)
        ax.scatter(x[sel], y[sel], s=2.0, color=cmap((k * 7) % 20), linewidths=0)
    ax.set_xlim(extent[0], extent[1])
    ax.set_ylim(extent[2], extent[3])
    ax.set_aspect("equal")
    ax.set_xlabel("x [kpc]")
    ax.set_ylabel("y [kpc]")
    what = "100 K particles" if two_phase else "all particles"
    ax.set_title(f"{what}; {len(shown_labels)} CF1 clumps > {min_particles} particles", fontsize=9)
    sig, sig2 = draw_h2_map(axes[1], frame, extent, cells=240,
                            title=f"column density, H2 in red, {frame['t']:g} Myr")
    table = in_section[["label", "n_particles", "mass_h2", "mass_gas", "r_34_pc", "r_eff_pc",
                        "x_centre", "y_centre", "arm", "alpha_virial"]].copy()
    table.insert(0, "run", catalogue_run(cat))
    n_arm = int(in_section["arm"].astype(bool).sum())
    run_kind = "two-phase" if two_phase else "single-phase"
    rows = [
        (figure, f"{run_kind}: clumps > {min_particles} particles in the section",
         88 if two_phase else 23, "", len(in_section), len(in_section), "1",
         "clumps whose centre lies in the section"),
        (figure, f"{run_kind}: interarm clumps in the section", "several" if two_phase else 0,
         "", len(in_section) - n_arm, len(in_section), "1", "arm flag of the catalogue"),
        (figure, f"{run_kind}: largest H2 column in the section", "5e-3 - 1e-2 (arm clouds)",
         "", float(sig2.max()), int(sig2.size), "g cm-2", "Section 6.2.3"),
        (figure, f"{run_kind}: particle mass in the section", round(THESIS_PARTICLE_MSUN, 1),
         "", float(cat.attrs.get("particle_mass_msun", np.nan)), int(box.sum()), "Msun",
         "median; the thesis's: 5000 Msun / 30 particles (Section 6.2.1)"),
    ]
    description = (
        f"Reproduces thesis Fig {figure}: CF1 clumps of a 1.2 x 1.2 kpc section ("
        f"{extent[0]:g} < x < {extent[1]:g}, {extent[2]:g} < y < {extent[3]:g} kpc, snapshot "
        f"frame; the thesis does not say which) of the {run_kind} run "
        f"{catalogue_run(cat)} at {frame['t']:g} Myr: left, the {what} in dark blue and the "
        f"members of each clump of > {min_particles} particles in colours; right, the column "
        f"density (grey) with H2 in red (galsph.plots.ch5.draw_h2_map). {_fmt_n(cat)} "
        f"particles, of {float(cat.attrs.get('particle_mass_msun', np.nan)):.3g} Msun in the "
        f"section (thesis: 6e6 two-phase, 4e6 at 50 K, {THESIS_PARTICLE_MSUN:.0f} Msun).")
    _save(fig, out, f"thesis Fig {figure}", description)
    _write_csv(table, Path(out).with_suffix(".csv"))
    write_numbers(rows, out)
    return table


def fig6_7(cat, frame, out, extent, min_particles=30):
    return section_figure(cat, frame, out, extent, min_particles, True, "6.7")


def fig6_8(cat, frame, out, extent, min_particles=30):
    return section_figure(cat, frame, out, extent, min_particles, False, "6.8")


def arm_numbers(clumps, min_particles=30, massive=1e4):
    """Counts of the resolved clumps in arm and interarm, their ratio and the fraction above
    `massive` Msun of H2 in each."""
    res = clumps[clumps["n_particles"] > min_particles]
    arm = res["arm"].astype(bool).values
    m = res["mass_h2"].values
    n_arm, n_inter = int(arm.sum()), int((~arm).sum())
    return {"n": len(res), "n_arm": n_arm, "n_interarm": n_inter,
            "ratio": n_inter / n_arm if n_arm else np.nan,
            "massive_arm": float((m[arm] > massive).mean()) if n_arm else np.nan,
            "massive_interarm": float((m[~arm] > massive).mean()) if n_inter else np.nan,
            "max_interarm": float(m[~arm].max()) if n_inter else np.nan}


def fig6_11(cat, frame, out, min_particles=30):
    """Fig 6.11: the resolved clumps over the whole disk, arm and interarm."""
    _check_time(cat, frame)
    clumps = clump_frame(cat)
    res = clumps[clumps["n_particles"] > min_particles]
    cold = _cold(frame, bool((frame["temperature"] >= T_SPLIT).any()
                             and (frame["temperature"] < T_SPLIT).any()))
    every = max(1, int(cold.sum()) // 60000)
    x, y = frame["x"][cold][::every], frame["y"][cold][::every]
    plt = _plt()
    fig, ax = plt.subplots(figsize=(6.6, 6.4), layout="constrained")
    ax.scatter(x, y, s=0.2, color="0.75", linewidths=0, rasterized=True)
    arm = res["arm"].astype(bool).values
    size = 4 + 30 * np.sqrt(res["mass_h2"].values / max(float(res["mass_h2"].max()), 1.0)) \
        if len(res) else []
    for sel, colour, text in ((arm, "red", "arm"), (~arm, "blue", "interarm")):
        ax.scatter(res["x_centre"].values[sel], res["y_centre"].values[sel],
                   s=np.asarray(size)[sel] if len(res) else 4, color=colour, linewidths=0,
                   label=f"{text} ({int(sel.sum())})")
    ax.set_xlim(-10, 10)
    ax.set_ylim(-10, 10)
    ax.set_aspect("equal")
    ax.set_xlabel("x [kpc]")
    ax.set_ylabel("y [kpc]")
    ax.legend(fontsize=8, loc="upper right")
    ax.set_title(f"CF1 clumps > {min_particles} particles, {frame['t']:g} Myr", fontsize=9)
    a = arm_numbers(clumps, min_particles)
    table = res[["label", "n_particles", "mass_h2", "x_centre", "y_centre", "arm"]].copy()
    table.insert(0, "run", catalogue_run(cat))
    rows = [
        ("6.11", f"clumps > {min_particles} particles over the disk", "", "", a["n"], a["n"],
         "1", ""),
        ("6.11", "interarm : arm clouds", 1 / 7, "", a["ratio"], a["n"], "1",
         f"{a['n_interarm']} interarm / {a['n_arm']} arm"),
        ("6.11", "fraction of interarm clouds > 1e4 Msun", 0.03, "", a["massive_interarm"],
         a["n_interarm"], "1", ""),
        ("6.11", "fraction of arm clouds > 1e4 Msun", 0.06, "", a["massive_arm"], a["n_arm"],
         "1", ""),
        ("6.11", "largest interarm cloud (the interarm spectrum's cut-off)", 3e4, "",
         a["max_interarm"], a["n_interarm"], "Msun", ""),
    ]
    description = (
        "Reproduces thesis Fig 6.11: the CF1 clumps of more than "
        f"{min_particles} particles over the whole disk of the two-phase run "
        f"{catalogue_run(cat)} at {frame['t']:g} Myr, at their centres (size ~ sqrt of the H2 "
        "mass), red in a spiral arm, blue interarm (the catalogue's arm flag), over the cold "
        f"particles in grey. {_fmt_n(cat)} particles (thesis 6e6).")
    _save(fig, out, "thesis Fig 6.11", description)
    _write_csv(table, Path(out).with_suffix(".csv"))
    write_numbers(rows, out)
    return table


# --- one section's clouds against particle mass (zoom convergence) ------------------------------

# the thesis's CF1 clouds of > 30 particles in the 1.2 kpc sections of Figs 6.7 / 6.8 (167 Msun
# per particle)
THESIS_SECTION_CLOUDS = {"two-phase": 88, "single-phase": 23}
# A quantity has converged from the particle mass where it stops changing between successive
# refinements: a cloud count within its Poisson error, a fraction within its binomial error, the
# slope within its fit errors (added in quadrature), a mass (the largest cloud, the H2 in
# clouds: no statistical error) within MASS_RTOL, the scatter of the two masses between the
# K = 15, 27 and 64 zooms of the 50 K section (benchmarks/2026-12-18-zoom).
MASS_RTOL = 0.15
ZOOM_REPORT_COLUMNS = ("factor", "coarse_mass_fraction", "wall_s", "global_wall_s")
CONVERGENCE_COLUMNS = ["factor", "particle_mass_msun", "n_particles", "clouds_over_cut",
                       "cut_msun", "largest_cloud_h2_msun", "h2_in_clouds_msun",
                       "bound_fraction", "spectrum_slope", "spectrum_slope_error",
                       "coarse_mass_fraction", "zoom_wall_s", "global_wall_s",
                       "global_wall_s_extrapolated", "run"]
# column: (its agreement rule of `_agree`: poisson, mass, binomial or an error column; units)
CONVERGED_QUANTITIES = {"clouds_over_cut": ("poisson", "1"),
                        "largest_cloud_h2_msun": ("mass", "Msun"),
                        "h2_in_clouds_msun": ("mass", "Msun"),
                        "bound_fraction": ("binomial", "1"),
                        "spectrum_slope": ("spectrum_slope_error", "1")}


def section_clouds(cat, extent, min_particles=30):
    """The CF1 clouds of more than `min_particles` particles whose centre lies in `extent`:
    their number, the largest H2 mass, the H2 in them (Msun), the bound fraction (alpha_G < 1,
    eq 6.1) and the slope of their H2 mass spectrum (`cloud_spectra.region_fit`)."""
    f = clump_frame(cat)
    res = f[(f["n_particles"] > min_particles) & inside(f, extent)]
    alpha = res["alpha_virial"].to_numpy(float)
    ok = np.isfinite(alpha)
    fit = region_fit(res["mass_h2"].to_numpy(float))
    return {"clouds_over_cut": len(res),
            "largest_cloud_h2_msun": float(res["mass_h2"].max()) if len(res) else 0.0,
            "h2_in_clouds_msun": float(res["mass_h2"].sum()),
            "bound_fraction": float((alpha[ok] < 1).mean()) if ok.any() else np.nan,
            "n_bound_sample": int(ok.sum()),
            "spectrum_slope": fit["alpha"], "spectrum_slope_error": fit["alpha_error"]}


def _agree(rule, a, b):
    """Whether two successive values of a quantity agree (CONVERGED_QUANTITIES' rule)."""
    va, vb = a[rule[0]], b[rule[0]]
    if not (np.isfinite(va) and np.isfinite(vb)):
        return False
    how = rule[1]
    if how in ("poisson", "mass") and not (va > 0 and vb > 0):
        return False  # no clouds at one of the two masses: nothing to converge
    if how == "poisson":
        return abs(vb - va) <= math.sqrt(va + vb)
    if how == "mass":
        return abs(vb - va) <= MASS_RTOL * max(va, vb)
    if how == "binomial":
        var = sum(p * (1 - p) / max(n, 1) for p, n in ((va, a["n_bound_sample"]),
                                                        (vb, b["n_bound_sample"])))
        return abs(vb - va) <= math.sqrt(max(var, 0.0))
    return abs(vb - va) <= math.hypot(a[how], b[how])


def converged_from(rows, column):
    """The particle mass (Msun) from which `column` agrees between every successive pair of
    `rows` (ordered by decreasing particle mass) down to the lightest; NaN when the last pair
    disagrees (not converged at the lightest particles)."""
    rule = (column, CONVERGED_QUANTITIES[column][0])
    mass = np.nan
    for a, b in zip(rows[-2::-1], rows[:0:-1]):  # from the lightest pair upwards
        if not _agree(rule, a, b):
            break
        mass = a["particle_mass_msun"]
    return mass


def zoom_convergence_table(global_cat, zooms, extent, min_particles=30, cost_exponent=1.46):
    """One row per particle mass (CONVERGENCE_COLUMNS, heaviest first): the global run's
    catalogue `global_cat` (K = 1) and each zoom's (`zooms`: (catalogue, zoom report row)
    pairs) over the same section `extent`.  A global run at a zoom's particle mass is costed
    as the global run over the zoom's interval times K**cost_exponent (the engine's cost
    against N per simulated Myr)."""
    rows = []
    for cat, report in [(global_cat, None), *zooms]:
        k = 1 if report is None else int(report["factor"])
        m = float(cat.attrs.get("particle_mass_msun", np.nan))
        row = {"factor": k, "particle_mass_msun": m, "cut_msun": min_particles * m,
               "n_particles": int(cat.attrs.get("n_particles", 0)), "run": catalogue_run(cat),
               **section_clouds(cat, extent, min_particles)}
        if report is None:
            row.update(coarse_mass_fraction=np.nan, zoom_wall_s=np.nan, global_wall_s=np.nan)
        else:
            row.update(coarse_mass_fraction=float(report["coarse_mass_fraction"]),
                       zoom_wall_s=float(report["wall_s"]),
                       global_wall_s=float(report["global_wall_s"]))
        rows.append(row)
    rows.sort(key=lambda r: -r["particle_mass_msun"])
    walls = [r["global_wall_s"] for r in rows if np.isfinite(r["global_wall_s"])]
    for r in rows:
        r["global_wall_s_extrapolated"] = (walls[0] * r["factor"] ** cost_exponent
                                           if walls else np.nan)
    return rows


def zoom_convergence(global_cat, zooms, out, extent, min_particles=30, cost_exponent=1.46,
                     phase="single-phase"):
    """results/figures/zoom_convergence.png (+ .csv, _numbers.csv): the clouds of one section
    (count above `min_particles` particles, the largest, the H2 in them, the bound fraction,
    the spectrum slope) and the wall time against particle mass, from the global run (K = 1)
    and its zooms of that section; the thesis's values at its 167 Msun beside them, and the
    particle mass from which each quantity has converged (`converged_from`)."""
    extent = _check_extent(extent)
    if phase not in THESIS_SECTION_CLOUDS:
        raise InputError(f"--phase {phase}: choose from {', '.join(THESIS_SECTION_CLOUDS)}")
    if not zooms:
        raise InputError("--zooms: give at least one zoom catalogue")
    rows = zoom_convergence_table(global_cat, zooms, extent, min_particles, cost_exponent)
    if len({r["factor"] for r in rows}) < len(rows):
        raise InputError("--zooms: two catalogues of the same factor")
    table = pd.DataFrame(rows)[CONVERGENCE_COLUMNS]
    m = table["particle_mass_msun"].to_numpy(float)
    plt = _plt()
    fig, axes = plt.subplots(1, 5, figsize=(17, 3.6), layout="constrained", sharex=True)
    thesis_n = THESIS_SECTION_CLOUDS[phase]
    axes[0].plot(m, table["clouds_over_cut"], "o-", label="ours")
    axes[0].plot([THESIS_PARTICLE_MSUN], [thesis_n], "r*", ms=10, label="thesis")
    axes[0].set(ylabel=f"CF1 clouds > {min_particles} particles")
    some = table["clouds_over_cut"].to_numpy() > 0  # no clouds: nothing on the log axis
    axes[1].plot(m[some], table["largest_cloud_h2_msun"][some], "o-", label="largest cloud")
    axes[1].plot(m[some], table["h2_in_clouds_msun"][some], "s--", label="H2 in the clouds")
    axes[1].set(ylabel=r"H$_2$ mass [M$_\odot$]", yscale="log")
    axes[2].plot(m, table["bound_fraction"], "o-")
    axes[2].set(ylabel=r"bound fraction ($\alpha_G$ < 1)", ylim=(0, 1))
    axes[3].errorbar(m, table["spectrum_slope"], yerr=table["spectrum_slope_error"], fmt="o-",
                     label="ours")
    thesis_slope = THESIS_SLOPES[("cf1", phase, 100.0, "all")]
    axes[3].axhline(thesis_slope, color="r", ls=":",
                    label=f"thesis, whole disk ({thesis_slope:g})")
    axes[3].set(ylabel=r"spectrum slope $\alpha$ (dN/dM $\propto$ M$^{-\alpha}$)")
    axes[4].plot(m, table["zoom_wall_s"], "o-", label="zoom")
    axes[4].plot(m, table["global_wall_s_extrapolated"], "s--",
                 label=f"global run (N$^{{{cost_exponent:g}}}$)")
    axes[4].set(ylabel="wall time over the zoom [s]", yscale="log")
    axes[0].set(xscale="log", xlim=(1.5 * m.max(), m.min() / 1.5))  # shared, lighter right
    for ax in axes:
        ax.set(xlabel=r"particle mass [M$_\odot$]")
        ax.axvline(THESIS_PARTICLE_MSUN, color="r", lw=0.8, alpha=0.5)
        if ax.get_legend_handles_labels()[0]:
            ax.legend(fontsize=7)
    t = float(global_cat.attrs.get("time_myr", np.nan))
    fig.suptitle(f"The CF1 clouds of the {phase} section ({extent[0]:g} < x < {extent[1]:g}, "
                 f"{extent[2]:g} < y < {extent[3]:g} kpc, {t:g} Myr) against particle mass; "
                 f"red: the thesis's {THESIS_PARTICLE_MSUN:.0f} Msun", fontsize=9)
    numbers = []
    near = int(np.argmin(np.abs(np.log(m / THESIS_PARTICLE_MSUN))))
    numbers.append(("zoom convergence", f"{phase}: clouds > {min_particles} particles in the "
                    "section at the particle mass nearest the thesis's", thesis_n, "",
                    int(table["clouds_over_cut"].iloc[near]), int(m[near] + 0.5), "1",
                    f"at {m[near]:.0f} Msun per particle (K = {table['factor'].iloc[near]})"))
    for column, (rule, units) in CONVERGED_QUANTITIES.items():
        mass = converged_from(rows, column)
        numbers.append(("zoom convergence", f"{column}: converged from particle mass", "", "",
                        mass, len(rows), "Msun", f"rule: {rule} (NaN: not converged at "
                        f"{m[-1]:.3g} Msun); value at the lightest: "
                        f"{table[column].iloc[-1]:.4g}{'' if units == '1' else ' ' + units}"))
    description = (
        f"The clouds of one section against particle mass: the {phase} run "
        f"{rows[0]['run']} (K = 1) and its zooms (K = "
        f"{', '.join(str(k) for k in table['factor'].iloc[1:])}) of the section, CF1 clouds "
        f"of > {min_particles} particles with their centre in it; the wall time of each zoom "
        "beside a global run at its particle mass (the global run over the same interval "
        f"times K^{cost_exponent:g}). Issue 14's convergence study; the thesis could not show "
        "one.")
    _save(fig, out, "zoom convergence", description)
    _write_csv(table, Path(out).with_suffix(".csv"))
    write_numbers(numbers, out)
    return table


# --- the summary table --------------------------------------------------------------------------

_PATH_RE = re.compile(r"(?P<run>[^/\\]+)[/\\](?P<method>cf1|cf2|lv)_t(?P<time>[0-9.]+)\.nc$")


def _first(frame, names):
    for n in names:
        if n in frame.columns:
            return n
    return None


def read_spectra(path):
    """The slopes table of `python -m galsph.plots.cloud_spectra slopes` as a DataFrame with
    columns run, method, time_myr, subset, alpha, n (what it can find: a `catalogue` path
    column gives run, method and time; a subset column named subset/region/selection/sample,
    else every row is "all")."""
    if path is None:
        return None
    t = read_table("--spectra", path)
    out = pd.DataFrame(index=t.index)
    cat = _first(t, ["catalogue", "catalog", "path", "file"])
    parsed = t[cat].astype(str).str.extract(_PATH_RE) if cat else None
    for key, names in (("run", ["run"]), ("method", ["method"]),
                       ("time_myr", ["time_myr", "time", "t_myr"])):
        col = _first(t, names)
        if col is not None:
            out[key] = t[col]
        elif parsed is not None:
            out[key] = parsed[key if key != "time_myr" else "time"]
        else:
            raise InputError(f"--spectra {path}: no column {names[0]!r} (nor a catalogue path)")
    out["time_myr"] = pd.to_numeric(out["time_myr"], errors="coerce")
    out["method"] = out["method"].astype(str).str.lower()
    sub = _first(t, ["subset", "region", "selection", "sample"])
    out["subset"] = t[sub].astype(str).str.lower() if sub else "all"
    alpha = _first(t, ["alpha", "slope", "alpha_fit", "index"])
    if alpha is None:
        raise InputError(f"--spectra {path}: no slope column (alpha or slope)")
    out["alpha"] = pd.to_numeric(t[alpha], errors="coerce")
    n = _first(t, ["n_fit", "n", "n_used", "n_clumps"])
    out["n"] = pd.to_numeric(t[n], errors="coerce") if n else np.nan
    out["note"] = t["note"].fillna("").astype(str) if "note" in t else ""
    return out


def _slope(spectra, run, method, time, subset="all"):
    if spectra is None:
        return np.nan, np.nan, "no --spectra given"
    s = spectra[(spectra["run"].astype(str) == str(run)) & (spectra["method"] == method)
                & np.isclose(spectra["time_myr"], float(time))]
    names = {"all": ("all", "total", "whole", "disk", "nan"), "arm": ("arm", "arms"),
             "interarm": ("interarm", "inter-arm", "inter")}[subset]
    s = s[s["subset"].isin(names)]
    if s.empty:
        return np.nan, np.nan, f"not in the spectra table ({subset})"
    note = str(s["note"].iloc[0]).strip()
    return (float(s["alpha"].iloc[0]), s["n"].iloc[0],
            "from the spectra table" + (f" ({note})" if note else ""))


def _find(cats, run, method, time):
    for c in cats:
        if (catalogue_run(c) == run and c.attrs.get("method") == method
                and np.isclose(float(c.attrs.get("time_myr", np.nan)), float(time))):
            return c
    return None


def clumps_summary(catalogues, out, spectra=None, lv=None, two_phase_run="two-phase",
                   single_run="T50", time=100.0, late_time=200.0,
                   section=(-7.8, -6.6, -2.9, -1.7), quarter=(-10.0, 0.0, -10.0, 0.0),
                   min_particles=30, section_runs=None):
    """results/tables/clumps_summary.csv: every cloud number of Sections 5.4 and 6.2 beside
    ours (columns SUMMARY_COLUMNS), each with the particle mass of the run it comes from.
    `catalogues`: loaded catalogues; `spectra`: the slopes table (read_spectra) or None (the
    slope rows NaN, with a note); `lv`: the l-v catalogue or None; `section_runs`: the runs
    of the section figures ({"two-phase": run, "single-phase": run}, e.g. zooms at the
    thesis's particle mass; default the global runs), whose clouds give the section rows."""
    section, quarter = _check_extent(section, "--section"), _check_extent(quarter, "--quarter")
    section_runs = {"two-phase": two_phase_run, "single-phase": single_run,
                    **{k: v for k, v in (section_runs or {}).items() if v}}
    particle_msun = {catalogue_run(c): float(c.attrs.get("particle_mass_msun", np.nan))
                     for c in catalogues}
    rows = []

    def row(quantity, thesis, galsph, n, run, method, t, note="", thesis_n=""):
        rows.append({"quantity": quantity, "thesis": thesis, "thesis_n": thesis_n,
                     "galsph": galsph, "galsph_n": n, "run": run, "method": method,
                     "time_myr": t, "particle_msun": particle_msun.get(run, np.nan),
                     "note": note})

    def missing(quantity, thesis, run, method, t, thesis_n=""):
        row(quantity, thesis, np.nan, 0, run, method, t, "no such catalogue", thesis_n)

    for run, kind, n_thesis in ((section_runs["two-phase"], "two-phase", 88),
                                (section_runs["single-phase"], "single-phase", 23)):
        c = _find(catalogues, run, "cf1", time)
        q = f"{kind}: clumps > {min_particles} particles in the 1.2 kpc section (Figs 6.7-6.8)"
        if c is None:
            missing(q, n_thesis, run, "cf1", time)
            continue
        f = clump_frame(c)
        res = f[(f["n_particles"] > min_particles) & inside(f, section)]
        row(q, n_thesis, len(res), len(res), run, "cf1", time, "centre in the section")
        row(f"{kind}: interarm clumps in the section", "several" if kind == "two-phase" else 0,
            int((~res["arm"].astype(bool)).sum()), len(res), run, "cf1", time)

    for run, kind, t, m_thesis in ((two_phase_run, "two-phase", time, 3e5),
                                   (single_run, "single-phase", time, 3e5),
                                   (two_phase_run, "two-phase", late_time, 6e5)):
        c = _find(catalogues, run, "cf1", t)
        q = f"{kind}: most massive clump (H2)"
        if c is None:
            missing(q, m_thesis, run, "cf1", t)
            continue
        f = clump_frame(c)
        if f.empty:
            row(q, m_thesis, np.nan, 0, run, "cf1", t, "no clumps")
            continue
        big = f.loc[f["mass_h2"].idxmax()]
        row(q, m_thesis, float(big["mass_h2"]), len(f), run, "cf1", t, "whole disk")
        if t == time:
            row(f"{kind}: r_34 of the most massive clump", 150.0, float(big["r_34_pc"]), 1,
                run, "cf1", t, "pc")

    for run, kind, thesis_total in ((two_phase_run, "two-phase", 1.4e7),
                                    (single_run, "single-phase", 5.7e6)):
        c = _find(catalogues, run, "cf1", time)
        q = f"{kind}: total H2 mass of the clumps (>= 10 particles) in the quarter (Fig 6.9)"
        if c is None:
            missing(q, thesis_total, run, "cf1", time)
            continue
        f = fig6_9_table(c, kind, quarter, min_particles)
        row(q, thesis_total, float(f["mass_h2"].sum()), len(f), run, "cf1", time, "Msun")

    c_two, c_one = (_find(catalogues, two_phase_run, "cf1", time),
                    _find(catalogues, single_run, "cf1", time))
    if c_two is not None and c_one is not None:
        n2 = len(fig6_9_table(c_two, "", quarter, min_particles))
        n1 = len(fig6_9_table(c_one, "", quarter, min_particles))
        row("single-phase / two-phase number of clumps in the quarter", "< 1/3",
            n1 / n2 if n2 else np.nan, n1 + n2, f"{single_run}/{two_phase_run}", "cf1", time)

    for c in catalogues:
        run, method = catalogue_run(c), c.attrs.get("method")
        t = float(c.attrs.get("time_myr", np.nan))
        f = clump_frame(c)
        res = f[f["n_particles"] > min_particles]
        if method == "cf1":
            sel = fig6_9_table(c, "", quarter, min_particles)
            sel = sel[sel["resolved"]]
            fit = fit_mass_radius(sel["r_34_pc"], sel["mass_plotted"])
            radius = "r_34"
        else:
            sel = res[inside(res, quarter)]
            fit = fit_mass_radius(sel["r_eff_pc"], MASS_FRACTION * sel["mass_h2"])
            radius = "r_eff"
        extent = [float(v) for v in np.ravel(c.attrs.get("extent", quarter))]
        where = ("the quarter" if not (len(extent) == 4 and quarter[0] <= extent[0]
                                       and extent[1] <= quarter[1] and quarter[2] <= extent[2]
                                       and extent[3] <= quarter[3])
                 else "the catalogue's extent ({:g} < x < {:g}, {:g} < y < {:g} kpc, within "
                      "the quarter)".format(*extent))
        row("M ~ r^k: exponent k", 2.0, fit["k"], fit["n"], run, method, t,
            f"3/4 M_H2 against {radius}, clumps > {min_particles} particles in {where}")
        row("implied surface density 3/4 M / (pi r^2)", 8.0, fit["sigma"], fit["n"], run,
            method, t, f"Msun pc-2, geometric mean, {radius}")
        alpha = res["alpha_virial"].values
        ok = np.isfinite(alpha)
        row("fraction of clumps unbound (alpha_G > 1)", "most", float((alpha[ok] > 1).mean())
            if ok.any() else np.nan, int(ok.sum()), run, method, t,
            f"clumps > {min_particles} particles")
        top = res.nlargest(10, "mass_h2")
        row("median alpha_G of the 10 most massive clumps", "< 10",
            float(np.nanmedian(top["alpha_virial"])) if len(top) else np.nan, len(top), run,
            method, t, "the thesis: the massive clumps are more bound")
        well = f[f["n_particles"] > 100]
        row("median velocity dispersion, clumps > 100 particles", "a few",
            float(np.nanmedian(well["sigma_kms"])) if len(well) else np.nan, len(well), run,
            method, t, "km s-1, 1D")
        if method == "cf2":
            row("largest CF2 clump (the truncation of the CF2 masses)", 1.5e5,
                float(f["mass_h2"].max()) if len(f) else np.nan, len(f), run, method, t,
                "Msun")
        if method == "cf1" and run == two_phase_run and np.isclose(t, time):
            a = arm_numbers(f, min_particles)
            row("interarm : arm clouds (Fig 6.11)", 1 / 7, a["ratio"], a["n"], run, method, t,
                f"{a['n_interarm']} interarm / {a['n_arm']} arm")
            row("fraction of interarm clouds > 1e4 Msun", 0.03, a["massive_interarm"],
                a["n_interarm"], run, method, t)
            row("fraction of arm clouds > 1e4 Msun", 0.06, a["massive_arm"], a["n_arm"], run,
                method, t)
            row("largest interarm cloud", 3e4, a["max_interarm"], a["n_interarm"], run,
                method, t, "Msun (the thesis's interarm cut-off)")

    slopes = [("mass spectrum slope alpha (Fig 6.10)", 2.35, two_phase_run, "cf1", time, "all"),
              ("mass spectrum slope alpha (Fig 6.10)", 1.6, single_run, "cf1", time, "all"),
              ("mass spectrum slope alpha", 3.3, two_phase_run, "cf2", time, "all"),
              ("mass spectrum slope alpha", 2.6, single_run, "cf2", time, "all"),
              ("mass spectrum slope alpha, later", 2.15, two_phase_run, "cf1", late_time, "all"),
              ("mass spectrum slope alpha, arm clouds (Fig 6.12)", 2.25, two_phase_run, "cf1",
               time, "arm"),
              ("mass spectrum slope alpha, interarm clouds (Fig 6.12)", 2.9, two_phase_run,
               "cf1", time, "interarm")]
    for kind, thesis in (("two-phase", 2.35), ("single-phase", 1.6)):
        run = section_runs[kind]
        if run not in (two_phase_run, single_run):
            slopes.append((f"mass spectrum slope alpha, the clouds of the {kind} section "
                           "(Figs 6.7-6.8)", thesis, run, "cf1", time, "all"))
    for quantity, thesis, run, method, t, subset in slopes:
        value, n, note = _slope(spectra, run, method, t, subset)
        if "section" in quantity:
            note += "; the thesis's slope is the whole disk's (Fig 6.10)"
        row(quantity, thesis, value, n, run, method, t, f"dN/dM ~ M^-alpha; {note}")

    if lv is not None:
        row("clouds in the l-v sample (Section 5.4)", 5044, int(lv.sizes["clump"]),
            int(lv.sizes["clump"]), catalogue_run(lv), "cf1",
            float(lv.attrs.get("time_myr", np.nan)),
            f"every clump of the l-v catalogue (threshold {lv.attrs.get('threshold', '?')} "
            "Msun per cell; the thesis's sample is 1/8 of a 1e6-particle disk)")
    else:
        row("clouds in the l-v sample (Section 5.4)", 5044, np.nan, 0, single_run, "cf1", time,
            "no l-v catalogue given")
    table = pd.DataFrame(rows, columns=SUMMARY_COLUMNS)
    _write_csv(table, out)
    return table


def resolution_table(catalogues, out, min_particles=30):
    """results/tables/clumps_resolution.csv: one row per catalogue (RESOLUTION_COLUMNS): the
    disk's particle count and gas particle mass (Msun, the catalogue's `particle_mass_msun`:
    the median snapshot mass, disk-mass factor included), the mass of the resolved cut (`min_particles` of ours
    against the thesis's 30 of 167 Msun), the clump counts (all, 10 to the cut, above it), the
    largest clump and the H2 in all clumps and in the resolved ones. Rows in order of method,
    time and particle count, so the same run at several N reads as a convergence sequence."""
    rows = []
    for c in catalogues:
        f = clump_frame(c)
        m_p = float(c.attrs.get("particle_mass_msun", np.nan))
        big = f.loc[f["mass_h2"].idxmax()] if not f.empty else None
        above = f["n_particles"] > min_particles
        rows.append({
            "run": catalogue_run(c), "method": c.attrs.get("method"),
            "time_myr": float(c.attrs.get("time_myr", np.nan)),
            "n_disk_particles": int(c.attrs.get("n_particles", c.sizes.get("particle", 0))),
            "particle_msun": m_p, "cut_msun": min_particles * m_p,
            "thesis_particle_msun": THESIS_PARTICLE_MSUN,
            "thesis_cut_msun": 30 * THESIS_PARTICLE_MSUN,
            "n_clumps": len(f),
            "n_10_to_cut": int(((f["n_particles"] >= MIN_PLOTTED) & ~above).sum()),
            "n_above_cut": int(above.sum()),
            "largest_h2_msun": float(big["mass_h2"]) if big is not None else np.nan,
            "largest_n_particles": int(big["n_particles"]) if big is not None else 0,
            "total_h2_msun": float(f["mass_h2"].sum()),
            "above_cut_h2_msun": float(f.loc[above, "mass_h2"].sum())})
    table = pd.DataFrame(rows, columns=RESOLUTION_COLUMNS)
    table = table.sort_values(["method", "time_myr", "n_disk_particles"], kind="stable")
    _write_csv(table.reset_index(drop=True), out)
    return table


# --- command line -------------------------------------------------------------------------------

def main(argv=None):
    """Command line: one product per call (see the module docstring)."""
    from .common import Parser, checked_output

    parser = Parser(prog="python -m galsph.plots.clouds",
                     description="The molecular cloud figures and table of thesis Section 6.2.")
    sub = parser.add_subparsers(dest="what", required=True)
    for name in ("fig6_7", "fig6_8"):
        p = sub.add_parser(name)
        p.add_argument("--catalogue", required=True, metavar="CAT.nc")
        p.add_argument("--snapshot", required=True, metavar="SNAPSHOT.nc")
        p.add_argument("--h2", required=True, metavar="H2.nc")
        p.add_argument("--extent", type=float, nargs=4, required=True,
                       metavar=("XMIN", "XMAX", "YMIN", "YMAX"))
    p = sub.add_parser("fig6_9")
    p.add_argument("--two-phase", required=True, metavar="CAT.nc")
    p.add_argument("--single", required=True, metavar="CAT.nc")
    p.add_argument("--extent", type=float, nargs=4, default=[-10.0, 0.0, -10.0, 0.0],
                   metavar=("XMIN", "XMAX", "YMIN", "YMAX"))
    p = sub.add_parser("fig6_11")
    p.add_argument("--catalogue", required=True, metavar="CAT.nc")
    p.add_argument("--snapshot", required=True, metavar="SNAPSHOT.nc")
    p = sub.add_parser("clumps_summary")
    p.add_argument("--catalogues", nargs="+", required=True, metavar="CAT.nc")
    p.add_argument("--spectra", default=None, metavar="CLOUD_SPECTRA.csv")
    p.add_argument("--lv", default=None, metavar="LV.nc")
    p.add_argument("--two-phase-run", default="two-phase")
    p.add_argument("--single-run", default="T50")
    p.add_argument("--time", type=float, default=100.0, metavar="MYR")
    p.add_argument("--late-time", type=float, default=200.0, metavar="MYR")
    p.add_argument("--section", type=float, nargs=4, default=[-7.8, -6.6, -2.9, -1.7])
    p.add_argument("--quarter", type=float, nargs=4, default=[-10.0, 0.0, -10.0, 0.0])
    p.add_argument("--two-phase-section-run", default=None, metavar="RUN",
                   help="the run of Fig 6.7's section (a zoom; default --two-phase-run)")
    p.add_argument("--single-section-run", default=None, metavar="RUN",
                   help="the run of Fig 6.8's section (a zoom; default --single-run)")
    p = sub.add_parser("clumps_resolution")
    p.add_argument("--catalogues", nargs="+", required=True, metavar="CAT.nc")
    p = sub.add_parser("zoom_convergence")
    p.add_argument("--global", dest="global_catalogue", required=True, metavar="CAT.nc",
                   help="the CF1 catalogue of the global run (K = 1)")
    p.add_argument("--zooms", nargs="+", required=True, metavar="CAT.nc",
                   help="the CF1 catalogues of its zooms of one section")
    p.add_argument("--reports", nargs="+", required=True, metavar="ZOOM_REPORT.csv",
                   help="each zoom's zoom_report.csv, in the order of --zooms")
    p.add_argument("--extent", type=float, nargs=4, required=True,
                   metavar=("XMIN", "XMAX", "YMIN", "YMAX"))
    p.add_argument("--phase", default="single-phase", metavar="single-phase|two-phase")
    p.add_argument("--cost-exponent", type=float, default=1.46, metavar="P",
                   help="the engine's cost per simulated Myr grows as N^P (default 1.46, "
                        "benchmarks/2026-12-18-signal-speed)")
    for action in sub.choices.values():
        action.add_argument("--min-particles", type=int, default=30, metavar="N")
        action.add_argument("--out", required=True, metavar="PNG or CSV")
    args = parser.parse_args(argv)
    what = args.what
    checked_output(parser, args.out, ".csv" if what.startswith("clumps_") else ".png")
    checked_numbers(parser, [("--min-particles", args.min_particles, 1, False),
                             ("--extent", getattr(args, "extent", None), None, True),
                             ("--time", getattr(args, "time", None), 0, False),
                             ("--late-time", getattr(args, "late_time", None), 0, False),
                             ("--section", getattr(args, "section", None), None, True),
                             ("--quarter", getattr(args, "quarter", None), None, True),
                             ("--cost-exponent", getattr(args, "cost_exponent", None), 0,
                              True)])
    with input_errors(parser, f"{what}: "):
        if what in ("fig6_7", "fig6_8"):
            cat = load_catalogue(args.catalogue)
            frame = load_frame(args.snapshot, load_h2(args.h2))
            (fig6_7 if what == "fig6_7" else fig6_8)(cat, frame, args.out, args.extent,
                                                     args.min_particles)
        elif what == "fig6_9":
            fig6_9(load_catalogue(args.two_phase, "--two-phase"),
                   load_catalogue(args.single, "--single"), args.out, args.extent,
                   args.min_particles)
        elif what == "fig6_11":
            fig6_11(load_catalogue(args.catalogue), load_frame(args.snapshot), args.out,
                    args.min_particles)
        elif what == "zoom_convergence":
            if len(args.reports) != len(args.zooms):
                raise InputError(f"--reports: {len(args.reports)} reports for "
                                 f"{len(args.zooms)} --zooms (one per zoom, in order)")
            reports = [read_table("--reports", r, ZOOM_REPORT_COLUMNS).iloc[0]
                       for r in args.reports]
            zooms = [(load_catalogue(c, "--zooms"), r) for c, r in zip(args.zooms, reports)]
            zoom_convergence(load_catalogue(args.global_catalogue, "--global"), zooms, args.out,
                             args.extent, args.min_particles, args.cost_exponent, args.phase)
        elif what == "clumps_resolution":
            resolution_table([load_catalogue(p, "--catalogues") for p in args.catalogues],
                             args.out, args.min_particles)
        else:
            cats = [load_catalogue(p, "--catalogues") for p in args.catalogues]
            spectra = read_spectra(args.spectra) if args.spectra else None
            lv = load_catalogue(args.lv, "--lv") if args.lv else None
            clumps_summary(cats, args.out, spectra, lv, args.two_phase_run, args.single_run,
                           args.time, args.late_time, args.section, args.quarter,
                           args.min_particles, {"two-phase": args.two_phase_section_run,
                                                "single-phase": args.single_section_run})
    return 0


if __name__ == "__main__":
    sys.exit(main())
