"""Figures and tables of thesis Chapter 4 drawn from galsph data.

fig4_1          Fig 4.1: the disk (eq 4.10) plus 10 x the spiral (eq 4.12) potential in the plane
fig4_2          Fig 4.2: the settled test particles (Section 4.5)
potential_table the numbers Section 4.3-4.5 quotes about the potential, beside ours

From the disk runs (galsph disk snapshots; maps and azimuths in the frame of the pattern, the
azimuth theta clockwise, the direction of flow, as the thesis measures it):

fig4_3 fig4_14  mass against density; N(L_z) of the whole disk (50 K, three times)
fig4_4 fig4_6 fig4_17 fig4_18 fig4_19
                column density maps (galsph.analysis.maps), one colour scale for all
fig4_5 fig4_8 fig4_16
                mean density / velocity dispersion in the 100 segments of the 7.5 kpc ring
fig4_7 fig4_12  the thesis's two diagrams drawn from data: the ring's particles on the spiral
                potential across an arm; one particle's path through an arm
fig4_9 fig4_15  L_z against azimuth of particles in an arm
fig4_10 fig4_11 L_z tracks of 10 test particles (no pressure) / 10 SPH particles at one azimuth
                (fig4_11 also writes fig4_11_numbers.csv: t_arm and L = t_arm v_perp, Sect 4.7.2)
fig4_13         the jump in L_z against the post-shock density
fig4_20 fig4_21 a dense clump in the arm and where its particles are later (the spur)
fig4_22         orbits of 5 particles through the shock and their L_z
fig7_3          a section of the 50 K disk beside its zoom re-simulation (galsph zoom; also
                fig7_3_numbers.csv)
disk_summary    results/tables/disk_summary.csv, one row per run (galsph.analysis.disk_summary)
ch4_comparison  the findings of Chapter 4 and Section 6.2 with ours beside each
ch4_convergence contrast and peak density against N and CPU time

Each figure is written with the CSV of what it plots (same name, .csv); the PNG metadata says
which thesis figure it reproduces, from which runs, at what N and times. Run as

    python -m galsph.plots.ch4 fig4_1 --out results/figures/fig4_1.png
    python -m galsph.plots.ch4 fig4_2 --settled SETTLED.nc --out results/figures/fig4_2.png
    python -m galsph.plots.ch4 potential_table --out results/tables/potential.csv
    python -m galsph.plots.ch4 fig4_5 --snapshots A.nc B.nc C.nc --out fig4_5.png
    python -m galsph.plots.ch4 disk_summary --ring-snapshots ... --spur-snapshots ... --out t.csv
"""
import math
import sys
from pathlib import Path

import numpy as np
import pandas as pd

from .. import units
from ..errors import InputError
from ..parallel import set_threads
from ..potentials import GalacticPotential
from .disk import (FULL_DISK, THESIS_SECTION, Snap, column_figure, map_panel, mass_density_figure,
                   pattern_xy, plain_label, read_snaps, render, runs_text, times_note)
from .common import (checked_numbers, input_errors, pyplot as _plt, read_table,
                     save_png as _save, write_csv as _write_csv)

SPIRAL_FACTOR = 10.0  # Fig 4.1: "the spiral potential has been multiplied by a factor of 10"
FIG4_2_SHOWN = 100_000  # Fig 4.2: "100,000 particles are shown here"


def fig4_1_data(potential=None, half_width=10.0, spacing=0.1, t=0.0):
    """Grid of psi_disk + SPIRAL_FACTOR psi_spiral in the plane z = 0 at time t (Myr).

    Columns x, y (kpc), phi_disk, phi_spiral, phi_plotted ((km/s)^2), on a square grid of
    `spacing` kpc out to +-half_width.
    """
    pot = potential or GalacticPotential()
    if pot.disk is None or pot.spiral is None:
        raise ValueError("Fig 4.1 needs the disk and the spiral")
    axis = np.round(np.arange(-half_width, half_width + 0.5 * spacing, spacing), 10)
    x, y = np.meshgrid(axis, axis, indexing="xy")
    z = np.zeros_like(x)
    disk = pot.disk.phi(x, y, z, t)
    spiral = pot.spiral.phi(x, y, z, t)
    return pd.DataFrame({"x": x.ravel(), "y": y.ravel(), "phi_disk": disk.ravel(),
                         "phi_spiral": spiral.ravel(),
                         "phi_plotted": (disk + SPIRAL_FACTOR * spiral).ravel()})


def plot_fig4_1(out, potential=None, spacing=0.1):
    """Fig 4.1 as a PNG at `out`, with its grid as CSV beside it; returns the grid."""
    plt = _plt()

    data = fig4_1_data(potential, spacing=spacing)
    n = int(round(np.sqrt(len(data))))
    x = data["x"].to_numpy().reshape(n, n)
    y = data["y"].to_numpy().reshape(n, n)
    phi = data["phi_plotted"].to_numpy().reshape(n, n) / 1e3
    fig, ax = plt.subplots(figsize=(6.2, 5.2))
    mesh = ax.pcolormesh(x, y, phi, shading="auto", cmap="viridis")
    ax.contour(x, y, phi, levels=24, colors="k", linewidths=0.4)
    fig.colorbar(mesh, ax=ax, label=r"$\psi_{disk} + 10\,\psi_{sp}$ [10$^3$ km$^2$ s$^{-2}$]")
    ax.set_xlabel("x [kpc]")
    ax.set_ylabel("y [kpc]")
    ax.set_aspect("equal")
    ax.set_title("Disk + 10 x spiral potential, z = 0, t = 0 (cf. thesis Fig 4.1)")
    out = Path(out)
    _save(fig, out, "thesis Fig 4.1",
          f"Reproduces thesis Fig 4.1: psi_disk (eq 4.10) + 10 psi_sp (eq 4.12, Cox & Gomez "
          f"2002 with their z-dependence; here z = 0) at t = 0, grid spacing {spacing} kpc. "
          "The thesis figure has no stated resolution.")
    _write_csv(data, out.with_suffix(".csv"))
    return data


def fig4_2_data(settled, shown=FIG4_2_SHOWN):
    """x, y (kpc) of the first `shown` settled particles by id (ids are drawn independently,
    so these are a random sample)."""
    ds = settled.sortby("particle")
    k = min(shown, ds.sizes["particle"])
    return pd.DataFrame({"particle": ds["particle"].values[:k], "x": ds["x"].values[:k],
                         "y": ds["y"].values[:k]})


def plot_fig4_2(settled, out, shown=FIG4_2_SHOWN):
    """Fig 4.2 (settled test particles) as a PNG at `out`, with the plotted points as CSV."""
    plt = _plt()

    data = fig4_2_data(settled, shown)
    n_total = settled.sizes["particle"]
    fig, ax = plt.subplots(figsize=(6, 6))
    size = float(np.clip(2.5e4 / len(data), 0.25, 4.0))  # points^2: ~1 pixel at 1e5 points
    ax.scatter(data["x"], data["y"], s=size, c="k", marker=".", linewidths=0, rasterized=True)
    ax.set_xlim(-10.5, 10.5)
    ax.set_ylim(-10.5, 10.5)
    ax.set_aspect("equal")
    ax.set_xlabel("x [kpc]")
    ax.set_ylabel("y [kpc]")
    t_settle = settled.attrs.get("t_settle", float("nan"))
    ax.set_title(f"Settled test particles, {len(data):,} of {n_total:,} shown "
                 f"(cf. thesis Fig 4.2)", fontsize=10)
    out = Path(out)
    _save(fig, out, "thesis Fig 4.2",
          f"Reproduces thesis Fig 4.2: test particles settled for {t_settle:.0f} Myr in the "
          f"disk + halo + spiral potential, {len(data)} of {n_total} shown. The thesis shows "
          "100,000 of the 1,000,000 particles it settled.")
    _write_csv(data, out.with_suffix(".csv"))
    return data


def potential_table(potential=None):
    """Numbers that thesis Sections 4.3-4.5 quote about the potential, beside ours.

    Columns quantity, units, thesis, galsph, note.
    """
    pot = potential or GalacticPotential()
    no_halo = GalacticPotential(**{**pot.parameters(), "halo": False})
    r8 = 8.0
    theta = np.linspace(0.0, 2.0 * np.pi, 3600, endpoint=False)
    x, y = r8 * np.cos(theta), r8 * np.sin(theta)
    spiral = pot.spiral.phi(x, y, 0.0 * x)
    sax, say, _ = pot.spiral.acceleration(x, y, 0.0 * x)
    radial_sp = np.abs(sax * np.cos(theta) + say * np.sin(theta)).max()
    ax_disk, _, _ = pot.disk.acceleration(r8, 0.0, 0.0)
    swing = spiral.max() - spiral.min()
    rows = [
        ("corotation radius, disk + halo", "kpc", "~11", pot.corotation_radius(),
         "Section 4.5: 'approximately 11 kpc'; the printed parameters give more with the halo"),
        ("corotation radius, disk only", "kpc", "11", no_halo.corotation_radius(),
         "Section 4.3.1: 11 kpc for the Cox & Gomez pattern speed"),
        ("pattern speed", "km s-1 kpc-1", "2e-8 rad/yr", pot.pattern_speed_kms_kpc, ""),
        ("circular speed at 8 kpc, disk + halo", "km s-1", "", float(pot.circular_velocity(r8)),
         ""),
        ("circular speed at 8 kpc, disk only", "km s-1", "220 (v0)",
         float(no_halo.circular_velocity(r8)), ""),
        ("orbital period at 5 kpc, disk + halo", "Myr", "150", float(pot.orbital_period(5.0)),
         "Section 4.5"),
        ("orbital period at 10 kpc, disk + halo", "Myr", "300", float(pot.orbital_period(10.0)),
         "Section 4.5"),
        ("orbital period at 5 kpc, disk only", "Myr", "150", float(no_halo.orbital_period(5.0)),
         ""),
        ("orbital period at 10 kpc, disk only", "Myr", "300",
         float(no_halo.orbital_period(10.0)), ""),
        ("spiral potential max - min at 8 kpc", "km2 s-2", "~200", swing,
         "Section 4.3: 'amplitude equivalent to ~200 km^2 s^-2'"),
        ("spiral (max - min) / disk potential at 8 kpc", "1", "0.03",
         swing / float(pot.disk.phi(r8, 0, 0)),
         "Section 4.3: 'a perturbation of 3 per cent to the disk potential'"),
        ("spiral / disk radial force at 8 kpc", "1", "0.03", radial_sp / abs(float(ax_disk)),
         "the thesis's 3 per cent is nearer this ratio than the potential ratio"),
        ("speed gained across the arm sqrt(2 (max - min))", "km s-1", "20",
         float(np.sqrt(2.0 * swing)), "Section 4.3"),
    ]
    return pd.DataFrame(rows, columns=["quantity", "units", "thesis", "galsph", "note"])

