"""Cloud mass spectra of thesis Section 6.2.2-6.2.3 (Figs 6.10, 6.12) from `galsph clumps` catalogues.

fig6_10  Fig 6.10: dN/dM of the CF1 clumps (> 30 particles) of the two-phase (solid) and the
         single-phase 50 K (dotted) runs at 100 Myr, with their ML power-law fits and a
         reference slope M^-2.35
fig6_12  Fig 6.12: the same for the arm (dotted) and interarm (solid) clumps of one catalogue
slopes   one row per catalogue x region (all, arm, interarm): our slopes beside the thesis's

The spectrum is dN/dM ~ M^-alpha of the clumps' H2 mass (`mass_h2`, Msun) for the clumps with
more than `min_particles` member particles (thesis: "> 30 particles"; the cut is strict, as the
thesis's wording). Regions come from the catalogue's `arm` flag (arm: True, interarm: False).

Slope. alpha is the maximum-likelihood fit of `galsph.analysis.mass_spectrum.fit_power_law`
(unbiased closed form, no upper cut), with its 1 sigma error and the KS distance of the masses
from the fitted law; the least-squares slope of the binned spectrum (5 bins per decade) is given
beside it for comparison only (it is biased at these counts; see that module).

Lower mass m_min of the fit (the rule). By default m_min is the smallest mass among the clumps
that pass the particle cut: the thesis fits "the clumps of > 30 particles", so the particle cut
is its completeness limit, and at the tens to hundreds of clumps per region a data-driven choice
(the m_min minimising the KS distance, Clauset et al. 2009) jumps between values from one
catalogue to the next and is not robust.  `m_min` (`--m-min`) overrides it: then only the
clumps of mass >= m_min enter the fit (`n_fit`), and the plotted spectrum starts there.  The KS
distance is reported so that a poor power law shows.  With fewer than MIN_CLUMPS (5) clumps in
the fit the slopes are NaN (not an error) and the `note` column says why; a catalogue with no
clumps at all gives NaN rows too.

Two-phase or single-phase is read from the catalogue's `run` attribute (`phase_of`): a run named
'two-phase' (or 'two_phase', 'twophase', 'multi-phase', 'multiphase', any case) is the thesis's
multi-phase run, any other name its single-phase 50 K run.  `thesis_slope` gives the thesis's
alpha for a catalogue (NaN where the thesis quotes none).

Each figure is written with the CSV of what it plots (same name, .csv) and
`<name>_numbers.csv` (figure, quantity, thesis, thesis_n, galsph, galsph_n, units, note), the
layout of `galsph.plots.ch5`.

    python -m galsph.plots.cloud_spectra PRODUCT --help
"""
import math
import sys
from pathlib import Path

import numpy as np
import pandas as pd

from ..analysis.mass_spectrum import binned_least_squares_slope, fit_power_law, mass_spectrum
from ..errors import InputError
from .common import (checked_numbers, checked_output, input_errors, read_input,
                     pyplot as _plt, save_png as _save, write_csv as _write_csv, write_numbers)

MIN_PARTICLES = 30  # thesis: clumps of "> 30 particles"
MIN_CLUMPS = 5  # fewer clumps than this in a fit: NaN slopes, with a note
BINS_PER_DECADE = 5
REFERENCE_ALPHA = 2.35  # the slope drawn on Fig 6.10
REGIONS = ("all", "arm", "interarm")
TWO_PHASE, SINGLE_PHASE = "two-phase", "single-phase"
_TWO_PHASE_NAMES = {"two-phase", "two_phase", "twophase", "two phase", "multi-phase",
                    "multi_phase", "multiphase", "multi phase"}
