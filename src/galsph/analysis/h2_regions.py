"""Where the H2 is: azimuthal profiles, arm and interarm gas, time spent molecular (thesis
Sections 5.3.1-5.3.2, Figs 5.7, 5.9, 6.5, 6.6).

Azimuthal profiles (Figs 5.7, 6.5; Section 5.3.1): "particles are selected from a ring centred at
r = 7.5 kpc with Delta r = 200 pc ... divided into 100 segments ... and the average molecular and
total gas densities for each segment calculated".  The average of a segment is the mean over its
particles (all particles have one mass, so this is mass-weighted) of rho (total) and of f rho
(H2; f = 2 n(H2)/n_p is the H2 mass fraction of the hydrogen).  theta is "measured in the
direction of flow": the gas turns clockwise, so theta = -atan2(y, x), in [0, 360) degrees.

Arm and interarm (Figs 5.9; the ratios of Sections 5.3.1-5.3.2).  The thesis does not say how it
separated them.  We cut the disk between r_min and r_max into rings of width dr, each into
n_segments segments; a segment belongs to the arm if its mean total density exceeds the mean over
the segments of its ring (so the arm is the overdense half of each ring, whatever the number of
arms).  Then the arm (interarm) H2 fraction is sum(m f) / sum(m) over arm (interarm) particles,
and the arm/interarm ratio of H2 (or total) density is the ratio of the mean segment densities.

Time above a fraction (Fig 6.6): "The average time for each fraction of H2 is determined from the
duration particles exceed that fraction of H2 during each simulation": for each threshold, every
particle that ever exceeds it contributes the total time it spends above it (each snapshot counts
for the interval around it: half the gaps to its neighbours); the figure is the mean over those
particles.  The mean length of one uninterrupted episode is given beside it.
"""
import numpy as np
import pandas as pd

from ..errors import InputError
from .pattern import flow_azimuth as _flow_azimuth_rad


def flow_azimuth(x, y):
    """Azimuth in degrees in [0, 360), increasing in the (clockwise) direction of flow
    (galsph.analysis.pattern.flow_azimuth, in degrees; fixed frame)."""
    return np.degrees(_flow_azimuth_rad(x, y))


def azimuthal_profile(x, y, values, r0=7.5, dr=0.2, n_segments=100):
    """Segment means of each array of `values` (dict name -> per-particle array) over the ring
    r0 +- dr/2 cut into n_segments in azimuth; DataFrame with theta_deg (segment centre),
    n_particles and one column per value (NaN in an empty segment)."""
    r = np.hypot(x, y)
    sel = np.abs(r - r0) <= 0.5 * dr
    theta = flow_azimuth(x[sel], y[sel])
    seg = np.minimum((theta / 360.0 * n_segments).astype(np.int64), n_segments - 1)
    counts = np.bincount(seg, minlength=n_segments)
    table = {"segment": np.arange(n_segments),
             "theta_deg": (np.arange(n_segments) + 0.5) * 360.0 / n_segments,
             "n_particles": counts}
    with np.errstate(invalid="ignore", divide="ignore"):
        for name, arr in values.items():
            sums = np.bincount(seg, weights=np.asarray(arr, dtype=np.float64)[sel],
                               minlength=n_segments)
            table[name] = np.where(counts > 0, sums / np.maximum(counts, 1), np.nan)
    return pd.DataFrame(table)


def arm_segments(x, y, rho, r_min=5.5, r_max=9.5, dr=0.2, n_segments=100):
    """Per particle: (ring segment index or -1 outside the rings, in_arm bool)."""
    r = np.hypot(x, y)
    ring = np.floor((r - r_min) / dr).astype(np.int64)
    n_rings = int(round((r_max - r_min) / dr))
    inside = (ring >= 0) & (ring < n_rings)
    theta = flow_azimuth(x, y)
    seg = np.minimum((theta / 360.0 * n_segments).astype(np.int64), n_segments - 1)
    cell = np.where(inside, ring * n_segments + seg, -1)
    n_cells = n_rings * n_segments
    counts = np.bincount(cell[inside], minlength=n_cells)
    sums = np.bincount(cell[inside], weights=rho[inside], minlength=n_cells)
    with np.errstate(invalid="ignore", divide="ignore"):
        mean = np.where(counts > 0, sums / np.maximum(counts, 1), np.nan).reshape(n_rings,
                                                                                 n_segments)
    ring_mean = np.nanmean(mean, axis=1)
    arm_cell = (mean > ring_mean[:, None]).ravel()
    in_arm = np.zeros(x.shape[0], dtype=bool)
    in_arm[inside] = arm_cell[cell[inside]]
    return cell, in_arm


