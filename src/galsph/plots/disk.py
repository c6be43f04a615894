"""What the figures of the disk runs share (plots.ch4, ch6, ch7): a snapshot with its run's
name (`Snap`, read by `read_snaps`), the column density maps in the pattern frame (`render`,
the inertial frame for a run in a live stellar disk; drawn by `map_panel`, tabulated by
`map_rows`, laid out by `column_figure`) on the one colour scale of thesis Chapter 4, the
mass-against-density figure (Figs 4.3, 6.3) and the captions' run and time notes."""
from pathlib import Path

import numpy as np
import pandas as pd

from ..errors import InputError
from .common import check_snapshot, pyplot as _plt, save_png as _save, write_csv as _write_csv

# One colour scale for every column density map (the thesis: "the same scaling is used on all
# subsequent column density plots in this chapter"), g cm^-2; the disk's mean, 2 Msun pc^-2,
# is 4.2e-4 g cm^-2.
COLUMN_RANGE_G_CM2 = (1e-5, 3e-2)
MAP_CELLS = 400  # cells across a map
THESIS_SECTION = (-9.0, -4.0, -5.0, 0.0)  # Figs 4.6, 6.1: -9 < x < -4, -5 < y < 0 kpc
FULL_DISK = (-10.0, 10.0, -10.0, 10.0)
MOLECULAR_DENSITY = 2.5  # Msun pc^-3, "the nominal density for molecular clouds" (Fig 4.3)


# what a disk snapshot (--snapshots, --ring-snapshots, --spur-snapshots) must hold
SNAPSHOT_VARIABLES = ("x", "y", "z", "vx", "vy", "vz", "mass", "rho", "h")


class Snap:
    """A disk snapshot with the name of its run (its folder) and its path."""

    def __init__(self, path, ds=None):
        from ..io import read_dataset

        self.path = Path(path)
        self.run = self.path.parent.name
        self.ds = check_snapshot(read_dataset(path) if ds is None else ds, path,
                                 SNAPSHOT_VARIABLES)
        self.time = float(self.ds.attrs.get("time", 0.0))
        self.n = int(self.ds.sizes["particle"])

    @property
    def label(self):
        return temperature_label(self.ds)


def temperature_label(ds):
    if int(ds.attrs.get("two_phase", 0)):
        return "two-phase (100 K + 10$^4$ K)"
    t = float(ds.attrs.get("temperature_k", float("nan")))
    return f"{t:g} K" if t < 1e4 else f"10$^{{{int(round(np.log10(t)))}}}$ K"


def plain_label(ds):
    if int(ds.attrs.get("two_phase", 0)):
        return "two-phase"
    return f"{float(ds.attrs.get('temperature_k', float('nan'))):g} K"


def runs_text(snaps):
    """'T50 (N = 100,000) at 0, 100 Myr; ...' for a caption."""
    parts = {}
    for s in snaps:
        parts.setdefault((s.run, s.n), []).append(f"{s.time:g}")
    return "; ".join(f"run {run} (N = {n:,}) at {', '.join(ts)} Myr"
                     for (run, n), ts in parts.items())


def times_note(snaps, thesis_times):
    """Say where a snapshot's time differs from the thesis's."""
    notes = [f"{s.time:g} Myr for the thesis's {t:g} Myr ({s.run} ends at {s.time:g})"
             for s, t in zip(snaps, thesis_times) if t is not None and abs(s.time - t) > 1e-6]
    return (" Times: " + "; ".join(notes) + ".") if notes else ""


def pattern_xy(snap):
    """Positions in the frame of the spiral pattern; as they are for a run in a live stellar
    disk, whose arms have no fixed pattern speed (Fig 7.2)."""
    from ..analysis.pattern import pattern_positions, snapshot_potential

    if snap.ds.attrs.get("potential_class") == "LiveStellarDisk":
        return snap.ds["x"].values, snap.ds["y"].values
    return pattern_positions(snap.ds, snapshot_potential(snap.ds, str(snap.path)).spiral)


def render(snap, extent, cells=MAP_CELLS, select=None):
    """Column density map (galsph.analysis.maps) of a snapshot in the pattern frame."""
    from ..analysis.maps import column_density

    x, y = pattern_xy(snap)
    m, h = snap.ds["mass"].values, snap.ds["h"].values
    if select is not None:
        x, y, m, h = x[select], y[select], m[select], h[select]
    shape = (int(round(cells * (extent[3] - extent[2]) / (extent[1] - extent[0]))), cells)
    return column_density(x, y, m, h, extent, shape=shape)