# --- the disk runs: Sections 4.6-4.8 (Figs 4.3-4.22), the summary table, the comparison ------

# the columns ch4_comparison reads: of disk_summary.csv (--summary), fig4_11_numbers.csv
# (--arm-numbers), ch6_two_phase.csv (--two-phase) and fig4_3.csv (--fig4-3)
SUMMARY_COLUMNS = ("run", "n_particles", "t_ring_myr", "t_spur_myr", "contrast",
                   "shock_offset_deg", "shock_offset_kpc", "shock_offsets_deg",
                   "shock_offset_deg_6.5kpc", "shock_offset_deg_8.5kpc", "arm_clumpiness",
                   "spur_clumpiness", "sigma_arm_kms", "clump_spacing_kpc", "spur_spacing_kpc")
COMPARISON_TABLES = {
    "--summary": SUMMARY_COLUMNS,
    "--fig4-3": ("run", "time_myr", "n_particles"),
    "--arm-numbers": ("quantity", "thesis", "galsph", "n_particles", "note"),
    "--two-phase": ("quantity", "thesis", "galsph", "n_particles", "time_myr", "agrees", "note"),
}


def fig4_4(snaps, out, thesis_times=(100,) * 4):
    """Fig 4.4: whole disk (20 x 20 kpc) at 100 Myr, T = 10, 100, 1000, 10^4 K."""
    letters = "abcd"
    panels = [(s, FULL_DISK, f"{letters[k]}) {s.label}, {s.time:g} Myr")
              for k, s in enumerate(snaps)]
    return column_figure(panels, out, "thesis Fig 4.4",
                         "Reproduces thesis Fig 4.4: column density of the whole disk (20 x 20 "
                         "kpc, pattern frame) at 100 Myr for T = 10, 100, 1000, 10^4 K (thesis: "
                         f"1e6 particles each). Ours: {runs_text(snaps)}."
                         + times_note(snaps, thesis_times), ncols=2)


def fig4_6(snaps, out, thesis_times=(50, 100, 150)):
    """Fig 4.6: the section -9 < x < -4, -5 < y < 0 kpc of the 50 K run at 50, 100, 150 Myr."""
    panels = [(s, THESIS_SECTION, f"{'i' * (k + 1)}) {s.time:g} Myr")
              for k, s in enumerate(snaps)]
    return column_figure(panels, out, "thesis Fig 4.6",
                         "Reproduces thesis Fig 4.6: column density of -9 < x < -4, -5 < y < 0 "
                         "kpc (pattern frame), 50 K, at 50, 100, 150 Myr (thesis: 4e6 "
                         f"particles). Ours: {runs_text(snaps)}."
                         + times_note(snaps, thesis_times))


def fig4_17(snaps, out, thesis_times=(0, 60, 160, 260)):
    """Fig 4.17: whole disk of the 50 K run at 0, 60, 160, 260 Myr."""
    panels = [(s, FULL_DISK, f"{'abcd'[k]}) {s.time:g} Myr") for k, s in enumerate(snaps)]
    return column_figure(panels, out, "thesis Fig 4.17",
                         "Reproduces thesis Fig 4.17: column density of the whole disk (20 x 20 "
                         "kpc, pattern frame), 50 K, at 0, 60, 160, 260 Myr (thesis: 4e6 "
                         f"particles). Ours: {runs_text(snaps)}."
                         + times_note(snaps, thesis_times), ncols=2)


def fig4_18(snaps, out, extent, thesis_times=(80, 120, 160)):
    """Fig 4.18: spurs and feathering, a 2 x 4 kpc box of the 50 K run at 80, 120, 160 Myr."""
    panels = [(s, tuple(extent), f"{'abc'[k]}) {s.time:g} Myr") for k, s in enumerate(snaps)]
    return column_figure(panels, out, "thesis Fig 4.18",
                         "Reproduces thesis Fig 4.18: column density of a 2 x 4 kpc box "
                         f"({extent[0]:g} < x < {extent[1]:g}, {extent[2]:g} < y < "
                         f"{extent[3]:g} kpc, pattern frame; the thesis does not say where), "
                         f"50 K, at 80, 120, 160 Myr. Ours: {runs_text(snaps)}."
                         + times_note(snaps, thesis_times), size=5.0)


def fig4_19(snaps, out, thesis_times=(220, 220, 220)):
    """Fig 4.19: a 5 x 5 kpc section at 220 Myr for 100, 1000, 10^4 K."""
    panels = [(s, THESIS_SECTION, f"{'abc'[k]}) {s.label}, {s.time:g} Myr")
              for k, s in enumerate(snaps)]
    return column_figure(panels, out, "thesis Fig 4.19",
                         "Reproduces thesis Fig 4.19: column density of a 5 x 5 kpc section "
                         "(-9 < x < -4, -5 < y < 0 kpc, pattern frame; the thesis does not say "
                         "which) at 220 Myr for 100, 1000, 10^4 K (thesis: 1e6 particles). "
                         f"Ours: {runs_text(snaps)}." + times_note(snaps, thesis_times))


def densest_clump(snap, region=THESIS_SECTION, r_range=(6.0, 8.5), radius=0.1):
    """Centre (pattern frame, kpc) and member ids of the densest clump of a snapshot inside
    `region` and r_range: the highest column density cell of a 12.5 pc map, and the particles
    within `radius` kpc of it."""
    cmap = render(snap, region)
    xc, yc = np.meshgrid(cmap.x_centres, cmap.y_centres)
    r = np.hypot(xc, yc)
    sig = np.where((r >= r_range[0]) & (r <= r_range[1]), cmap.sigma, -1.0)
    k = np.unravel_index(int(np.argmax(sig)), sig.shape)
    centre = (float(xc[k]), float(yc[k]))
    x, y = pattern_xy(snap)
    members = np.hypot(x - centre[0], y - centre[1]) < radius
    return centre, snap.ds["particle"].values[members]


def clump_to_spur(snaps, out, thesis, caption, box=2.0):
    """Figs 4.20, 4.21: the densest clump of the first snapshot (in the Fig 4.6 section) and
    where its particles are in the second; 2 x 2 kpc maps centred on them."""
    first, second = snaps
    centre, ids = densest_clump(first)
    x2, y2 = pattern_xy(second)
    pos = np.isin(second.ds["particle"].values, ids)
    centre2 = (float(np.median(x2[pos])), float(np.median(y2[pos])))
    half = box / 2

    def around(c):
        return (c[0] - half, c[0] + half, c[1] - half, c[1] + half)

    x1, y1 = pattern_xy(first)
    pos1 = np.isin(first.ds["particle"].values, ids)

    def overlay(k, ax, snap):
        xs, ys, sel = (x1, y1, pos1) if k == 0 else (x2, y2, pos)
        ax.scatter(xs[sel], ys[sel], s=2, c="tab:red", linewidths=0, label="clump particles")
        if k == 0:
            ax.legend(loc="upper left", fontsize=7)

    frame = column_figure([(first, around(centre), f"{first.time:g} Myr: the clump"),
                           (second, around(centre2), f"{second.time:g} Myr: its particles")],
                          out, thesis, caption + f" The clump: {ids.size} particles within "
                          f"100 pc of the densest cell at ({centre[0]:.2f}, {centre[1]:.2f}) "
                          "kpc; red dots mark them in both panels.", size=4.5, overlay=overlay)
    _write_csv(pd.DataFrame({"particle": ids, "time_myr": first.time,
                             "centre_x_kpc": centre[0], "centre_y_kpc": centre[1]}),
               Path(out).with_name(Path(out).stem + "_members.csv"))
    return frame


def fig4_20(snaps, out, thesis_times=(100, 160)):
    return clump_to_spur(snaps, out, "thesis Fig 4.20",
                         "Reproduces thesis Fig 4.20: formation of a spur (160 Myr) from a dense "
                         "clump in the arm (100 Myr), 50 K, 2 x 2 kpc (pattern frame; thesis: 4e6"
                         f" particles, traced backwards from the spur). Ours: {runs_text(snaps)}"
                         ", traced forwards from the densest clump of the Fig 4.6 section."
                         + times_note(snaps, thesis_times))


def fig4_21(snaps, out, thesis_times=(180, 220)):
    return clump_to_spur(snaps, out, "thesis Fig 4.21",
                         "Reproduces thesis Fig 4.21: formation of a spur (220 Myr) from a clump "
                         "in the arm (180 Myr), 1000 K, 2 x 2 kpc (pattern frame; thesis: 1e6 "
                         f"particles). Ours: {runs_text(snaps)}, traced forwards from the "
                         "densest clump of the Fig 4.6 section." + times_note(snaps, thesis_times))


# --- profiles in the 7.5 kpc ring ------------------------------------------------------------

def ring_frame(snaps, column="rho_mean"):
    """The ring profiles (galsph.analysis.rings) of snapshots, one block of rows each."""
    from ..analysis.disk_summary import ring_measures

    rows = []
    for s in snaps:
        prof, m = ring_measures(s.ds)
        prof.insert(0, "run", s.run)
        prof.insert(1, "label", plain_label(s.ds))
        prof.insert(2, "n_particles", s.n)
        prof.insert(3, "time_myr", s.time)
        prof["contrast"] = m.contrast
        prof["shock_offset_deg"] = m.offset_deg
        prof["minima_deg"] = " ".join(f"{v:.2f}" for v in m.minima_deg)
        rows.append((prof, m))
    return rows


def _density_profile_figure(snaps, out, thesis, caption, colours):
    plt = _plt()
    fig, ax = plt.subplots(figsize=(8, 4.2), layout="constrained")
    rows = ring_frame(snaps)
    for (prof, m), s, c in zip(rows, snaps, colours):
        ax.plot(prof["theta_deg"], prof["rho_mean"], "-", color=c, lw=1.2,
                label=f"{s.label} (contrast {m.contrast:.0f}, offset {m.offset_deg:+.0f}°)")
    for v in rows[0][1].minima_deg:
        ax.axvline(v, ls="--", color="0.4", lw=0.8)
    ax.set_yscale("log")
    ax.set_xlim(0, 360)
    ax.set_xlabel(r"$\theta$ [degrees, clockwise, pattern frame: the direction of flow]")
    ax.set_ylabel(r"mean density [M$_\odot$ pc$^{-3}$]")
    ax.legend(fontsize=8, loc="upper right")
    ax.set_title(f"7.5 kpc ring, 100 segments of 200 pc x 471 pc ({thesis[7:]})", fontsize=9)
    frame = pd.concat([p for p, _ in rows], ignore_index=True)
    _save(fig, Path(out), thesis, caption)
    _write_csv(frame, Path(out).with_suffix(".csv"))
    return frame


