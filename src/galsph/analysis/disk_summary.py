"""What one disk run shows (thesis Sections 4.6-4.8): the row of results/tables/disk_summary.csv.

`ring_measures(ds)` measures a snapshot in the 7.5 kpc ring (galsph.analysis.rings): the
arm/interarm density contrast, the shock offset from the potential minimum (also at 6.5 and
8.5 kpc, where the thesis places the shocks of the two-armed runs), the peak density, the
in-arm velocity dispersion. `arm_structure(ds, offset_deg)` measures the clumps along the
arm ridge and the spurs just downstream of it (galsph.analysis.spacing). `summary_row` puts
them together with the run's size and cost (its run_log.csv from `galsph disk`).

Bands of arm phase (fractions of the 2 pi / N between two minima, measured from the shock, i.e.
the ring's density peak): the arm ridge is the shock +- 0.04 (+-3.6 degrees for N = 4, about
+-0.47 kpc at 7.5 kpc), the spur band 0.10 to 0.35 past the shock: the leading side of the arm,
where the thesis sees the spurs leave ("these features occur on the leading edge of the spiral
arm", Section 4.8.1). Both between 5.5 and 9.5 kpc, away from the disk's edges.
"""
import math

import numpy as np
import pandas as pd

from ..errors import InputError
from ..io import read_csv
from .pattern import pattern_positions, snapshot_potential, snapshot_time
from .rings import RING_RADIUS, arm_measures, ring_profile
from .spacing import arm_spacing

RIDGE_BAND = (-0.04, 0.04)
SPUR_BAND = (0.10, 0.35)
R_BAND = (5.5, 9.5)


def ring_measures(ds, radius=RING_RADIUS, select=None):
    """(profile DataFrame, ArmMeasures) of a disk snapshot at `radius` (kpc)."""
    spiral = snapshot_potential(ds).spiral
    if spiral is None:
        raise InputError("ring measures need a snapshot run with the spiral potential")
    x, y = pattern_positions(ds, spiral)
    prof = ring_profile(x, y, ds["vx"].values, ds["vy"].values, ds["vz"].values,
                        ds["mass"].values, ds["rho"].values, radius=radius, select=select)
    return prof, arm_measures(prof, spiral, radius=radius)


def arm_structure(ds, offset_deg, band, select=None):
    """Peak spacing, periodogram wavelength and clumpiness (galsph.analysis.spacing.arm_spacing)
    of the band `band` (fractions of 2 pi / N past the shock at `offset_deg`)."""
    spiral = snapshot_potential(ds).spiral
    x, y = pattern_positions(ds, spiral)
    mass = ds["mass"].values
    if select is not None:
        x, y, mass = x[select], y[select], mass[select]
    width = 2 * math.pi / spiral.n_arms
    shock = math.radians(offset_deg) if math.isfinite(offset_deg) else 0.0
    lo, hi = shock + band[0] * width, shock + band[1] * width
    # arm phases live in [0, width): shift the band into that range
    base = math.floor(lo / width) * width
    lo, hi = lo - base, hi - base
    res = arm_spacing(x, y, mass, spiral, lo, min(hi, width), *R_BAND)
    if hi > width:  # the band wraps past the next minimum: take the rest too (rare)
        more = arm_spacing(x, y, mass, spiral, 0.0, hi - width, *R_BAND)
        if math.isnan(res["spacing"]):
            res = more
    return res


def run_cost(run_log, t_myr):
    """Wall time (s) of a run up to t_myr from its run_log.csv (the row at that time, summed
    over restarts: a resumed run restarts its wall clock, so the per-Myr wall times are
    integrated)."""
    log = read_csv(run_log)
    if log.empty:
        return float("nan")
    log = log.drop_duplicates("time_myr", keep="last").sort_values("time_myr")
    upto = log[log["time_myr"] <= t_myr + 1e-6]
    dt = np.diff(np.concatenate([[0.0], upto["time_myr"].to_numpy()]))
    return float(np.sum(upto["wall_per_myr_s"].to_numpy() * dt)
                 + (upto["wall_s"].iloc[0] if len(upto) else 0.0))


