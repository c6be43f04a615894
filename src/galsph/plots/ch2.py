"""Figures of thesis Chapter 2 (Figs 2.1-2.11) and of the studies past it, from shock-tube runs.

Each `fig*` function takes snapshots and/or histories (`run_shocktube_history`) and returns
(figure, {suffix: DataFrame}): the DataFrame under "" is what the figure plots, the others are
the numbers behind it with the thesis's beside ours (written as <name>_<suffix>.csv).  The
caption (drawn under the figure and stored in the PNG metadata) names the thesis figure and the
resolution.  `FIGURES` maps product names to these functions; `galsph chapter2` writes them.
"""
import numpy as np
import pandas as pd

from ..analysis.penetration import penetration_count
from ..analysis.shocks import analytic_profile, smoothed_profile
from ..errors import InputError
from ..experiments import chapter2 as ch2
from ..ics.lattice import colliding_flow_lattice
from .common import pyplot as _plt, save_png

COLOURS = {"sph": "tab:blue", "xsph": "tab:orange", "asph": "tab:green", "axsph": "tab:red"}
MARKERS = {"sph": "x", "xsph": "+", "asph": "o", "axsph": "s"}


def _caption(fig, text):
    """Draw the caption under the axes and keep it for the PNG metadata."""
    fig.text(0.01, 0.005, text, fontsize=7, va="bottom", ha="left", wrap=True)
    fig.subplots_adjust(bottom=0.16)
    fig.galsph_caption = text
    return fig


def _resolutions(datasets):
    """The runs' resolutions, and their y-z box where it is narrower than the thesis's."""
    text = ", ".join(str(r) for r in sorted({int(d.attrs["resolution"]) for d in datasets}))
    boxes = {(float(d.attrs.get("half_width", 1.0)), int(d.attrs["resolution"]))
             for d in datasets}
    narrow = sorted((w, r) for w, r in boxes if w != 1.0)
    if narrow:
        where = "; ".join(f"|y|, |z| < {w:g} at {r}" for w, r in narrow)
        text += f" (periodic box {where}: the same repeating lattice)"
    return text


def _one(datasets, what, **match):
    """The one dataset whose attributes match; InputError naming `what` otherwise."""
    found = [d for d in datasets if all(_attr_eq(d.attrs.get(k), v) for k, v in match.items())]
    if len(found) != 1:
        raise InputError(f"{what}: expected one run with {match}, found {len(found)}")
    return found[0]


def _attr_eq(value, wanted):
    if isinstance(wanted, float):
        return value is not None and abs(float(value) - wanted) < 1e-9
    return value == wanted


def _slab(z, d, z0):
    """Particles in z0 - d/4 <= z < z0 + 3d/4: one sheet of each stream of the offset lattice."""
    return (z >= z0 - 0.25 * d) & (z < z0 + 0.75 * d)


def _xy_panel(ax, x, y, stream, title):
    for s, colour in ((1, "tab:blue"), (-1, "tab:red")):
        sel = stream == s
        ax.scatter(x[sel], y[sel], s=4, color=colour, lw=0)
    ax.axvline(0.0, color="k", lw=0.5, ls=":")
    ax.set_title(title, fontsize=9)
    ax.set_xlabel("x")
    ax.set_ylabel("y")


# --- Fig 2.1: the particle distributions --------------------------------------------------------

def fig2_1(snapshots=(), histories=(), resolution=8):
    """Fig 2.1: cubic, unaligned and offset lattices near x = 0, one sheet of each stream."""
    plt = _plt()
    fig, axes = plt.subplots(1, 3, figsize=(10, 3.8), sharey=True)
    d = 1.0 / resolution
    rows = []
    for ax, kind in zip(axes, ("cubic", "unaligned", "offset")):
        pos, _ = colliding_flow_lattice(kind, resolution, (-1.0, 1.0), (-1.0, 1.0), (-1.0, 1.0))
        stream = np.where(pos[:, 0] < 0, 1, -1)
        sel = _slab(pos[:, 2], d, 0.5 * d) & (np.abs(pos[:, 0]) < 0.5) & (np.abs(pos[:, 1]) < 0.5)
        _xy_panel(ax, pos[sel, 0], pos[sel, 1], stream[sel], kind)
        rows.append(pd.DataFrame({"lattice": kind, "x": pos[sel, 0], "y": pos[sel, 1],
                                  "z": pos[sel, 2], "stream": stream[sel]}))
    numbers = pd.DataFrame([ch2.lattice_numbers(kind, resolution)
                            for kind in ("cubic", "unaligned", "offset")])
    _caption(fig, f"galsph, cf. thesis Fig 2.1: the particle distributions at {resolution} "
             "particles per unit length (a slab of one lattice spacing in z; blue: stream from "
             "x < 0, red: from x > 0). Our construction: unaligned = alternate x-layers shifted "
             "by (d/2, d/2); offset = the x > 0 stream shifted by (d/2, d/2).")
    return fig, {"": pd.concat(rows, ignore_index=True), "numbers": numbers}