def fig4_5(snaps, out, thesis_times=(100, 100, 100)):
    """Fig 4.5: mean density against azimuth at 7.5 kpc, 50, 1000, 10^4 K at 100 Myr."""
    return _density_profile_figure(
        snaps, out, "thesis Fig 4.5",
        "Reproduces thesis Fig 4.5: mean SPH density of the particles in 100 segments of a 200 pc"
        " ring at 7.5 kpc against the clockwise azimuth (pattern frame) for 50, 1000, 10^4 K at "
        "100 Myr (thesis: 1e6 particles); dashed: the potential minima. Contrast = mean arm "
        "peak / median interarm segment; offset = peak past the minimum. Ours: "
        f"{runs_text(snaps)}." + times_note(snaps, thesis_times),
        ["tab:blue", "tab:green", "tab:red"])


def fig4_8(snaps, out, thesis_times=(100, 100)):
    """Fig 4.8: the same for the two-armed potential, 100 K and 10^4 K."""
    return _density_profile_figure(
        snaps, out, "thesis Fig 4.8",
        "Reproduces thesis Fig 4.8: mean density against azimuth at 7.5 kpc for 100 K and 10^4 K"
        " gas in the two-armed (N = 2) potential (the thesis does not give the time or N; "
        "we use 100 Myr); dashed: the potential minima. Ours: "
        f"{runs_text(snaps)}." + times_note(snaps, thesis_times), ["tab:blue", "tab:red"])


def fig4_16(snaps, out, thesis_times=(100,)):
    """Fig 4.16: velocity dispersion against azimuth, 50 K, 100 Myr."""
    plt = _plt()
    (prof, m), = ring_frame(snaps)
    s = snaps[0]
    fig, ax = plt.subplots(figsize=(8, 4.2), layout="constrained")
    ax.plot(prof["theta_deg"], prof["sigma_vperp"], "-", color="k",
            label=r"$\sigma$ of $v_\perp = \sqrt{v_x^2 + v_y^2}$ (thesis definition)")
    ax.plot(prof["theta_deg"], prof["sigma_vz"], ":", color="k", label=r"$\sigma$ of $v_z$")
    ax.plot(prof["theta_deg"], prof["sigma_v2d"], "-", color="tab:orange", lw=0.8,
            label=r"$\sqrt{\sigma_{v_r}^2 + \sigma_{v_\theta}^2}$ (about the segment mean)")
    for v in m.minima_deg:
        ax.axvline(v, ls="--", color="0.5", lw=0.8)
    ax2 = ax.twinx()
    ax2.plot(prof["theta_deg"], prof["rho_mean"], color="tab:blue", lw=0.6, alpha=0.5)
    ax2.set_yscale("log")
    ax2.set_ylabel(r"mean density [M$_\odot$ pc$^{-3}$] (blue)", color="tab:blue")
    ax.set_xlim(0, 360)
    ax.set_xlabel(r"$\theta$ [degrees, clockwise: the direction of flow]")
    ax.set_ylabel(r"velocity dispersion [km s$^{-1}$]")
    ax.legend(fontsize=7, loc="upper left")
    ax.set_title(f"{s.label}, {s.time:g} Myr, N = {s.n:,}: in-arm "
                 f"$\\sigma(v_\\perp)$ = {m.sigma_arm:.1f} km/s, interarm "
                 f"{m.sigma_interarm:.1f} km/s", fontsize=9)
    _save(fig, Path(out), "thesis Fig 4.16",
          "Reproduces thesis Fig 4.16: dispersion of v_perp = sqrt(vx^2 + vy^2) (solid) and of vz "
          "(dotted) in 100 segments of the 200 pc ring at 7.5 kpc, 50 K, 100 Myr (thesis: 4e6 "
          "particles; inertial velocities); orange: the dispersion of the in-plane velocity "
          f"about each segment's mean. Ours: {runs_text(snaps)}."
          + times_note(snaps, thesis_times))
    _write_csv(prof, Path(out).with_suffix(".csv"))
    return prof


# --- mass against density -------------------------------------------------------------------

def fig4_3(snaps, out, thesis_times=(0, 100, 280)):
    """Fig 4.3: mass against density, 50 K, at 0, 100 and 280 Myr."""
    from ..analysis.density_distribution import distribution_distance

    labels = [f"{s.time:g} Myr" for s in snaps]
    dist = [distribution_distance(snaps[i].ds["rho"].values, snaps[i].ds["mass"].values,
                                  snaps[j].ds["rho"].values, snaps[j].ds["mass"].values)
            for i, j in ((0, 1), (1, 2))] if len(snaps) == 3 else []
    extra = (f" Largest difference of the cumulative mass fractions in log density: "
             f"{dist[0]:.3f} from {snaps[0].time:g} to {snaps[1].time:g} Myr, {dist[1]:.3f} from "
             f"{snaps[1].time:g} to {snaps[2].time:g} Myr.") if dist else ""
    frame = mass_density_figure(
        snaps, out, "thesis Fig 4.3",
        "Reproduces thesis Fig 4.3: mass against SPH density (0.1 dex bins), 50 K, at the start,"
        " after 100 Myr and at 280 Myr (thesis: 4e6 particles); dotted: 2.5 Msun pc^-3. Ours: "
        f"{runs_text(snaps)}." + times_note(snaps, thesis_times) + extra,
        labels, ["D-", "x-", "s-"])
    if dist:
        frame["ks_from_previous"] = frame["curve"].map(
            {labels[0]: np.nan, labels[1]: dist[0], labels[2]: dist[1]})
        _write_csv(frame, Path(out).with_suffix(".csv"))
    return frame


# --- angular momentum -------------------------------------------------------------------------

def _sector_mask(snap, r_range, theta_range):
    from ..analysis.pattern import flow_azimuth

    x, y = pattern_xy(snap)
    r = np.hypot(x, y)
    th = np.degrees(flow_azimuth(x, y))
    lo, hi = theta_range
    inside = (th >= lo) & (th < hi) if lo < hi else (th >= lo) | (th < hi)
    return (r >= r_range[0]) & (r < r_range[1]) & inside


def _arm_sector(snap, half_width_deg=None):
    """The azimuth range (degrees) from a quarter of a sector before the second minimum at
    7.5 kpc to three quarters after it (one arm and the interarm gas behind it)."""
    from ..analysis.pattern import minimum_flow_azimuths, snapshot_potential

    sp = snapshot_potential(snap.ds, str(snap.path)).spiral
    minima = np.degrees(minimum_flow_azimuths(sp, np.asarray(7.5)))
    w = 360.0 / sp.n_arms
    t0 = float(minima[0])
    return (t0 - 0.25 * w) % 360, (t0 + 0.75 * w) % 360, t0


def _unwrap_deg(theta_deg, lo):
    return np.mod(np.asarray(theta_deg) - lo, 360.0) + lo


def fig4_9(snaps, out, thesis_times=(10, 50)):
    """Fig 4.9: L_z against azimuth of particles chosen in an arm at 50 Myr, at 10 and 50 Myr."""
    from ..analysis.pattern import flow_azimuth, lz

    early, late = snaps
    lo, hi, tmin = _arm_sector(late)
    # particles in the arm at the later time: r 6.8-7.8 kpc, within the arm's FWHM of the ring
    from ..analysis.disk_summary import ring_measures

    _, m = ring_measures(late.ds)
    shock = (tmin + m.offset_deg) % 360
    sel = _sector_mask(late, (6.5, 8.5), ((shock - 6) % 360, (shock + 6) % 360))
    ids = late.ds["particle"].values[sel]
    plt = _plt()
    fig, axes = plt.subplots(2, 1, figsize=(7, 7), sharex=False, layout="constrained")
    rows = []
    for ax, s in zip(axes, (early, late)):
        sub = s.ds.sel(particle=ids)
        x, y = pattern_xy(Snap(s.path, sub))
        th = np.degrees(flow_azimuth(x, y))
        centre = math.degrees(math.atan2(np.mean(np.sin(np.radians(th))),
                                         np.mean(np.cos(np.radians(th)))))
        th = centre + np.mod(th - centre + 180.0, 360.0) - 180.0  # continuous across 0
        l = lz(sub["x"].values, sub["y"].values, sub["vx"].values, sub["vy"].values)
        ax.scatter(th, l, s=1.5, c="k", linewidths=0)
        ax.set_ylabel(r"$L_z$ [kpc km s$^{-1}$]")
        ax.set_xlabel(r"$\theta$ [degrees, clockwise]")
        ax.set_title(f"{s.time:g} Myr", fontsize=9)
        rows.append(pd.DataFrame({"time_myr": s.time, "particle": ids, "theta_deg": th,
                                  "lz_kpc_kms": l, "r_kpc": np.hypot(x, y)}))
    fig.suptitle(f"{late.label}, N = {late.n:,}: {ids.size} particles within 6$^\\circ$ of the "
                 f"arm's density peak at {late.time:g} Myr, 6.5 < r < 8.5 kpc", fontsize=9)
    frame = pd.concat(rows, ignore_index=True)
    _save(fig, Path(out), "thesis Fig 4.9",
          "Reproduces thesis Fig 4.9: L_z (positive clockwise, per unit mass) against clockwise "
          "azimuth of particles chosen in a spiral arm at 50 Myr (here: within 6 degrees of the "
          "7.5 kpc ring's density peak, 6.5 < r < 8.5 kpc), at 10 Myr (top) and 50 Myr (bottom)"
          f" (thesis: 4e6 particles). Ours: {runs_text(snaps)}."
          + times_note(snaps, thesis_times))
    _write_csv(frame, Path(out).with_suffix(".csv"))
    return frame


def _track_ids(first, n=10, r_range=(6.8, 7.8)):
    """`n` particles at one azimuth (0, clockwise) spread over r_range at the first time."""
    from ..analysis.angular_momentum import same_azimuth_sample

    x, y = pattern_xy(first)
    lo, hi, tmin = _arm_sector(first)
    theta0 = np.radians((tmin + 0.5 * 360.0 / snapshot_arms(first)) % 360)  # mid-interarm
    for window in (1.0, 2.0, 4.0, 8.0, 16.0):
        try:
            return same_azimuth_sample(x, y, first.ds["particle"].values, n, *r_range,
                                       theta0=theta0, window_deg=window)
        except Exception:  # too few particles in the window: widen it
            continue
    return first.ds["particle"].values[:n]