THESIS_N = {TWO_PHASE: "6e6", SINGLE_PHASE: "4e6"}  # particles of the thesis runs (Sec 6.1)
# alpha of dN/dM ~ M^-alpha quoted in Sections 6.2.2-6.2.3: (method, phase, time_myr, region)
THESIS_SLOPES = {
    ("cf1", TWO_PHASE, 100.0, "all"): 2.35,  # Fig 6.10
    ("cf1", SINGLE_PHASE, 100.0, "all"): 1.6,  # Fig 6.10
    ("cf2", TWO_PHASE, 100.0, "all"): 3.3,
    ("cf2", SINGLE_PHASE, 100.0, "all"): 2.6,
    ("cf1", TWO_PHASE, 200.0, "all"): 2.15,
    ("cf1", TWO_PHASE, 100.0, "arm"): 2.25,  # Fig 6.12
    ("cf1", TWO_PHASE, 100.0, "interarm"): 2.9,  # Fig 6.12, "a cut off in mass at ~3e4 Msun"
}
THESIS_INTERARM_CUTOFF = 3e4  # Msun
THESIS_INTERARM_TO_ARM = 1.0 / 7.0  # "the ratio of interarm to arm clouds is approximately 1:7"
THESIS_FRACTION_ABOVE_1E4 = {"interarm": 0.03, "arm": 0.06}
SLOPE_COLUMNS = ["catalogue", "run", "method", "time_myr", "region", "min_particles",
                 "n_clumps", "n_fit", "m_min", "m_max", "alpha", "alpha_error", "ks_distance",
                 "binned_alpha", "binned_alpha_error", "thesis_alpha", "snapshot_particles",
                 "note"]


# --- the thesis's numbers ---------------------------------------------------------------------

def phase_of(run):
    """'two-phase' for a run named two-phase (also two_phase, twophase, multi-phase, multiphase;
    any case), else 'single-phase' (the thesis's other run, the single-phase 50 K disk)."""
    name = str(run).strip().lower()
    return TWO_PHASE if name in _TWO_PHASE_NAMES else SINGLE_PHASE


def thesis_slope(run, method, time_myr, region="all"):
    """The thesis's alpha (dN/dM ~ M^-alpha) for the clumps of `method` ('cf1'/'cf2') of `run`
    (`phase_of`: 'two-phase' or any other name = single-phase 50 K) at `time_myr` (matched
    within 1 Myr) in `region` ('all', 'arm', 'interarm'); NaN where the thesis quotes none:
    CF1 two-phase 2.35 (100 Myr), 2.15 (200 Myr), arm 2.25 and interarm 2.9 (100 Myr); CF1
    single-phase 1.6; CF2 two-phase 3.3, single-phase 2.6 (100 Myr)."""
    try:
        t = float(time_myr)
    except (TypeError, ValueError):
        return math.nan
    key = (str(method).lower(), phase_of(run), region)
    for (m, p, tt, r), alpha in THESIS_SLOPES.items():
        if (m, p, r) == key and abs(t - tt) <= 1.0:
            return alpha
    return math.nan


# --- catalogues and fits ----------------------------------------------------------------------

CATALOGUE_VARIABLES = ("mass_h2", "n_particles", "arm")  # what a catalogue must hold


def load_catalogue(path, flag="--catalogues"):
    """A `galsph clumps` catalogue (without its per-particle variables); InputError (naming
    `flag`) unless one."""
    need = CATALOGUE_VARIABLES
    ds = read_input(flag, path, "clumps", need, ("method",),
                    expected="a galsph clumps catalogue")
    if ds.attrs.get("method") not in ("cf1", "cf2"):
        raise InputError(f"{flag}: {path} is not a galsph clumps catalogue (its method is "
                         f"{ds.attrs.get('method')!r}, not cf1 or cf2)")
    if any(ds[v].dims != ("clump",) for v in need):
        raise InputError(f"{flag}: {path} is not a galsph clumps catalogue ({', '.join(need)} "
                         "must lie on dimension `clump`)")
    ds = ds.drop_vars([v for v in ds.variables if "particle" in ds[v].dims])
    ds.attrs["source"] = str(path)
    return ds


def _label(ds):
    return str(ds.attrs.get("run", "?"))


def _time(ds):
    try:
        return float(ds.attrs.get("time_myr", math.nan))
    except (TypeError, ValueError):
        return math.nan


def _snapshot_n(ds):
    try:
        return int(ds.attrs.get("n_particles"))
    except (TypeError, ValueError):
        return 0


