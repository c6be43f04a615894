"""Spacing of the clumps along the spiral arms and of the interarm spurs (thesis Sections 4.7.2,
4.8.1).

The thesis estimates the clump spacing as L ~ t_arm v_perp ~ 600 pc (60 Myr in the arm at
10 km/s), "in rough agreement with the mean distance between the highest density peaks along
the arm", and reads the spur spacing off Fig 4.18c: "a regular spacing (~0.7 kpc after
160 Myr)". Here both spacings are measured on profiles of mass along the arms:

- `along_arm_profiles`: for each arm, the particles of a band of arm phase (azimuth past the
  potential minimum upstream, galsph.analysis.pattern.arm_phase) between r_min and r_max,
  binned by their distance along the arm, s = (r - r_min) / sin(pitch) (the arc length of a
  logarithmic spiral of that pitch angle), as mass per unit length. A band over the arm ridge
  gives the clumps; a band just downstream of the arm (on its leading side, where the thesis
  sees the spurs leave) crosses the spurs.
- `peak_spacing`: the mean distance between consecutive peaks of a profile, the peaks found
  (scipy.signal.find_peaks) on the profile smoothed by a Gaussian of `smooth` bins, keeping
  those whose prominence exceeds `prominence` x the profile's median (and the shot noise);
- `dominant_wavelength`: the wavelength of the highest peak of the periodogram of the profile
  less its trend (a Gaussian smoothing over 1/8 of its length), between 2 bins and a quarter of
  the profile's length (beside the peak count, as a check);
- `clumpiness`: the excess rms of a mass profile over its shot noise, divided by its mean
  (0 for particles placed at random along the arm; about 1 for a profile of isolated clumps).
"""
import math

import numpy as np
from scipy.ndimage import gaussian_filter1d
from scipy.signal import find_peaks

from ..errors import InputError
from .pattern import arm_index, arm_phase


def along_arm_profiles(x, y, mass, spiral, phase_lo, phase_hi, r_min=5.5, r_max=9.5,
                       bin_kpc=0.05):
    """Mass per unit length (Msun/kpc) along each arm in the band phase_lo <= arm phase <
    phase_hi (radians past the minimum), pattern-frame positions in kpc. Returns (s_centres
    (kpc), profiles (N_arms, n_bins), counts (N_arms, n_bins))."""
    if not (r_max > r_min > 0 and bin_kpc > 0):
        raise InputError(f"along_arm_profiles: need 0 < r_min < r_max and bin > 0 (got "
                         f"{r_min}, {r_max}, {bin_kpc})")
    x = np.asarray(x, dtype=float)
    y = np.asarray(y, dtype=float)
    mass = np.asarray(mass, dtype=float)
    r = np.hypot(x, y)
    ph = arm_phase(spiral, x, y)
    arm = arm_index(spiral, x, y)
    sin_pitch = math.sin(math.radians(spiral.pitch_angle))
    length = (r_max - r_min) / sin_pitch
    n_bins = max(4, int(round(length / bin_kpc)))
    edges = np.linspace(0.0, length, n_bins + 1)
    s = (r - r_min) / sin_pitch
    keep = (ph >= phase_lo) & (ph < phase_hi) & (r >= r_min) & (r < r_max)
    profiles = np.zeros((spiral.n_arms, n_bins))
    counts = np.zeros((spiral.n_arms, n_bins), dtype=np.int64)
    width = edges[1] - edges[0]
    for k in range(spiral.n_arms):
        sel = keep & (arm == k)
        profiles[k] = np.histogram(s[sel], bins=edges, weights=mass[sel])[0] / width
        counts[k] = np.histogram(s[sel], bins=edges)[0]
    return 0.5 * (edges[1:] + edges[:-1]), profiles, counts


