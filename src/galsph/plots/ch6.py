"""Figures and tables of thesis Section 6.2 (the dynamics of the two-phase disk).

fig6_1          Fig 6.1: column density of a 5 x 5 kpc section at 60, 140, 220 Myr
fig6_2          Fig 6.2: the particles of the two phases in a section at 100 Myr
fig6_3          Fig 6.3: mass against density, two-phase and single-phase (50 K) at 100 Myr
ch6_two_phase   the Section 6.2 findings (cold gas in dense clumps confined by the warm phase,
                its shock offset from the warm gas's, the narrow cold arm) beside ours

Each figure is written with the CSV of what it plots; the PNG metadata says which thesis figure
it reproduces and at what resolution. The column density maps are those of galsph.plots.disk
(galsph.analysis.maps, pattern frame, one colour scale). Run as

    python -m galsph.plots.ch6 fig6_1 --snapshots A.nc B.nc C.nc --out fig6_1.png
    python -m galsph.plots.ch6 ch6_two_phase --two-phase TP.nc --single-phase T50.nc --out t.csv
"""
import sys
from pathlib import Path

import numpy as np
import pandas as pd

from ..errors import InputError
from ..parallel import set_threads
from .common import (checked_numbers, input_errors, pyplot as _plt, save_png as _save,
                     write_csv as _write_csv)
from .disk import (MOLECULAR_DENSITY, THESIS_SECTION, column_figure, mass_density_figure,
                   pattern_xy, read_snaps, runs_text, times_note)

T_SPLIT = 1000.0  # K: cold below, warm above (the phases are 100 K and 10^4 K)


def _cold(snap):
    """True for the cold particles of a two-phase snapshot, from each particle's temperature."""
    if "temperature" not in snap.ds:
        raise InputError(f"{snap.path}: not a two-phase snapshot (no `temperature`)")
    t = snap.ds["temperature"].values
    cold = t < T_SPLIT
    if cold.all() or not cold.any():
        raise InputError(f"{snap.path}: not a two-phase snapshot (no gas both below and above "
                         f"{T_SPLIT:g} K)")
    return cold


def fig6_1(snaps, out, thesis_times=(60, 140, 220)):
    """Fig 6.1: the section -9 < x < -4, -5 < y < 0 kpc of the two-phase disk."""
    panels = [(s, THESIS_SECTION, f"{'abc'[k]}) {s.time:g} Myr") for k, s in enumerate(snaps)]
    return column_figure(panels, out, "thesis Fig 6.1",
                         "Reproduces thesis Fig 6.1: column density (both phases) of -9 < x < -4,"
                         " -5 < y < 0 kpc (pattern frame) of the two-phase disk (100 K + 10^4 K,"
                         " 1e9 Msun) at 60, 140, 220 Myr (thesis: 6e6 particles). Ours: "
                         f"{runs_text(snaps)}." + times_note(snaps, thesis_times))


def fig6_2(snaps, out, thesis_times=(100,), extent=THESIS_SECTION):
    """Fig 6.2: positions of the cold (blue) and warm (red) particles in a section."""
    s = snaps[0]
    cold = _cold(s)
    x, y = pattern_xy(s)
    inside = (x >= extent[0]) & (x < extent[1]) & (y >= extent[2]) & (y < extent[3])
    plt = _plt()
    fig, axes = plt.subplots(1, 2, figsize=(11, 5.4), sharey=True, layout="constrained")
    rows = []
    for ax, (is_cold, colour, name) in zip(axes, ((True, "tab:blue", "100 K"),
                                                  (False, "tab:red", "10$^4$ K"))):
        sel = inside & (cold == is_cold)
        ax.scatter(x[sel], y[sel], s=0.6, c=colour, linewidths=0, rasterized=True)
        ax.set_xlim(extent[0], extent[1])
        ax.set_ylim(extent[2], extent[3])
        ax.set_aspect("equal")
        ax.set_xlabel("x [kpc]")
        ax.set_title(f"{name}: {sel.sum():,} particles", fontsize=9)
        rows.append(pd.DataFrame({"phase": "cold" if is_cold else "warm",
                                  "particle": s.ds["particle"].values[sel], "x_kpc": x[sel],
                                  "y_kpc": y[sel], "rho": s.ds["rho"].values[sel]}))
    axes[0].set_ylabel("y [kpc]")
    fig.suptitle(f"two-phase disk, {s.time:g} Myr, N = {s.n:,} (pattern frame)", fontsize=9)
    frame = pd.concat(rows, ignore_index=True)
    frame["time_myr"] = s.time
    _save(fig, Path(out), "thesis Fig 6.2",
          "Reproduces thesis Fig 6.2: positions of the 100 K (blue) and 10^4 K (red) particles "
          f"of a section of the two-phase disk ({extent[0]:g} < x < {extent[1]:g}, {extent[2]:g}"
          f" < y < {extent[3]:g} kpc, pattern frame; the thesis does not say which section) "
          f"after 100 Myr (thesis: 6e6 particles). Ours: {runs_text(snaps)}."
          + times_note(snaps, thesis_times))
    _write_csv(frame, Path(out).with_suffix(".csv"))
    return frame