def clump_masses(ds, min_particles=MIN_PARTICLES, region="all"):
    """H2 masses (Msun) of the clumps of `ds` with more than `min_particles` particles in
    `region` ('all', 'arm': arm flag set, 'interarm': not set)."""
    if region not in REGIONS:
        raise InputError(f"region={region!r}: choose one of {', '.join(REGIONS)}")
    keep = ds["n_particles"].values > min_particles
    arm = ds["arm"].values.astype(bool)
    if region == "arm":
        keep &= arm
    elif region == "interarm":
        keep &= ~arm
    return ds["mass_h2"].values[keep].astype(float)


def region_fit(masses, m_min=None, bins_per_decade=BINS_PER_DECADE):
    """Slopes of one set of clump masses (module docstring): dict n_clumps, n_fit, m_min, m_max,
    alpha, alpha_error, ks_distance, binned_alpha, binned_alpha_error, note; NaN slopes with a
    note when fewer than MIN_CLUMPS clumps enter the fit."""
    m = np.asarray(masses, dtype=float).ravel()
    notes = []
    good = np.isfinite(m) & (m > 0)
    if not good.all():
        notes.append(f"{int((~good).sum())} clumps without a positive H2 mass left out")
        m = m[good]
    out = {"n_clumps": int(m.size), "n_fit": 0, "m_min": math.nan, "m_max": math.nan,
           "alpha": math.nan, "alpha_error": math.nan, "ks_distance": math.nan,
           "binned_alpha": math.nan, "binned_alpha_error": math.nan}
    lo = (float(m.min()) if m.size else math.nan) if m_min is None else float(m_min)
    used = m[m >= lo] if m.size else m
    out.update(n_fit=int(used.size), m_min=lo,
               m_max=float(used.max()) if used.size else math.nan)
    if used.size < MIN_CLUMPS:
        notes.append(f"{used.size} clumps in the fit (fewer than {MIN_CLUMPS}): no slope")
        out["note"] = "; ".join(notes)
        return out
    try:
        fit = fit_power_law(used, lo)
    except InputError as err:  # e.g. all masses equal
        notes.append(f"no slope: {err}")
        out["note"] = "; ".join(notes)
        return out
    out.update(alpha=fit.alpha, alpha_error=fit.alpha_error, ks_distance=fit.ks_distance)
    b_alpha, b_err, n_bins = binned_least_squares_slope(used, lo, bins_per_decade)
    out.update(binned_alpha=b_alpha, binned_alpha_error=b_err)
    if not np.isfinite(b_alpha):
        notes.append(f"binned slope: only {n_bins} non-empty bins")
    out["note"] = "; ".join(notes)
    return out


def slopes_table(catalogues, min_particles=MIN_PARTICLES, m_min=None,
                 bins_per_decade=BINS_PER_DECADE):
    """One row per catalogue x region (SLOPE_COLUMNS), with the thesis's alpha beside ours."""
    rows = []
    for ds in catalogues:
        run, method, t = _label(ds), ds.attrs["method"], _time(ds)
        for region in REGIONS:
            fit = region_fit(clump_masses(ds, min_particles, region), m_min, bins_per_decade)
            rows.append({"catalogue": Path(ds.attrs.get("source", "")).name, "run": run,
                         "method": method, "time_myr": t, "region": region,
                         "min_particles": min_particles, **fit,
                         "thesis_alpha": thesis_slope(run, method, t, region),
                         "snapshot_particles": _snapshot_n(ds)})
    return pd.DataFrame(rows, columns=SLOPE_COLUMNS)


def write_slopes(catalogues, out, min_particles=MIN_PARTICLES, m_min=None):
    table = slopes_table(catalogues, min_particles, m_min)
    _write_csv(table, out)
    return table


# --- figures ----------------------------------------------------------------------------------