def arm_interarm(x, y, rho, mass, f, r_min=5.5, r_max=9.5, dr=0.2, n_segments=100):
    """Arm and interarm numbers of one snapshot (see the module docstring): a dict with
    arm_h2_fraction, interarm_h2_fraction, arm_mass_fraction (of the gas in the rings),
    h2_density_ratio and total_density_ratio (arm / interarm, means of segment means)."""
    x, y, rho, mass, f = (np.asarray(a, dtype=np.float64) for a in (x, y, rho, mass, f))
    cell, in_arm = arm_segments(x, y, rho, r_min, r_max, dr, n_segments)
    inside = cell >= 0
    if not inside.any():
        raise InputError("no particles between r_min and r_max")
    arm = inside & in_arm
    inter = inside & ~in_arm

    def frac(sel):
        return float(np.sum(mass[sel] * f[sel]) / np.sum(mass[sel])) if sel.any() else np.nan

    n_cells = int(cell.max()) + 1
    counts = np.bincount(cell[inside], minlength=n_cells)
    occupied = counts > 0
    seg_rho = np.bincount(cell[inside], weights=rho[inside], minlength=n_cells)[occupied] \
        / counts[occupied]
    seg_h2 = np.bincount(cell[inside], weights=(rho * f)[inside], minlength=n_cells)[occupied] \
        / counts[occupied]
    seg_arm = np.zeros(n_cells, dtype=bool)
    seg_arm[cell[arm]] = True
    seg_arm = seg_arm[occupied]
    with np.errstate(invalid="ignore", divide="ignore"):
        h2_ratio = float(seg_h2[seg_arm].mean() / seg_h2[~seg_arm].mean()) \
            if seg_arm.any() and (~seg_arm).any() else np.nan
        rho_ratio = float(seg_rho[seg_arm].mean() / seg_rho[~seg_arm].mean()) \
            if seg_arm.any() and (~seg_arm).any() else np.nan
    return {"arm_h2_fraction": frac(arm), "interarm_h2_fraction": frac(inter),
            "arm_mass_fraction": float(mass[arm].sum() / mass[inside].sum()),
            "h2_density_ratio": h2_ratio, "total_density_ratio": rho_ratio,
            "rings_h2_fraction": frac(inside)}


def frame_weights(times):
    """Time each snapshot stands for: half the gaps to its neighbours (Myr)."""
    t = np.asarray(times, dtype=np.float64)
    if t.size < 2:
        return np.zeros_like(t)
    gaps = np.diff(t)
    w = np.zeros_like(t)
    w[:-1] += 0.5 * gaps
    w[1:] += 0.5 * gaps
    return w


def time_above(fraction, times, thresholds):
    """Fig 6.6: for each threshold, the mean total time (Myr) spent above it by the particles
    that exceed it at some snapshot, their number, and the mean length of one episode.
    `fraction` has shape (time, particle)."""
    fraction = np.asarray(fraction)
    w = frame_weights(times)
    rows = []
    for q in thresholds:
        above = fraction > q
        ever = above.any(axis=0)
        total = (above * w[:, None]).sum(axis=0)
        # episodes: rising edges of `above` along time
        starts = above & ~np.vstack([np.zeros((1, above.shape[1]), bool), above[:-1]])
        n_episodes = starts.sum()
        rows.append({"threshold": float(q), "n_exceeding": int(ever.sum()),
                     "mean_time_myr": float(total[ever].mean()) if ever.any() else 0.0,
                     "mean_episode_myr": float(total.sum() / n_episodes) if n_episodes else 0.0})
    return pd.DataFrame(rows)


def density_cutoff(rho, f, level=0.01, quantile=0.01):
    """The density below which gas is atomic (Fig 5.2's "clear cut off"): the `quantile` of
    rho among the particles with f > level (NaN if none)."""
    sel = np.asarray(f) > level
    return float(np.quantile(np.asarray(rho)[sel], quantile)) if sel.any() else np.nan
