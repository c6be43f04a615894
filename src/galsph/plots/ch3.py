"""Figures and tables of thesis Chapter 3 drawn from galsph data.

    fig3_1 ... fig3_16   Figs 3.1-3.16 (PNG, with the CSV of what each plots beside it)
    table3_1             Table 3.1: our slopes beside the thesis's, with fit and seed errors
    ch3_cost             the cost of every run (wall time, particle updates)
    ch3_fractals         fractal dimension by box counting and filling factors, over seeds
    ch3_mass_loading     mass-loading slopes over seeds beside the thesis's (Section 3.2.6)
    ch3_convergence      slope against N and against time (PNG + CSV)

Run as `python -m galsph.plots.ch3 PRODUCT --out FILE [--runs DIR ...] [--dispersion CSV ...]
[--mass-loading CSV ...]`. Every PNG's metadata names the thesis figure and the resolution.

Slopes (`run_slope`): sigma of v_x against size at the scene's measurement time, fitted by
`fit_slope` over `analysis.dispersion.fit_range`: from `fit_min_h` median smoothing lengths of
the shocked gas (smaller regions are not resolved) to the size where sigma levels off, at most
`fit_max`, and not past a step in sigma steeper than r^1; the figures mark the fitted points.
The figures use the energy rule's shocked gas; Table 3.1 also gives the slope on each other
rule the dispersion tables hold (SELECTIONS). The analytic curves are fitted over the rising
part (see `analytic_slopes`).
"""
import math
import sys
from pathlib import Path

import numpy as np
import pandas as pd

from ..analysis.column_density import column_density
from ..analysis.dispersion import (FIT_MAX, FIT_MIN_H, FLAT_SLOPE, column_densities, fit_range,
                                   fit_slope, local_slopes, multiple_collision_dispersion,
                                   two_clump_dispersion)
from ..analysis.filling import box_counting_dimension, filling_factor
from ..errors import InputError
from ..experiments.chapter3 import (SELECTIONS, SOUND_SPEED, TABLE_3_1, THESIS_N,
                                    initial_particles, scene_spec, thesis_particles)
from ..ics.fractals import THESIS_FRACTALS, fractal_dimension, fractal_particles
from .common import (checked_numbers, checked_output, input_errors, read_input, read_table,
                     pyplot as _plt, save_png as _save, write_csv as _write_csv)

# Section 3.2.6: semi-analytic slopes over seeds, and the simulation's, as the thesis quotes them
THESIS_MASS_LOADING = {"clumps0.1": (0.48, 0.03, 0.43), "fractal2.2": (0.43, 0.16, 0.4),
                       "fractal2.7": (0.25, 0.15, 0.3)}
COLUMN_RANGE = (90.0, 9e6)  # Fig 3.1: particles per unit area at 2e5 particles
LABELS = {"uniform": "uniform", "clumps0.1": r"clumps $r_{cl}=0.1$",
          "clumps0.2": r"clumps $r_{cl}=0.2$", "nested": "clumps 0.4/0.1/0.04",
          "fractal2.2": "2.2D fractal", "fractal2.7": "2.7D fractal"}
STYLES = {"uniform": ":", "clumps0.1": "-", "clumps0.2": "-.", "nested": "-",
          "fractal2.2": "-", "fractal2.7": ":"}


# --- helpers ------------------------------------------------------------------------------------

# what the inputs must hold: a run (--runs) is a folder of `galsph ch3-run` snapshots, t0.000.nc
# first; a dispersion table (--dispersion) is `galsph dispersion` output; a mass-loading table
# (--mass-loading) is `galsph mass-loading` output
RUN_VARIABLES = ("x", "y", "z")
RUN_ATTRS = ("scene", "seed", "n_particles")
COST_ATTRS = RUN_ATTRS + ("time", "particle_updates", "wall_time_s", "settle_wall_time_s",
                          "threads")
DISPERSION_COLUMNS = ("scene", "seed", "n_particles", "time", "component", "size", "sigma",
                      "selection", "h_shocked")
# how ch3_convergence draws each shocked-gas rule (experiments.chapter3.SELECTIONS): the
# figures and Table 3.1's alpha_ours use the first, the table gives alpha_<rule> of the others
RULE_STYLE = {"energy": ("-", "o"), "dense": (":", "s"), "density": ("-.", "^")}
MASS_LOADING_COLUMNS = ("distribution", "seed", "n_particles", "cell", "size", "sigma")


def _snapshot(run_dir, t):
    return read_input("--runs", Path(run_dir) / f"t{t:.3f}.nc", "chapter3",
                      RUN_VARIABLES, RUN_ATTRS)


def run_start(run_dir):
    """The t = 0 snapshot of a Chapter 3 run folder; InputError unless it is one."""
    if not Path(run_dir).is_dir():
        raise InputError(f"--runs: {run_dir} is not a folder (a run of galsph ch3-run)")
    return _snapshot(run_dir, 0.0)


class _Scenes(dict):
    """Run folders by scene; a scene with no run is an InputError naming those there are."""

    def __missing__(self, scene):
        have = ", ".join(sorted(self)) or "none"
        raise InputError(f"--runs: no run of scene {scene} (the runs given are of {have})")


def _runs_by_scene(run_dirs):
    out = _Scenes()
    for d in run_dirs:
        out[run_start(d).attrs["scene"]] = Path(d)
    return out


def load_dispersion(paths, selection=SELECTIONS[0]):
    """The rows of one shocked-gas selection (`galsph dispersion --selection`) of all the
    dispersion tables, in one frame."""
    if not paths:
        return pd.DataFrame(columns=list(DISPERSION_COLUMNS))
    disp = pd.concat([read_table("--dispersion", p, DISPERSION_COLUMNS) for p in paths],
                     ignore_index=True)
    return disp[disp.selection == selection]


def _curve_range(curve, fit_min_h, fit_max):
    """`fit_range` of a curve (size, sigma, h_shocked)."""
    return fit_range(curve["size"].values, curve["sigma"].values,
                     float(curve["h_shocked"].iloc[0]), fit_min_h, max_size=fit_max)


def run_slope(curve, fit_min_h=FIT_MIN_H, fit_max=FIT_MAX):
    """(slope, fit error, points, fit range low, high) of one run's sigma(r) at one time, over
    `fit_range` (NaN where fewer than 3 sizes lie in it)."""
    lo, hi = _curve_range(curve, fit_min_h, fit_max)
    alpha, err, n = fit_slope(curve["size"].values, curve["sigma"].values, lo, hi)
    return alpha, err, n, lo, hi