# --- Figs 2.2-2.4: penetration pictures -------------------------------------------------------

def _xy_data(ds, label):
    d = 1.0 / ds.attrs["resolution"]
    sel = (_slab(ds.z.values, d, 0.5 * d) & (np.abs(ds.x.values) < 1.0)
           & (np.abs(ds.y.values) < 0.5))
    return pd.DataFrame({"panel": label, "x": ds.x.values[sel], "y": ds.y.values[sel],
                         "stream": ds.stream.values[sel], "alpha": ds.alpha.values[sel]})


def fig2_2(snapshots, histories=()):
    """Fig 2.2: offset lattice, v0 = 1, t = 1/v0: SPH and XSPH (epsilon = 1) without
    viscosity, SPH with alpha = 1, aSPH; the layers past x = 0 in each title."""
    plt = _plt()
    panels = [("SPH, alpha = 0", dict(scheme="sph", sph_alpha=0.0)),
              ("XSPH (epsilon = 1), alpha = 0", dict(scheme="xsph", sph_alpha=0.0)),
              ("SPH, alpha = 1", dict(scheme="sph", sph_alpha=1.0)),
              ("aSPH", dict(scheme="asph"))]
    fig, axes = plt.subplots(2, 2, figsize=(9, 7.5), sharex=True, sharey=True)
    frames, counts = [], []
    for ax, (label, match) in zip(axes.ravel(), panels):
        ds = _one(snapshots, f"Fig 2.2 panel {label!r}", **match)
        layers = _final_layers(ds, histories)
        df = _xy_data(ds, label)
        _xy_panel(ax, df.x.values, df.y.values, df.stream.values, f"{label}: {layers} layers")
        frames.append(df)
        counts.append({"panel": label, "layers_past_x0": layers, "time": ds.attrs["time"]})
    _caption(fig, f"galsph, cf. thesis Fig 2.2: offset lattice, {_when(ds)} (thesis: v0 = 1 c_s, "
             f"t = 1/v0), resolution {_resolutions(snapshots)}; xy positions in a slab one "
             "spacing thick "
             "in z (blue: stream from x < 0). Thesis: SPH without viscosity penetrates fully, "
             "XSPH stops the streams, SPH alpha = 1 lets one layer through, aSPH more.")
    return fig, {"": pd.concat(frames, ignore_index=True), "numbers": pd.DataFrame(counts)}


def _when(ds):
    """'v0 = 5 c_s, t = 2/v0' for a snapshot."""
    a = ds.attrs
    return f"v0 = {a['v0']:g} c_s, t = {a['time'] * a['v0']:.3g}/v0"


def _final_layers(ds, histories):
    """Our layer count at the end of the run of snapshot `ds` (from its history)."""
    for h in histories:
        if all(h.attrs.get(k) == ds.attrs.get(k) for k in ("scheme", "lattice", "v0",
                                                           "resolution", "t_end", "sph_alpha",
                                                           "sph_epsilon", "sph_integrator")):
            return penetration_count(h.crossed_fraction.values[-1])
    raise InputError(f"no history for the run {ds.attrs['scheme']} v0={ds.attrs['v0']}")


def fig2_3(snapshots, histories=()):
    """Fig 2.3: alpha of the particles of the aSPH run of Fig 2.2 against x."""
    plt = _plt()
    ds = _one(snapshots, "Fig 2.3", scheme="asph")
    free = ds.boundary.values == 0
    df = pd.DataFrame({"x": ds.x.values[free], "alpha": ds.alpha.values[free],
                       "stream": ds.stream.values[free]})
    fig, ax = plt.subplots(figsize=(6, 4.2))
    ax.scatter(df.x, df.alpha, s=3, color="tab:green", lw=0)
    ax.set_xlim(-1.5, 1.5)
    ax.set_xlabel("x")
    ax.set_ylabel("alpha")
    peak = float(df.alpha.max())
    ax.set_title(f"aSPH, offset lattice, {_when(ds)}: max alpha {peak:.2f} (thesis 0.8 at "
                 "v0 = 1, t = 1/v0)", fontsize=9)
    _caption(fig, f"galsph, cf. thesis Fig 2.3: alpha of the particles of the aSPH run of "
             f"Fig 2.2, resolution {ds.attrs['resolution']}.")
    return fig, {"": df, "numbers": pd.DataFrame([{"alpha_max": peak, "thesis": 0.8,
                                                   "time": ds.attrs["time"]}])}