def snapshot_arms(snap):
    from ..analysis.pattern import snapshot_potential

    return snapshot_potential(snap.ds, str(snap.path)).spiral.n_arms


def _lz_track_figure(track, out, thesis, caption, title):
    plt = _plt()
    fig, ax = plt.subplots(figsize=(7, 4.5), layout="constrained")
    t = track["time"].values
    for j in range(track.sizes["particle"]):
        ax.plot(t, track["lz"].values[:, j], lw=1)
    ax.set_xlabel("time [Myr]")
    ax.set_ylabel(r"$L_z$ [kpc km s$^{-1}$]")
    ax.set_title(title, fontsize=9)
    frame = track[["lz", "r", "theta", "x", "y"] + (["rho"] if "rho" in track else [])] \
        .to_dataframe().reset_index()
    _save(fig, Path(out), thesis, caption)
    _write_csv(frame, Path(out).with_suffix(".csv"))
    return frame


def fig4_10(settled, out, t_end=120.0, every=1.0, n=10):
    """Fig 4.10: L_z against time of 10 test particles (no pressure) at one azimuth."""
    from ..analysis.angular_momentum import same_azimuth_sample, test_particle_tracks

    from ..analysis.pattern import minimum_flow_azimuths, snapshot_potential

    pot = snapshot_potential(settled)
    x, y = settled["x"].values, settled["y"].values

    tmin = float(minimum_flow_azimuths(pot.spiral, np.asarray(7.5))[0])
    theta0 = (tmin + 0.5 * 2 * np.pi / pot.spiral.n_arms) % (2 * np.pi)
    ids = None
    for window in (1.0, 2.0, 4.0, 8.0, 16.0):
        try:
            ids = same_azimuth_sample(x, y, settled["particle"].values, n, 6.8, 7.8,
                                      theta0=theta0, window_deg=window)
            break
        except Exception:
            continue
    if ids is None:
        ids = settled["particle"].values[:n]
    sub = settled.sel(particle=ids)
    track = test_particle_tracks(pot, sub["x"].values, sub["y"].values, sub["vx"].values,
                                 sub["vy"].values, 0.0, t_end, every)
    track = track.assign_coords(particle=ids)
    return _lz_track_figure(
        track, out, "thesis Fig 4.10",
        "Reproduces thesis Fig 4.10: L_z (positive clockwise, per unit mass) against time of 10 "
        "test particles (no pressure) that start at one azimuth (the middle of an interarm "
        "region at 7.5 kpc) and 6.8 < r < 7.8 kpc, moved in the full potential from the settled "
        f"state (galsph settle, {settled.sizes['particle']:,} particles) with a 0.5 Myr leapfrog,"
        f" sampled every {every:g} Myr.",
        f"test particles (no hydrodynamics), {n} at one azimuth, 6.8 < r < 7.8 kpc")


def fig4_11(snaps, out):
    """Fig 4.11: L_z against time of 10 SPH particles at one azimuth, 6.8 < r < 7.8 kpc; also
    writes <out>_numbers.csv with the time spent in the arm (Section 4.7.2)."""
    from ..analysis.angular_momentum import tracks

    snaps = sorted(snaps, key=lambda s: s.time)
    ids = _track_ids(snaps[0])
    track = tracks([s.ds for s in snaps], ids)
    every = float(np.median(np.diff(track["time"].values))) if len(snaps) > 1 else float("nan")
    frame = _lz_track_figure(
        track, out, "thesis Fig 4.11",
        "Reproduces thesis Fig 4.11: L_z (positive clockwise, per unit mass) against time of 10 "
        "SPH particles that start at one azimuth (the middle of an interarm region at 7.5 kpc) "
        f"and 6.8 < r < 7.8 kpc, 50 K (thesis: 4e6 particles). Ours: run {snaps[0].run} "
        f"(N = {snaps[0].n:,}), snapshots every {every:g} Myr from {snaps[0].time:g} to "
        f"{snaps[-1].time:g} Myr.",
        f"{snaps[0].label}, N = {snaps[0].n:,}: 10 particles at one azimuth, 6.8 < r < 7.8 kpc")
    # the time in the arm (Section 4.7.2) from many particles: all of 6.8 < r < 7.8 kpc
    numbers = arm_time_numbers(snaps)
    _write_csv(numbers, Path(out).with_name(Path(out).stem + "_numbers.csv"))
    return frame


