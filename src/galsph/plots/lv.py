"""Longitude-velocity figures of thesis Section 5.4 (Figs 5.11-5.14) and Fig 6.13.

fig5_11  the clouds of the disk (x-y) with the two LSRs, (0, 6.5) and (0, 10.5) kpc (crosses),
         and the 1/8-of-the-disk sample outlined
fig5_12  V_LSR against galactic longitude of the sample's clouds seen from (0, 6.5) kpc; right
         panel the FCRAO CO survey (Heyer et al. 1998) when --survey gives it
fig5_13  the same; right panel the CO line survey of Yang et al. (2002) when --survey gives it
fig5_14  the same seen from (0, 10.5) kpc, the edge of the disk
fig6_13  the same as fig5_12 for a two-phase catalogue (Section 6.2.4)

    python -m galsph.plots.lv PRODUCT --catalogue CAT.nc --snapshot SNAP.nc --out FIG.png \
        [--survey FILE.csv --survey-l COL --survey-v COL] [--l-range L0 L1] [--wedge-centre DEG]

CAT.nc is a `galsph clumps` catalogue (Section 5.4: CF1 with 10 Msun of H2 per 5 pc cell,
`--method cf1 --threshold 10`), SNAP.nc the disk snapshot it was made from (the clouds'
velocities are their member particles' mass-weighted mean).  Conventions (longitude, V_LSR, the
1/8 wedge): galsph.analysis.lv.  Surveys are not shipped: --survey reads a CSV of the observed
catalogue with a longitude column (deg) and a V_LSR column (km/s), named by --survey-l/-v
(default l, v).  The x axis runs with longitude decreasing to the right, as observers draw l-v
diagrams; --l-range limits it (default all longitudes; FCRAO covers 102.49-141.54 deg).

Each writes the PNG, the CSV of the clouds plotted (clump, l_deg, v_lsr_kms, distance_kpc,
mass_h2_msun, x_kpc, y_kpc) and `<name>_numbers.csv` (thesis: 5044 clouds in the sample from
(0, 6.5); the surveys' object counts, 7724 FCRAO and 1331 Yang, are theirs, not ours).
"""
import sys
from pathlib import Path

import numpy as np
import pandas as pd

from ..analysis import lv
from .common import (checked_numbers, checked_output, input_errors, read_input, read_snapshot,
                     pyplot as _plt, save_png as _save, write_csv as _write_csv, write_numbers)

# what the inputs must hold: a cloud catalogue with its members (--catalogue) and a disk
# snapshot (--snapshot) to pair them by particle id
CATALOGUE_VARIABLES = ("clump", "particle", "x_centre", "y_centre", "mass_h2", "member_clump")
SNAPSHOT_VARIABLES = ("particle", "x", "y", "vx", "vy", "mass")

THESIS_SAMPLE = 5044          # "The grid based method gave a total of 5044 objects"
THESIS_N = "4e6"              # the 50 K run of Chapters 4-5 (Section 4.5)
SURVEYS = {"fig5_12": ("FCRAO CO survey (Heyer et al. 1998)", 7724),
           "fig5_13": ("CO molecular line survey (Yang et al. 2002)", 1331)}
PRODUCTS = {
    "fig5_11": ("5.11", lv.LSR_SUN, "the clouds of the disk and the two LSRs"),
    "fig5_12": ("5.12", lv.LSR_SUN, "V_LSR against longitude from (0, 6.5) kpc [+ FCRAO]"),
    "fig5_13": ("5.13", lv.LSR_SUN, "V_LSR against longitude from (0, 6.5) kpc [+ Yang 2002]"),
    "fig5_14": ("5.14", lv.LSR_EDGE, "V_LSR against longitude from (0, 10.5) kpc"),
    "fig6_13": ("6.13", lv.LSR_SUN, "V_LSR against longitude from (0, 6.5) kpc, two-phase"),
}
SURVEY_HINT = ("no survey drawn: add one with --survey FILE.csv --survey-l COL --survey-v COL "
               "(longitude deg, V_LSR km/s)")


def cloud_table(cat, snap, lsr_xy, potential):
    """Every clump of the catalogue with its longitude, V_LSR and distance from lsr_xy."""
    vx, vy = lv.cloud_velocities(cat, snap)
    x = cat["x_centre"].values.astype(np.float64)
    y = cat["y_centre"].values.astype(np.float64)
    lon, vl, dist = lv.lsr_view(x, y, vx, vy, lsr_xy, potential)
    table = pd.DataFrame({"clump": cat["clump"].values, "l_deg": lon, "v_lsr_kms": vl,
                          "distance_kpc": dist, "mass_h2_msun": cat["mass_h2"].values,
                          "x_kpc": x, "y_kpc": y})
    if "arm" in cat:
        table["arm"] = cat["arm"].values.astype(bool)
    return table


def sample_of(table, centre_deg, l_range):
    """The clouds of the 1/8 wedge within the longitude range (and with a finite V_LSR)."""
    keep = lv.eighth_of_disk(table["x_kpc"], table["y_kpc"], centre_deg)
    keep &= lv.in_longitude_range(table["l_deg"], l_range)
    keep &= np.isfinite(table["v_lsr_kms"].to_numpy())
    return table[keep].reset_index(drop=True)