def _spectrum(masses, fit, curve, ds, region, bins_per_decade):
    """The binned spectrum plotted for one curve, with the ML fit's dN/dM at the bin centres
    (normalised to the n_fit clumps above m_min)."""
    m = masses[masses >= fit["m_min"]] if np.isfinite(fit["m_min"]) else masses[:0]
    if m.size < 2:
        return pd.DataFrame(columns=["curve", "run", "method", "region", "m_lo", "m_hi",
                                     "m_mid", "n", "dndm", "dndm_err", "fit_dndm"])
    spec = mass_spectrum(m, bins_per_decade, fit["m_min"])
    a, lo, n = fit["alpha"], fit["m_min"], fit["n_fit"]
    spec["fit_dndm"] = n * (a - 1) / lo * (spec["m_mid"] / lo) ** -a if np.isfinite(a) \
        else np.nan
    spec.insert(0, "region", region)
    spec.insert(0, "method", ds.attrs["method"])
    spec.insert(0, "run", _label(ds))
    spec.insert(0, "curve", curve)
    return spec


def _draw(ax, spec, fit, style, color, label):
    if spec.empty:
        return
    s = spec[spec["n"] > 0]
    text = f"{label}: {fit['n_fit']} clumps"
    if np.isfinite(fit["alpha"]):
        text += rf", $\alpha$ = {fit['alpha']:.2f} $\pm$ {fit['alpha_error']:.2f}"
    ax.errorbar(s["m_mid"], s["dndm"], yerr=s["dndm_err"], ls=style, color=color, marker="o",
                ms=3, capsize=0, elinewidth=0.6, label=text)
    if np.isfinite(fit["alpha"]):
        mm = np.geomspace(fit["m_min"], max(fit["m_max"], fit["m_min"] * 1.01), 50)
        a = fit["alpha"]
        ax.plot(mm, fit["n_fit"] * (a - 1) / fit["m_min"] * (mm / fit["m_min"]) ** -a,
                color=color, lw=0.8, alpha=0.6)


def _spectrum_figure(curves, title, reference=None):
    """Axes with one spectrum per (spec, fit, style, color, label); the reference slope drawn
    from the first curve's first bin, a factor 3 above it."""
    plt = _plt()
    fig, ax = plt.subplots(figsize=(6.0, 4.6))
    drawn = False
    for spec, fit, style, color, label in curves:
        _draw(ax, spec, fit, style, color, label)
        drawn |= not spec.empty and bool((spec["n"] > 0).any())
    if reference is not None and drawn:
        base = next(spec for spec, *_ in curves if not spec.empty and (spec["n"] > 0).any())
        s = base[base["n"] > 0]
        m0, y0 = float(s["m_mid"].iloc[0]), 3 * float(s["dndm"].iloc[0])
        mm = np.geomspace(m0, m0 * 100, 20)
        ax.plot(mm, y0 * (mm / m0) ** -reference, "k--", lw=0.8,
                label=rf"$dN/dM \propto M^{{-{reference:g}}}$")
    if drawn:
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.legend(fontsize=7, frameon=False)
    else:
        ax.text(0.5, 0.5, "fewer than 2 clumps pass the particle cut in every curve",
                ha="center", va="center", transform=ax.transAxes, fontsize=8)
    ax.set_xlabel(r"M(H$_2$) [M$_\odot$]")
    ax.set_ylabel(r"dN/dM [M$_\odot^{-1}$]")
    ax.set_title(title, fontsize=9)
    fig.tight_layout()
    return fig


def _fmt(x, digits=3):
    return "" if x is None or not np.isfinite(x) else f"{x:.{digits}g}"


def _slope_rows(figure, what, fit, thesis, thesis_n, n_snap, extra=""):
    note = f"ML fit above m_min = {_fmt(fit['m_min'])} Msun, n = {fit['n_fit']}"
    if np.isfinite(fit["ks_distance"]):
        note += f", KS distance {_fmt(fit['ks_distance'], 2)}"
    note += (f"; {fit['note']}" if fit["note"] else "") + extra
    err = _fmt(fit["alpha_error"], 2)
    ours = f"{fit['alpha']:.2f} +- {err}" if np.isfinite(fit["alpha"]) else "nan"
    binned = f"{fit['binned_alpha']:.2f}" if np.isfinite(fit["binned_alpha"]) else "nan"
    return [(figure, f"alpha, {what} (ML)", _fmt(thesis), thesis_n, ours, n_snap, "1", note),
            (figure, f"alpha, {what} (binned least squares, for comparison)", _fmt(thesis),
             thesis_n, binned, n_snap, "1", f"{BINS_PER_DECADE} bins per decade from m_min; "
             "biased at small counts"),
            (figure, f"clumps in the fit, {what}", "", thesis_n, str(fit["n_fit"]), n_snap,
             "1", f"of {fit['n_clumps']} passing the particle cut")]