def fig6_3(snaps, out, thesis_times=(100, 100)):
    """Fig 6.3: mass against density, two-phase (first) and single-phase (second), 100 Myr."""
    return mass_density_figure(
        snaps, out, "thesis Fig 6.3",
        "Reproduces thesis Fig 6.3: mass against SPH density (0.1 dex bins) of the two-phase and "
        "the single-phase (50 K) disks after 100 Myr (thesis: 6e6 and 4e6 particles; the "
        "two-phase disk has twice the mass); dotted: 2.5 Msun pc^-3. Ours: "
        f"{runs_text(snaps)}." + times_note(snaps, thesis_times),
        [f"two-phase, {snaps[0].time:g} Myr", f"single phase ({snaps[1].label}), "
                                               f"{snaps[1].time:g} Myr"], ["x-", "o-"])


def _fwhm_deg(prof, m):
    """Mean width (degrees) of the arms' half-maximum runs of a ring profile."""
    d = prof["rho_mean"].to_numpy()
    return float(np.sum(np.isfinite(d) & (d >= 0.5 * m.peak_density)) / max(len(m.offsets_deg), 1)
                 * 360.0 / len(d))


def two_phase_table(two_phase, single):
    """The Section 6.2 findings with ours beside them: quantity, thesis, galsph, n_particles,
    time_myr, agrees, note."""
    from ..analysis.disk_summary import RIDGE_BAND, arm_structure, ring_measures

    cold = _cold(two_phase)
    warm = ~cold
    pc, mc = ring_measures(two_phase.ds, select=cold)
    pw, mw = ring_measures(two_phase.ds, select=warm)
    rho, mass = two_phase.ds["rho"].values, two_phase.ds["mass"].values
    med_c, med_w = float(np.median(rho[cold])), float(np.median(rho[warm]))
    cl_c = arm_structure(two_phase.ds, mc.offset_deg, RIDGE_BAND, select=cold)["clumpiness"]
    cl_w = arm_structure(two_phase.ds, mw.offset_deg, RIDGE_BAND, select=warm)["clumpiness"]
    w_c, w_w = _fwhm_deg(pc, mc), _fwhm_deg(pw, mw)
    rho1, m1 = single.ds["rho"].values, single.ds["mass"].values
    hi2 = float(mass[rho > MOLECULAR_DENSITY].sum() / mass.sum())
    hi1 = float(m1[rho1 > MOLECULAR_DENSITY].sum() / m1.sum())
    lo2 = float(mass[rho < 1e-3].sum() / mass.sum())
    lo1 = float(m1[rho1 < 1e-3].sum() / m1.sum())
    n, t = two_phase.n, two_phase.time
    d_off = mc.offset_deg - mw.offset_deg
    rows = [
        ("shock offset at 7.5 kpc, cold (100 K) gas", "offset from the warm gas's shock",
         f"{mc.offset_deg:+.1f} deg", "", "density peak past the potential minimum"),
        ("shock offset at 7.5 kpc, warm (10^4 K) gas", "", f"{mw.offset_deg:+.1f} deg", "", ""),
        ("cold minus warm shock offset", "> 0: the warm gas peaks at a lower azimuth "
         "(Fig 6.5)", f"{d_off:+.1f} deg", "yes" if d_off > 0 else "no",
         "per arm: cold " + " ".join(f"{o:.0f}" for o in mc.offsets_deg) + "; warm "
         + " ".join(f"{o:.0f}" for o in mw.offsets_deg)),
        ("arm width (half maximum) at 7.5 kpc, cold / warm", "the warm gas's shock is much "
         "wider; the cold gas forms a very narrow arm", f"{w_c:.1f} / {w_w:.1f} deg",
         "yes" if w_w > w_c else "no", "mean width of the arms' half-maximum segments"),
        ("median SPH density, cold / warm", "cold gas in small dense clumps, warm gas smooth",
         f"{med_c:.3g} / {med_w:.3g} Msun pc^-3 (ratio {med_c / med_w:.1f})",
         "yes" if med_c > 3 * med_w else "no", ""),
        ("arm clumpiness, cold / warm", "cold clumpy, warm smooth", f"{cl_c:.2f} / {cl_w:.2f}",
         "yes" if cl_c > cl_w else "no",
         "excess rms over shot noise / mean of the mass along the arm ridge"),
        ("arm/interarm contrast at 7.5 kpc, cold / warm", "", f"{mc.contrast:.1f} / "
         f"{mw.contrast:.1f}", "", "mean peak / median interarm segment"),
        ("mass fraction above 2.5 Msun pc^-3, two-phase / single-phase",
         "higher in the two-phase disk (Fig 6.3)", f"{hi2:.3g} / {hi1:.3g}",
         ("yes" if hi2 > hi1 else "no") if hi2 + hi1 > 0 else "",
         f"single phase: {single.run} (N = {single.n:,}); largest densities "
         f"{rho.max():.3g} / {rho1.max():.3g} Msun pc^-3"),
        ("mass fraction below 1e-3 Msun pc^-3, two-phase / single-phase",
         "higher in the two-phase disk (the warm gas, Fig 6.3)", f"{lo2:.3g} / {lo1:.3g}",
         "yes" if lo2 > lo1 else "no", ""),
    ]
    return pd.DataFrame([{"quantity": q, "thesis": th, "galsph": g, "n_particles": n,
                          "time_myr": t, "agrees": a, "note": note}
                         for q, th, g, a, note in rows])