def fitted(curve, fit_min_h=FIT_MIN_H, fit_max=FIT_MAX):
    """Which sizes of a curve `run_slope` fits (those fit_slope keeps between the range's ends)."""
    lo, hi = _curve_range(curve, fit_min_h, fit_max)
    r, sigma = curve["size"].values, curve["sigma"].values
    return ((r >= lo * (1 - 1e-12)) & (r <= hi * (1 + 1e-12)) & np.isfinite(sigma)
            & (sigma > 0))


def _curve(disp, scene, time=None, component="x", seed=None, n=None):
    sel = disp[(disp.scene == scene) & (disp.component == component)]
    if seed is not None:
        sel = sel[sel.seed == seed]
    if n is not None:
        sel = sel[sel.n_particles == n]
    if sel.empty:
        return sel
    t = scene_spec(scene)["t_measure"] if time is None else time
    sel = sel[np.isclose(sel.time, t)]
    return sel


def _mean_curve(disp, scene, component="x", time=None):
    """sigma(r) averaged over the seeds of a scene at its measurement time (first N found)."""
    sel = _curve(disp, scene, time, component)
    if sel.empty:
        raise InputError(f"no dispersion table of scene {scene} at its measurement time")
    sel = sel[sel.n_particles == sel.n_particles.iloc[0]]
    g = sel.groupby("size")
    return pd.DataFrame({"size": g.size().index, "sigma": g.sigma.mean().values,
                         "sigma_seed_std": g.sigma.std().values, "n_seeds": g.seed.nunique().values,
                         "h_shocked": g.h_shocked.mean().values,
                         "n_particles": g.n_particles.first().values})


def _sigma_axes(ax, cs_line=True):
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("size scale r")
    ax.set_ylabel(r"$\sigma$")
    if cs_line:
        ax.axhline(SOUND_SPEED, color="0.6", lw=0.8)