def _caption(figure, datasets, min_particles):
    runs = "; ".join(f"{_label(ds)} {ds.attrs['method'].upper()} at {_time(ds):g} Myr, "
                     f"N = {_snapshot_n(ds)}" for ds in datasets)
    return (f"Thesis {figure}: clump mass spectrum dN/dM of the H2 mass of the clumps with "
            f"> {min_particles:g} particles (thesis: > 30, 6e6-particle two-phase and 4e6 "
            f"single-phase runs). Ours: {runs}. ML power-law fits drawn as thin lines.")


def fig6_10(two_phase, single, out, min_particles=MIN_PARTICLES, m_min=None,
            bins_per_decade=BINS_PER_DECADE):
    """Fig 6.10: the spectra of two catalogues (two-phase solid, single-phase dotted), their ML
    fits and M^-2.35; writes out (PNG), its .csv and _numbers.csv. Returns the numbers."""
    curves, specs, rows = [], [], []
    for ds, style, color in ((two_phase, "-", "C3"), (single, ":", "C0")):
        masses = clump_masses(ds, min_particles)
        fit = region_fit(masses, m_min, bins_per_decade)
        label = f"{_label(ds)} ({ds.attrs['method'].upper()}, {_time(ds):g} Myr)"
        spec = _spectrum(masses, fit, label, ds, "all", bins_per_decade)
        curves.append((spec, fit, style, color, label))
        specs.append(spec)
        phase = phase_of(_label(ds))
        rows += _slope_rows("6.10", label, fit,
                            thesis_slope(_label(ds), ds.attrs["method"], _time(ds)),
                            THESIS_N[phase], _snapshot_n(ds))
        rows.append(("6.10", f"most massive clump, {label}", "3e5", THESIS_N[phase],
                     _fmt(float(masses.max())) if masses.size else "", _snapshot_n(ds),
                     "Msun", "thesis: ~3e5 Msun in both runs at 100 Myr (Section 6.2.2)"))
    n_two, n_one = (clump_masses(ds, min_particles).size for ds in (two_phase, single))
    rows.append(("6.10", "clumps single-phase / two-phase", "< 0.33", "4e6 / 6e6",
                 _fmt(n_one / n_two) if n_two else "", f"{_snapshot_n(single)} / "
                 f"{_snapshot_n(two_phase)}", "1", "thesis: Fig 6.9, a quarter of the disk; ours: "
                 "the whole catalogue, after the particle cut"))
    fig = _spectrum_figure(curves, "Fig 6.10: clump mass spectra (solid: two-phase, dotted: "
                           "single-phase)", REFERENCE_ALPHA)
    _save(fig, out, "Fig 6.10 (thesis Section 6.2.2): cloud mass spectra",
          _caption("Fig 6.10", (two_phase, single), min_particles))
    _write_csv(pd.concat([s for s in specs if not s.empty] or [specs[0]], ignore_index=True),
               Path(out).with_suffix(".csv"))
    return write_numbers(rows, out)


