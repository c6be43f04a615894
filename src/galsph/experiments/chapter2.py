"""Thesis Chapter 2 from shock-tube runs: Tables 2.1-2.4, the layer-count calibration, the
numbers the text quotes, and the studies past the thesis (speed against accuracy, where each
method fails).

Every function takes run outputs (snapshots and histories of `run_shocktube_history`) and
returns pandas DataFrames with our value beside the thesis's.  The thesis numbers below are
copied from its tables and text; nothing here is fitted to them.
"""
import math

import numpy as np
import pandas as pd

from ..analysis.penetration import (THRESHOLD, crossed_fraction, penetrated_layers,
                                    penetration_count)
from ..analysis.shocks import l1_density_error, shock_state, smoothed_profile
from ..errors import InputError
from ..io import read_dataset
from .shocktube import shocktube_lattice

SCHEMES = ("sph", "xsph", "asph", "axsph")
SCHEME_LABELS = {"sph": "SPH", "xsph": "XSPH", "asph": "aSPH", "axsph": "aXSPH"}
V0S = (1, 2, 5, 10, 20)

# Tables 2.1 and 2.4: {v0: ((layers at 2/v0 for SPH, XSPH, aSPH, aXSPH), (at 4/v0))}
THESIS_TABLE_2_1 = {1: ((1, 0, 2, 0), (1, 0, 2, 0)), 2: ((3, 2, 3, 2), (9, 5, 8, 4)),
                    5: ((5, 4, 5, 3), (10, 8, 9, 7)), 10: ((5, 4, 5, 3), (10, 9, 9, 7)),
                    20: ((5, 4, 5, 4), (10, 9, 10, 8))}
THESIS_TABLE_2_4 = {1: ((0, 0, 1, 0), (0, 0, 1, 0)), 2: ((1, 0, 1, 0), (1, 0, 1, 0)),
                    5: ((1, 0, 1, 1), (1, 1, 1, 1)), 10: ((1, 0, 1, 1), (2, 1, 1, 0)),
                    20: ((1, 0, 1, 1), (3, 1, 1, 0))}
# Table 2.2: {source factor: ((aSPH, aXSPH) at 2/v0, (aSPH, aXSPH) at 4/v0)}, v0 = 5
THESIS_TABLE_2_2 = {1: ((5, 3), (9, 7)), 2: ((4, 2), (8, 7)), 4: ((2, 1), (6, 4)),
                    10: ((1, 0), (3, 2))}
# Table 2.3: {epsilon: (v0=1 alpha=0, v0=1 alpha=1, v0=5 alpha=0, v0=5 alpha=1)}, XSPH; the
# thesis gives no time; its alpha = 0, epsilon = 0 entries equal the free-streaming count at
# t = 2/v0 (9), so t = 2/v0.
THESIS_TABLE_2_3 = {0.0: (9, 1, 9, 4), 0.2: (7, 1, 8, 4), 0.4: (4, 1, 8, 4), 0.6: (2, 0, 6, 4),
                    0.8: (1, 0, 5, 3), 1.0: (0, 0, 4, 3)}
# Section 2.4.1: layers crossed with no pressure and no viscosity, resolution 8
THESIS_FREE_STREAMING = {2: 9, 4: 18}
THESIS_RESOLUTION = 8
# Section 2.4.1: peak of max alpha (aSPH) for v0 = 1, 2, 5, 10, 20 (the last "eventually",
# after 4/v0); Sections 2.5.1-2.5.2: alpha reached in Figs 2.8-2.10
THESIS_ALPHA_PEAK = {1: 0.8, 2: 1.4, 5: 2.3, 10: 2.6, 20: 3.5}
THESIS_FIGURE_ALPHA = {"fig2.8": 0.7, "fig2.9": 2.5, "fig2.10": 0.55}
# Section 2.4.1: how far aXSPH particles get past x = 0 at v0 = 10, "half that of standard SPH"
THESIS_DISTANCE_V10 = {"axsph": 0.08, "sph": 0.16}
# Section 2.4.2: change of the shock density with the source factor (x2: "very little
# difference", no number)
THESIS_SOURCE_DENSITY = {1: 0.0, 4: -0.15, 10: -1.0 / 3.0}

TABLES = {  # lattice, thesis values, the thesis's columns in order
    "table2.1": ("offset", THESIS_TABLE_2_1, SCHEMES),
    "table2.4": ("unaligned", THESIS_TABLE_2_4, SCHEMES),
    "table2.2": ("offset", THESIS_TABLE_2_2, ("asph", "axsph")),
    "table2.3": ("offset", THESIS_TABLE_2_3, ("v0=1 alpha=0", "v0=1 alpha=1", "v0=5 alpha=0",
                                              "v0=5 alpha=1")),
}