def arm_time_numbers(snaps, r_range=(6.8, 7.8), max_particles=4000):
    """t_arm (Section 4.7.2): the median time particles of r_range at the first snapshot spend
    within the arm (arm phase inside the half-maximum run of the 7.5 kpc ring's density
    profile, averaged over the snapshots from 40 Myr on, when the shock has formed)."""
    from ..analysis.angular_momentum import arm_residence, tracks
    from ..analysis.disk_summary import ring_measures

    first = snaps[0]
    x, y = pattern_xy(first)
    r = np.hypot(x, y)
    ids = first.ds["particle"].values[(r >= r_range[0]) & (r < r_range[1])]
    rng = np.random.default_rng(0)
    if ids.size > max_particles:
        ids = np.sort(rng.choice(ids, max_particles, replace=False))
    later = [s for s in snaps if s.time >= 40.0] or snaps
    widths, offsets, sigmas = [], [], []
    for s in later[:: max(1, len(later) // 8)]:
        prof, m = ring_measures(s.ds)
        offsets.append(m.offset_deg)
        sigmas.append(m.sigma_arm)
        d = prof["rho_mean"].to_numpy()
        widths.append(np.sum(np.isfinite(d) & (d >= 0.5 * m.peak_density)) / len(m.offsets_deg)
                      * 360.0 / len(d))
    width = float(np.nanmedian(widths))
    offset = float(np.nanmedian(offsets))
    lo = np.radians(offset - 0.5 * width)
    hi = np.radians(offset + 0.5 * width)
    track = tracks([s.ds for s in later], ids)
    n_arms = snapshot_arms(first)
    w = 2 * np.pi / n_arms
    lo_m, hi_m = lo % w, (lo % w) + (hi - lo)
    t_arm = arm_residence(track, lo_m, min(hi_m, w))
    sigma = float(np.nanmedian(sigmas))
    t_med = float(np.median(t_arm)) if t_arm.size else float("nan")
    length = t_med * sigma * units.KMS_MYR_IN_KPC  # kpc
    return pd.DataFrame([
        {"quantity": "arm band (ring FWHM, clockwise degrees past the minimum)", "units": "deg",
         "thesis": "", "galsph": f"{offset - 0.5 * width:.1f} to {offset + 0.5 * width:.1f}",
         "n_particles": first.n, "note": f"median over snapshots {later[0].time:g}-"
                                          f"{later[-1].time:g} Myr"},
        {"quantity": "t_arm, median time in the arm band", "units": "Myr", "thesis": "60",
         "galsph": t_med, "n_particles": first.n,
         "note": f"{t_arm.size} complete passages of {ids.size} particles at "
                 f"{r_range[0]}-{r_range[1]} kpc; sampling {np.median(np.diff(track['time'])):g}"
                 " Myr"},
        {"quantity": "in-arm v_perp dispersion", "units": "km s-1", "thesis": "10",
         "galsph": sigma, "n_particles": first.n, "note": "median over the same snapshots"},
        {"quantity": "clump spacing estimate L = t_arm v_perp", "units": "kpc", "thesis": "0.6",
         "galsph": length, "n_particles": first.n, "note": "Section 4.7.2"},
    ])


def fig4_13(snaps, out, r_range=(6.8, 7.8), max_particles=3000):
    """Fig 4.13: the jump in L_z against the post-shock density."""
    from ..analysis.angular_momentum import lz_jumps, tracks

    snaps = sorted(snaps, key=lambda s: s.time)
    first = snaps[0]
    x, y = pattern_xy(first)
    r = np.hypot(x, y)
    ids = first.ds["particle"].values[(r >= r_range[0]) & (r < r_range[1])]
    if ids.size > max_particles:
        ids = np.sort(np.random.default_rng(0).choice(ids, max_particles, replace=False))
    later = [s for s in snaps if s.time >= 20.0] or snaps
    track = tracks([s.ds for s in later], ids)
    j = lz_jumps(track)
    plt = _plt()
    fig, ax = plt.subplots(figsize=(6.5, 4.5), layout="constrained")
    ax.scatter(j["rho2"], j["dlz"], s=2, c="k", linewidths=0)
    pre = float(np.percentile(j["rho1"], 95))
    ax.axvline(pre, ls=":", color="0.3")
    ax.set_xscale("log")
    ax.set_xlabel(r"post-shock density $\rho(2)$ [M$_\odot$ pc$^{-3}$]")
    ax.set_ylabel(r"$L_z(2) - L_z(1)$ [kpc km s$^{-1}$]")
    lr = np.log10(j["rho2"].to_numpy())
    corr = float(np.corrcoef(lr, j["dlz"].to_numpy())[0, 1]) if len(j) > 2 else float("nan")
    ax.set_title(f"{first.label}, N = {first.n:,}: {len(j)} particles of {r_range[0]}-"
                 f"{r_range[1]} kpc; correlation of dL_z with log rho(2): {corr:.2f}",
                 fontsize=8)
    every = float(np.median(np.diff(track["time"].values)))
    _save(fig, Path(out), "thesis Fig 4.13",
          "Reproduces thesis Fig 4.13: the largest rise of L_z between consecutive snapshots "
          f"({every:g} Myr apart, from {later[0].time:g} to {later[-1].time:g} Myr) of particles "
          f"that start at {r_range[0]} < r < {r_range[1]} kpc, against the density after the "
          "rise; dotted: 95th percentile of the densities before it (the thesis: all pre-shock "
          f"densities lie below its dotted line; 4e6 particles). Ours: run {first.run} "
          f"(N = {first.n:,}). Pearson correlation of dL_z with log10 rho(2): {corr:.2f}.")
    j["corr_dlz_logrho2"] = corr
    _write_csv(j, Path(out).with_suffix(".csv"))
    return j


def fig4_14(snaps, out, thesis_times=(0, 140, 280)):
    """Fig 4.14: N(L_z) of the whole disk at the start, 140 and 280 Myr."""
    from ..analysis.angular_momentum import lz_distribution
    from ..analysis.pattern import lz

    values = [lz(s.ds["x"].values, s.ds["y"].values, s.ds["vx"].values, s.ds["vy"].values)
              for s in snaps]
    lo = min(float(np.percentile(v, 0.1)) for v in values)
    hi = max(float(np.percentile(v, 99.9)) for v in values)
    edges = np.linspace(lo, hi, 121)
    plt = _plt()
    fig, ax = plt.subplots(figsize=(7, 4.5), layout="constrained")
    rows = []
    for s, v, st in zip(snaps, values, ["-", "--", ":"]):
        d = lz_distribution(v, edges)
        d.insert(0, "run", s.run)
        d.insert(1, "n_particles", s.n)
        d.insert(2, "time_myr", s.time)
        d["mean_lz"] = float(np.mean(v))
        rows.append(d)
        ax.step(d["lz_mid"], d["n"], st, where="mid", color="k",
                label=f"{s.time:g} Myr (mean {np.mean(v):.0f})")
    ax.set_xlabel(r"$L_z$ [kpc km s$^{-1}$]")
    ax.set_ylabel(r"$N(L_z)$")
    ax.legend(fontsize=8)
    ax.set_title(f"{snaps[0].label}, N = {snaps[0].n:,}, whole disk", fontsize=9)
    frame = pd.concat(rows, ignore_index=True)
    _save(fig, Path(out), "thesis Fig 4.14",
          "Reproduces thesis Fig 4.14: number of particles per L_z bin (positive clockwise, per "
          "unit mass) for the whole disk at the start, 140 and 280 Myr, 50 K (thesis: 4e6 "
          f"particles). Ours: {runs_text(snaps)}." + times_note(snaps, thesis_times))
    _write_csv(frame, Path(out).with_suffix(".csv"))
    return frame


def fig4_15(snaps, out, thesis_times=(50,)):
    """Fig 4.15: particles of a sector across an arm in (theta, r), and L_z against theta."""
    from ..analysis.pattern import flow_azimuth, lz

    s = snaps[0]
    lo, hi, tmin = _arm_sector(s)
    sel = _sector_mask(s, (6.5, 8.5), (lo, hi))
    sub = s.ds.isel(particle=np.flatnonzero(sel))
    x, y = pattern_xy(Snap(s.path, sub))
    th = _unwrap_deg(np.degrees(flow_azimuth(x, y)), lo)
    r = np.hypot(x, y)
    l = lz(sub["x"].values, sub["y"].values, sub["vx"].values, sub["vy"].values)
    plt = _plt()
    fig, axes = plt.subplots(2, 1, figsize=(7, 7), sharex=True, layout="constrained")
    axes[0].scatter(th, r, s=1.0, c="k", linewidths=0)
    axes[0].set_ylabel("r [kpc]")
    axes[1].scatter(th, l, s=1.0, c="k", linewidths=0)
    axes[1].set_ylabel(r"$L_z$ [kpc km s$^{-1}$]")
    axes[1].set_xlabel(r"$\theta$ [degrees, clockwise: gas moves left to right]")
    for ax in axes:
        ax.axvline(_unwrap_deg(tmin, lo), ls="--", color="0.5", lw=0.8)
    axes[0].set_title(f"{s.label}, {s.time:g} Myr, N = {s.n:,}: {sel.sum()} particles, "
                      "6.5 < r < 8.5 kpc (dashed: potential minimum at 7.5 kpc)", fontsize=8)
    frame = pd.DataFrame({"particle": sub["particle"].values, "theta_deg": th, "r_kpc": r,
                          "lz_kpc_kms": l, "rho": sub["rho"].values, "time_myr": s.time})
    _save(fig, Path(out), "thesis Fig 4.15",
          "Reproduces thesis Fig 4.15: particles of a sector of the disk (6.5 < r < 8.5 kpc, one "
          "arm and the interarm gas behind it) in (theta, r) (top) and their L_z against theta "
          "(bottom) after 50 Myr, 50 K (thesis: 4e6 particles). Ours: "
          f"{runs_text(snaps)}." + times_note(snaps, thesis_times))
    _write_csv(frame, Path(out).with_suffix(".csv"))
    return frame


def _clump_track_ids(snaps, t_pick, n=5):
    """Five particles of the densest clump at t_pick that entered it at different times: the
    members, sorted by the time of their largest L_z jump, taken at 5 evenly spaced ranks."""
    from ..analysis.angular_momentum import lz_jumps, tracks

    pick = min(snaps, key=lambda s: abs(s.time - t_pick))
    _, members = densest_clump(pick)
    if members.size < n:
        _, members = densest_clump(pick, radius=0.3)
    track = tracks([s.ds for s in snaps if s.time <= pick.time], members)
    j = lz_jumps(track).sort_values("t2")
    k = np.unique(np.linspace(0, len(j) - 1, min(n, len(j))).round().astype(int))
    return j["particle"].to_numpy()[k], pick


def fig4_22(snaps, out, t_pick=100.0, span=(40.0, 120.0)):
    """Fig 4.22: orbits of 5 particles through the shock in the pattern frame, and their L_z."""
    from ..analysis.angular_momentum import tracks
    from ..analysis.disk_summary import ring_measures
    from ..analysis.pattern import arm_curve, snapshot_potential

    snaps = sorted(snaps, key=lambda s: s.time)
    ids, pick = _clump_track_ids(snaps, t_pick)
    inside = [s for s in snaps if span[0] - 1e-6 <= s.time <= span[1] + 1e-6] or snaps
    track = tracks([s.ds for s in inside], ids)
    sp = snapshot_potential(pick.ds, str(pick.path)).spiral
    _, m = ring_measures(pick.ds)
    plt = _plt()
    fig, axes = plt.subplots(2, 1, figsize=(7, 9), layout="constrained")
    colours = ["tab:red", "gold", "tab:green", "tab:blue", "tab:purple"]
    t = track["time"].values
    marks = np.unique(np.linspace(0, t.size - 1, 3).round().astype(int))
    for j in range(track.sizes["particle"]):
        c = colours[j % len(colours)]
        axes[0].plot(track["x"].values[:, j], track["y"].values[:, j], "-", color=c, lw=1)
        axes[0].plot(track["x"].values[marks, j], track["y"].values[marks, j], "s", color=c,
                     mfc="none", ms=6)
        axes[1].plot(t, track["lz"].values[:, j], "-", color=c, lw=1)
    # the shock: the arm curve at the 7.5 kpc ring's offset, for the arms near the paths
    rr = np.linspace(5.0, 10.0, 200)
    xs, ys = track["x"].values, track["y"].values
    pad = 0.5
    box = (xs.min() - pad, xs.max() + pad, ys.min() - pad, ys.max() + pad)
    for k in range(sp.n_arms):
        cx, cy = arm_curve(sp, rr, k, np.radians(m.offset_deg))
        axes[0].plot(cx, cy, ":", color="k", lw=1)
    axes[0].set_xlim(box[0], box[1])
    axes[0].set_ylim(box[2], box[3])
    axes[0].set_aspect("equal")
    axes[0].set_xlabel("x [kpc] (pattern frame)")
    axes[0].set_ylabel("y [kpc]")
    axes[0].set_title(f"{pick.label}, N = {pick.n:,}: 5 particles of the densest clump at "
                      f"{pick.time:g} Myr\nsquares at {', '.join(f'{t[k]:g}' for k in marks)} "
                      "Myr; dotted: the shock (ring density peak)", fontsize=8)
    axes[1].set_xlabel("time [Myr]")
    axes[1].set_ylabel(r"$L_z$ [kpc km s$^{-1}$]")
    frame = track[["x", "y", "lz", "rho", "r", "theta"]].to_dataframe().reset_index()
    _save(fig, Path(out), "thesis Fig 4.22",
          "Reproduces thesis Fig 4.22: orbits (pattern frame) of 5 particles through the spiral "
          "shock and their L_z (positive clockwise, per unit mass) against time, 50 K (thesis: "
          f"4e6 particles). Ours: run {pick.run} (N = {pick.n:,}), snapshots every "
          f"{np.median(np.diff(t)):g} Myr from {t[0]:g} to {t[-1]:g} Myr; the 5 particles belong "
          f"to the densest clump of the Fig 4.6 section at {pick.time:g} Myr and entered it at "
          "different times (5 ranks of the time of their largest L_z jump).")
    _write_csv(frame, Path(out).with_suffix(".csv"))
    return frame


def fig4_12(snaps, out, t_pick=100.0, span=(40.0, 120.0)):
    """Fig 4.12 from data: one particle's path through an arm in the pattern frame, over the
    column density at the time it is in the arm, with the three stages of the thesis's
    diagram: (1) entry (the L_z jump), (2) along the arm, (3) leaving it."""
    from ..analysis.angular_momentum import lz_jumps, tracks
    from ..analysis.pattern import arm_curve, snapshot_potential

    snaps = sorted(snaps, key=lambda s: s.time)
    pick = min(snaps, key=lambda s: abs(s.time - t_pick))
    _, members = densest_clump(pick)
    inside = [s for s in snaps if span[0] - 1e-6 <= s.time <= span[1] + 1e-6] or snaps
    # the member whose L_z jumps most (the clearest entry into the shock)
    jumps = lz_jumps(tracks([s.ds for s in inside], members))
    track = tracks([s.ds for s in inside],
                   [int(jumps.sort_values("dlz")["particle"].iloc[-1])])
    t = track["time"].values
    lzv = track["lz"].values[:, 0]
    k1 = int(np.argmax(np.diff(lzv))) + 1  # just after the jump: in the shock
    after = lzv[k1:]
    k2 = k1 + int(np.argmax(after))  # highest L_z, then it loses L_z along the arm
    k3 = k2 + int(np.argmin(lzv[k2:]))  # lowest L_z after it: leaving the arm
    k_mid = (k1 + k3) // 2
    sp = snapshot_potential(pick.ds, str(pick.path)).spiral
    plt = _plt()
    fig, axes = plt.subplots(1, 2, figsize=(11, 5), gridspec_kw={"width_ratios": [1.2, 1]},
                             layout="constrained")
    xs, ys = track["x"].values[:, 0], track["y"].values[:, 0]
    pad = 0.6
    ext = (xs.min() - pad, xs.max() + pad, ys.min() - pad, ys.max() + pad)
    side = max(ext[1] - ext[0], ext[3] - ext[2])
    cx, cy = 0.5 * (ext[0] + ext[1]), 0.5 * (ext[2] + ext[3])
    ext = (cx - side / 2, cx + side / 2, cy - side / 2, cy + side / 2)
    mid = min(inside, key=lambda s: abs(s.time - t[k_mid]))
    cmap = render(mid, ext, cells=300)
    map_panel(axes[0], cmap, f"column density at {mid.time:g} Myr, path {t[0]:g}-{t[-1]:g} "
                              "Myr")
    axes[0].plot(xs, ys, "-", color="tab:red", lw=1.2)
    rr = np.linspace(5.0, 10.0, 200)
    for k in range(sp.n_arms):
        axes[0].plot(*arm_curve(sp, rr, k, 0.0), "--", color="tab:blue", lw=0.8)
    for lab, k in (("1", k1), ("2", k_mid), ("3", k3)):
        axes[0].annotate(lab, (xs[k], ys[k]), color="tab:red", fontsize=12, weight="bold",
                         xytext=(4, 4), textcoords="offset points")
        axes[0].plot(xs[k], ys[k], "o", color="tab:red", ms=4)
        axes[1].annotate(lab, (t[k], lzv[k]), color="tab:red", fontsize=12, weight="bold",
                         xytext=(4, 4), textcoords="offset points")
    axes[0].set_xlim(ext[0], ext[1])
    axes[0].set_ylim(ext[2], ext[3])
    axes[1].plot(t, lzv, "-", color="tab:red")
    axes[1].set_xlabel("time [Myr]")
    axes[1].set_ylabel(r"$L_z$ [kpc km s$^{-1}$]")
    axes[1].set_title("1: enters the arm (L_z jumps); 2: along the arm (loses L_z); "
                      "3: leaves it", fontsize=8)
    frame = pd.DataFrame({"time_myr": t, "x_kpc": xs, "y_kpc": ys, "lz_kpc_kms": lzv,
                          "rho": track["rho"].values[:, 0],
                          "stage": ["1" if k == k1 else "2" if k == k_mid else "3" if k == k3
                                    else "" for k in range(t.size)]})
    _save(fig, Path(out), "thesis Fig 4.12",
          "Thesis Fig 4.12 is a diagram of a particle's passage through a spiral arm in the frame "
          "of the pattern; this is one real particle's path (red: of the particles of the densest"
          f" clump of the Fig 4.6 section at {pick.time:g} Myr, the one whose L_z jumps most) "
          "from the 50 K run "
          f"{pick.run} (N = {pick.n:,}), over the column density when it is in the arm; dashed: "
          "the potential minima; 1: the sample just after its largest L_z jump (entry), 2: "
          "half-way to 3, the lowest L_z after the jump (leaving the arm).")
    _write_csv(frame, Path(out).with_suffix(".csv"))
    return frame


def fig4_7(snaps, out, thesis_times=(None,)):
    """Fig 4.7 from data: the spiral potential across an arm at 7.5 kpc with the ring's
    particles on it (their build-up where the gas climbs out of the minimum)."""
    from ..analysis.pattern import flow_azimuth, snapshot_potential

    s = snaps[0]
    pot = snapshot_potential(s.ds, str(s.path))
    sp = pot.spiral
    x, y = pattern_xy(s)
    r = np.hypot(x, y)
    ring = np.abs(r - 7.5) < 0.1
    lo, hi, tmin = _arm_sector(s)
    th = np.degrees(flow_azimuth(x[ring], y[ring]))
    thu = _unwrap_deg(th, lo)
    keep = thu < lo + 360.0 / sp.n_arms
    grid = np.linspace(lo, lo + 360.0 / sp.n_arms, 400)
    g = np.radians(grid)
    phi_curve = sp.phi(7.5 * np.cos(-g), 7.5 * np.sin(-g), 0.0 * g, 0.0)
    tp = np.radians(thu[keep])
    phi_p = sp.phi(7.5 * np.cos(-tp), 7.5 * np.sin(-tp), 0.0 * tp, 0.0)
    plt = _plt()
    fig, ax = plt.subplots(figsize=(8, 4.5), layout="constrained")
    ax.plot(grid, phi_curve, "-", color="k", lw=1)
    rng = np.random.default_rng(1)
    jitter = rng.uniform(-1, 1, phi_p.size) * 0.03 * np.ptp(phi_curve)
    ax.plot(thu[keep], phi_p + jitter, "x", color="tab:red", ms=3, mew=0.5)
    ax.axvline(_unwrap_deg(tmin, lo), ls="--", color="0.5", lw=0.8)
    ax.set_xlabel(r"$\theta$ [degrees, clockwise: the direction of flow]")
    ax.set_ylabel(r"$\psi_{sp}$ at 7.5 kpc [km$^2$ s$^{-2}$]")
    ax.set_title(f"{s.label}, {s.time:g} Myr, N = {s.n:,}: {keep.sum()} particles of the "
                 "7.4-7.6 kpc ring\n(crosses, jittered vertically; flow left to right)",
                 fontsize=9)
    frame = pd.DataFrame({"theta_deg": thu[keep], "phi_sp_kms2": phi_p,
                          "particle": s.ds["particle"].values[ring][keep]})
    _save(fig, Path(out), "thesis Fig 4.7",
          "Thesis Fig 4.7 is a diagram of gas particles on a cross-section of the spiral "
          "potential; here the cross-section is the spiral potential along the 7.5 kpc ring "
          "across one arm, and the crosses the particles of a run in that ring placed on it at "
          "their azimuths (dashed: the minimum; flow left to right). Ours: "
          f"{runs_text(snaps)}." + times_note(snaps, thesis_times))
    _write_csv(frame, Path(out).with_suffix(".csv"))
    return frame


# --- the summary table, the thesis comparison, the convergence chart -------------------------

def disk_summary(ring_snaps, spur_snaps, benchmarks_dir=None, threads=None):
    """results/tables/disk_summary.csv: one row per run (galsph.analysis.disk_summary)."""
    from ..analysis.disk_summary import summary_row

    rows = []
    for a, b in zip(ring_snaps, spur_snaps):
        if a.run != b.run:

            raise InputError(f"disk_summary: snapshots of {a.run} and {b.run} paired")
        log = a.path.parent / "run_log.csv"
        bench = Path(benchmarks_dir) / f"{a.run}.benchmark.tsv" if benchmarks_dir else None
        rows.append(summary_row(a.run, a.ds, b.ds, log if log.is_file() else None,
                                bench if bench is not None and bench.is_file() else None,
                                threads))
    return pd.DataFrame(rows)


def _row(summary, run):
    hit = summary[summary["run"] == run]
    return None if hit.empty else hit.iloc[0]


def thesis_comparison(summary, runs, fig4_3=None, arm_numbers=None, two_phase=None):
    """The findings of thesis Chapter 4 and Section 6.2 with ours beside each (a DataFrame):
    quantity, thesis, thesis_n, galsph, galsph_run, galsph_n, time_myr, agrees, note.
    `runs` maps roles (t10, t50, t100, t1000, t10000, n2_t100, n2_t10000, two_phase) to run
    names; missing runs give empty rows."""
    rows = []

    def add(quantity, thesis, thesis_n, role, value, note, agrees=""):
        r = _row(summary, runs.get(role)) if role else None
        rows.append({"quantity": quantity, "thesis": thesis, "thesis_n": thesis_n,
                     "galsph": value if value is not None else "",
                     "galsph_run": r["run"] if r is not None else "",
                     "galsph_n": int(r["n_particles"]) if r is not None else "",
                     "time_myr": r["t_ring_myr"] if r is not None else "",
                     "agrees": agrees, "note": note})

    def val(role, col):
        r = _row(summary, runs.get(role)) if role else None
        return None if r is None else r[col]

    c50, c1e4 = val("t50", "contrast"), val("t10000", "contrast")
    add("arm/interarm density contrast at 7.5 kpc, 50 K", "~40", "1e6", "t50", c50,
        "mean arm peak / median interarm segment of the mean SPH density (agrees: within a "
        "factor of 2)",
        "" if c50 is None else ("yes" if 20 <= c50 <= 80 else "no"))
    add("arm/interarm density contrast at 7.5 kpc, 10^4 K", "~5", "1e6", "t10000", c1e4,
        "as above (agrees: within a factor of 2)",
        "" if c1e4 is None else ("yes" if 2.5 <= c1e4 <= 10 else "no"))
    if c50 is not None and c1e4 is not None:
        add("contrast ratio 50 K / 10^4 K", "~8", "1e6", "t50", c50 / c1e4,
            "the temperature dependence, the robust part of the comparison",
            "yes" if c50 / c1e4 > 2 else "no")
    for role, lab in (("t10", "10 K"), ("t50", "50 K"), ("t100", "100 K"),
                      ("t1000", "1000 K"), ("t10000", "10^4 K")):
        off = val(role, "shock_offset_deg")
        add(f"shock offset from the potential minimum at 7.5 kpc, N = 4, {lab}",
            "after the minimum (> 0)", "1e6", role,
            None if off is None else f"{off:+.1f} deg ({val(role, 'shock_offset_kpc'):+.2f} kpc;"
                                     f" per arm {val(role, 'shock_offsets_deg')})",
            "density peak past the minimum, + = downstream", "" if off is None else
            ("yes" if off > 0 else "no"))
    for role, lab, want in (("n2_t100", "100 K", "after the minimum (> 0)"),
                            ("n2_t10000", "10^4 K", "before the minimum (< 0)")):
        off = val(role, "shock_offset_deg")
        add(f"shock offset at 7.5 kpc, N = 2, {lab}", want, "1e6?", role,
            None if off is None else f"{off:+.1f} deg ({val(role, 'shock_offset_kpc'):+.2f} kpc)",
            "Fig 4.8 (the thesis gives neither N nor the time)",
            "" if off is None else ("yes" if (off > 0) == (want.startswith("after")) else "no"))
    for role, lab in (("n2_t100", "100 K"), ("n2_t10000", "10^4 K")):
        for radius, want in (("6.5", "after the minimum (> 0)"),
                             ("8.5", "before the minimum (< 0)")):
            off = val(role, f"shock_offset_deg_{radius}kpc")
            add(f"shock offset at {radius} kpc, N = 2, {lab}", want, "1e6?", role,
                None if off is None else f"{off:+.1f} deg", "Section 4.6.3",
                "" if off is None else ("yes" if (off > 0) == want.startswith("after")
                                        else "no"))
    for role, lab in (("t50", "50 K"), ("t100", "100 K"), ("t1000", "1000 K"),
                      ("t10000", "10^4 K")):
        cl, sc = val(role, "arm_clumpiness"), val(role, "spur_clumpiness")
        want = "smooth" if role == "t10000" else "clumpy arms, spurs, feathering"
        add(f"structure of the arms and interarm gas, {lab}", want, "1e6 (4e6 at 50 K)", role,
            None if cl is None else f"arm clumpiness {cl:.2f}, spur-band clumpiness {sc:.2f}",
            "excess rms over shot noise / mean of the mass along the arm ridge and 0.10-0.35 "
            "of an arm spacing downstream (0: smooth)", "")
    s50 = val("t50", "sigma_arm_kms")
    add("in-arm velocity dispersion of v_perp, 50 K", "~10 km/s", "4e6", "t50", s50,
        "Fig 4.16 definition (dispersion of sqrt(vx^2 + vy^2)) over the arms' half-maximum "
        "segments; sigma_arm_2d_kms in disk_summary.csv gives the dispersion about the mean "
        "(agrees: within a factor of 2)",
        "" if s50 is None else ("yes" if 5 <= s50 <= 20 else "no"))
    cs = val("t50", "clump_spacing_kpc")
    add("clump spacing along the arms, 50 K", "~0.6 kpc", "4e6", "t50", cs,
        "mean distance between significant peaks of the mass along the arm ridge (agrees: "
        "within a factor of 2)",
        "" if cs is None or not np.isfinite(cs) else ("yes" if 0.3 <= cs <= 1.2 else "no"))
    if arm_numbers is not None:
        a = arm_numbers.set_index("quantity")
        for q in ("t_arm, median time in the arm band",
                  "clump spacing estimate L = t_arm v_perp"):
            if q in a.index:
                rows.append({"quantity": q + " (Section 4.7.2)", "thesis": a.loc[q, "thesis"],
                             "thesis_n": "4e6", "galsph": a.loc[q, "galsph"],
                             "galsph_run": runs.get("tracks", ""),
                             "galsph_n": a.loc[q, "n_particles"], "time_myr": "",
                             "agrees": "", "note": a.loc[q, "note"]})
    r = _row(summary, runs.get("t50"))
    sp = None if r is None else r["spur_spacing_kpc"]
    rows.append({"quantity": "spur spacing, 50 K", "thesis": "~0.7 kpc after 160 Myr",
                 "thesis_n": "4e6", "galsph": sp if sp is not None else "",
                 "galsph_run": "" if r is None else r["run"],
                 "galsph_n": "" if r is None else int(r["n_particles"]),
                 "time_myr": "" if r is None else r["t_spur_myr"],
                 "agrees": "" if sp is None or not np.isfinite(sp) else
                 ("yes" if 0.35 <= sp <= 1.4 else "no"),
                 "note": "mean distance between significant peaks of the mass 0.10-0.35 of an "
                         "arm spacing downstream of the arm (agrees: within a factor of 2)"})
    if fig4_3 is not None and "ks_from_previous" in fig4_3:
        ks = fig4_3.groupby("time_myr")["ks_from_previous"].first()
        times = list(ks.index)
        n = int(fig4_3["n_particles"].iloc[0])
        if len(times) == 3:
            rows.append({"quantity": "mass distribution in density: change after ~100 Myr",
                         "thesis": "does not change significantly after ~100 Myr",
                         "thesis_n": "4e6",
                         "galsph": f"KS distance {ks.iloc[1]:.3f} ({times[0]:g}-{times[1]:g} "
                                   f"Myr), {ks.iloc[2]:.3f} ({times[1]:g}-{times[2]:g} Myr)",
                         "galsph_run": fig4_3["run"].iloc[0], "galsph_n": n, "time_myr": "",
                         "agrees": "yes" if ks.iloc[2] < ks.iloc[1] else "no",
                         "note": "largest difference of the cumulative mass fractions in log "
                                 "density (Fig 4.3)"})
    if two_phase is not None:
        t = two_phase.set_index("quantity")
        for q in t.index:
            rows.append({"quantity": q, "thesis": t.loc[q, "thesis"], "thesis_n": "6e6",
                         "galsph": t.loc[q, "galsph"], "galsph_run": runs.get("two_phase", ""),
                         "galsph_n": t.loc[q, "n_particles"], "time_myr": t.loc[q, "time_myr"],
                         "agrees": t.loc[q, "agrees"], "note": t.loc[q, "note"]})
    return pd.DataFrame(rows)


def convergence_figure(summary, runs, out):
    """results/figures/ch4_convergence.png: contrast and peak density against N and CPU time."""
    rows = summary[summary["run"].isin(runs)].copy()
    rows = rows.sort_values("n_particles")
    plt = _plt()
    fig, axes = plt.subplots(1, 2, figsize=(10, 4), layout="constrained")
    xs = [("n_particles", "N (particles)"), ("cpu_s_to_t_ring", "CPU time to 100 Myr [s]")]
    for ax, (col, lab) in zip(axes, xs):
        ax.plot(rows[col], rows["contrast"], "o-", color="k", label="arm/interarm contrast")
        ax.plot(rows[col], rows["contrast_peak_trough"], "s--", color="0.5", mfc="none",
                label="peak / trough contrast")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel(lab)
        ax.set_ylabel("density contrast at 7.5 kpc")
        ax2 = ax.twinx()
        ax2.plot(rows[col], rows["peak_density_msun_pc3"], "^-", color="tab:blue",
                 label="arm peak density (ring)")
        ax2.plot(rows[col], rows["max_density_msun_pc3"], "v:", color="tab:blue", mfc="none",
                 label="largest particle density")
        ax2.set_yscale("log")
        ax2.set_ylabel(r"density [M$_\odot$ pc$^{-3}$]", color="tab:blue")
        ax.axhline(40, color="tab:red", lw=0.8, ls="-.")
        ax.text(ax.get_xlim()[0], 42, " thesis ~40 (1e6)", color="tab:red", fontsize=7)
        if col == "n_particles":
            ax.legend(fontsize=7, loc="lower left")
            ax2.legend(fontsize=7, loc="lower right")
    t = rows["t_ring_myr"].iloc[0] if len(rows) else float("nan")
    fig.suptitle(f"50 K disk at {t:g} Myr against resolution ({', '.join(rows['run'])})",
                 fontsize=9)
    cols = ["run", "n_particles", "t_ring_myr", "contrast", "contrast_peak_trough",
            "peak_density_msun_pc3", "max_density_msun_pc3", "shock_offset_deg",
            "sigma_arm_kms", "wall_s_to_t_ring", "cpu_s_to_t_ring"]
    _save(fig, Path(out), "galsph convergence of Chapter 4",
          "Convergence of the 50 K disk (thesis Section 4.6): arm/interarm density contrast at "
          "7.5 kpc and arm peak density at 100 Myr against the number of particles and the CPU "
          "time to reach 100 Myr (the Snakemake benchmark's CPU time of the run, shared out in "
          "proportion to the wall time of run_log.csv; wall x threads without a benchmark). The "
          "thesis quotes a contrast of ~40 at 1e6. Runs: "
          + ", ".join(f"{r.run} (N = {int(r.n_particles):,})" for r in rows.itertuples()) + ".")
    _write_csv(rows[cols], Path(out).with_suffix(".csv"))
    return rows[cols]



def zoom_spec(ds):
    """The `zoom` record of a zoom re-simulation's snapshot (`galsph zoom`), or None."""
    import yaml

    try:
        config = yaml.safe_load(str(ds.attrs.get("config", ""))) or {}
    except yaml.YAMLError:
        return None
    return config.get("zoom") if isinstance(config, dict) else None


def fig7_3(snaps, out, thesis_times=(None, None)):
    """Fig 7.3: a section of the 50 K disk (thesis 300 x 300 pc) and the same section re-run at
    K times the mass resolution (`galsph zoom`; thesis 80), on Fig 4.4's colour scale.  Writes
    <out>_numbers.csv: the section, the factor, the particle masses and counts, the peak column
    density and the coarse mass fraction in the section, the thesis's beside ours."""
    from ..analysis.pattern import pattern_omega, snapshot_potential, to_pattern_frame
    from ..experiments.zoom import contamination, in_section

    coarse, fine = snaps
    spec = zoom_spec(fine.ds)
    if spec is None:
        raise InputError(f"{fine.path}: not a snapshot of a zoom run (galsph zoom); fig7_3 "
                         "takes the global run's snapshot, then the zoom's")
    if abs(coarse.time - fine.time) > 1e-6:
        raise InputError(f"the two snapshots are at {coarse.time:g} and {fine.time:g} Myr; "
                         "fig7_3 draws one time")
    size, factor = float(spec["size_kpc"]), int(spec["factor"])
    cx, cy = (float(c) for c in spec["centre_kpc"])
    if spec.get("frame", "snapshot") == "snapshot":  # the maps are drawn in the pattern frame
        spiral = snapshot_potential(fine.ds, str(fine.path)).spiral
        if spiral is not None:
            cx, cy = (float(v) for v in to_pattern_frame(cx, cy, fine.time,
                                                         pattern_omega(spiral)))
    half = 0.5 * size
    extent = (cx - half, cx + half, cy - half, cy + half)
    m_coarse = float(np.max(coarse.ds.mass.values))
    m_fine = float(np.min(fine.ds.mass.values))
    panels = [(coarse, extent, f"a) {coarse.run}, {m_coarse:.3g} M$_\\odot$ per particle"),
              (fine, extent, f"b) re-run x{factor}, {m_fine:.3g} M$_\\odot$")]
    frame = column_figure(
        panels, out, "thesis Fig 7.3",
        f"Reproduces thesis Fig 7.3: a {size * 1e3:g} x {size * 1e3:g} pc section of spiral arm "
        f"of the {plain_label(fine.ds)} disk at {fine.time:g} Myr (pattern frame), a) in the "
        f"global run, b) re-run from {float(spec['start_myr']):g} Myr with the particles of the "
        f"section split {factor} ways (galsph zoom; thesis: 300 x 300 pc, 80 times the "
        f"resolution). Ours: {runs_text(snaps)}.")
    inside = [in_section(s.ds, (cx, cy), half, "pattern") for s in snaps]
    peak = frame.groupby("panel").sigma_msun_pc2.max()
    fraction = contamination(fine.ds, spec["centre_kpc"], size, spec.get("frame", "snapshot"))[0]
    # the thesis's 50 K run: 4e6 particles of 125 Msun (Section 5.3), re-run at 80 times the
    # resolution (Section 7.2), so 125/80 Msun if the factor is in mass, as ours is
    rows = [("section_side_pc", 300.0, size * 1e3),
            ("resolution_factor", 80.0, factor),
            ("particle_mass_global_msun", 125.0, m_coarse),
            ("particle_mass_zoom_msun", 125.0 / 80.0, m_fine),
            ("particles_in_section_global", np.nan, int(inside[0].sum())),
            ("particles_in_section_zoom", np.nan, int(inside[1].sum())),
            ("peak_column_global_msun_pc2", np.nan, float(peak.get(0, np.nan))),
            ("peak_column_zoom_msun_pc2", np.nan, float(peak.get(1, np.nan))),
            ("coarse_mass_fraction_zoom", np.nan, fraction)]
    numbers = pd.DataFrame(rows, columns=["quantity", "thesis", "ours"])
    _write_csv(numbers, Path(out).with_name(Path(out).stem + "_numbers.csv"))
    return frame


# products of the disk runs: name -> (function, number of snapshots or None for any, help)
DISK_FIGURES = {
    "fig4_3": (fig4_3, 3, "Fig 4.3: mass against density, 50 K at 0, 100, 280 Myr"),
    "fig4_4": (fig4_4, 4, "Fig 4.4: whole disk at 100 Myr, 10, 100, 1000, 10^4 K"),
    "fig4_5": (fig4_5, 3, "Fig 4.5: density against azimuth, 50, 1000, 10^4 K"),
    "fig4_6": (fig4_6, 3, "Fig 4.6: section of the 50 K disk at 50, 100, 150 Myr"),
    "fig4_7": (fig4_7, 1, "Fig 4.7 from data: particles on the potential across an arm"),
    "fig4_8": (fig4_8, 2, "Fig 4.8: density against azimuth, N = 2, 100 K and 10^4 K"),
    "fig4_9": (fig4_9, 2, "Fig 4.9: L_z phase space at 10 and 50 Myr"),
    "fig4_11": (fig4_11, None, "Fig 4.11: L_z tracks of 10 SPH particles (+ _numbers.csv)"),
    "fig4_12": (fig4_12, None, "Fig 4.12 from data: one particle through an arm"),
    "fig4_13": (fig4_13, None, "Fig 4.13: L_z jump against post-shock density"),
    "fig4_14": (fig4_14, 3, "Fig 4.14: N(L_z) at 0, 140, 280 Myr"),
    "fig4_15": (fig4_15, 1, "Fig 4.15: a sector in (theta, r) and L_z against theta"),
    "fig4_16": (fig4_16, 1, "Fig 4.16: velocity dispersion against azimuth"),
    "fig4_17": (fig4_17, 4, "Fig 4.17: whole 50 K disk at 0, 60, 160, 260 Myr"),
    "fig4_18": (fig4_18, 3, "Fig 4.18: spurs and feathering, 2 x 4 kpc, 80, 120, 160 Myr"),
    "fig4_19": (fig4_19, 3, "Fig 4.19: 5 x 5 kpc at 220 Myr, 100, 1000, 10^4 K"),
    "fig4_20": (fig4_20, 2, "Fig 4.20: a clump at 100 Myr and its spur at 160 Myr, 50 K"),
    "fig4_21": (fig4_21, 2, "Fig 4.21: the same at 180 and 220 Myr, 1000 K"),
    "fig4_22": (fig4_22, None, "Fig 4.22: orbits of 5 particles through the shock"),
    "fig7_3": (fig7_3, 2, "Fig 7.3: a section and its zoom re-run (global, zoom snapshot)"),
}


def main(argv=None):
    """Command line: one figure or table per call (see the module docstring)."""
    from .common import Parser, checked_output

    parser = Parser(prog="python -m galsph.plots.ch4",
                     description="Figures and tables of thesis Chapter 4.")
    sub = parser.add_subparsers(dest="what", required=True)
    p1 = sub.add_parser("fig4_1", help="thesis Fig 4.1")
    p1.add_argument("--out", required=True, metavar="PNG")
    p1.add_argument("--spacing", type=float, default=0.1, metavar="KPC")
    p2 = sub.add_parser("fig4_2", help="thesis Fig 4.2")
    p2.add_argument("--settled", required=True, metavar="SETTLED.nc")
    p2.add_argument("--out", required=True, metavar="PNG")
    p2.add_argument("--shown", type=int, default=FIG4_2_SHOWN, metavar="N")
    p3 = sub.add_parser("potential_table", help="numbers of Sections 4.3-4.5")
    p3.add_argument("--out", required=True, metavar="CSV")
    for name, (_, count, text) in DISK_FIGURES.items():
        p = sub.add_parser(name, help=text)
        p.add_argument("--snapshots", nargs="+", required=True, metavar="SNAPSHOT.nc",
                       help=f"disk snapshots ({count if count else 'the run'}'s, in order)")
        p.add_argument("--out", required=True, metavar="PNG")
        p.add_argument("--thesis-times", nargs="+", type=float, metavar="MYR",
                       help="the thesis's times of the panels (captions note differences)")
        p.add_argument("--threads", type=int, metavar="N", help="numba threads")
        if name == "fig4_18":
            p.add_argument("--extent", nargs=4, type=float, required=True,
                           metavar=("XMIN", "XMAX", "YMIN", "YMAX"))
    p = sub.add_parser("fig4_10", help="Fig 4.10: L_z tracks of 10 test particles")
    p.add_argument("--settled", required=True, metavar="SETTLED.nc")
    p.add_argument("--t-end", type=float, default=120.0, metavar="MYR")
    p.add_argument("--out", required=True, metavar="PNG")
    p = sub.add_parser("disk_summary", help="results/tables/disk_summary.csv")
    p.add_argument("--ring-snapshots", nargs="+", required=True, metavar="SNAPSHOT.nc",
                   help="one per run: ring measures and clumps (100 Myr)")
    p.add_argument("--spur-snapshots", nargs="+", required=True, metavar="SNAPSHOT.nc",
                   help="one per run, same order: spurs (160 Myr)")
    p.add_argument("--benchmarks-dir", metavar="DIR",
                   help="where <run>.benchmark.tsv (Snakemake benchmarks) are")
    p.add_argument("--run-threads", type=int, metavar="N",
                   help="threads of the runs (CPU time = wall x threads without a benchmark)")
    p.add_argument("--threads", type=int, metavar="N", help="numba threads")
    p.add_argument("--out", required=True, metavar="CSV")
    p = sub.add_parser("ch4_comparison", help="the thesis's findings beside ours")
    p.add_argument("--summary", required=True, metavar="CSV")
    p.add_argument("--roles", nargs="+", default=[], metavar="ROLE=RUN")
    p.add_argument("--fig4-3", metavar="CSV")
    p.add_argument("--arm-numbers", metavar="CSV", help="fig4_11_numbers.csv")
    p.add_argument("--two-phase", metavar="CSV", help="ch6_two_phase.csv")
    p.add_argument("--out", required=True, metavar="CSV")
    p = sub.add_parser("ch4_convergence", help="results/figures/ch4_convergence.png")
    p.add_argument("--snapshots", nargs="+", required=True, metavar="SNAPSHOT.nc",
                   help="one per run, at the same time (100 Myr)")
    p.add_argument("--benchmarks-dir", metavar="DIR")
    p.add_argument("--run-threads", type=int, metavar="N")
    p.add_argument("--threads", type=int, metavar="N", help="numba threads")
    p.add_argument("--out", required=True, metavar="PNG")
    args = parser.parse_args(argv)
    what = args.what
    suffix = ".csv" if what in ("potential_table", "disk_summary", "ch4_comparison") else ".png"
    checked_output(parser, args.out, suffix)
    checked_numbers(parser, [
        ("--spacing", getattr(args, "spacing", None), 0, True),
        ("--shown", getattr(args, "shown", None), 1, False),
        ("--t-end", getattr(args, "t_end", None), 0, True),
        ("--thesis-times", getattr(args, "thesis_times", None), 0, False),
        ("--extent", getattr(args, "extent", None), None, True),
        ("--threads", getattr(args, "threads", None), 1, False),
        ("--run-threads", getattr(args, "run_threads", None), 1, False)])
    with input_errors(parser, "--threads: "):
        set_threads(getattr(args, "threads", None))
    if what == "fig4_1":
        plot_fig4_1(args.out, spacing=args.spacing)
    elif what in ("fig4_2", "fig4_10"):
        from ..experiments.disk_ics import check_settled
        from ..io import read_dataset

        with input_errors(parser, f"--settled {args.settled}: "):
            settled = read_dataset(args.settled)
            check_settled(settled)
        if what == "fig4_2":
            plot_fig4_2(settled, args.out, shown=args.shown)
        else:
            fig4_10(settled, args.out, t_end=args.t_end)
    elif what == "potential_table":
        _write_csv(potential_table(), args.out)
    elif what in DISK_FIGURES:
        func, count, _ = DISK_FIGURES[what]
        if count is not None and len(args.snapshots) != count:
            parser.error(f"--snapshots: {what} takes {count} snapshots, got "
                         f"{len(args.snapshots)}")
        if count is None and len(args.snapshots) < 3:
            parser.error(f"--snapshots: {what} needs the snapshots of a run (3 or more)")
        options = {}
        if args.thesis_times:
            if count is not None and len(args.thesis_times) != count:
                parser.error(f"--thesis-times: give {count} times")
            options["thesis_times"] = tuple(args.thesis_times)
        if what == "fig4_18":
            e = args.extent
            if not (e[1] > e[0] and e[3] > e[2]):
                parser.error(f"--extent {' '.join(map(str, e))}: needs XMIN < XMAX, YMIN < YMAX")
            options["extent"] = e
        snaps = read_snaps(parser, args.snapshots)
        with input_errors(parser, f"{what}: "):
            func(snaps, args.out, **options)
    elif what == "disk_summary":
        if len(args.ring_snapshots) != len(args.spur_snapshots):
            parser.error("--ring-snapshots and --spur-snapshots: give one of each per run")
        ring = read_snaps(parser, args.ring_snapshots, "--ring-snapshots")
        spur = read_snaps(parser, args.spur_snapshots, "--spur-snapshots")
        with input_errors(parser, "disk_summary: "):
            table = disk_summary(ring, spur, args.benchmarks_dir, args.run_threads)
        _write_csv(table, args.out)
    elif what == "ch4_comparison":
        roles = {}
        for item in args.roles:
            if "=" not in item:
                parser.error(f"--roles {item}: must be ROLE=RUN")
            k, v = item.split("=", 1)
            roles[k] = v
        frames = {}
        with input_errors(parser):
            for flag, path in (("--summary", args.summary), ("--fig4-3", args.fig4_3),
                               ("--arm-numbers", args.arm_numbers),
                               ("--two-phase", args.two_phase)):
                if path is not None:
                    frames[flag] = read_table(flag, path, COMPARISON_TABLES[flag])
        table = thesis_comparison(frames["--summary"], roles, frames.get("--fig4-3"),
                                  frames.get("--arm-numbers"), frames.get("--two-phase"))
        _write_csv(table, args.out)
    elif what == "ch4_convergence":
        snaps = read_snaps(parser, args.snapshots)
        with input_errors(parser, "ch4_convergence: "):
            summary = disk_summary(snaps, snaps, args.benchmarks_dir, args.run_threads)
        convergence_figure(summary, list(summary["run"]), args.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