def fig2_4(snapshots, histories=()):
    """Fig 2.4: the XSPH, v0 = 5 (Mach 10) run at t = 2/v0 with its penetrating layers."""
    plt = _plt()
    ds = _one(snapshots, "Fig 2.4", scheme="xsph")
    layers = _final_layers(ds, histories)
    df = _xy_data(ds, "XSPH")
    fig, ax = plt.subplots(figsize=(7, 4.5))
    _xy_panel(ax, df.x.values, df.y.values, df.stream.values,
              f"XSPH, Mach {2 * ds.attrs['v0']:g}, {_when(ds)}: {layers} layers past x = 0 "
              "(thesis example: 4)")
    ax.set_xlim(-0.6, 0.6)
    _caption(fig, f"galsph, cf. thesis Fig 2.4: offset lattice, resolution "
             f"{ds.attrs['resolution']}; xy positions in a slab one spacing thick in z.")
    return fig, {"": df, "numbers": pd.DataFrame([{"layers_past_x0": layers, "thesis": 4}])}


# --- Figs 2.5-2.7: max alpha against time --------------------------------------------------

def _alpha_lines(ax, curves, styles):
    for name, g in curves.groupby("curve", sort=False):
        ax.plot(g.t_v0, g.alpha_max, label=name, **styles.get(name, {}))
    ax.set_xlabel("t v0")
    ax.set_ylabel("max alpha")
    ax.legend(fontsize=7)


def fig2_5(snapshots, histories):
    """Fig 2.5: max alpha against t v0 for aSPH and aXSPH, offset lattice, v0 = 1, 2, 20 (all
    v0 of the histories in the CSV), and the peaks beside Section 2.4.1's."""
    plt = _plt()
    runs = [h for h in histories if h.attrs["scheme"] in ("asph", "axsph")
            and h.attrs["lattice"] == "offset"]
    if not runs:
        raise InputError("Fig 2.5: no aSPH/aXSPH offset-lattice history")
    def label(a):
        name = f"{ch2.SCHEME_LABELS[a['scheme']]} v0={a['v0']:g}"
        return name + (f" (to {a['t_end'] * a['v0']:g}/v0)" if a["t_end"] * a["v0"] > 4.01 else "")

    curves = ch2.alpha_histories(runs, label)
    shown = curves[curves.v0.isin([1.0, 2.0, 20.0])]
    fig, ax = plt.subplots(figsize=(7, 4.8))
    _alpha_lines(ax, shown, {})
    _caption(fig, f"galsph, cf. thesis Fig 2.5: max alpha against time for aSPH and aXSPH, "
             f"offset lattice, resolution {_resolutions(runs)}, v0 = 1, 2, 20 c_s. Thesis peaks "
             "(aSPH): 0.8, 1.4 (v0 = 1, 2), 2.3, 2.6 (v0 = 5, 10), ~3.5 eventually for v0 = 20.")
    return fig, {"": curves, "numbers": ch2.alpha_peaks(runs)}


def fig2_6(snapshots, histories):
    """Fig 2.6: max alpha against time, aSPH, Mach 10, the three lattices."""
    plt = _plt()
    runs = [_one(histories, f"Fig 2.6 {lat}", scheme="asph", lattice=lat, v0=5.0)
            for lat in ("unaligned", "cubic", "offset")]
    curves = ch2.alpha_histories(runs, lambda a: a["lattice"])
    fig, ax = plt.subplots(figsize=(7, 4.8))
    _alpha_lines(ax, curves, {"unaligned": {"ls": "-"}, "cubic": {"ls": ":"},
                              "offset": {"ls": "--"}})
    _caption(fig, f"galsph, cf. thesis Fig 2.6: max alpha against time, aSPH, Mach 10 "
             f"(v0 = 5), resolution {_resolutions(runs)}: unaligned (solid), cubic (dotted), "
             "offset (dashed). Thesis: minimal variation between distributions.")
    return fig, {"": curves, "numbers": ch2.alpha_peaks(runs)}