# What the tables and figures read from the runs (this module and galsph.plots.ch2): the
# attributes of a run, then the variables of a final snapshot and of a history.
SNAPSHOT_KIND = "a shock-tube snapshot (galsph shocktube --out)"
HISTORY_KIND = "a shock-tube history (galsph shocktube --history)"
RUN_ATTRS = ("scheme", "lattice", "eos", "v0", "resolution", "t_end", "sph_alpha",
             "sph_epsilon", "sph_source_factor", "sph_integrator", "sph_courant",
             "sph_force_factor", "sph_gamma")
SNAPSHOT_VARIABLES = ("particle", "x", "y", "z", "vx", "mass", "rho", "h", "alpha", "stream",
                      "boundary")
SNAPSHOT_ATTRS = RUN_ATTRS + ("time", "sound_speed", "n_particles", "particle_updates",
                              "wall_time_s", "cpu_time_s", "threads")
HISTORY_VARIABLES = ("time", "alpha_max", "crossed_fraction", "penetration_distance",
                     "rho_shock")
HISTORY_ATTRS = RUN_ATTRS


def read_snapshot(path):
    """The final snapshot of a `galsph shocktube` run; InputError if it is missing, unreadable
    or lacks what the Chapter 2 products read (SNAPSHOT_VARIABLES, SNAPSHOT_ATTRS)."""
    return read_dataset(path, SNAPSHOT_KIND, SNAPSHOT_VARIABLES, SNAPSHOT_ATTRS)


def read_history(path):
    """The history of a `galsph shocktube --history` run, checked as read_snapshot is."""
    return read_dataset(path, HISTORY_KIND, HISTORY_VARIABLES, HISTORY_ATTRS)


def free_streaming_layers(resolution, v0t):
    """Layers of a stream past x = 0 after free streaming a distance v0 t: layer k starts at
    -(k + 1/2)/resolution, so floor(resolution v0 t + 1/2)."""
    return int(math.floor(resolution * v0t + 0.5 + 1e-9))


def _run_key(ds):
    a = ds.attrs
    return (f"{a['scheme']} {a['lattice']} {a['eos']} v0={a['v0']:g} res={a['resolution']} "
            f"t_end={a['t_end']:g}")


def sample_at(history, t):
    """Index of the history sample nearest time t, or None if the run did not reach t (or a
    guard stopped it before)."""
    times = history.time.values
    tol = 1e-6 * max(1.0, abs(t))
    if history.attrs.get("status") == "guard" and history.attrs["guard_time"] < t - tol:
        return None
    if times.size == 0 or times[-1] < t - tol:
        return None
    i = int(np.argmin(np.abs(times - t)))
    spacing = history.attrs["t_end"] / max(times.size - 1, 1)
    return i if abs(times[i] - t) <= 0.51 * spacing else None


def _layers_at(history, k, threshold=THRESHOLD):
    """(count, sample time) of the run at t = k/v0, or (nan, nan)."""
    i = sample_at(history, k / history.attrs["v0"])
    if i is None:
        return np.nan, np.nan
    frac = history.crossed_fraction.values[i]
    return penetration_count(frac, threshold), float(history.time.values[i])


def _table_times(table):
    return (2,) if table == "table2.3" else (2, 4)