def peak_spacing(s, profile, smooth=1.0, prominence=0.5, counts=None):
    """Mean distance between consecutive significant peaks of `profile` sampled at `s`
    (evenly spaced), and the number of peaks: (spacing, n_peaks); spacing is NaN with fewer
    than two peaks. A peak must stand `prominence` x the median of the smoothed profile above
    its surroundings and, given the particle `counts` per bin, 3 shot-noise standard
    deviations of the smoothed profile."""
    s = np.asarray(s, dtype=float)
    p = np.asarray(profile, dtype=float)
    if s.size != p.size or s.size < 4:
        raise InputError("peak_spacing: needs matching s and profile of 4 or more samples")
    ps = gaussian_filter1d(p, smooth, mode="nearest") if smooth > 0 else p
    level = float(np.median(ps))
    need = prominence * max(level, 0.0)
    if counts is not None:
        c = np.asarray(counts, dtype=float)
        m_per = float(p.sum() / c.sum()) if c.sum() > 0 else 0.0
        # shot noise of one bin, reduced by the smoothing (sum of squared Gaussian weights)
        reduce = 1.0 / math.sqrt(2.0 * math.sqrt(math.pi) * smooth) if smooth > 0 else 1.0
        need = max(need, 3.0 * m_per * math.sqrt(max(np.median(c), 1.0)) * reduce)
    if not need > 0:
        need = None
    peaks, _ = find_peaks(ps, prominence=need, distance=2)
    if peaks.size < 2:
        return float("nan"), int(peaks.size)
    return float(np.mean(np.diff(s[peaks]))), int(peaks.size)


def dominant_wavelength(s, profile):
    """Wavelength (units of s) of the strongest periodogram peak of the detrended profile,
    between 2 samples and a quarter of the length."""
    s = np.asarray(s, dtype=float)
    p = np.asarray(profile, dtype=float)
    if s.size < 8:
        raise InputError("dominant_wavelength: needs 8 or more samples")
    ds = s[1] - s[0]
    f = np.fft.rfftfreq(p.size, d=ds)
    # remove the trend along the arm (scales above a quarter of its length)
    detrended = p - gaussian_filter1d(p, p.size / 8.0, mode="nearest")
    power = np.abs(np.fft.rfft(detrended * np.hanning(p.size))) ** 2
    length = ds * p.size
    ok = (f >= 4.0 / length) & (f <= 0.5 / ds)
    if not np.any(ok):
        return float("nan")
    k = np.flatnonzero(ok)[np.argmax(power[ok])]
    return float(1.0 / f[k])


def clumpiness(profile, counts):
    """Excess rms over shot noise / mean of a mass profile with `counts` particles per bin
    (equal-mass particles assumed for the shot noise)."""
    p = np.asarray(profile, dtype=float)
    c = np.asarray(counts, dtype=float)
    mean = p.mean()
    if not mean > 0 or c.sum() <= 0:
        return float("nan")
    m_per = p.sum() / c.sum()  # profile units per particle
    shot = m_per ** 2 * c.mean()
    excess = max(p.var() - shot, 0.0)
    return float(math.sqrt(excess) / mean)


def arm_spacing(x, y, mass, spiral, phase_lo, phase_hi, r_min=5.5, r_max=9.5, bin_kpc=0.05,
                smooth=1.0, prominence=0.5):
    """Spacing of the peaks along all arms in a band of arm phase: a dict with spacing (kpc,
    pooled: the mean over arms of each arm's mean peak distance, weighted by its number of
    intervals), n_peaks, wavelength (the periodogram's, median over arms) and clumpiness (mean
    over arms)."""
    s, profiles, counts = along_arm_profiles(x, y, mass, spiral, phase_lo, phase_hi, r_min,
                                             r_max, bin_kpc)
    spacings, weights, waves, clumps, n_peaks = [], [], [], [], 0
    for p, c in zip(profiles, counts):
        if c.sum() < 10:
            continue
        sp, n = peak_spacing(s, p, smooth, prominence, counts=c)
        n_peaks += n
        if n >= 2:
            spacings.append(sp)
            weights.append(n - 1)
        waves.append(dominant_wavelength(s, p))
        clumps.append(clumpiness(p, c))
    spacing = float(np.average(spacings, weights=weights)) if spacings else float("nan")
    return {"spacing": spacing, "n_peaks": n_peaks,
            "wavelength": float(np.nanmedian(waves)) if waves else float("nan"),
            "clumpiness": float(np.nanmean(clumps)) if clumps else float("nan")}
