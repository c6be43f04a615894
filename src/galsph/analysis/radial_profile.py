"""Rings against arms: the radial surface-density profile of a disk and its ring measures.

A cold disk that winds its gas into rings shows it in Sigma(R), the mass per annulus over the
annulus's area: deep radial gaps between narrow peaks, where a disk with spiral arms averages
its arms over azimuth into a smooth Sigma(R). The measures are those of the Phantom peer
reference (`PHANTOM_REFERENCE`, copied from `../shared/reference/phantom_disk/`; the same
column names), so that a
galsph run and Phantom's can be set side by side:

- `radial_max_over_min_6_9p5`: max / min of Sigma(R) in 100 pc annuli with centres in 6-9.5 kpc;
- `peak1_R`, `peak2_R`, `gap_depth`: the two highest radial peaks of Sigma(R) (annuli higher
  than the two on either side, centres in 5.5-9.5 kpc) and the lowest Sigma between them over
  the lower peak (1: no gap; a ring pair with an emptied region between them: << 1);
- `A4_6_9p5`: the m = 4 Fourier amplitude |sum m exp(4 i phi)| / sum m in 0.25 kpc annuli over
  6-9.5 kpc, averaged with the annuli's masses as weights (four arms: large; rings: small);
- `ring7p5_max_over_min`, `ring7p5_p90_over_p10`: max / min and p90 / p10 of the masses of 100
  equal azimuthal segments of the annulus 7.4-7.6 kpc (inf where a segment is empty).

These reproduce Phantom's metrics.csv from its snapshots and sigma_R.csv
(tests/analysis/test_radial_profile.py); the peak rule is inferred from that file, which it
matches in 26 of 28 rows (in the two others, corotation11 at 0 Myr and printed at 80 Myr,
near-equal peaks compete and the rule picks another pair).
"""
import math
from pathlib import Path

import numpy as np
import pandas as pd

from ..errors import InputError

ANNULUS = 0.1  # kpc
PROFILE_RANGE = (5.0, 10.0)  # kpc
MAX_MIN_RANGE = (6.0, 9.5)  # kpc, annulus centres
PEAK_RANGE = (5.5, 9.5)  # kpc, annulus centres
PEAK_HALF_WIDTH = 2  # annuli on either side a peak must exceed
A4_ANNULUS = 0.25  # kpc
A4_RANGE = (6.0, 9.5)  # kpc
SEGMENT_RING = (7.4, 7.6)  # kpc
N_SEGMENTS = 100

PHANTOM_REFERENCE = Path(__file__).resolve().parent.parent / "reference" / "phantom_disk"
METRICS = ("A4_6_9p5", "radial_max_over_min_6_9p5", "gap_depth", "peak1_R", "peak2_R",
           "ring7p5_max_over_min", "ring7p5_p90_over_p10")


def _arrays(x, y, mass):
    x, y, mass = (np.asarray(a, dtype=np.float64).ravel() for a in (x, y, mass))
    if not (x.shape == y.shape == mass.shape) or x.size == 0:
        raise InputError("x, y and mass must be non-empty arrays of one length")
    return x, y, mass


def surface_density_profile(x, y, mass, r_range=PROFILE_RANGE, width=ANNULUS):
    """(R, Sigma): annulus centres (kpc) and surface densities (Msun pc^-2) of the particles
    at in-plane positions x, y (kpc, any z) with masses `mass` (Msun)."""
    x, y, mass = _arrays(x, y, mass)
    n = int(round((r_range[1] - r_range[0]) / width))
    edges = r_range[0] + width * np.arange(n + 1)
    m, _ = np.histogram(np.hypot(x, y), bins=edges, weights=mass)
    area_pc2 = math.pi * (edges[1:] ** 2 - edges[:-1] ** 2) * 1e6
    return 0.5 * (edges[1:] + edges[:-1]), m / area_pc2


def gap_measures(radius, sigma):
    """(peak1_R, peak2_R, gap_depth) of a profile (module docstring); NaN if < 2 peaks."""
    radius, sigma = np.asarray(radius, dtype=np.float64), np.asarray(sigma, dtype=np.float64)
    k = PEAK_HALF_WIDTH
    inside = np.flatnonzero((radius > PEAK_RANGE[0]) & (radius < PEAK_RANGE[1]))
    peaks = [i for i in inside
             if all(sigma[i] >= sigma[j] for j in range(max(0, i - k), min(sigma.size, i + k + 1)))
             and sigma[i] > 0]
    if len(peaks) < 2:
        return math.nan, math.nan, math.nan
    a, b = sorted(sorted(peaks, key=lambda i: -sigma[i])[:2])
    return float(radius[a]), float(radius[b]), float(sigma[a:b + 1].min() / min(sigma[a], sigma[b]))


def ring_metrics(x, y, mass):
    """The ring measures of the module docstring as a dict keyed by `METRICS`, with
    `radial_rms_over_mean_6_9p5` (the s.d. of Sigma(R) over its mean, 6-9.5 kpc) beside them."""
    x, y, mass = _arrays(x, y, mass)
    radius, sigma = surface_density_profile(x, y, mass)
    inner = (radius > MAX_MIN_RANGE[0]) & (radius < MAX_MIN_RANGE[1])
    s = sigma[inner]
    out = {"radial_max_over_min_6_9p5": float(s.max() / s.min()) if s.min() > 0 else math.inf,
           "radial_rms_over_mean_6_9p5": float(s.std() / s.mean()) if s.mean() > 0 else math.nan}
    out["peak1_R"], out["peak2_R"], out["gap_depth"] = gap_measures(radius, sigma)

    r = np.hypot(x, y)
    phi = np.arctan2(y, x)
    n = int(round((A4_RANGE[1] - A4_RANGE[0]) / A4_ANNULUS))
    edges = A4_RANGE[0] + A4_ANNULUS * np.arange(n + 1)
    ring = np.digitize(r, edges) - 1
    ok = (ring >= 0) & (ring < n)
    w = np.bincount(ring[ok], weights=mass[ok], minlength=n)
    c = np.bincount(ring[ok], weights=mass[ok] * np.cos(4 * phi[ok]), minlength=n)
    sn = np.bincount(ring[ok], weights=mass[ok] * np.sin(4 * phi[ok]), minlength=n)
    filled = w > 0
    out["A4_6_9p5"] = (float(np.sum(np.hypot(c, sn)[filled])) / float(w.sum())
                       if filled.any() else math.nan)

    sel = (r >= SEGMENT_RING[0]) & (r < SEGMENT_RING[1])
    seg, _ = np.histogram(phi[sel], bins=N_SEGMENTS, range=(-math.pi, math.pi),
                          weights=mass[sel])
    p10, p90 = np.percentile(seg, [10, 90])
    out["ring7p5_max_over_min"] = float(seg.max() / seg.min()) if seg.min() > 0 else math.inf
    out["ring7p5_p90_over_p10"] = float(p90 / p10) if p10 > 0 else math.inf
    return out


def phantom_reference():
    """Phantom's ring measures and Sigma(R) (`PHANTOM_REFERENCE`): (metrics, sigma_R) DataFrames
    with columns potential (printed, corotation11), time_myr, and the measures or R_kpc and
    sigma_msun_pc2."""
    return (pd.read_csv(PHANTOM_REFERENCE / "metrics.csv"),
            pd.read_csv(PHANTOM_REFERENCE / "sigma_R.csv"))
