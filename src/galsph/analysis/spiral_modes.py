"""Spiral structure of a particle disk without a prescribed pattern (thesis Section 7.2, Fig 7.2):
Fourier amplitudes, the log-spiral spectrum, pitch angle and arm/interarm contrast.

- Fourier amplitude of mode m in a ring: A_m = |sum_j m_j exp(-i m theta_j)| / sum_j m_j (0 for
  an axisymmetric disk; about 1/sqrt(N) for N equal particles at random).  Over an annulus,
  the mass-weighted mean of A_m in rings RING_WIDTH wide: a wound spiral's phase turns with
  radius, so one sum over a wide annulus would cancel it.
- Log-spiral spectrum over an annulus (Sellwood & Athanassoula 1986, eq 4):
  A(m, p) = |sum_j m_j exp(-i (m theta_j + p ln R_j))| / sum_j m_j.  A logarithmic spiral
  m theta + p ln R = const has pitch angle alpha = atan(m / |p|).  theta is counter-clockwise,
  and the disks of galsph turn clockwise (`potentials.galactic`), so an arm trails when theta
  grows outwards along it: p < 0.  `pitch_angle` is positive for trailing arms and negative
  for leading ones.
- Arm/interarm contrast: in each ring, the surface density in `n_bins` azimuthal sectors, the
  mean of the densest quarter over the mean of the thinnest quarter, averaged over the rings.
  (The thesis measures its contrast on the fixed spiral's arm phase, `analysis.rings`; a live
  pattern has none, so this one needs no pattern.)

Each public function takes particle arrays (x, y in kpc, mass) and an annulus; `spiral_summary`
selects the annulus once and measures it every way.
"""
import math

import numpy as np
import pandas as pd

from ..errors import InputError

M_MAX = 12  # the largest arm number measured (a peak at the cap would not be one)
RING_WIDTH = 0.5  # kpc
N_SECTORS = 24  # azimuthal sectors per ring of the contrast
P_GRID = np.linspace(-40.0, 40.0, 401)  # log-spiral wavenumbers p (pitch down to ~1.4 deg at m=1)


def _annulus(x, y, mass, r_in, r_out):
    """(R, theta, mass, r_in) of the particles with r_in <= R < r_out."""
    r = np.hypot(x, y)
    keep = (r >= r_in) & (r < r_out)
    if not keep.any():
        raise InputError(f"no particles between {r_in:g} and {r_out:g} kpc")
    return r[keep], np.arctan2(y[keep], x[keep]), np.asarray(mass, dtype=np.float64)[keep], r_in


def _rings(r, r_in, ring_width):
    """Ring index of each radius and the number of rings."""
    ring = ((r - r_in) / ring_width).astype(np.int64)
    return ring, int(ring.max()) + 1


def _amplitudes(sel, m_max, ring_width):
    r, theta, w, r_in = sel
    ring, n_rings = _rings(r, r_in, ring_width)
    terms = w * np.exp(-1j * np.arange(1, m_max + 1)[:, None] * theta)
    sums = np.stack([np.bincount(ring, weights=t.real, minlength=n_rings)
                     + 1j * np.bincount(ring, weights=t.imag, minlength=n_rings)
                     for t in terms])
    mass_ring = np.bincount(ring, weights=w, minlength=n_rings)
    full = mass_ring > 0
    return np.abs(sums[:, full]).sum(axis=1) / mass_ring[full].sum()


def _spectrum(sel, m, p):
    r, theta, w, _ = sel
    phase = m * theta[None, :] + np.asarray(p)[:, None] * np.log(r)[None, :]
    return np.abs((w * np.exp(-1j * phase)).sum(axis=1)) / w.sum()


def _contrast(sel, n_bins, ring_width):
    r, theta, w, r_in = sel
    ring, n_rings = _rings(r, r_in, ring_width)
    sector = ((theta + math.pi) / (2 * math.pi) * n_bins).astype(np.int64) % n_bins
    table = np.bincount(ring * n_bins + sector, weights=w,
                        minlength=n_rings * n_bins).reshape(n_rings, n_bins)
    table = np.sort(table[table.sum(axis=1) > 0], axis=1)
    quarter = max(n_bins // 4, 1)
    low, high = table[:, :quarter].mean(axis=1), table[:, -quarter:].mean(axis=1)
    if np.any(low == 0):
        return math.inf
    return float(np.sum(table.sum(axis=1) * high / low) / table.sum())


def fourier_amplitudes(x, y, mass, r_in, r_out, m_max=M_MAX, ring_width=RING_WIDTH):
    """A_m for m = 1..m_max over the annulus r_in <= R < r_out (kpc): the mass-weighted mean of
    each ring's A_m (docstring), array (m_max,)."""
    return _amplitudes(_annulus(x, y, mass, r_in, r_out), m_max, ring_width)


def log_spiral_spectrum(x, y, mass, r_in, r_out, m, p=P_GRID):
    """|A(m, p)| on the wavenumbers p over the annulus (docstring)."""
    return _spectrum(_annulus(x, y, mass, r_in, r_out), m, p)


def pitch_angle(m, p):
    """Pitch angle in degrees of the log spiral (m, p): positive trailing, negative leading
    (the disk turns clockwise)."""
    if p == 0:
        return 90.0
    return math.copysign(math.degrees(math.atan(m / abs(p))), -p)


def azimuthal_contrast(x, y, mass, r_in, r_out, n_bins=N_SECTORS, ring_width=RING_WIDTH):
    """Arm/interarm contrast over the annulus: in each ring, the mean mass of the densest
    quarter of `n_bins` sectors over that of the thinnest quarter; the rings' mass-weighted
    mean (inf if a ring has an empty sector).  Particle noise alone gives about
    1 + 2.5 sqrt(n_bins / N_ring) for N_ring particles per ring."""
    return _contrast(_annulus(x, y, mass, r_in, r_out), n_bins, ring_width)


def spiral_summary(x, y, mass, r_in, r_out, m_max=M_MAX):
    """One row: A_1..A_m_max, the strongest m >= 2 (`m_dominant`), its log-spiral peak
    (`p_peak`, `pitch_deg`, `A_peak`) and the arm/interarm `contrast`, in the annulus."""
    sel = _annulus(x, y, mass, r_in, r_out)
    amp = _amplitudes(sel, m_max, RING_WIDTH)
    m_dom = int(np.argmax(amp[1:]) + 2)
    spectrum = _spectrum(sel, m_dom, P_GRID)
    k = int(np.argmax(spectrum))
    row = {f"A{m}": float(a) for m, a in zip(range(1, m_max + 1), amp)}
    row.update(m_dominant=m_dom, p_peak=float(P_GRID[k]), A_peak=float(spectrum[k]),
               pitch_deg=pitch_angle(m_dom, P_GRID[k]),
               contrast=_contrast(sel, N_SECTORS, RING_WIDTH),
               n_particles=int(sel[0].size))
    return row


def spiral_table(snapshots, r_in, r_out, component, m_max=M_MAX):
    """spiral_summary of each snapshot Dataset (x, y, mass, attrs['time'] in Myr): a DataFrame
    with `time_myr`, `component` (e.g. "stars", "gas"), `r_in`, `r_out` and the summary."""
    rows = []
    for ds in snapshots:
        row = {"time_myr": float(ds.attrs["time"]), "component": component,
               "r_in_kpc": r_in, "r_out_kpc": r_out}
        row.update(spiral_summary(ds["x"].values, ds["y"].values, ds["mass"].values, r_in,
                                  r_out, m_max))
        rows.append(row)
    return pd.DataFrame(rows)