def _lv_axes(ax, l_range):
    lo, hi = (0.0, 360.0) if l_range is None else l_range
    if lo > hi:  # a range through 0: draw it unwrapped would need shifting; show all instead
        lo, hi = 0.0, 360.0
    ax.set_xlim(hi, lo)
    ax.set_xlabel("galactic longitude l (deg)")
    ax.set_ylabel(r"$V_{LSR}$ (km s$^{-1}$)")


def _g(value):
    try:
        return f"{float(value):g}"
    except (TypeError, ValueError):
        return str(value)


def _label(cat):
    method = str(cat.attrs.get("method", "?")).upper()
    units = cat.attrs.get("threshold_units", "")
    return (f"run {cat.attrs.get('run', '?')}, t = {_g(cat.attrs.get('time_myr', '?'))} Myr, "
            f"{method} threshold {_g(cat.attrs.get('threshold', '?'))} {units}").strip()


def _wedge_text(centre_deg):
    lo, hi = centre_deg - lv.DEFAULT_WIDTH_DEG / 2, centre_deg + lv.DEFAULT_WIDTH_DEG / 2
    return f"1/8 of the disk: azimuth atan2(y, x) {lo:g}-{hi:g} deg"


def figure(product, cat, snap, out, potential=None, survey=None, centre_deg=None,
           l_range=None, n_particles=None):
    """Draw one product; returns the table of the clouds plotted."""
    fig_no, lsr_xy, _ = PRODUCTS[product]
    centre_deg = lv.DEFAULT_CENTRE_DEG if centre_deg is None else float(centre_deg)
    out = Path(out)
    table = cloud_table(cat, snap, lsr_xy, potential)
    sample = sample_of(table, centre_deg, l_range)
    label = _label(cat)
    wedge = _wedge_text(centre_deg)
    plt = _plt()
    notes = []
    if product == "fig5_11":
        fig, ax = plt.subplots(figsize=(6.2, 6.0))
        ax.scatter(table["x_kpc"], table["y_kpc"], s=1.5, c="0.6", lw=0, label="all clouds")
        ax.scatter(sample["x_kpc"], sample["y_kpc"], s=1.5, c="k", lw=0, label="the 1/8 sample")
        r = np.linspace(0.0, 10.5, 2)
        for a in (centre_deg - 22.5, centre_deg + 22.5):
            ax.plot(r * np.cos(np.radians(a)), r * np.sin(np.radians(a)), "b--", lw=0.8)
        for xy, name in ((lv.LSR_SUN, "(0, 6.5)"), (lv.LSR_EDGE, "(0, 10.5)")):
            ax.plot(*xy, "r+", ms=14, mew=2)
            ax.annotate(name, xy, textcoords="offset points", xytext=(6, -12), color="r",
                        fontsize=8)
        ax.set_xlim(-11, 11)
        ax.set_ylim(-11, 11)
        ax.set_aspect("equal")
        ax.set_xlabel("x (kpc)")
        ax.set_ylabel("y (kpc)")
        ax.legend(fontsize=7, loc="lower left", markerscale=4)
        ax.set_title(f"{len(table):,} clouds ({label}); crosses: the LSRs\n{wedge}, "
                     "rotation clockwise", fontsize=8)
        plotted = table
    else:
        panels = 2 if (survey is not None and product in SURVEYS) or \
            (survey is not None and product == "fig6_13") else 1
        fig, axes = plt.subplots(1, panels, figsize=(5.2 * panels, 4.4), squeeze=False)
        ax = axes[0][0]
        ax.scatter(sample["l_deg"], sample["v_lsr_kms"], s=1.5, c="k", lw=0)
        _lv_axes(ax, l_range)
        ax.set_title(f"model: {len(sample):,} clouds seen from ({lsr_xy[0]:g}, {lsr_xy[1]:g}) kpc"
                     f"\n{label}\n{wedge}", fontsize=7)
        if panels == 2:
            sv = survey if l_range is None else \
                survey[lv.in_longitude_range(survey["l"], l_range)]
            a2 = axes[0][1]
            a2.scatter(sv["l"], sv["v"], s=1.5, c="k", lw=0)
            _lv_axes(a2, l_range)
            y0, y1 = ax.get_ylim()
            z0, z1 = a2.get_ylim()
            for a in (ax, a2):
                a.set_ylim(min(y0, z0), max(y1, z1))
            name = SURVEYS.get(product, ("observed survey", None))[0]
            a2.set_title(f"{name}: {len(sv):,} objects", fontsize=7)
        elif product in SURVEYS or product == "fig6_13":
            notes.append(SURVEY_HINT)
            fig.text(0.5, 0.005, SURVEY_HINT, ha="center", va="bottom", fontsize=6.5,
                     color="0.3")
        fig.tight_layout(rect=(0, 0.04 if notes else 0, 1, 1))
        plotted = sample
    _save(fig, out, f"thesis Fig {fig_no}",
          f"Reproduces thesis Fig {fig_no}: {PRODUCTS[product][2]}. {label}. {wedge}. "
          f"N = {n_particles} particles (thesis {THESIS_N}). " + " ".join(notes))
    columns = ["clump", "l_deg", "v_lsr_kms", "distance_kpc", "mass_h2_msun", "x_kpc", "y_kpc"]
    _write_csv(plotted[columns], out.with_suffix(".csv"))
    write_numbers(number_rows(product, cat, table, sample, survey, centre_deg, l_range,
                               n_particles), out)
    return plotted