def fig2_7(snapshots, histories):
    """Fig 2.7: max alpha against time, aSPH, Mach 10, unaligned lattice, four resolutions."""
    plt = _plt()
    runs = sorted([h for h in histories if h.attrs["scheme"] == "asph"],
                  key=lambda h: h.attrs["resolution"])
    if not runs:
        raise InputError("Fig 2.7: no aSPH history")
    curves = ch2.alpha_histories(runs, lambda a: f"resolution {a['resolution']}")
    styles = dict(zip(curves.curve.unique(), ({"ls": "-"}, {"ls": ":"}, {"ls": "--"},
                                              {"ls": "-."}, {"ls": "-", "lw": 0.5})))
    fig, ax = plt.subplots(figsize=(7, 4.8))
    _alpha_lines(ax, curves, styles)
    _caption(fig, f"galsph, cf. thesis Fig 2.7: max alpha against time, aSPH, Mach 10, "
             f"unaligned lattice, resolutions {_resolutions(runs)}. Thesis: the peak does not "
             "depend on resolution; alpha rises slightly faster at higher resolution.")
    return fig, {"": curves, "numbers": ch2.alpha_peaks(runs)}


# --- Figs 2.8-2.11: against the analytic solution -------------------------------------------

def _profile_frame(ds, x):
    a = ds.attrs
    names = ("vx", "u") if a["eos"] == "adiabatic" else ("vx",)
    prof = smoothed_profile(ds, x, names)
    rho, vx, u = analytic_profile(x, a["time"], a["eos"], a["v0"], a["sph_gamma"])
    frame = pd.DataFrame({"scheme": a["scheme"], "kind": "smoothed y=z=0", "x": x,
                          "rho": prof["rho"], "vx": prof["vx"],
                          "rho_analytic": rho, "vx_analytic": vx})
    if a["eos"] == "adiabatic":
        frame["u"] = prof["u"]
        frame["u_analytic"] = u
    return frame


def _analytic_line(ax, x, y):
    ax.plot(x, y, "k--", lw=1.0)


def _scheme_runs(snapshots, number):
    """One run per scheme, in the thesis's order (SPH, XSPH, aSPH, aXSPH); a scheme may be
    missing, none may appear twice."""
    present = [s for s in ch2.SCHEMES if any(d.attrs.get("scheme") == s for d in snapshots)]
    if not present:
        raise InputError(f"Fig {number}: no run of any scheme")
    return [_one(snapshots, f"Fig {number} {s}", scheme=s) for s in present]


def _isothermal_figure(snapshots, figure, number, x_half):
    plt = _plt()
    runs = _scheme_runs(snapshots, number)
    a0 = runs[0].attrs
    x = np.linspace(-x_half, x_half, 401)
    fig, axes = plt.subplots(len(runs), 2, figsize=(9, 2.75 * len(runs) + 0.5), sharex=True,
                             squeeze=False)
    frames = []
    for row, ds in zip(axes, runs):
        s = ds.attrs["scheme"]
        sel = ch2.layer_particles(ds)
        prof = _profile_frame(ds, x)
        frames.append(pd.DataFrame({"scheme": s, "kind": "particle", "x": ds.x.values[sel],
                                    "rho": ds.rho.values[sel], "vx": ds.vx.values[sel]}))
        frames.append(prof)
        for ax, q in zip(row, ("rho", "vx")):
            ax.plot(ds.x.values[sel], ds[q].values[sel], "+", color="tab:blue", ms=3)
            ax.plot(x, prof[q], color="tab:red", lw=1.2)
            _analytic_line(ax, x, prof[f"{q}_analytic"])
            ax.set_ylabel(f"{ch2.SCHEME_LABELS[s]}: {'density' if q == 'rho' else 'v_x'}")
    for ax in axes[-1]:
        ax.set_xlabel("x")
        ax.set_xlim(-x_half, x_half)
    _caption(fig, f"galsph, cf. thesis Fig {number}: isothermal Mach {2 * a0['v0']:g} shock at "
             f"t = {a0['time']:g}, unaligned lattice, resolution {_resolutions(runs)}: "
             "particles of one lattice sheet (blue +), smoothed profile along y = z = 0 (red), "
             "analytic solution eqs 2.19-2.20 (dashed).")
    return fig, {"": pd.concat(frames, ignore_index=True),
                 "numbers": ch2.profile_numbers(runs, figure)}