def map_rows(cmap, panel, snap):
    """The nonzero cells of a map as CSV rows (what a map figure plots)."""
    xc, yc = np.meshgrid(cmap.x_centres, cmap.y_centres)
    nz = cmap.sigma > 0
    return pd.DataFrame({"panel": panel, "time_myr": snap.time, "x_kpc": xc[nz],
                         "y_kpc": yc[nz], "sigma_msun_pc2": cmap.sigma[nz]})


def map_panel(ax, cmap, title=None):
    from matplotlib.colors import LogNorm

    col = np.where(cmap.sigma > 0, cmap.g_cm2(), np.nan)
    im = ax.imshow(col, origin="lower", extent=cmap.extent, cmap="gray_r",
                   norm=LogNorm(*COLUMN_RANGE_G_CM2), interpolation="nearest")
    ax.set_aspect("equal")
    ax.set_xlabel("x [kpc]")
    ax.set_ylabel("y [kpc]")
    if title:
        ax.set_title(title, fontsize=9)
    return im


def column_figure(panels, out, thesis, caption, ncols=None, size=4.0, overlay=None):
    """Maps of `panels` = [(Snap, extent, title)] side by side (or ncols per row), one colour
    scale; writes the PNG and the CSV of every nonzero cell; returns the CSV frame."""
    plt = _plt()
    n = len(panels)
    ncols = ncols or n
    nrows = int(np.ceil(n / ncols))
    widths = [(e[1] - e[0]) / (e[3] - e[2]) for _, e, _ in panels[:ncols]]
    fig, axes = plt.subplots(nrows, ncols, figsize=(size * sum(widths) + 1.5, size * nrows),
                             squeeze=False, layout="constrained")
    rows = []
    im = None
    for k, (snap, extent, title) in enumerate(panels):
        ax = axes[k // ncols][k % ncols]
        cmap = render(snap, extent)
        im = map_panel(ax, cmap, title)
        if overlay is not None:
            overlay(k, ax, snap)
        rows.append(map_rows(cmap, k, snap))
    for k in range(n, nrows * ncols):
        axes[k // ncols][k % ncols].axis("off")
    fig.colorbar(im, ax=axes.ravel().tolist(), label=r"column density [g cm$^{-2}$]",
                 shrink=0.8)
    frame = pd.concat(rows, ignore_index=True)
    _save(fig, Path(out), thesis, caption)
    _write_csv(frame, Path(out).with_suffix(".csv"))
    return frame



# --- mass against density -------------------------------------------------------------------

def mass_density_figure(snaps, out, thesis, caption, labels, styles):
    from ..analysis.density_distribution import mass_by_density

    plt = _plt()
    fig, ax = plt.subplots(figsize=(6.5, 4.5), layout="constrained")
    rows = []
    for s, lab, st in zip(snaps, labels, styles):
        d = mass_by_density(s.ds["rho"].values, s.ds["mass"].values)
        d.insert(0, "curve", lab)
        d.insert(1, "run", s.run)
        d.insert(2, "n_particles", s.n)
        d.insert(3, "time_myr", s.time)
        rows.append(d)
        ok = d["mass"] > 0
        ax.plot(10 ** d["log_rho_mid"][ok], d["mass"][ok], st, ms=4, label=lab, mfc="none")
    ax.axvline(MOLECULAR_DENSITY, ls=":", color="0.4")
    ax.text(MOLECULAR_DENSITY * 1.1, ax.get_ylim()[1] * 0.5, "2.5 M$_\\odot$ pc$^{-3}$",
            fontsize=7, color="0.3")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel(r"density [M$_\odot$ pc$^{-3}$]")
    ax.set_ylabel(r"mass per 0.1 dex [M$_\odot$]")
    ax.legend(fontsize=8)
    frame = pd.concat(rows, ignore_index=True)
    _save(fig, Path(out), thesis, caption)
    _write_csv(frame, Path(out).with_suffix(".csv"))
    return frame


def read_snaps(parser, paths, flag="--snapshots"):
    """A Snap of each path; the parser's one-line error (naming `flag`) at the first that is
    not a disk snapshot."""
    out = []
    for p in paths:
        try:
            out.append(Snap(p))
        except InputError as err:
            parser.error(" ".join(f"{flag}: {err}".split()))
    return out