def number_rows(product, cat, table, sample, survey, centre_deg, l_range, n_particles):
    fig_no, lsr_xy, _ = PRODUCTS[product]
    n = "" if n_particles is None else str(int(n_particles))
    method = str(cat.attrs.get("method", "?"))
    thr = cat.attrs.get("threshold", "?")
    setting = f"ours: {method} threshold {_g(thr)} {cat.attrs.get('threshold_units', '')}"
    if not (method == "cf1" and _g(thr) == "10"):
        setting += " (Section 5.4 uses CF1 with 10 Msun of H2 per 5 pc cell)"
    lr = "all longitudes" if l_range is None else f"l = {l_range[0]:g}-{l_range[1]:g} deg"
    where = f"seen from ({lsr_xy[0]:g}, {lsr_xy[1]:g}) kpc"
    rows = []
    thesis_count = THESIS_SAMPLE if lsr_xy == lv.LSR_SUN and product != "fig6_13" else ""
    rows.append((fig_no, f"clouds in the 1/8 sample {where}", thesis_count,
                 THESIS_N if thesis_count != "" else "", len(sample), n, "clouds",
                 f"{setting}; {_wedge_text(centre_deg)}; {lr}"
                 + ("; thesis: 5044 objects from (0, 6.5) (Section 5.4)" if thesis_count
                    else "")))
    rows.append((fig_no, "clouds in the whole catalogue", "", "", len(table), n, "clouds",
                 setting))
    if "arm" in table:
        frac = float((~sample["arm"]).mean()) if len(sample) else float("nan")
        rows.append((fig_no, "interarm fraction of the sample's clouds",
                     "more than single-phase" if product == "fig6_13" else "", "",
                     f"{frac:.3f}", n, "",
                     "arm: the catalogue's `arm` flag; the thesis (Fig 6.13): 'clearly more "
                     "clouds between the spiral arms' in the two-phase run than in "
                     "Figs 5.12-5.13"))
    if product in SURVEYS:
        name, count = SURVEYS[product]
        got = len(survey) if survey is not None else ""
        rows.append((fig_no, f"objects of the {name}", count, "", got, "", "objects",
                     "the survey's own count, not a model number; galsph column: the rows read "
                     "from --survey" if survey is not None else
                     "the survey's own count, not a model number; " + SURVEY_HINT))
    return rows


def main(argv=None):
    """Command line: one figure per call (see the module docstring)."""
    from .common import Parser

    parser = Parser(prog="python -m galsph.plots.lv",
                     description="Longitude-velocity figures of thesis Section 5.4 and Fig 6.13.")
    sub = parser.add_subparsers(dest="what", required=True)
    for name, (_, _, text) in PRODUCTS.items():
        p = sub.add_parser(name, help=text)
        p.add_argument("--catalogue", required=True, metavar="CAT.nc")
        p.add_argument("--snapshot", required=True, metavar="SNAP.nc")
        p.add_argument("--out", required=True, metavar="PNG")
        p.add_argument("--survey", metavar="FILE.csv")
        p.add_argument("--survey-l", default="l", metavar="COL")
        p.add_argument("--survey-v", default="v", metavar="COL")
        p.add_argument("--l-range", nargs=2, type=float, metavar=("L0", "L1"))
        p.add_argument("--wedge-centre", type=float, default=lv.DEFAULT_CENTRE_DEG,
                       metavar="DEG", help="azimuth atan2(y, x) of the 1/8 wedge's bisector")
    args = parser.parse_args(argv)
    from ..analysis.pattern import snapshot_potential

    checked_output(parser, args.out, ".png")
    checked_numbers(parser, [("--l-range", args.l_range, None, True),
                             ("--wedge-centre", args.wedge_centre, None, True)])
    with input_errors(parser, f"{args.what}: "):
        cat = lv.check_catalogue(read_input("--catalogue", args.catalogue, "clumps",
                                            CATALOGUE_VARIABLES))
        snap = read_snapshot("--snapshot", args.snapshot, SNAPSHOT_VARIABLES)
        potential = snapshot_potential(snap, f"--snapshot {args.snapshot}")
        survey = None
        if args.survey:
            survey = lv.read_survey(args.survey, args.survey_l, args.survey_v)
        n = int(snap.attrs.get("n_particles", snap.sizes.get("particle", 0)))
        figure(args.what, cat, snap, args.out, potential=potential, survey=survey,
               centre_deg=args.wedge_centre,
               l_range=tuple(args.l_range) if args.l_range else None, n_particles=n)
    return 0


if __name__ == "__main__":
    sys.exit(main())