def fig2_8(snapshots, histories=()):
    """Fig 2.8: isothermal Mach 2 at t = 1, four schemes, against eqs 2.19-2.20."""
    return _isothermal_figure(snapshots, "fig2.8", "2.8", 2.0)


def fig2_9(snapshots, histories=()):
    """Fig 2.9: isothermal Mach 20 at t = 0.25, four schemes, against eqs 2.19-2.20."""
    return _isothermal_figure(snapshots, "fig2.9", "2.9", 0.3)


def _adiabatic_figure(snapshots, figure, number, x_half):
    plt = _plt()
    runs = _scheme_runs(snapshots, number)
    a0 = runs[0].attrs
    x = np.linspace(-x_half, x_half, 401)
    fig, axes = plt.subplots(2, 2, figsize=(10, 8))
    frames = []
    for ds in runs:
        s = ds.attrs["scheme"]
        prof = _profile_frame(ds, x)
        frames.append(prof)
        for ax, q in zip(axes.ravel()[:3], ("rho", "vx", "u")):
            ax.plot(x, prof[q], color=COLOURS[s], lw=1.2, label=ch2.SCHEME_LABELS[s])
        if s in ("asph", "axsph"):
            free = ds.boundary.values == 0
            axes[1, 1].plot(ds.x.values[free], ds.alpha.values[free], MARKERS[s], ms=2,
                            color=COLOURS[s], label=ch2.SCHEME_LABELS[s])
            frames.append(pd.DataFrame({"scheme": s, "kind": "particle alpha",
                                        "x": ds.x.values[free], "alpha": ds.alpha.values[free]}))
    for ax, q, label in zip(axes.ravel()[:3], ("rho", "vx", "u"),
                            ("density", "v_x", "thermal energy u")):
        _analytic_line(ax, x, frames[0][f"{q}_analytic"])
        ax.set_ylabel(label)
        ax.set_xlabel("x")
    axes[1, 1].set_xlim(-x_half, x_half)
    axes[1, 1].set_ylabel("alpha (particles)")
    axes[1, 1].set_xlabel("x")
    axes[0, 0].legend(fontsize=7)
    axes[1, 1].legend(fontsize=7)
    _caption(fig, f"galsph, cf. thesis Fig {number}: adiabatic (gamma = 5/3) Mach "
             f"{2 * a0['v0']:g} shock (v0 in units of c_s = sqrt(gamma)) at t = {a0['time']:g}, "
             f"unaligned lattice, resolution {_resolutions(runs)}: smoothed profiles along "
             "y = z = 0, analytic eqs 2.15-2.18 (dashed, velocities converted to sqrt(p0/rho0) "
             "units); bottom right: alpha of the particles. The excess u at x = 0 is wall heating.")
    return fig, {"": pd.concat(frames, ignore_index=True),
                 "numbers": ch2.profile_numbers(runs, figure)}


def fig2_10(snapshots, histories=()):
    """Fig 2.10: adiabatic Mach 2 at t = 1, four schemes, against eqs 2.15-2.18."""
    return _adiabatic_figure(snapshots, "fig2.10", "2.10", 2.5)


def fig2_11(snapshots, histories=()):
    """Fig 2.11: adiabatic Mach 20 at t = 0.1, four schemes, against eqs 2.15-2.18."""
    return _adiabatic_figure(snapshots, "fig2.11", "2.11", 1.0)


# --- past the thesis ----------------------------------------------------------------------------