def fig6_12(ds, out, min_particles=MIN_PARTICLES, m_min=None, bins_per_decade=BINS_PER_DECADE):
    """Fig 6.12: the spectra of the arm (dotted) and interarm (solid) clumps of one catalogue,
    with their ML fits; writes out (PNG), its .csv and _numbers.csv. Returns the numbers."""
    curves, specs, rows, counts = [], [], [], {}
    n_snap, thesis_n = _snapshot_n(ds), THESIS_N[phase_of(_label(ds))]
    for region, style, color in (("interarm", "-", "C3"), ("arm", ":", "C0")):
        masses = clump_masses(ds, min_particles, region)
        counts[region] = masses
        fit = region_fit(masses, m_min, bins_per_decade)
        spec = _spectrum(masses, fit, region, ds, region, bins_per_decade)
        curves.append((spec, fit, style, color, region))
        specs.append(spec)
        rows += _slope_rows("6.12", f"{region} clumps", fit,
                            thesis_slope(_label(ds), ds.attrs["method"], _time(ds), region),
                            thesis_n, n_snap)
        frac = float(np.mean(masses > 1e4)) if masses.size else math.nan
        rows.append(("6.12", f"fraction of {region} clumps above 1e4 Msun",
                     _fmt(THESIS_FRACTION_ABOVE_1E4[region]), thesis_n, _fmt(frac), n_snap, "1",
                     f"of {masses.size} {region} clumps (Section 6.2.3)"))
    inter, arm = counts["interarm"], counts["arm"]
    rows.append(("6.12", "most massive interarm clump (the thesis's cut-off)",
                 _fmt(THESIS_INTERARM_CUTOFF), thesis_n, _fmt(float(inter.max()))
                 if inter.size else "", n_snap, "Msun", "thesis: interarm spectrum cut off at "
                 "~3e4 Msun"))
    rows.append(("6.12", "interarm : arm clouds", _fmt(THESIS_INTERARM_TO_ARM), thesis_n,
                 _fmt(inter.size / arm.size) if arm.size else "", n_snap, "1",
                 f"thesis ~1:7; ours {inter.size}:{arm.size} (Fig 6.11)"))
    fig = _spectrum_figure(curves, f"Fig 6.12: {_label(ds)} clumps (dotted: arm, solid: "
                           "interarm)")
    _save(fig, out, "Fig 6.12 (thesis Section 6.2.3): arm and interarm cloud mass spectra",
          _caption("Fig 6.12", (ds,), min_particles) + " Regions from the catalogue's arm flag.")
    _write_csv(pd.concat([s for s in specs if not s.empty] or [specs[0]], ignore_index=True),
               Path(out).with_suffix(".csv"))
    return write_numbers(rows, out)


# --- command line -----------------------------------------------------------------------------

COUNTS = {"fig6_10": 2, "fig6_12": 1}


def main(argv=None):
    """Command line: one product per call (see the module docstring)."""
    from .common import Parser

    parser = Parser(prog="python -m galsph.plots.cloud_spectra",
                     description="Cloud mass spectra of thesis Sections 6.2.2-6.2.3.")
    sub = parser.add_subparsers(dest="what", required=True)
    helps = {"fig6_10": ("Fig 6.10: two-phase and single-phase CF1 spectra",
                         "TWO_PHASE.nc SINGLE_PHASE.nc", "PNG"),
             "fig6_12": ("Fig 6.12: arm and interarm spectra", "CATALOGUE.nc", "PNG"),
             "slopes": ("slopes table, one row per catalogue x region", "CATALOGUE.nc", "CSV")}
    for name, (text, meta, kind) in helps.items():
        p = sub.add_parser(name, help=text)
        p.add_argument("--catalogues", nargs="+", required=True, metavar=meta)
        p.add_argument("--min-particles", type=float, default=MIN_PARTICLES, metavar="N",
                       help="keep clumps with more than N particles (default 30)")
        p.add_argument("--m-min", type=float, default=None, metavar="MSUN",
                       help="lower mass of the fit (default: the smallest mass passing the cut)")
        p.add_argument("--out", required=True, metavar=kind)
    args = parser.parse_args(argv)
    checked_output(parser, args.out, ".csv" if args.what == "slopes" else ".png")
    checked_numbers(parser, [("--min-particles", args.min_particles, 0, False),
                             ("--m-min", args.m_min, 0, True)])
    want = COUNTS.get(args.what)
    if want is not None and len(args.catalogues) != want:
        parser.error(f"{args.what}: give {want} catalogue{'s' if want > 1 else ''} "
                     f"(got {len(args.catalogues)})")
    with input_errors(parser, f"{args.what}: "):
        cats = [load_catalogue(p) for p in args.catalogues]
        options = {"min_particles": args.min_particles, "m_min": args.m_min}
        if args.what == "fig6_10":
            fig6_10(cats[0], cats[1], args.out, **options)
        elif args.what == "fig6_12":
            fig6_12(cats[0], args.out, **options)
        else:
            write_slopes(cats, args.out, **options)
    return 0


if __name__ == "__main__":
    sys.exit(main())