FIGURES = {
    "fig6_1": (fig6_1, 3, "Fig 6.1: section of the two-phase disk at 60, 140, 220 Myr"),
    "fig6_2": (fig6_2, 1, "Fig 6.2: the particles of the two phases at 100 Myr"),
    "fig6_3": (fig6_3, 2, "Fig 6.3: mass against density, two-phase and 50 K at 100 Myr"),
}


def main(argv=None):
    """Command line: one figure or table per call (see the module docstring)."""
    from .common import Parser, checked_output

    parser = Parser(prog="python -m galsph.plots.ch6",
                     description="Figures and tables of thesis Section 6.2.")
    sub = parser.add_subparsers(dest="what", required=True)
    for name, (_, count, text) in FIGURES.items():
        p = sub.add_parser(name, help=text)
        p.add_argument("--snapshots", nargs=count, required=True, metavar="SNAPSHOT.nc")
        p.add_argument("--thesis-times", nargs=count, type=float, metavar="MYR")
        p.add_argument("--threads", type=int, metavar="N", help="numba threads")
        p.add_argument("--out", required=True, metavar="PNG")
    p = sub.add_parser("ch6_two_phase", help="the Section 6.2 findings beside ours")
    p.add_argument("--two-phase", required=True, metavar="SNAPSHOT.nc")
    p.add_argument("--single-phase", required=True, metavar="SNAPSHOT.nc")
    p.add_argument("--out", required=True, metavar="CSV")
    args = parser.parse_args(argv)
    checked_output(parser, args.out, ".png" if args.what in FIGURES else ".csv")
    checked_numbers(parser, [("--thesis-times", getattr(args, "thesis_times", None), 0, False),
                             ("--threads", getattr(args, "threads", None), 1, False)])
    with input_errors(parser, "--threads: "):
        set_threads(getattr(args, "threads", None))
    with input_errors(parser, f"{args.what}: "):
        if args.what in FIGURES:
            func, _, _ = FIGURES[args.what]
            snaps = read_snaps(parser, args.snapshots)
            for s in (snaps if args.what in ("fig6_1", "fig6_2") else snaps[:1]):
                _cold(s)
            options = {"thesis_times": tuple(args.thesis_times)} if args.thesis_times else {}
            func(snaps, args.out, **options)
        else:
            two, one = read_snaps(parser, [args.two_phase], "--two-phase")[0], \
                read_snaps(parser, [args.single_phase], "--single-phase")[0]
            _cold(two)
            _write_csv(two_phase_table(two, one), args.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