def speed_accuracy(snapshots, histories=(), window=1.0):
    """L1 density error in |x| < window against wall-clock time (left) and CPU time (right,
    what a busy shared machine does not inflate): four schemes, both integrators, each
    resolution; the Pareto front in wall time (best accuracy for the cost) marked."""
    plt = _plt()
    df = ch2.speed_accuracy(snapshots, window)
    mach = sorted(df.mach.unique())
    fig, axes = plt.subplots(1, 2, figsize=(12, 5.5), sharey=True)
    for ax, cost in zip(axes, ("wall_time_s", "cpu_time_s")):
        for (s, integ), g in df.groupby(["scheme", "integrator"]):
            g = g.dropna(subset=["l1"]).sort_values("resolution")
            ax.plot(g[cost], g.l1, "-" if integ == "rk2" else ":", color=COLOURS[s],
                    marker=MARKERS[s], label=f"{ch2.SCHEME_LABELS[s]} {integ}")
            for _, r in g.iterrows():
                ax.annotate(str(r.resolution), (r[cost], r.l1), fontsize=6,
                            textcoords="offset points", xytext=(3, 3))
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.xaxis.set_minor_formatter(plt.NullFormatter())  # crowded on a short decade
    front = df[df.pareto].sort_values("wall_time_s")
    axes[0].plot(front.wall_time_s, front.l1, color="k", lw=3, alpha=0.2, label="Pareto front")
    axes[0].set_xlabel(f"wall-clock time [s] ({int(df.threads.max())} thread(s))")
    axes[1].set_xlabel("CPU time [s]")
    axes[0].set_ylabel(f"relative L1 density error, |x| < {window:g}")
    axes[0].legend(fontsize=7, ncol=2)
    _caption(fig, f"galsph, beyond thesis Figs 2.8-2.9: isothermal Mach "
             f"{', '.join(f'{m:g}' for m in mach)} at t = {df.time.max():g}, unaligned lattice, "
             f"resolutions {_resolutions(snapshots)} (labels): error of the smoothed density "
             "along y = z = 0 against eqs 2.19-2.20 versus the cost of the run; solid RK2, "
             "dotted leapfrog.")
    return fig, {"": df, "numbers": df[df.pareto]}


def penetration_mach(snapshots, histories):
    """Layers past x = 0 at 2/v0 and 4/v0 against Mach per scheme, offset lattice, with the
    free-streaming count and Table 2.1."""
    plt = _plt()
    df = ch2.penetration_vs_mach(histories)
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.6), sharey=True)
    for ax, k in zip(axes, (2, 4)):
        for s, g in df.groupby("scheme"):
            ax.plot(g.mach, g[f"layers_t{k}"], "-", marker=MARKERS[s], color=COLOURS[s],
                    label=f"{ch2.SCHEME_LABELS[s]} (ours)")
            ax.plot(g.mach, g[f"thesis_t{k}"], "--", marker=MARKERS[s], color=COLOURS[s],
                    alpha=0.5, label=f"{ch2.SCHEME_LABELS[s]} (thesis)")
        free = ch2.free_streaming_layers(int(df.resolution.iloc[0]), k)
        ax.axhline(free, color="k", lw=0.8, ls=":", label=f"free streaming ({free})")
        ax.set_xscale("log")
        ax.set_xlabel("Mach number 2 v0")
        ax.set_title(f"t = {k}/v0", fontsize=9)
    axes[0].set_ylabel("layers past x = 0")
    axes[1].legend(fontsize=6, ncol=2)
    _caption(fig, f"galsph, beyond thesis Table 2.1: particle penetration on the offset lattice "
             f"against Mach number up to {df.mach.max():g} (v0 = {df.v0.max():g}), resolution "
             f"{_resolutions(histories)}; dashed: thesis Table 2.1 (its free-streaming count is "
             f"9 and 18 layers, ours {df.free_t4.iloc[0] // 2} and {df.free_t4.iloc[0]}).")
    return fig, {"": df, "numbers": ch2.penetration_onset(df)}


def courant(snapshots, histories, window=0.25):
    """Mach 20: status and L1 error of each Courant factor's run, per integrator, with the
    force criterion (f = 0.25) and without it; the first guard trip marked."""
    plt = _plt()
    df = ch2.courant_study(snapshots, histories, window)
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.6), sharey=True)
    for ax, (ff, g_ff) in zip(axes, df.groupby("force_factor")):
        for integ, g in g_ff.groupby("integrator"):
            colour = "tab:blue" if integ == "rk2" else "tab:orange"
            ok = g[g.status == "completed"]
            ax.plot(ok.courant, ok.l1, "-o", color=colour, label=f"{integ}: completed")
            bad = g[g.status == "guard"]
            for _, r in bad.iterrows():
                ax.axvline(r.courant, color=colour, ls=":", lw=1)
            if len(bad):
                ax.plot(bad.courant, np.full(len(bad), ok.l1.max() if len(ok) else 1.0), "x",
                        color=colour, ms=9, label=f"{integ}: guard tripped")
        ax.axvline(0.3, color="k", lw=0.8, ls="--", label="default C = 0.3")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("Courant factor C")
        ax.set_title("force criterion f = 0.25 (default)" if ff < 1 else
                     f"force criterion off (f = {ff:g})", fontsize=9)
        ax.legend(fontsize=7)
    axes[0].set_ylabel(f"relative L1 density error, |x| < {window:g}")
    a = snapshots[0].attrs
    _caption(fig, f"galsph, beyond the thesis: isothermal Mach {2 * a['v0']:g} ({a['scheme']}, "
             f"unaligned lattice, resolution {_resolutions(snapshots)}, t = {a['t_end']:g}) "
             "for increasing Courant factor; x: the engine's guard stopped the run.")
    return fig, {"": df, "numbers": ch2.courant_limits(df)}


