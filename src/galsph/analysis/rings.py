"""Profiles against azimuth in a ring of the disk (thesis Figs 4.5, 4.8, 4.16; Section 4.6.3).

"The density is determined from a ring of width 200 pc centred at 7.5 kpc. The ring is divided
into 100 segments each of length r dtheta = 500 pc and area 9 x 10^4 pc^2, with the average
density calculated in each segment" (Section 4.6.1; the same ring for the velocity dispersion,
Section 4.7.3). 100 segments of 2 pi 7.5 kpc / 100 = 471 pc give 9.4e4 pc^2, the thesis's
"500 pc" rounded.

`ring_profile` bins particles (any z) of pattern-frame positions by the clockwise azimuth theta
of galsph.analysis.pattern (the direction of flow) and returns, per segment: the particle count,
the mass, the surface density (mass / segment area), the mean SPH density of the particles
(the thesis's "average density"; NaN in an empty segment), the dispersion of the in-plane
speed v_perp = sqrt(vx^2 + vy^2) and of vz (the thesis's Fig 4.16 definitions, inertial
velocities), and the dispersion of the in-plane velocity about the segment mean in the local
(v_r, v_theta) axes, sqrt(sigma_r^2 + sigma_theta^2) (frame-independent; given beside it).

Measures of a profile (`arm_measures`), per arm sector of width 2 pi / N that starts at a
potential minimum (so each sector holds one arm and the interarm gas behind it):

- peak: the highest mean density in the sector; its azimuth past the sector's minimum is the
  shock offset (the thesis's "the gas shocks after the potential minimum", Fig 4.5: positive
  = downstream of the minimum, in the direction of flow; negative = before it, i.e. the peak
  lies in the last part of the previous sector, so sectors are taken from -1/4 of a sector
  before each minimum to 3/4 after it);
- trough: the lowest mean density in the sector;
- interarm level: the median mean density of the segments outside every arm (an arm: the
  contiguous segments around its peak whose density is at least half the peak);
- contrast: mean over arms of the peak / the interarm level (the arm-to-interarm ratio one
  reads off Fig 4.5), and, noisier at low N, the mean peak / the mean trough;
- in-arm velocity dispersion: the mean of the v_perp dispersion over the segments of the
  sector whose density is at least half the peak (the arm's full width at half maximum).
"""
import math
from dataclasses import dataclass

import numpy as np
import pandas as pd

from ..errors import InputError
from .pattern import flow_azimuth, minimum_flow_azimuths

RING_RADIUS = 7.5  # kpc
RING_WIDTH = 0.2  # kpc
N_SEGMENTS = 100


def _std(v):
    return float(np.std(v)) if v.size > 1 else float("nan")


def _nanmean(v):
    v = np.asarray(v, dtype=float)
    v = v[np.isfinite(v)]
    return float(v.mean()) if v.size else float("nan")


def ring_profile(x, y, vx, vy, vz, mass, rho, radius=RING_RADIUS, width=RING_WIDTH,
                 n_segments=N_SEGMENTS, select=None):
    """Per-segment profile of the ring (see the module docstring) as a DataFrame.

    Positions (kpc) in the pattern frame, velocities km/s, mass Msun, rho Msun pc^-3; `select`
    an optional boolean mask of the particles to use (e.g. one phase). Columns: segment,
    theta_deg (segment centre, clockwise), n, mass, sigma_msun_pc2, rho_mean (Msun pc^-3),
    sigma_vperp, sigma_vz, sigma_v2d (km s-1).
    """
    if not (radius > 0 and width > 0 and width < 2 * radius):
        raise InputError(f"ring radius={radius!r}, width={width!r}: need 0 < width < 2 radius")
    if not (isinstance(n_segments, (int, np.integer)) and n_segments >= 2):
        raise InputError(f"n_segments={n_segments!r}: must be an integer >= 2")
    x, y, vx, vy, vz, mass, rho = (np.asarray(a, dtype=np.float64)
                                   for a in (x, y, vx, vy, vz, mass, rho))
    r = np.hypot(x, y)
    keep = np.abs(r - radius) < 0.5 * width
    if select is not None:
        keep &= np.asarray(select, dtype=bool)
    theta = flow_azimuth(x[keep], y[keep])
    seg = np.minimum((theta / (2 * np.pi) * n_segments).astype(np.int64), n_segments - 1)
    # local unit vectors (counter-clockwise azimuth phi = atan2(y, x))
    phi = np.arctan2(y[keep], x[keep])
    vr = vx[keep] * np.cos(phi) + vy[keep] * np.sin(phi)
    vt = -vx[keep] * np.sin(phi) + vy[keep] * np.cos(phi)
    vperp = np.hypot(vx[keep], vy[keep])
    m, rh, vzk = mass[keep], rho[keep], vz[keep]
    area_pc2 = 2 * np.pi * radius * width / n_segments * 1e6
    order = np.argsort(seg, kind="stable")
    bounds = np.searchsorted(seg[order], np.arange(n_segments + 1))
    rows = []
    for k in range(n_segments):
        idx = order[bounds[k]:bounds[k + 1]]
        n = idx.size
        rows.append({
            "segment": k,
            "theta_deg": (k + 0.5) * 360.0 / n_segments,
            "n": n,
            "mass": float(m[idx].sum()),
            "sigma_msun_pc2": float(m[idx].sum()) / area_pc2,
            "rho_mean": float(rh[idx].mean()) if n else float("nan"),
            "sigma_vperp": _std(vperp[idx]),
            "sigma_vz": _std(vzk[idx]),
            "sigma_v2d": math.sqrt(_std(vr[idx]) ** 2 + _std(vt[idx]) ** 2) if n > 1
            else float("nan"),
        })
    return pd.DataFrame(rows)