def summary_row(name, ring_ds, spur_ds, run_log=None, benchmark=None, threads=None):
    """The disk_summary.csv row of run `name`: ring measures of `ring_ds` (100 Myr), clumps
    along the arm of `ring_ds`, spurs of `spur_ds` (160 Myr), size and cost."""
    prof, m = ring_measures(ring_ds)
    # the thesis also places the N = 2 shocks at 6.5 and 8.5 kpc (Section 4.6.3)
    m_in, m_out = ring_measures(ring_ds, radius=6.5)[1], ring_measures(ring_ds, radius=8.5)[1]
    clumps = arm_structure(ring_ds, m.offset_deg, RIDGE_BAND)
    _, m_spur = ring_measures(spur_ds)
    spurs = arm_structure(spur_ds, m_spur.offset_deg, SPUR_BAND)
    t_ring, t_spur = snapshot_time(ring_ds), snapshot_time(spur_ds)
    two_phase = bool(int(ring_ds.attrs.get("two_phase", 0)))
    temp = "100+1e4" if two_phase else f"{float(ring_ds.attrs.get('temperature_k', np.nan)):g}"
    spiral = snapshot_potential(ring_ds).spiral
    row = {
        "run": name, "temperature_k": temp, "n_arms": spiral.n_arms,
        "n_particles": int(ring_ds.sizes["particle"]),
        "t_ring_myr": round(t_ring, 3),
        "contrast": m.contrast, "contrast_peak_trough": m.contrast_trough,
        "peak_density_msun_pc3": m.peak_density,
        "interarm_density_msun_pc3": m.interarm_density,
        "max_density_msun_pc3": float(ring_ds["rho"].max()),
        "shock_offset_deg": m.offset_deg, "shock_offset_kpc": m.offset_kpc,
        "shock_offsets_deg": " ".join(f"{o:.1f}" for o in m.offsets_deg),
        "shock_offset_deg_6.5kpc": m_in.offset_deg, "shock_offset_deg_8.5kpc": m_out.offset_deg,
        "sigma_arm_kms": m.sigma_arm, "sigma_arm_2d_kms": m.sigma_arm_2d,
        "sigma_interarm_kms": m.sigma_interarm,
        "clump_spacing_kpc": clumps["spacing"], "clump_peaks": clumps["n_peaks"],
        "clump_wavelength_kpc": clumps["wavelength"], "arm_clumpiness": clumps["clumpiness"],
        "t_spur_myr": round(t_spur, 3),
        "spur_spacing_kpc": spurs["spacing"], "spur_peaks": spurs["n_peaks"],
        "spur_wavelength_kpc": spurs["wavelength"], "spur_clumpiness": spurs["clumpiness"],
        "simulated_myr": None, "wall_s": None, "wall_s_to_t_ring": None, "cpu_s_to_t_ring": None,
    }
    if run_log is not None:
        log = read_csv(run_log)
        row["simulated_myr"] = float(log["time_myr"].max()) if len(log) else float("nan")
        row["wall_s"] = run_cost(run_log, row["simulated_myr"])
        row["wall_s_to_t_ring"] = run_cost(run_log, t_ring)
        cpu = None
        if benchmark is not None:
            try:
                b = read_csv(benchmark, sep="\t")
                cpu = float(b["cpu_time"].iloc[-1])
            except (OSError, KeyError, ValueError, IndexError, pd.errors.EmptyDataError):
                cpu = None
        if cpu is not None and row["wall_s"] and row["wall_s"] > 0:
            # the benchmark's CPU time of the whole run, shared out in proportion to wall time
            row["cpu_s_to_t_ring"] = cpu * row["wall_s_to_t_ring"] / row["wall_s"]
        elif threads:
            row["cpu_s_to_t_ring"] = row["wall_s_to_t_ring"] * threads
    return row