def source_term(snapshots, histories):
    """Shock density and peak alpha against the source factor (Section 2.4.2)."""
    plt = _plt()
    df = ch2.source_term_study(histories)
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.6))
    for s, g in df.groupby("scheme"):
        axes[0].plot(g.source_factor, 100 * g.rho_change, "-", marker=MARKERS[s],
                     color=COLOURS[s], label=ch2.SCHEME_LABELS[s])
        axes[1].plot(g.source_factor, g.alpha_ratio, "-", marker=MARKERS[s], color=COLOURS[s],
                     label=ch2.SCHEME_LABELS[s])
    thesis = df.dropna(subset=["thesis_rho_change"]).drop_duplicates("source_factor")
    axes[0].plot(thesis.source_factor, 100 * thesis.thesis_rho_change, "k*", ms=10,
                 label="thesis")
    axes[1].plot(df.source_factor.unique(), df.source_factor.unique(), "k--",
                 label="thesis: same factor")
    axes[0].set_ylabel("change of the shock density [%]")
    axes[1].set_ylabel("peak alpha / peak alpha at factor 1")
    for ax in axes:
        ax.set_xscale("log")
        ax.set_xlabel("factor on the source term of eq 2.12")
        ax.legend(fontsize=7)
    _caption(fig, f"galsph, cf. thesis Section 2.4.2 / Table 2.2: offset lattice, v0 = 5, "
             f"t = 4/v0, resolution {_resolutions(histories)}; shock density = mean density "
             "of the particles inside the analytic shocked region. Thesis: -15% at x4, -33% at "
             "x10, alpha rising by the same factor.")
    return fig, {"": df, "numbers": df.dropna(subset=["thesis_rho_change"])}


def neighbour_floor(snapshots, histories=()):
    """Fig 2.9 (isothermal Mach 20) with and without the neighbour-number floor, per scheme:
    the smoothed density along y = z = 0 beside eq 2.19 (left) and the particles' h in the
    shocked gas against the lattice spacing d (right: below 2h = d/sqrt(2) a particle's
    kernel stays inside its own x-column)."""
    plt = _plt()
    study = ch2.neighbour_floor_study(snapshots)
    schemes = [s for s in ch2.SCHEMES if s in set(study.scheme)]
    a0 = snapshots[0].attrs
    x = np.linspace(-0.3, 0.3, 301)
    fig, axes = plt.subplots(len(schemes), 2, figsize=(10, 2.6 * len(schemes) + 0.6),
                             sharex=True, squeeze=False)
    frames = []
    for row, scheme in zip(axes, schemes):
        for ds in sorted((d for d in snapshots if d.attrs["scheme"] == scheme),
                         key=lambda d: int(d.attrs.get("sph_min_neighbours", 0))):
            floor = int(ds.attrs.get("sph_min_neighbours", 0))
            label = f"floor {floor}" if floor else "eq 2.7 alone"
            colour = "tab:green" if floor else "tab:red"
            prof = _profile_frame(ds, x).assign(min_neighbours=floor)
            frames.append(prof)
            row[0].plot(x, prof.rho, color=colour, label=label)
            free = (ds.boundary.values == 0) & (np.abs(ds.x.values) < 0.3)
            row[1].plot(ds.x.values[free], ds.h.values[free] * ds.attrs["resolution"], ".",
                        color=colour, ms=1.5, label=label)
        _analytic_line(row[0], x, prof.rho_analytic)
        row[0].set_yscale("log")
        row[0].set_ylabel(f"{ch2.SCHEME_LABELS[scheme]}: density")
        row[1].axhline(0.5 / np.sqrt(2.0), color="k", lw=0.8, ls=":")
        row[1].set_yscale("log")
        row[1].set_ylabel("h / d")
        row[0].legend(fontsize=7)
    for ax in axes[-1]:
        ax.set_xlabel("x")
    _caption(fig, f"galsph, cf. thesis Fig 2.9: isothermal Mach {2 * a0['v0']:g} at "
             f"t = {a0['time']:g}, unaligned lattice, resolution {_resolutions(snapshots)}, "
             "with eq 2.7's h alone (red) and with the neighbour-number floor (green); "
             "dashed: eq 2.19. Right: h of the particles over the lattice spacing d; dotted: "
             "2h = d/sqrt(2), the distance to the nearest x-column of the unaligned lattice, "
             "below which a kernel sees only its own column.")
    return fig, {"": pd.concat(frames, ignore_index=True),
                 "numbers": ch2.neighbour_floor_effect(study)}