def _thesis_value(table, row, col, k):
    """The thesis's count in row `row`, column `col` at t = k/v0 (NaN where it has none)."""
    _, reference, cols = TABLES[table]
    ref = reference.get(int(row) if table != "table2.3" and row == int(row) else row)
    if ref is None or col not in cols:
        return np.nan
    return ref[cols.index(col)] if table == "table2.3" else ref[k // 2 - 1][cols.index(col)]


def _table_cells(table, histories):
    """One row per cell of thesis Table `table`: ours from the histories, beside the thesis's
    (thesis cells without a run of ours are listed too, with ours NaN)."""
    lattice, reference, cols = TABLES[table]
    rows = {}
    for h in histories:
        a = h.attrs
        if a["lattice"] != lattice or a["eos"] != "isothermal":
            continue
        v0 = float(a["v0"])
        if table in ("table2.1", "table2.4"):
            row, col = v0, a["scheme"]
        elif table == "table2.2":
            row, col = float(a["sph_source_factor"]), a["scheme"]
        else:
            row, col = round(float(a["sph_epsilon"]), 6), f"v0={v0:g} alpha={a['sph_alpha']:g}"
        for k in _table_times(table):
            ours, t = _layers_at(h, k)
            rows[(row, col, k)] = {"ours": ours, "free_ours": free_streaming_layers(
                a["resolution"], k), "t_sample": t, "resolution": a["resolution"],
                "status": a.get("status", ""), "run": _run_key(h)}
    if not rows:
        raise InputError(f"{table}: none of the histories is a run of this table")
    resolution = max(r["resolution"] for r in rows.values())
    keys = set(rows) | {(float(r), c, k) for r in reference for c in cols
                        for k in _table_times(table)}
    records = []
    for row, col, k in keys:
        ours = rows.get((row, col, k), {"ours": np.nan, "t_sample": np.nan, "status": "not run",
                                        "run": "", "resolution": resolution,
                                        "free_ours": free_streaming_layers(resolution, k)})
        thesis, free_thesis = _thesis_value(table, row, col, k), THESIS_FREE_STREAMING[k]
        records.append({
            "table": table, "row": row, "column": col, "t_v0": k, "ours": ours["ours"],
            "thesis": thesis, "free_ours": ours["free_ours"], "free_thesis": free_thesis,
            "ours_fraction": ours["ours"] / ours["free_ours"],
            "thesis_fraction": thesis / free_thesis, "diff": ours["ours"] - thesis,
            "diff_scaled": ours["ours"] * free_thesis / ours["free_ours"] - thesis,
            "t_sample": ours["t_sample"], "resolution": ours["resolution"],
            "status": ours["status"], "run": ours["run"]})
    cells = pd.DataFrame(records)
    cells["order"] = cells["column"].map({c: i for i, c in enumerate(cols)})
    cells = cells.sort_values(["row", "order", "t_v0"], kind="stable").drop(columns="order")
    cells["beyond_one_layer"] = cells["diff"].abs() > 1
    cells["beyond_one_layer_scaled"] = cells["diff_scaled"].abs() > 1
    return cells.reset_index(drop=True)


def penetration_table(table, histories):
    """Thesis Table 2.1, 2.2, 2.3 or 2.4 ('table2.N'): (wide table, one row per cell).

    The wide table has one row per thesis row (v0, source factor or epsilon) and, for each
    column and time, `<column> t=<k>/v0 ours` beside `... thesis`, with the free-streaming
    counts of both at the end.  The cells table adds the counts as fractions of the
    free-streaming count (16 and 32 layers for us at resolution 8, 9 and 18 in the thesis) and
    the difference in thesis layers after scaling ours by that ratio.
    """
    cells = _table_cells(table, histories)
    label = {"table2.1": "v0", "table2.4": "v0", "table2.2": "source_factor",
             "table2.3": "epsilon"}[table]
    wide = pd.DataFrame({label: sorted(cells["row"].unique())})
    by_cell = cells.set_index(["row", "column", "t_v0"])
    for col in TABLES[table][2]:
        name = SCHEME_LABELS.get(col, col)
        for k in _table_times(table):
            for what in ("ours", "thesis"):
                wide[f"{name} t={k}/v0 {what}"] = [by_cell[what][(r, col, k)]
                                                   for r in wide[label]]
    for k in _table_times(table):
        free = cells[cells["t_v0"] == k]
        wide[f"free streaming t={k}/v0 ours"] = [
            free[free["row"] == r]["free_ours"].max() for r in wide[label]]
        wide[f"free streaming t={k}/v0 thesis"] = THESIS_FREE_STREAMING[k]
    return wide, cells


# --- the layer-count calibration of Section 2.4.1 ----------------------------------------------

def _kinematic_counts(lattice, resolution, v0t, offset_in_x=False):
    """Free-streaming counts at displacement v0 t for the layer definitions compared in
    `free_streaming_calibration`: {definition: count}."""
    half_length = 4.0 * math.ceil((2.0 * v0t + 2.0) / 4.0)  # both streams long enough
    pos, lab = shocktube_lattice(lattice, resolution, half_length)
    x = pos[:, 0].copy()
    stream, layer, boundary = lab["stream"], lab["layer"], lab["boundary"]
    if offset_in_x:
        x[stream < 0] += 0.5 / resolution
    x += stream * v0t
    n_depth = int(layer.max() + 1) // 2
    frac = crossed_fraction(x, layer, stream, np.zeros_like(boundary), n_depth)
    counts = {
        "majority past x = 0 (ours)": int(penetrated_layers(frac, 0.5).max()),
        "any particle past x = 0": int(penetrated_layers(frac, 0.0).max()),
        "every particle past x = 0": int(penetrated_layers(frac, 1.0 - 1e-9).max()),
    }
    # past the leading layer of the opposing stream (where that layer is now)
    depth0 = {s: np.median(x[(stream == s) & (layer == (n_depth - 1 if s > 0 else n_depth))])
              for s in (1, -1)}
    past = []
    for s in (1, -1):
        sel = stream == s
        front = depth0[-s]
        crossed = s * (x - front) > 0
        d = np.where(s > 0, n_depth - 1 - layer, layer - n_depth)[sel]
        per = np.bincount(d[crossed[sel]], minlength=n_depth) / np.bincount(d, minlength=n_depth)
        past.append(int((per > 0.5).sum()))
    counts["majority past the opposing leading layer"] = max(past)
    return counts


def consistent_layer_spacing(counts=THESIS_FREE_STREAMING, phases=np.linspace(0.0, 1.0, 401)):
    """Which lattices can give free-streaming `counts` ({v0 t: layers}, the thesis's 9 and 18)?

    A stream's layers start at -(k + phi) s (k = 0, 1, ...; our lattices have phi = 1/2) and move
    rigidly, so every whole-layer count (a majority, any or every particle past x = 0) is the
    number of k with (k + phi) s < v0 t, ceil(v0 t / s - phi).  For count n at displacement D that
    holds for (n - 1 + phi) / D < 1/s <= (n + phi) / D.  One row per phase phi (the last row: any
    phase) with the open interval of layers per unit length 1/s that gives every count.
    """
    rows = []
    for phi in phases[:-1]:
        lo = max((n - 1 + phi) / d for d, n in counts.items())
        hi = min((n + phi) / d for d, n in counts.items())
        if lo < hi:
            rows.append({"phase": float(phi), "layers_per_length_lo": lo,
                         "layers_per_length_hi": hi})
    table = pd.DataFrame(rows)
    if table.empty:
        raise InputError(f"no lattice spacing gives the counts {counts}")
    table = pd.concat([table[np.isin(table.phase, (0.0, 0.25, 0.5, 0.75))], pd.DataFrame(
        [{"phase": np.nan, "layers_per_length_lo": table.layers_per_length_lo.min(),
          "layers_per_length_hi": table.layers_per_length_hi.max()}])], ignore_index=True)
    table["spacing_lo"] = 1.0 / table.layers_per_length_hi
    table["spacing_hi"] = 1.0 / table.layers_per_length_lo
    for n in (4, THESIS_RESOLUTION):
        table[f"holds_for_{n}"] = ((table.layers_per_length_lo < n)
                                   & (n <= table.layers_per_length_hi))
    return table


def free_streaming_calibration(histories=(), resolution=THESIS_RESOLUTION):
    """Layers crossed with no pressure and no viscosity at t = 2/v0 and 4/v0, against the
    thesis's 9 and 18 (Section 2.4.1), for each layer definition and lattice construction.

    `kinematic` rows are exact free streaming (x + v t) of our lattices (and of an offset
    variant whose x > 0 stream is also shifted by d/2 in x); `engine` rows are the
    pressure-free, alpha = 0 runs among `histories` (our definition).
    """
    rows = []
    for lattice, offset_x in (("cubic", False), ("unaligned", False), ("offset", False),
                              ("offset", True)):
        name = lattice + (" + d/2 in x" if offset_x else "")
        by_k = {k: _kinematic_counts(lattice, resolution, k, offset_x) for k in (2, 4)}
        for definition in by_k[2]:
            rows.append({"source": "kinematic", "lattice": name, "resolution": resolution,
                         "definition": definition, "ours_t2": by_k[2][definition],
                         "thesis_t2": THESIS_FREE_STREAMING[2], "ours_t4": by_k[4][definition],
                         "thesis_t4": THESIS_FREE_STREAMING[4], "status": "exact"})
    for h in histories:
        a = h.attrs
        if not a.get("pressure_free"):
            continue
        counts = {k: _layers_at(h, k)[0] for k in (2, 4)}
        rows.append({"source": "engine", "lattice": a["lattice"],
                     "resolution": a["resolution"], "definition": "majority past x = 0 (ours)",
                     "ours_t2": counts[2], "thesis_t2": THESIS_FREE_STREAMING[2],
                     "ours_t4": counts[4], "thesis_t4": THESIS_FREE_STREAMING[4],
                     "status": a.get("status", "")})
    return pd.DataFrame(rows)


# --- alpha histories (Figs 2.3, 2.5-2.7) --------------------------------------------------------

def alpha_histories(histories, label):
    """Long table of max alpha against time, one curve per history; `label(attrs)` names it."""
    frames = []
    for h in histories:
        a = h.attrs
        frames.append(pd.DataFrame({
            "curve": label(a), "scheme": a["scheme"], "lattice": a["lattice"],
            "v0": a["v0"], "resolution": a["resolution"], "time": h.time.values,
            "t_v0": h.time.values * a["v0"], "alpha_max": h.alpha_max.values}))
    return pd.concat(frames, ignore_index=True)


def alpha_peaks(histories):
    """Peak of max alpha per run up to 4/v0 and over the whole run, beside Section 2.4.1's,
    and the layers past x = 0 at 4/v0."""
    rows = []
    for h in histories:
        a = h.attrs
        tv = h.time.values * a["v0"]
        rows.append({"scheme": a["scheme"], "lattice": a["lattice"], "v0": a["v0"],
                     "mach": 2 * a["v0"], "resolution": a["resolution"],
                     "t_end_v0": a["t_end"] * a["v0"],
                     "peak_to_4_v0": float(h.alpha_max.values[tv <= 4 + 1e-9].max()),
                     "peak_whole_run": float(h.alpha_max.values.max()),
                     "thesis_peak": THESIS_ALPHA_PEAK.get(int(a["v0"]), np.nan),
                     "layers_t4": _layers_at(h, 4)[0], "status": a.get("status", "")})
    return pd.DataFrame(rows).sort_values(["scheme", "v0", "t_end_v0"]).reset_index(drop=True)


# --- comparisons with the analytic solutions (Figs 2.8-2.11) -----------------------------------

def layer_particles(ds):
    """Particles of one lattice sheet, d/4 <= z < 5d/4: the sheet z = d/2 of the even x-layers
    and z = d of the odd ones (shifted by d/2 on the unaligned lattice); thesis Fig 2.8 plots
    "particles from 1 layer of the lattice"."""
    d = 1.0 / ds.attrs["resolution"]
    z = ds.z.values
    return (z >= 0.25 * d) & (z < 1.25 * d)


def profile_numbers(snapshots, figure):
    """Plateau values of the smoothed profiles along y = z = 0 against eqs 2.15-2.20, and the
    largest alpha against the value the thesis quotes for `figure` ('fig2.8' ... 'fig2.11')."""
    rows = []
    for ds in snapshots:
        a = ds.attrs
        s = shock_state(a["eos"], a["v0"], a["sph_gamma"])
        xs = s["v_shock"] * a["sound_speed"] * a["time"]
        x = np.linspace(-0.5 * xs, 0.5 * xs, 21)
        names = ("vx", "u") if a["eos"] == "adiabatic" else ("vx",)
        prof = smoothed_profile(ds, x, names)
        centre = smoothed_profile(ds, np.array([0.0]), names)
        row = {"figure": figure, "scheme": a["scheme"], "eos": a["eos"], "v0": a["v0"],
               "mach": 2 * a["v0"], "resolution": a["resolution"], "time": a["time"],
               "rho_plateau": float(prof["rho"].mean()), "rho_analytic": s["rho1"],
               "rho_ratio": float(prof["rho"].mean()) / s["rho1"],
               "vx_plateau_abs": float(np.abs(prof["vx"]).mean()),
               "alpha_max": float(ds.alpha.values[ds.boundary.values == 0].max()),
               "thesis_alpha": (THESIS_FIGURE_ALPHA.get(figure, np.nan)
                                if a["scheme"] in ("asph", "axsph") else np.nan),
               "status": a.get("status", "")}
        if a["eos"] == "adiabatic":
            row.update({"u_plateau": float(prof["u"].mean()), "u_analytic": s["u1"],
                        "u_centre": float(centre["u"][0]),
                        "u_centre_over_analytic": float(centre["u"][0] / s["u1"])})
        rows.append(row)
    return pd.DataFrame(rows)


# --- beyond the thesis -------------------------------------------------------------------------

def neighbour_floor_study(snapshots):
    """Fig 2.9 with and without the neighbour-number floor (SPHParameters.min_neighbours): one
    row per run with the smoothed plateau density against eq 2.19 (`profile_numbers`), the
    90th percentile of the particles' density in the analytic shocked layer, the fewest
    neighbours, the smallest h against the lattice spacing, and the cost."""
    rows = []
    for ds in snapshots:
        a = ds.attrs
        s = shock_state(a["eos"], a["v0"], a["sph_gamma"])
        free = ds.boundary.values == 0
        inside = free & (np.abs(ds.x.values) < s["v_shock"] * a["sound_speed"] * a["time"])
        rho_in = ds.rho.values[inside]
        rows.append({"scheme": a["scheme"], "min_neighbours": int(a.get("sph_min_neighbours", 0)),
                     "mach": 2 * a["v0"], "resolution": a["resolution"], "time": a["time"],
                     "rho_ratio": profile_numbers([ds], "fig2.9").rho_ratio.iloc[0],
                     "rho_p90_ratio": (float(np.percentile(rho_in, 90)) / s["rho1"]
                                       if rho_in.size else np.nan),
                     "neighbours_min": a["neighbours_min"],
                     "h_min_over_spacing": float(ds.h.values[free].min()) * a["resolution"],
                     "cpu_time_s": a["cpu_time_s"], "particle_updates": a["particle_updates"],
                     "status": a.get("status", "")})
    if not rows:
        raise InputError("neighbour floor: no Fig 2.9 run")
    return pd.DataFrame(rows).sort_values(["scheme", "min_neighbours"]).reset_index(drop=True)


def neighbour_floor_effect(study):
    """Per scheme and resolution: the plateau density over eq 2.19 and the CPU time without
    the floor (min_neighbours 0) and with it, side by side."""
    off = study[study.min_neighbours == 0].set_index(["scheme", "resolution"])
    on = study[study.min_neighbours > 0].set_index(["scheme", "resolution"])
    both = off.join(on, lsuffix="_without", rsuffix="_with", how="inner")
    if both.empty:
        raise InputError("neighbour floor: no scheme has runs with and without the floor")
    both["cpu_ratio"] = both.cpu_time_s_with / both.cpu_time_s_without
    return both[["min_neighbours_with", "rho_ratio_without", "rho_ratio_with",
                 "rho_p90_ratio_without", "rho_p90_ratio_with", "neighbours_min_without",
                 "neighbours_min_with", "cpu_time_s_without", "cpu_time_s_with",
                 "cpu_ratio"]].reset_index()


def speed_accuracy(snapshots, window):
    """L1 density error over |x| < window (`analysis.shocks.l1_density_error`) against the
    run's wall-clock and CPU time, per scheme, integrator and resolution; and the runs on the
    Pareto front (no other run is both faster and more accurate)."""
    rows = []
    for ds in snapshots:
        a = ds.attrs
        done = a.get("status", "completed") == "completed"
        rows.append({"scheme": a["scheme"], "integrator": a["sph_integrator"],
                     "resolution": a["resolution"], "v0": a["v0"], "mach": 2 * a["v0"],
                     "time": a["time"], "half_width": a.get("half_width", 1.0),
                     "n_particles": a["n_particles"],
                     "particle_updates": a["particle_updates"], "wall_time_s": a["wall_time_s"],
                     "cpu_time_s": a["cpu_time_s"], "threads": a["threads"],
                     "window": window, "l1": l1_density_error(ds, window) if done else np.nan,
                     "status": a.get("status", "")})
    df = pd.DataFrame(rows).sort_values(["scheme", "integrator", "resolution"])
    df = df.reset_index(drop=True)
    ok = df.dropna(subset=["l1"]).sort_values("wall_time_s")
    front, best = [], np.inf
    for i, r in ok.iterrows():
        if r["l1"] < best:
            front.append(i)
            best = r["l1"]
    df["pareto"] = df.index.isin(front)
    return df


def penetration_vs_mach(histories, lattice="offset"):
    """Layers past x = 0 at 2/v0 and 4/v0 against Mach number per scheme (Table 2.1 extended),
    the distance of the deepest particle, and where penetration is still growing at 4/v0."""
    rows = []
    for h in histories:
        a = h.attrs
        if a["lattice"] != lattice or a.get("pressure_free") or a["eos"] != "isothermal":
            continue
        if a["sph_source_factor"] != 1.0 or abs(a["t_end"] * a["v0"] - 4) > 1e-6:
            continue
        l2, _ = _layers_at(h, 2)
        l4, _ = _layers_at(h, 4)
        i4 = sample_at(h, 4 / a["v0"])
        dist = float(h.penetration_distance.values[i4].max()) if i4 is not None else np.nan
        ref = THESIS_TABLE_2_1.get(int(a["v0"])) if a["v0"] == int(a["v0"]) else None
        col = SCHEMES.index(a["scheme"])
        rows.append({"scheme": a["scheme"], "v0": a["v0"], "mach": 2 * a["v0"],
                     "resolution": a["resolution"], "layers_t2": l2, "layers_t4": l4,
                     "growth_t2_t4": l4 - l2,
                     "free_t4": free_streaming_layers(a["resolution"], 4),
                     "fraction_t4": l4 / free_streaming_layers(a["resolution"], 4),
                     "distance_t4": dist,
                     "thesis_t2": ref[0][col] if ref else np.nan,
                     "thesis_t4": ref[1][col] if ref else np.nan,
                     "thesis_distance": (THESIS_DISTANCE_V10.get(a["scheme"], np.nan)
                                         if a["v0"] == 10 else np.nan),
                     "status": a.get("status", "")})
    if not rows:
        raise InputError("penetration against Mach: no offset-lattice run to t = 4/v0")
    return pd.DataFrame(rows).sort_values(["scheme", "v0"]).reset_index(drop=True)


def penetration_onset(df):
    """Per scheme: the lowest Mach number at which the layer count still grows between 2/v0
    and 4/v0 (penetration not halted), ours and Table 2.1's."""
    rows = []
    for scheme, g in df.groupby("scheme"):
        g = g.sort_values("mach")
        ours = g[g.growth_t2_t4 > 0].mach
        thesis = g[(g.thesis_t4 - g.thesis_t2) > 0].mach
        rows.append({"scheme": scheme, "first_mach_still_penetrating": ours.min(),
                     "thesis_first_mach_still_penetrating": thesis.min(),
                     "layers_t4_at_max_mach": g.layers_t4.iloc[-1],
                     "max_mach": g.mach.iloc[-1]})
    return pd.DataFrame(rows)


def lattice_numbers(kind, resolution):
    """Particles per layer and the closest approach across x = 0 of a lattice of Fig 2.1: the
    distance from a particle of the first layer of one stream to the nearest particle of the
    other stream's first layer, once the layers have met at x = 0."""
    pos, lab = shocktube_lattice(kind, resolution, 2.0)
    half = (lab["layer"].max() + 1) // 2
    depth0 = lab["layer"] == half
    a = pos[lab["layer"] == half - 1][:, 1:]
    b = pos[depth0][:, 1:]
    diff = a[:, None, :] - b[None, :, :]
    diff -= 2.0 * np.round(diff / 2.0)  # periodic, width 2
    return {"lattice": kind, "resolution": resolution, "particles_per_layer": int(depth0.sum()),
            "closest_yz_offset_in_spacings": float(np.sqrt((diff ** 2).sum(-1)).min()
                                                   * resolution)}


def courant_study(snapshots, histories, window):
    """Per integrator and force factor: the status of each Courant factor's run (completed or
    the guard that stopped it, and when), its L1 density error and shock density."""
    hist = {_run_key(h) + f" {h.attrs['sph_integrator']} {h.attrs['sph_courant']:g} "
            f"{h.attrs['sph_force_factor']:g}": h for h in histories}
    rows = []
    for ds in snapshots:
        a = ds.attrs
        key = _run_key(ds) + f" {a['sph_integrator']} {a['sph_courant']:g} " \
                             f"{a['sph_force_factor']:g}"
        h = hist.get(key)
        done = a.get("status") == "completed"
        rows.append({"integrator": a["sph_integrator"], "force_factor": a["sph_force_factor"],
                     "courant": a["sph_courant"], "scheme": a["scheme"], "v0": a["v0"],
                     "resolution": a["resolution"], "status": a.get("status", ""),
                     "guard_time": a.get("guard_time", np.nan),
                     "guard_message": a.get("guard_message", ""),
                     "l1": l1_density_error(ds, window) if done else np.nan,
                     "rho_shock": (float(h.rho_shock.values[-1]) if h is not None and done
                                   else np.nan),
                     "rho_analytic": shock_state(a["eos"], a["v0"], a["sph_gamma"])["rho1"],
                     "particle_updates": a["particle_updates"],
                     "wall_time_s": a["wall_time_s"]})
    df = pd.DataFrame(rows).sort_values(["integrator", "force_factor", "courant"])
    return df.reset_index(drop=True)


def courant_limits(study):
    """Smallest Courant factor whose run tripped a guard, per integrator and force factor (NaN
    when none did), and the largest below it that completed."""
    rows = []
    for (integ, ff), g in study.groupby(["integrator", "force_factor"]):
        bad = g[g["status"] == "guard"]["courant"]
        first_bad = float(bad.min()) if len(bad) else np.nan
        good = g[(g["status"] == "completed")
                 & ((g["courant"] < first_bad) if len(bad) else True)]["courant"]
        rows.append({"integrator": integ, "force_factor": ff,
                     "first_guard_courant": first_bad,
                     "largest_stable_courant": float(good.max()) if len(good) else np.nan,
                     "margin_over_default": (float(good.max()) / 0.3 if len(good)
                                             else np.nan)})
    return pd.DataFrame(rows)


def source_term_study(histories):
    """Shock density and peak alpha at 4/v0 against the source factor (Section 2.4.2), relative
    to factor 1 of the same scheme, beside the thesis's -15% (x4) and -33% (x10)."""
    rows = []
    for h in histories:
        a = h.attrs
        i = sample_at(h, 4 / a["v0"])
        if i is None:
            continue
        rows.append({"scheme": a["scheme"], "v0": a["v0"], "resolution": a["resolution"],
                     "source_factor": a["sph_source_factor"],
                     "rho_shock": float(h.rho_shock.values[i]),
                     "alpha_peak": float(h.alpha_max.values[: i + 1].max()),
                     "status": a.get("status", "")})
    if not rows:
        raise InputError("source term: no run reached t = 4/v0")
    df = pd.DataFrame(rows).sort_values(["scheme", "source_factor"]).reset_index(drop=True)
    base = df[df["source_factor"] == 1.0].set_index("scheme")
    df["rho_change"] = df["rho_shock"] / df["scheme"].map(base["rho_shock"]) - 1.0
    df["alpha_ratio"] = df["alpha_peak"] / df["scheme"].map(base["alpha_peak"])
    df["thesis_rho_change"] = df["source_factor"].map(
        lambda f: THESIS_SOURCE_DENSITY.get(int(f), np.nan) if f == int(f) else np.nan)
    df["thesis_alpha_ratio"] = df["source_factor"]
    return df


# --- where each method fails (beyond the thesis) ------------------------------------------------

# A run fails where the engine's guard stopped it, where its shock density (the mean density
# inside the analytic shocked region, eqs 2.19-2.20) is off the analytic one by more than this
# factor either way, or where more than this fraction of the free-streaming layers has crossed
# x = 0 at its end (the shock did not stop the streams).
FAILURE_DENSITY_FACTOR = 2.0
FAILURE_PENETRATION = 0.25


def failure_map(histories, lattice="unaligned", t_end_v0=4.0):
    """One row per isothermal `lattice` run to t = `t_end_v0`/v0 (scheme, Mach number,
    resolution; a second run of the same cell, from another sweep, is left out): whether it
    completed, its cost (CPU s, particle updates), its shock density over the analytic rho1,
    its layers past x = 0 as a fraction of free streaming, and `fails`: the criteria it fails
    ('guard', 'density', 'penetration'; '' where it passes)."""
    rows = []
    for h in histories:
        a = h.attrs
        if a["lattice"] != lattice or a["eos"] != "isothermal" or a.get("pressure_free"):
            continue
        t_v0 = a["t_end"] * a["v0"]
        if abs(t_v0 - t_end_v0) > 1e-6:
            continue
        guard = a.get("status") == "guard"
        i = sample_at(h, a["t_end"])
        layers = penetration_count(h.crossed_fraction.values[i]) if i is not None else np.nan
        rho = float(h.rho_shock.values[i]) if i is not None else np.nan
        ratio = rho / shock_state("isothermal", a["v0"])["rho1"]
        free = free_streaming_layers(a["resolution"], t_v0)
        fails = []
        if guard:
            fails.append("guard")
        if not guard and not (1.0 / FAILURE_DENSITY_FACTOR <= ratio <= FAILURE_DENSITY_FACTOR):
            fails.append("density")  # NaN too: no particle inside the analytic shocked layer
        if not guard and layers / free > FAILURE_PENETRATION:
            fails.append("penetration")
        rows.append({"scheme": a["scheme"], "v0": a["v0"], "mach": 2 * a["v0"],
                     "resolution": a["resolution"], "t_end_v0": t_v0,
                     "status": a.get("status", ""), "guard_time_v0": (
                         a["guard_time"] * a["v0"] if guard else np.nan),
                     "cpu_time_s": a["cpu_time_s"], "wall_time_s": a["wall_time_s"],
                     "particle_updates": a["particle_updates"], "n_particles": a["n_particles"],
                     "rho_shock": rho, "rho_shock_over_analytic": ratio, "layers": layers,
                     "free_streaming_layers": free, "penetration_fraction": layers / free,
                     "fails": "+".join(fails)})
    if not rows:
        raise InputError(f"failure map: no isothermal {lattice}-lattice run to "
                         f"t = {t_end_v0:g}/v0 among the histories")
    return (pd.DataFrame(rows).drop_duplicates(["scheme", "v0", "resolution"])
            .sort_values(["scheme", "mach", "resolution"]).reset_index(drop=True))


def failure_regions(df):
    """Per scheme: the runs that pass and fail, the lowest Mach number at which any run fails
    and, per resolution, the lowest failing Mach number (NaN: none fails)."""
    rows = []
    for scheme, g in df.groupby("scheme"):
        row = {"scheme": scheme, "runs": len(g), "failing": int((g.fails != "").sum()),
               "first_failing_mach": g[g.fails != ""].mach.min()}
        for res, gr in g.groupby("resolution"):
            row[f"first_failing_mach_res{res}"] = gr[gr.fails != ""].mach.min()
        rows.append(row)
    return pd.DataFrame(rows)