@dataclass
class ArmMeasures:
    """What `arm_measures` finds in a ring profile (see the module docstring)."""

    contrast: float            # mean peak / interarm median
    contrast_trough: float     # mean peak / mean trough
    interarm_density: float    # median mean density outside the arms (Msun pc^-3)
    peak_density: float        # mean over arms of the peak mean density (Msun pc^-3)
    trough_density: float      # mean over arms of the lowest mean density
    offset_deg: float          # mean shock offset past the minimum (degrees, + = downstream)
    offset_kpc: float          # the same as arc length at the ring radius
    offsets_deg: tuple         # per arm
    sigma_arm: float           # in-arm v_perp dispersion (km s-1)
    sigma_arm_2d: float        # in-arm local 2D dispersion (km s-1)
    sigma_interarm: float      # v_perp dispersion outside the arms (km s-1)
    minima_deg: tuple          # the potential minima (clockwise azimuth, degrees)


def arm_measures(profile, spiral, radius=RING_RADIUS, column="rho_mean"):
    """Contrast, shock offset and in-arm dispersion of a `ring_profile` (module docstring)."""
    theta = np.radians(profile["theta_deg"].to_numpy())
    dens = profile[column].to_numpy(dtype=float)
    n_seg = theta.size
    n_arms = spiral.n_arms
    width = 2 * np.pi / n_arms
    minima = np.atleast_1d(minimum_flow_azimuths(spiral, np.asarray(radius)))
    peaks, troughs, offsets, arm_sig, arm_sig2, inter = [], [], [], [], [], []
    in_arm = np.zeros(n_seg, dtype=bool)
    for tmin in minima:
        d = np.mod(theta - tmin + 0.25 * width, 2 * np.pi) - 0.25 * width  # in [-w/4, 7w/4)
        sector = (d >= -0.25 * width) & (d < 0.75 * width)
        if not np.any(sector & np.isfinite(dens)):
            continue
        ds = np.where(sector & np.isfinite(dens), dens, -np.inf)
        k = int(np.argmax(ds))
        peaks.append(dens[k])
        offsets.append(math.degrees(d[k]))
        lo = np.where(sector & np.isfinite(dens), dens, np.inf)
        troughs.append(float(np.min(lo)))
        arm = sector & np.isfinite(dens) & (dens >= 0.5 * dens[k])
        # keep the contiguous run of half-maximum segments around the peak
        run = np.zeros(n_seg, dtype=bool)
        j = k
        while arm[j % n_seg] and not run[j % n_seg]:
            run[j % n_seg] = True
            j += 1
        j = k - 1
        while arm[j % n_seg] and not run[j % n_seg]:
            run[j % n_seg] = True
            j -= 1
        in_arm |= run
        arm_sig.append(_nanmean(profile["sigma_vperp"].to_numpy()[run]))
        arm_sig2.append(_nanmean(profile["sigma_v2d"].to_numpy()[run]))
    sig = profile["sigma_vperp"].to_numpy()
    inter = _nanmean(sig[~in_arm])
    peaks, troughs = np.asarray(peaks), np.asarray(troughs)
    outside = ~in_arm & np.isfinite(dens)
    if not np.any(outside):  # no segment below half an arm's peak: a flat profile
        outside = np.isfinite(dens)
    interarm = float(np.median(dens[outside])) if np.any(outside) else float("nan")
    contrast_trough = float(peaks.mean() / troughs.mean()) \
        if troughs.size and troughs.mean() > 0 else float("inf")
    contrast = float(peaks.mean() / interarm) if interarm > 0 else float("inf")
    offset = float(np.mean(offsets)) if offsets else float("nan")
    return ArmMeasures(
        contrast=contrast, contrast_trough=contrast_trough, interarm_density=interarm,
        peak_density=float(peaks.mean()) if peaks.size else float("nan"),
        trough_density=float(troughs.mean()) if troughs.size else float("nan"),
        offset_deg=offset, offset_kpc=math.radians(offset) * radius,
        offsets_deg=tuple(float(o) for o in offsets),
        sigma_arm=_nanmean(arm_sig),
        sigma_arm_2d=_nanmean(arm_sig2),
        sigma_interarm=float(inter),
        minima_deg=tuple(float(math.degrees(m)) for m in minima))