def failure_map(snapshots, histories):
    """Where each method fails: per scheme a grid of Mach number against resolution, coloured
    by the shock density over the analytic one, each cell labelled with the penetrated fraction
    of free streaming and the CPU time; failing cells crossed, guard trips marked 'G'."""
    plt = _plt()
    from matplotlib.colors import TwoSlopeNorm

    df = ch2.failure_map(histories)
    machs, resolutions = sorted(df.mach.unique()), sorted(df.resolution.unique())
    schemes = [s for s in ch2.SCHEMES if s in set(df.scheme)]
    fig, axes = plt.subplots(1, len(schemes), figsize=(3.6 * len(schemes) + 1.2, 4.2),
                             sharey=True, squeeze=False)
    norm = TwoSlopeNorm(0.0, -1.5, 1.5)
    for ax, scheme in zip(axes[0], schemes):
        g = df[df.scheme == scheme]
        grid = np.full((len(resolutions), len(machs)), np.nan)
        for _, r in g.iterrows():
            grid[resolutions.index(r.resolution), machs.index(r.mach)] = np.log10(
                r.rho_shock_over_analytic)
        im = ax.imshow(grid, origin="lower", cmap="RdBu_r", norm=norm, aspect="auto")
        for _, r in g.iterrows():
            i, j = resolutions.index(r.resolution), machs.index(r.mach)
            if r.status == "guard":
                ax.text(j, i, "G", ha="center", va="center", fontsize=12, weight="bold")
                continue
            if r.fails:
                ax.plot(j, i, "x", color="k", ms=22, mew=1, alpha=0.6)
            ax.text(j, i, f"{100 * r.penetration_fraction:.0f}%\n{r.cpu_time_s:.0f}s",
                    ha="center", va="center", fontsize=6)
        ax.set_xticks(range(len(machs)), [f"{m:g}" for m in machs])
        ax.set_yticks(range(len(resolutions)), [str(r) for r in resolutions])
        ax.set_xlabel("Mach number 2 v0")
        ax.set_title(ch2.SCHEME_LABELS[scheme], fontsize=9)
    axes[0][0].set_ylabel("particles per unit length")
    fig.subplots_adjust(right=0.9, wspace=0.08)
    fig.colorbar(im, cax=fig.add_axes([0.92, 0.15, 0.012, 0.7]),
                 label="log10 shock density / analytic")
    t_v0 = ", ".join(f"{t:g}" for t in sorted(df.t_end_v0.unique()))
    _caption(fig, f"galsph, beyond the thesis: isothermal colliding flows on the unaligned "
             f"lattice, resolutions {', '.join(str(r) for r in resolutions)}, at t = {t_v0}/v0; "
             f"labels: layers past x = 0 as a fraction of free streaming, and CPU time. "
             f"Crossed: the run fails (shock density off the analytic "
             f"by more than x{ch2.FAILURE_DENSITY_FACTOR:g}, or more than "
             f"{100 * ch2.FAILURE_PENETRATION:.0f}% of the layers through); G: the engine's "
             "guard stopped it.")
    return fig, {"": df, "numbers": ch2.failure_regions(df)}


FIGURES = {
    "fig2_1": fig2_1, "fig2_2": fig2_2, "fig2_3": fig2_3, "fig2_4": fig2_4, "fig2_5": fig2_5,
    "fig2_6": fig2_6, "fig2_7": fig2_7, "fig2_8": fig2_8, "fig2_9": fig2_9, "fig2_10": fig2_10,
    "fig2_11": fig2_11, "ch2_speed_accuracy": speed_accuracy,
    "ch2_penetration_mach": penetration_mach, "ch2_courant": courant,
    "ch2_source_term": source_term, "ch2_failure_map": failure_map,
    "ch2_neighbour_floor": neighbour_floor,
}


def save_figure(fig, path):
    """Write a figure as PNG atomically with its caption (`_caption`) in the metadata."""
    caption = getattr(fig, "galsph_caption", "")
    save_png(fig, path, caption.split(":")[0], caption)