def _half_line(ax, r, sigma):
    """The observed sigma ~ r^0.5 (dashed), through the curve's middle."""
    good = np.isfinite(sigma)
    if not good.any():
        return
    k = np.flatnonzero(good)[good.sum() // 2]
    rr = np.array([r[good].min(), r[good].max()])
    ax.plot(rr, sigma[k] * (rr / r[k]) ** 0.5, "k--", lw=0.8, label=r"$\sigma\propto r^{0.5}$")


def _n_text(frames):
    ns = sorted({int(n) for f in frames for n in f["n_particles"]})
    return ", ".join(f"{n}" for n in ns)


# --- column-density figures (3.1, 3.2, 3.3, 3.8) ------------------------------------------------

def _column_panel(ax, ds, xr, yr, npix=200):
    """Column density (particles per unit area) of a snapshot in the window xr x yr."""
    import matplotlib.colors as mcolors

    grid, xe, ye = column_density(ds.x.values, ds.y.values, ds.h.values, xr, yr, npix)
    scale = ds.sizes["particle"] / THESIS_N
    lo, hi = COLUMN_RANGE[0] * scale, COLUMN_RANGE[1] * scale
    ax.imshow(np.clip(grid.T, lo, hi), origin="lower", extent=(*xr, *yr),
              norm=mcolors.LogNorm(lo, hi), cmap="inferno", aspect="equal")
    ax.set_xlabel("x")
    ax.set_ylabel("y")
    ax.set_title(f"{ds.attrs['scene']}  t = {ds.attrs['time']:.2f}", fontsize=8)
    xc = 0.5 * (xe[1:] + xe[:-1])
    yc = 0.5 * (ye[1:] + ye[:-1])
    gx, gy = np.meshgrid(xc, yc, indexing="ij")
    return pd.DataFrame({"scene": ds.attrs["scene"], "time": ds.attrs["time"], "x": gx.ravel(),
                         "y": gy.ravel(), "column": grid.ravel()})


def _column_figure(panels, title):
    plt = _plt()

    rows = max(p[0] for p in panels) + 1
    cols = max(p[1] for p in panels) + 1
    fig, axes = plt.subplots(rows, cols, figsize=(4.2 * cols, 3.8 * rows), squeeze=False)
    frames = [_column_panel(axes[r][c], ds, xr, yr) for r, c, ds, xr, yr in panels]
    fig.suptitle(title, fontsize=9)
    fig.tight_layout()
    return fig, pd.concat(frames, ignore_index=True)


def fig3_1(runs, **_):
    """Fig 3.1: uniform (top) and clumpy r_cl = 0.1 (bottom) gas in the sinusoidal potential,
    t = 0.15 (2.8 < x < 4.8) and t = 0.25 (3.2 < x < 5.2)."""
    by = _runs_by_scene(runs)
    panels = []
    for r, scene in enumerate(("sp-uniform", "sp-clumps0.1")):
        panels.append((r, 0, _snapshot(by[scene], 0.15), (2.8, 4.8), (-1, 1)))
        panels.append((r, 1, _snapshot(by[scene], 0.25), (3.2, 5.2), (-1, 1)))
    n = panels[0][2].sizes["particle"]
    fig, frame = _column_figure(panels, f"Fig 3.1 (galsph, N = {n}; thesis 2e5): log column "
                                        f"density, particles per unit area x N/2e5")
    return fig, frame, f"thesis Fig 3.1, N = {n} particles (thesis 2e5)"


def fig3_2(runs, **_):
    """Fig 3.2: nested clumps at t = 0 (-1 < x < 1) and t = 0.25 (3.2 < x < 5.2)."""
    d = _runs_by_scene(runs)["sp-nested"]
    panels = [(0, 0, _snapshot(d, 0.0), (-1, 1), (-1, 1)),
              (0, 1, _snapshot(d, 0.25), (3.2, 5.2), (-1, 1))]
    n = panels[0][2].sizes["particle"]
    fig, frame = _column_figure(panels, f"Fig 3.2 (galsph, N = {n}; thesis 2e5)")
    return fig, frame, f"thesis Fig 3.2, N = {n} particles (thesis 2e5)"


def fig3_3(runs, **_):
    """Fig 3.3: the 2.2D fractal at t = 0 (-1.5 < x, y < 1.5) and t = 0.25 (3.2 < x < 5.2)."""
    d = _runs_by_scene(runs)["sp-fractal2.2"]
    panels = [(0, 0, _snapshot(d, 0.0), (-1.5, 1.5), (-1.5, 1.5)),
              (0, 1, _snapshot(d, 0.25), (3.2, 5.2), (-1, 1))]
    n = panels[0][2].sizes["particle"]
    fig, frame = _column_figure(panels, f"Fig 3.3 (galsph, N = {n}; thesis ~2e6)")
    return fig, frame, f"thesis Fig 3.3, N = {n} particles (thesis 1953125)"


def fig3_8(runs, **_):
    """Fig 3.8: the 45 degree oblique shock of clumpy gas at t = 0.2 (2.6 < x < 4.6,
    -0.8 < y < 1.8)."""
    d = _runs_by_scene(runs)["sp-oblique45-clumps0.1"]
    panels = [(0, 0, _snapshot(d, 0.2), (2.6, 4.6), (-0.8, 1.8))]
    n = panels[0][2].sizes["particle"]
    fig, frame = _column_figure(panels, f"Fig 3.8 (galsph, N = {n}; thesis 2e5)")
    return fig, frame, f"thesis Fig 3.8, N = {n} particles (thesis 2e5)"


# --- dispersion figures (3.4-3.7, 3.9-3.11) -----------------------------------------------------

def _dispersion_panel(ax, disp, scenes, title, fit_min_h, fit_max):
    """sigma(r) of each scene (mean over seeds); filled markers on the sizes `run_slope` fits."""
    frames = []
    for scene in scenes:
        c = _mean_curve(disp, scene)
        dist = scene_spec(scene)["distribution"]
        color = "k" if dist != "clumps0.2" else "C0"
        ax.plot(c["size"], c["sigma"], STYLES[dist], color=color, label=LABELS[dist])
        c = c.assign(scene=scene, fitted=fitted(c, fit_min_h, fit_max))
        ax.plot(c["size"][c.fitted], c["sigma"][c.fitted], "o", ms=3, color=color)
        frames.append(c)
    mid = frames[len(frames) // 2]
    _half_line(ax, mid["size"].values, mid["sigma"].values)
    _sigma_axes(ax)
    ax.set_title(title, fontsize=8)
    ax.legend(fontsize=7)
    return frames


def _dispersion_figure(disp, panels, name, caption, fit_min_h, fit_max):
    plt = _plt()

    fig, axes = plt.subplots(1, len(panels), figsize=(4.5 * len(panels), 3.8), squeeze=False)
    frames = []
    for ax, (scenes, title) in zip(axes[0], panels):
        frames += _dispersion_panel(ax, disp, scenes, title, fit_min_h, fit_max)
    n = _n_text(frames)
    fig.suptitle(f"{name} (galsph, N = {n}; markers: the sizes fitted)", fontsize=9)
    fig.tight_layout()
    return fig, pd.concat(frames, ignore_index=True), f"{caption}, N = {n} particles"


def fig3_4(dispersion, fit_min_h=FIT_MIN_H, fit_max=FIT_MAX, **_):
    """Fig 3.4: sigma(r), shock tubes v0 = 10 c_s (left) and 20 c_s (right)."""
    disp = load_dispersion(dispersion)
    panels = [([f"st-m{m}-{d}" for d in ("uniform", "clumps0.1", "clumps0.2")],
               f"shock tube, v0 = {m} c_s (thesis 'M = {2 * m}')") for m in (10, 20)]
    return _dispersion_figure(disp, panels, "Fig 3.4", "thesis Fig 3.4 (thesis 2e5)",
                              fit_min_h, fit_max)


def fig3_5(dispersion, fit_min_h=FIT_MIN_H, fit_max=FIT_MAX, **_):
    """Fig 3.5: sigma(r), sinusoidal potential, uniform and clumpy gas."""
    disp = load_dispersion(dispersion)
    return _dispersion_figure(disp, [(["sp-uniform", "sp-clumps0.1", "sp-clumps0.2"],
                                      "sinusoidal potential")], "Fig 3.5",
                              "thesis Fig 3.5 (thesis 2e5)", fit_min_h, fit_max)


def fig3_6(dispersion, fit_min_h=FIT_MIN_H, fit_max=FIT_MAX, **_):
    """Fig 3.6: sigma(r), nested clumps."""
    disp = load_dispersion(dispersion)
    return _dispersion_figure(disp, [(["sp-nested"], "clumps of diameters 0.4, 0.1, 0.04")],
                              "Fig 3.6", "thesis Fig 3.6 (thesis 2e5)", fit_min_h, fit_max)


def fig3_7(dispersion, fit_min_h=FIT_MIN_H, fit_max=FIT_MAX, **_):
    """Fig 3.7: sigma(r), 2.2D and 2.7D fractals."""
    disp = load_dispersion(dispersion)
    return _dispersion_figure(disp, [(["sp-fractal2.2", "sp-fractal2.7"], "fractals")],
                              "Fig 3.7", "thesis Fig 3.7 (thesis 2e6 and 3e6)", fit_min_h,
                              fit_max)


OBLIQUE_SCENES = {45.0: "sp-oblique45-clumps0.1", 30.0: "sp-oblique30-clumps0.1"}


def eq3_2_check(disp, fit_min_h=FIT_MIN_H):
    """sigma_x / sigma_y measured against eq 3.2, max(|s| cos t, c_s) / max(|s| sin t, c_s),
    with |s| the dispersion along the potential's normal (cos t, sin t), at each size;
    `resolved` marks r >= fit_min_h h."""
    rows = []
    for theta, scene in OBLIQUE_SCENES.items():
        cx = _mean_curve(disp, scene, "x")
        cy = _mean_curve(disp, scene, "y")
        cn = _mean_curve(disp, scene, "normal")
        t = math.radians(theta)
        for k in range(len(cx)):
            s = cn["sigma"].iloc[k]
            pred = max(s * math.cos(t), SOUND_SPEED) / max(s * math.sin(t), SOUND_SPEED)
            rows.append({"theta": theta, "size": cx["size"].iloc[k],
                         "sigma_x": cx["sigma"].iloc[k], "sigma_y": cy["sigma"].iloc[k],
                         "sigma_normal": s, "ratio_measured": cx["sigma"].iloc[k] / cy["sigma"].iloc[k],
                         "ratio_eq3_2": pred,
                         "resolved": bool(cx["size"].iloc[k] >= fit_min_h * cx["h_shocked"].iloc[k]),
                         "n_particles": int(cx["n_particles"].iloc[k])})
    return pd.DataFrame(rows)


def fig3_9(dispersion, fit_min_h=FIT_MIN_H, **_):
    """Fig 3.9: sigma_x (solid) and sigma_y (dotted) of the 45 and 30 degree oblique shocks;
    the CSV also holds the check of eq 3.2."""
    plt = _plt()

    disp = load_dispersion(dispersion)
    frame = eq3_2_check(disp, fit_min_h)
    fig, axes = plt.subplots(1, 2, figsize=(9, 3.8))
    for ax, theta in zip(axes, (45.0, 30.0)):
        f = frame[frame.theta == theta]
        ax.plot(f["size"], f["sigma_x"], "k-", label=r"$\sigma_x$")
        ax.plot(f["size"], f["sigma_y"], "k:", label=r"$\sigma_y$")
        _half_line(ax, f["size"].values, f["sigma_x"].values)
        _sigma_axes(ax)
        ax.set_title(f"oblique shock, theta = {theta:g} deg", fontsize=8)
        ax.legend(fontsize=7)
    n = int(frame["n_particles"].iloc[0])
    fig.suptitle(f"Fig 3.9 (galsph, N = {n})", fontsize=9)
    fig.tight_layout()
    return fig, frame, f"thesis Fig 3.9, N = {n} particles (thesis 2e5)"


def fig3_10(dispersion, **_):
    """Fig 3.10: the largest line-of-sight dispersion (over sizes) against viewing angle phi
    (anticlockwise from +x, 10 degree steps) for the 45 (solid) and 30 (dotted) degree shocks."""
    plt = _plt()

    disp = load_dispersion(dispersion)
    rows = []
    for theta, scene in OBLIQUE_SCENES.items():
        sel = disp[(disp.scene == scene)
                   & np.isclose(disp.time, scene_spec(scene)["t_measure"])]
        for comp, g in sel[sel.component.str.startswith("los")].groupby("component"):
            m = g.groupby("size").sigma.mean()
            rows.append({"theta": theta, "phi": float(comp[3:]), "sigma_max": m.max(),
                         "size_at_max": m.idxmax(), "n_particles": int(g.n_particles.iloc[0])})
    frame = pd.DataFrame(rows).sort_values(["theta", "phi"])
    fig, ax = plt.subplots(figsize=(5, 3.8))
    for theta, style in ((45.0, "k-"), (30.0, "k:")):
        f = frame[frame.theta == theta]
        ax.plot(f["phi"], f["sigma_max"], style, label=f"theta = {theta:g} deg")
    ax.set_xlabel(r"viewing angle $\phi$ (deg)")
    ax.set_ylabel(r"max $\sigma_{los}$")
    ax.legend(fontsize=7)
    n = int(frame["n_particles"].iloc[0])
    ax.set_title(f"Fig 3.10 (galsph, N = {n})", fontsize=9)
    fig.tight_layout()
    return fig, frame, f"thesis Fig 3.10, N = {n} particles (thesis 2e5)"


def _load_mass_loading(ml_paths):
    if not ml_paths:
        raise InputError("--mass-loading: give the mass-loading tables (galsph mass-loading)")
    return pd.concat([read_table("--mass-loading", p, MASS_LOADING_COLUMNS) for p in ml_paths],
                     ignore_index=True)


def mass_loading_slopes(ml, fit_max=FIT_MAX, fit_min_cells=2.0):
    """Slope of each seed's mass-loading curve, fitted from fit_min_cells cells to fit_max."""
    rows = []
    for (dist, seed), g in ml.groupby(["distribution", "seed"]):
        lo = fit_min_cells * float(g["cell"].iloc[0])
        a, e, n = fit_slope(g["size"].values, g["sigma"].values, lo, fit_max)
        rows.append({"distribution": dist, "seed": seed, "slope": a, "fit_error": e,
                     "n_points": n, "fit_lo": lo, "fit_hi": fit_max,
                     "n_particles": int(g["n_particles"].iloc[0])})
    return pd.DataFrame(rows)


def fig3_11(dispersion, mass_loading, fit_min_h=FIT_MIN_H, fit_max=FIT_MAX, **_):
    """Fig 3.11: simulated sigma(r) (solid) and the semi-analytic mass-loading estimate
    (dotted, seed 1, scaled by the inflow speed 50 c_s) for clumps r_cl = 0.1, 2.2D, 2.7D."""
    plt = _plt()

    disp = load_dispersion(dispersion)
    ml = _load_mass_loading(mass_loading)
    v_scale = scene_spec("sp-clumps0.1")["v0"]
    fig, axes = plt.subplots(1, 3, figsize=(13, 3.8))
    frames = []
    for ax, dist in zip(axes, ("clumps0.1", "fractal2.2", "fractal2.7")):
        c = _mean_curve(disp, f"sp-{dist}")
        m = ml[(ml.distribution == dist) & (ml.seed == ml.seed.min())]
        ax.plot(c["size"], c["sigma"], "k-", label="simulation")
        ax.plot(m["size"], m["sigma"] * v_scale, "k:", label="mass loading x 50 c_s")
        _half_line(ax, c["size"].values, c["sigma"].values)
        _sigma_axes(ax)
        ax.set_title(LABELS[dist], fontsize=8)
        ax.legend(fontsize=7)
        frames.append(pd.DataFrame({"distribution": dist, "kind": "simulation",
                                    "size": c["size"], "sigma": c["sigma"],
                                    "n_particles": c["n_particles"]}))
        frames.append(pd.DataFrame({"distribution": dist, "kind": "mass_loading",
                                    "size": m["size"], "sigma": m["sigma"] * v_scale,
                                    "n_particles": m["n_particles"]}))
    frame = pd.concat(frames, ignore_index=True)
    fig.suptitle(f"Fig 3.11 (galsph; simulations N = {_n_text(frames[::2])}, mass loading "
                 f"N = {_n_text(frames[1::2])})", fontsize=9)
    fig.tight_layout()
    return fig, frame, ("thesis Fig 3.11; simulations at N = " + _n_text(frames[::2])
                        + ", mass loading at N = " + _n_text(frames[1::2]))


# --- analytic models (3.12-3.16) ---------------------------------------------------------------

ANALYTIC_RADII = np.logspace(-2, 0.3, 24)


def overlap_rise_range(b, r2=1.0):
    """Fit range of a two-clump curve's rising part: from 1/20 to 1/2 of the half-width of the
    overlap of the two projected clumps along the line of centres (1 - b/2 for r2 = 1; the
    thesis: the relation flattens for sizes > r - b/2)."""
    half = 0.5 * (min(1.0 - 0.5 * b, 0.5 * b + r2) - max(-1.0 - 0.5 * b, 0.5 * b - r2))
    return 0.05 * half, 0.5 * half


def fig3_12(**_):
    """Fig 3.12: the geometry of two colliding clumps (impact parameter b, columns Sigma_1,2)."""
    plt = _plt()

    b = 0.5
    fig, ax = plt.subplots(figsize=(5, 4))
    t = np.linspace(0, 2 * np.pi, 200)
    ax.plot(-1.5 + np.cos(t), -0.5 * b + np.sin(t), "k-")
    ax.plot(1.5 + np.cos(t), 0.5 * b + np.sin(t), "k-")
    ax.annotate("", (-0.3, -0.5 * b), (-1.2, -0.5 * b), arrowprops={"arrowstyle": "->"})
    ax.annotate("", (0.3, 0.5 * b), (1.2, 0.5 * b), arrowprops={"arrowstyle": "->"})
    ax.text(-1.5, -0.5 * b - 0.2, r"$+v_0$", ha="center")
    ax.text(1.5, 0.5 * b + 0.15, r"$-v_0$", ha="center")
    ax.plot([0, 0], [-1.6, 1.6], "k--", lw=0.8)
    ax.annotate("", (2.8, 0.5 * b), (2.8, -0.5 * b), arrowprops={"arrowstyle": "<->"})
    ax.text(2.9, 0.0, "b", va="center")
    ax.plot([-2.5, 0.0], [0.1, 0.1], color="C0", lw=3, label=r"$\Sigma_1$ column")
    ax.plot([0.0, 2.5], [0.1, 0.1], color="C1", lw=3, label=r"$\Sigma_2$ column")
    ax.set_aspect("equal")
    ax.set_xlabel("x (flow)")
    ax.set_ylabel("y")
    ax.legend(fontsize=7, loc="lower right")
    ax.set_title("Fig 3.12 (galsph): two clumps, r1 = r2 = 1, b = 0.5", fontsize=9)
    frame = pd.DataFrame({"clump": [1, 2], "x_centre": [-1.5, 1.5], "y_centre": [-b / 2, b / 2],
                          "radius": [1.0, 1.0], "v": [1.0, -1.0], "b": [b, b]})
    return fig, frame, "thesis Fig 3.12 (diagram; analytic, no particles)"


def fig3_13(**_):
    """Fig 3.13: columns of each clump and the post-shock velocity (eq 3.3) along y at z = 0,
    b = 0.5."""
    plt = _plt()

    b = 0.5
    y = np.linspace(-1.6, 1.6, 641)
    s1, s2, v = column_densities(y, 0.0, b)
    fig, ax = plt.subplots(figsize=(5, 3.8))
    ax.plot(y, v, "k-", label=r"$v_s$ (eq 3.3)")
    ax.plot(y, s1, "k:", label=r"$\Sigma_1$")
    ax.plot(y, s2, "k--", label=r"$\Sigma_2$")
    ax.set_xlabel("y")
    ax.legend(fontsize=7)
    ax.set_title("Fig 3.13 (galsph, analytic): b = 0.5, z = 0", fontsize=9)
    fig.tight_layout()
    return fig, pd.DataFrame({"y": y, "sigma1": s1, "sigma2": s2, "v": v}), \
        "thesis Fig 3.13 (analytic)"


def _analytic_figure(curves, title, caption, thesis_slopes):
    plt = _plt()

    fig, ax = plt.subplots(figsize=(5, 3.8))
    styles = [":", "-", "-.", "--"]
    frames = []
    for (label, sigma, fit), style, thesis in zip(curves, styles, thesis_slopes):
        ax.plot(ANALYTIC_RADII, sigma, "k" + style, label=f"{label} (slope {fit[0]:.2f})")
        frames.append(pd.DataFrame({"curve": label, "radius": ANALYTIC_RADII, "sigma": sigma,
                                    "slope": fit[0], "slope_error": fit[1], "fit_lo": fit[2],
                                    "fit_hi": fit[3], "slope_thesis": thesis}))
    _half_line(ax, ANALYTIC_RADII, curves[1][1])
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("disk radius")
    ax.set_ylabel(r"$\sigma / v_0$")
    ax.legend(fontsize=7)
    ax.set_title(title, fontsize=9)
    fig.tight_layout()
    return fig, pd.concat(frames, ignore_index=True), caption


def _two_clump_curve(b, r2):
    sigma = two_clump_dispersion(b, r2, ANALYTIC_RADII)
    lo, hi = overlap_rise_range(b, r2)
    a, e, _ = fit_slope(ANALYTIC_RADII, sigma, lo, hi)
    return sigma, (a, e, lo, hi)


def fig3_14(**_):
    """Fig 3.14: two clumps of radius 1, b = 0.1, 0.5, 1, 1.75."""
    curves = [(f"b = {b:g}", *_two_clump_curve(b, 1.0)) for b in (0.1, 0.5, 1.0, 1.75)]
    return _analytic_figure(curves, "Fig 3.14 (galsph, analytic): r1 = r2 = 1",
                            "thesis Fig 3.14 (analytic, eq 3.3)", [1.0] * 4)


def fig3_15(**_):
    """Fig 3.15: b = 1, r2 = 1, 0.75, 0.5, 0.25."""
    curves = [(f"r2 = {r2:g}", *_two_clump_curve(1.0, r2)) for r2 in (1.0, 0.75, 0.5, 0.25)]
    return _analytic_figure(curves, "Fig 3.15 (galsph, analytic): b = 1",
                            "thesis Fig 3.15 (analytic, eq 3.3)", [1.0] * 4)


MULTIPLE_FIT = (0.01, 1.0)  # Fig 3.16 slopes: over the radii the thesis's figures span


def fig3_16(n_collisions=200, seed=1, **_):
    """Fig 3.16: two clumps (b = 0.5) and the mean over many collisions with random b
    (f(b) = 1), b biased to large values (f(b) = b), and random b and r2."""
    sig, fit = _two_clump_curve(0.5, 1.0)
    curves = [("b = 0.5", sig, fit)]
    for label, pdf, r2r in (("random b", "uniform", False), ("f(b) = b", "linear", False),
                            ("random b and r2", "uniform", True)):
        _, s, _, _ = multiple_collision_dispersion(n_collisions, seed, pdf, r2r, ANALYTIC_RADII)
        a, e, _ = fit_slope(ANALYTIC_RADII, s, *MULTIPLE_FIT)
        curves.append((label, s, (a, e, *MULTIPLE_FIT)))
    # Section 3.3.2: r^1 (two clumps), r^0.8 (random b), "slightly flatter" (f(b) = b: no
    # number), r^0.7 (random b and r2)
    return _analytic_figure(curves, f"Fig 3.16 (galsph, analytic): {n_collisions} collisions",
                            f"thesis Fig 3.16 (analytic, {n_collisions} collisions, seed {seed})",
                            [1.0, 0.8, math.nan, 0.7])


# --- tables ----------------------------------------------------------------------------------

def _filling_at(scene, n, seed):
    spec = scene_spec(scene)
    x = initial_particles(spec, n, seed)[0]
    return filling_factor(x, spec["lo"], spec["hi"])


def _scene_slopes(disp, scene, keys, fit_min_h, fit_max):
    """Each run's (seed, slope, fit error, fit range low, high, points) of a scene at its
    measurement time and its slope at the thesis's time, for the runs `keys` (scene, seed, N)
    that `disp` holds a curve of."""
    spec = scene_spec(scene)
    fits, early = [], []
    for _, seed, n in keys:
        c = _curve(disp, scene, seed=seed, n=n)
        if c.empty:
            continue
        a, e, npts, lo, hi = run_slope(c, fit_min_h, fit_max)
        fits.append((seed, a, e, lo, hi, npts))
        c0 = _curve(disp, scene, spec["t_thesis"], seed=seed, n=n)
        early.append(run_slope(c0, fit_min_h, fit_max)[0] if not c0.empty else math.nan)
    return fits, early


def _mean(fits, k):
    return float(np.mean([f[k] for f in fits])) if fits else math.nan


def _seed_std(fits):
    return float(np.std([f[1] for f in fits], ddof=1)) if len(fits) > 1 else math.nan


def table3_1(runs, dispersion, fit_min_h=FIT_MIN_H, fit_max=FIT_MAX):
    """Table 3.1 with our numbers: F at our N (from the t = 0 snapshot) and at the thesis's N
    (the same distribution, unsettled), the slope alpha at the measurement time averaged over
    seeds, its mean fit error and its scatter over seeds, and the slope at the time of the
    thesis's figures (t = 0.25 for the sinusoidal potential), beside the thesis's F and alpha.
    fit_lo, fit_hi and fit_points are each run's fit range (`run_slope`), averaged over seeds;
    alpha is NaN where no run resolves 3 sizes between them (sigma flat from fit_lo on).
    These are on the energy rule's shocked gas; alpha_<rule>, its fit error and seed scatter
    and fit range are the same measurement on each other selection of SELECTIONS (NaN
    where the dispersion tables do not hold it)."""
    disp = {rule: load_dispersion(dispersion, rule) for rule in SELECTIONS}
    initial = {}
    for d in runs:
        ds = run_start(d)
        spec = scene_spec(ds.attrs["scene"])
        x = np.stack([ds.x.values, ds.y.values, ds.z.values], axis=1)
        initial[(ds.attrs["scene"], int(ds.attrs["seed"]), int(ds.attrs["n_particles"]))] = \
            filling_factor(x, spec["lo"], spec["hi"])
    rows = []
    for scene, test, dist, length, f_thesis, mach, a_thesis in TABLE_3_1:
        keys = [k for k in initial if k[0] == scene]
        if not keys:
            continue
        spec = scene_spec(scene)
        fits, early = _scene_slopes(disp[SELECTIONS[0]], scene, keys, fit_min_h, fit_max)
        seed0 = min(k[1] for k in keys)
        row = {
            "test": test, "distribution": dist, "scene": scene, "L": length, "mach": mach,
            "F_thesis_percent": f_thesis,
            "F_ours_percent": 100 * np.mean([initial[k] for k in keys]),
            "F_ours_at_thesis_N_percent": 100 * _filling_at(scene, thesis_particles(scene), seed0)
            if not dist.startswith("fractal") else 100 * filling_factor(
                fractal_particles(**_fractal_args(dist), n_particles=None, seed=seed0),
                scene_spec(scene)["lo"], scene_spec(scene)["hi"]),
            "alpha_thesis": a_thesis, "alpha_ours": _mean(fits, 1),
            "alpha_fit_error": _mean(fits, 2), "alpha_seed_std": _seed_std(fits),
            "alpha_ours_at_t_thesis": float(np.nanmean(early)) if early else math.nan,
            "t_thesis": spec["t_thesis"],
            "n_seeds": len(fits), "seeds": " ".join(map(str, sorted(f[0] for f in fits))),
            "n_particles": int(np.mean([k[2] for k in keys])),
            "n_particles_thesis": thesis_particles(scene),
            "t_measure": scene_spec(scene)["t_measure"],
            "fit_lo": _mean(fits, 3), "fit_hi": _mean(fits, 4), "fit_points": _mean(fits, 5)}
        for rule in SELECTIONS[1:]:
            other, _ = _scene_slopes(disp[rule], scene, keys, fit_min_h, fit_max)
            row.update({f"alpha_{rule}": _mean(other, 1),
                        f"alpha_{rule}_fit_error": _mean(other, 2),
                        f"alpha_{rule}_seed_std": _seed_std(other),
                        f"fit_lo_{rule}": _mean(other, 3), f"fit_hi_{rule}": _mean(other, 4),
                        f"fit_points_{rule}": _mean(other, 5)})
        rows.append(row)
    return pd.DataFrame(rows)


def _fractal_args(dist):
    p = THESIS_FRACTALS[dist[len("fractal"):] + "D"]
    return {"L": p["L"], "N": p["N"], "H": p["H"], "lo": -1.5, "hi": 1.5}


def ch3_cost(runs):
    """Cost of every run: particles, particle updates, settle and total wall time, updates/s."""
    rows = []
    for d in runs:
        snaps = sorted(Path(d).glob("t*.nc"))
        if not snaps:
            raise InputError(f"--runs: {d} holds no snapshot t*.nc (a run of galsph ch3-run)")
        last = read_input("--runs", snaps[-1], "chapter3", (), COST_ATTRS)
        a = last.attrs
        run_wall = a["wall_time_s"] - a["settle_wall_time_s"]
        rows.append({"scene": a["scene"], "seed": int(a["seed"]), "n_particles": int(a["n_particles"]),
                     "t_end": float(a["time"]), "particle_updates": int(a["particle_updates"]),
                     "settle_wall_s": float(a["settle_wall_time_s"]),
                     "wall_s": float(a["wall_time_s"]),
                     "updates_per_s": a["particle_updates"] / run_wall if run_wall > 0 else math.nan,
                     "threads": int(a["threads"])})
    return pd.DataFrame(rows).sort_values(["scene", "n_particles", "seed"])


def ch3_fractals(n_seeds=20):
    """Fractal dimension by box counting (cube sides 3 L^-k, k = 2 .. H-2: the middle levels,
    away from the few largest boxes and the point-by-point smallest) and the 32^3 filling
    factor of the thesis's two fractals, over seeds 1..n_seeds."""
    rows = []
    for name, p in THESIS_FRACTALS.items():
        sides = 3.0 * p["L"] ** -np.arange(2.0, p["H"] - 1.0)
        for seed in range(1, n_seeds + 1):
            x = fractal_particles(p["L"], p["N"], p["H"], None, seed)
            rows.append({"fractal": name, "L": p["L"], "N": p["N"], "H": p["H"], "seed": seed,
                         "points": x.shape[0], "D_log_N_over_log_L": fractal_dimension(p["L"], p["N"]),
                         "D_box_counting": box_counting_dimension(x, (-1.5,) * 3, (1.5,) * 3, sides),
                         "F_percent": 100 * filling_factor(x, (-1.5,) * 3, (1.5,) * 3),
                         "F_thesis_percent": 10 if name == "2.2D" else 23})
    return pd.DataFrame(rows)


def ch3_mass_loading(mass_loading, dispersion, fit_min_h=FIT_MIN_H, fit_max=FIT_MAX):
    """Mass-loading slopes over seeds (mean, std) and our simulation's slope, beside the
    thesis's (Section 3.2.6)."""
    slopes = mass_loading_slopes(_load_mass_loading(mass_loading), fit_max)
    disp = load_dispersion(dispersion)
    rows = []
    for dist, g in slopes.groupby("distribution"):
        sim = []
        c = _curve(disp, f"sp-{dist}")
        for seed in sorted(c.seed.unique()):
            sim.append(run_slope(c[c.seed == seed], fit_min_h, fit_max)[0])
        t_mean, t_std, t_sim = THESIS_MASS_LOADING[dist]
        rows.append({"distribution": dist, "n_seeds": len(g), "slope_mean": g.slope.mean(),
                     "slope_std": g.slope.std(ddof=1), "thesis_mean": t_mean, "thesis_std": t_std,
                     "simulation_slope": float(np.mean(sim)) if sim else math.nan,
                     "thesis_simulation_slope": t_sim,
                     "n_particles": int(g.n_particles.iloc[0]), "fit_lo": g.fit_lo.iloc[0],
                     "fit_hi": fit_max})
    return pd.DataFrame(rows)


def ch3_convergence(dispersion, fit_min_h=FIT_MIN_H, fit_max=FIT_MAX, **_):
    """Slope against N at each scene's measurement time, one panel per scene (mean over seeds,
    bars: their scatter, or the fit error for one seed; dashes: the thesis's alpha), the local
    slope of sigma(r) against r / h (what depends on r / h at every N is the kernel's, not the
    gas's), and the slope against time, for every scene run at more than one N.  Seeds are grouped by the N
    asked for (`n_nominal`: the particle number to 2 significant digits; clumps give each seed
    a slightly different count).  The local slopes and the slope against time are the energy
    rule's; the slope against N is drawn for every shocked-gas rule the tables hold (energy
    solid, the others open markers: RULE_STYLE).  The CSV holds every run's fit (`kind` fit,
    one row per rule: `selection`) and local slopes (`kind` local)."""
    plt = _plt()
    from matplotlib.ticker import NullFormatter

    thesis = {r[0]: r[6] for r in TABLE_3_1}
    rows, local = [], []
    for rule in SELECTIONS:
        disp = load_dispersion(dispersion, rule)
        disp = disp[disp.component == "x"]
        for (scene, seed, n, t), c in disp.groupby(["scene", "seed", "n_particles", "time"]):
            c = c.sort_values("size")
            a, e, npts, lo, hi = run_slope(c, fit_min_h, fit_max)
            t_measure = scene_spec(scene)["t_measure"]
            nominal = int(float(f"{n:.2g}"))
            rows.append({"kind": "fit", "selection": rule, "scene": scene, "seed": seed,
                         "n_particles": n, "n_nominal": nominal, "time": t, "slope": a,
                         "fit_error": e, "fit_points": npts, "fit_lo": lo, "fit_hi": hi,
                         "t_measure": t_measure, "alpha_thesis": thesis.get(scene, math.nan)})
            if rule == SELECTIONS[0] and np.isclose(t, t_measure):
                h = float(c["h_shocked"].iloc[0])
                local.append(pd.DataFrame({
                    "kind": "local", "selection": rule, "scene": scene, "seed": seed,
                    "n_particles": n, "n_nominal": nominal, "time": t,
                    "size": c["size"].values, "r_over_h": c["size"].values / h,
                    "slope": local_slopes(c["size"].values, c["sigma"].values),
                    "t_measure": t_measure}))
    every_rule = pd.DataFrame(rows, columns=["kind", "selection", "scene", "seed", "n_particles",
                                             "n_nominal", "time", "slope", "fit_error",
                                             "fit_points", "fit_lo", "fit_hi", "t_measure",
                                             "alpha_thesis"])
    frame = every_rule[every_rule.selection == SELECTIONS[0]]
    multi = frame.groupby("scene").n_nominal.nunique()
    scenes = [r[0] for r in TABLE_3_1 if r[0] in multi[multi > 1].index]
    scenes += sorted(set(multi[multi > 1].index) - set(scenes))
    ncols = 4
    nrows = max(1, -(-len(scenes) // ncols)) + 1
    fig = plt.figure(figsize=(3.4 * ncols, 2.6 * nrows), layout="constrained")
    grid = fig.add_gridspec(nrows, ncols)
    at_measure = every_rule[np.isclose(every_rule.time, every_rule.t_measure)]
    local = pd.concat(local, ignore_index=True) if local else pd.DataFrame(
        columns=["scene", "seed", "n_nominal", "size", "r_over_h", "slope"])
    nmax = frame.n_nominal.max()
    ax_local = fig.add_subplot(grid[nrows - 1, :ncols // 2])
    ax_time = fig.add_subplot(grid[nrows - 1, ncols // 2:])
    for k, scene in enumerate(scenes):
        ax = fig.add_subplot(grid[k // ncols, k % ncols])
        color = f"C{k % 10}"
        for rule in SELECTIONS:
            g = at_measure[(at_measure.scene == scene) & (at_measure.selection == rule)]
            if g.empty:
                continue
            g = g.groupby("n_nominal")
            mean, spread = g.slope.mean(), g.slope.std(ddof=1)
            spread = spread.where(g.seed.nunique() > 1, g.fit_error.mean())
            primary = rule == SELECTIONS[0]
            ax.errorbar(mean.index, mean.values, spread.values, capsize=2,
                        marker=RULE_STYLE[rule][1], ls=RULE_STYLE[rule][0], label=rule,
                        color=color, mfc=color if primary else "none")
        if scene in thesis:
            ax.axhline(thesis[scene], color="0.3", ls="--", lw=0.8, label="thesis")
        ax.set_xscale("log")
        ns = sorted(at_measure[at_measure.scene == scene].n_nominal.unique())
        ax.set_xticks(ns, [f"{n:.2g}" for n in ns])
        ax.xaxis.set_minor_formatter(NullFormatter())
        ax.set_title(scene, fontsize=8)
        ax.tick_params(labelsize=6)
        if k % ncols == 0:
            ax.set_ylabel(r"slope $\alpha$", fontsize=7)
        if k == 0:
            ax.legend(fontsize=5)
        largest = frame[frame.scene == scene].n_nominal.max()
        for n, g in local[local.scene == scene].groupby("n_nominal"):
            m = g.groupby("size")[["r_over_h", "slope"]].mean()
            ax_local.plot(m.r_over_h, m.slope, marker=".", ms=2, lw=0.6, color=color,
                          alpha=0.3 + 0.7 * n / nmax, label=scene if n == largest else None)
        first = frame[(frame.scene == scene) & (frame.seed == frame.seed.min())]
        for n, g in first.groupby("n_nominal"):
            g = g.sort_values("time")
            ax_time.plot(g.time, g.slope, marker="o", ms=3, lw=0.6, color=color,
                         alpha=0.3 + 0.7 * n / nmax, label=scene if n == largest else None)
    ax_local.set_xscale("log")
    ax_local.axvline(fit_min_h, color="0.5", lw=0.8)
    ax_local.axhline(FLAT_SLOPE, color="0.5", lw=0.8, ls=":")
    ax_local.set_xlabel("r / h of the shocked gas (energy rule; paler: smaller N)", fontsize=7)
    ax_local.set_ylabel(r"local slope d ln $\sigma$ / d ln r", fontsize=7)
    ax_time.set_xlabel("time (energy rule; paler: smaller N)", fontsize=7)
    ax_time.set_ylabel(r"slope $\alpha$", fontsize=7)
    for ax in (ax_local, ax_time):
        ax.tick_params(labelsize=6)
        ax.legend(fontsize=5, ncols=2)
    fig.suptitle("Chapter 3 convergence (galsph): slope of sigma(r) against N per scene and "
                 "shocked-gas rule (dashes: the thesis), local slope against r/h, slope "
                 "against time", fontsize=9)
    out = pd.concat([every_rule, local], ignore_index=True)
    return fig, out, "galsph convergence chart (no thesis figure); N as listed in the CSV"


FIGURES = {f"fig3_{k}": globals()[f"fig3_{k}"] for k in range(1, 17)}
FIGURES["ch3_convergence"] = ch3_convergence
TABLES = ("table3_1", "ch3_cost", "ch3_fractals", "ch3_mass_loading")


def check_inputs(args):
    """Read what the product will read (the runs' t = 0 snapshots and the tables), so that bad
    input stops before anything is computed; InputError naming the option and the file."""
    for d in args.runs:
        run_start(d)
    load_dispersion(args.dispersion)
    if args.mass_loading:
        _load_mass_loading(args.mass_loading)


def main(argv=None):
    from .common import Parser

    parser = Parser(prog="python -m galsph.plots.ch3", description=__doc__.splitlines()[0])
    parser.add_argument("product", choices=list(FIGURES) + list(TABLES))
    parser.add_argument("--out", required=True)
    parser.add_argument("--runs", nargs="*", default=[])
    parser.add_argument("--dispersion", nargs="*", default=[])
    parser.add_argument("--mass-loading", nargs="*", default=[])
    parser.add_argument("--fit-min-h", type=float, default=FIT_MIN_H)
    parser.add_argument("--fit-max", type=float, default=FIT_MAX)
    parser.add_argument("--n-collisions", type=int, default=200)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--n-seeds", type=int, default=20)
    args = parser.parse_args(argv)
    out = checked_output(parser, args.out, ".csv" if args.product in TABLES else ".png")
    checked_numbers(parser, [("--fit-min-h", args.fit_min_h, 0, True),
                             ("--fit-max", args.fit_max, 0, True),
                             ("--n-collisions", args.n_collisions, 1, False),
                             ("--seed", args.seed, 0, False),
                             ("--n-seeds", args.n_seeds, 1, False)])
    with input_errors(parser):
        check_inputs(args)
    try:
        if args.product in TABLES:
            kwargs = {"table3_1": dict(runs=args.runs, dispersion=args.dispersion,
                                       fit_min_h=args.fit_min_h, fit_max=args.fit_max),
                      "ch3_cost": dict(runs=args.runs),
                      "ch3_fractals": dict(n_seeds=args.n_seeds),
                      "ch3_mass_loading": dict(mass_loading=args.mass_loading,
                                               dispersion=args.dispersion,
                                               fit_min_h=args.fit_min_h, fit_max=args.fit_max),
                      }[args.product]
            _write_csv(globals()[args.product](**kwargs), out)
            return 0
        fig, frame, caption = FIGURES[args.product](
            runs=args.runs, dispersion=args.dispersion, mass_loading=args.mass_loading,
            fit_min_h=args.fit_min_h, fit_max=args.fit_max, n_collisions=args.n_collisions,
            seed=args.seed)
    except (InputError, KeyError, FileNotFoundError) as err:
        parser.error(" ".join(str(err).split()))
    _write_csv(frame, out.with_suffix(".csv"))
    _save(fig, out, f"galsph {args.product}", caption)
    return 0


if __name__ == "__main__":
    sys.exit(main())
