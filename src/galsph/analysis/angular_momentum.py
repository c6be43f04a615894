"""Angular momentum of the disk gas through the spiral shocks (thesis Section 4.7.1,
Figs 4.9-4.15, 4.22).

L_z is per unit mass, in kpc km/s, positive for the clockwise rotation of the disk
(galsph.analysis.pattern.lz). Positions are in the frame of the pattern and theta is the
clockwise azimuth there (the direction of flow), as the thesis measures it.

- `tracks(snapshots, ids)`: the time series of chosen particles over a run's snapshots, an
  xarray Dataset on (time, particle) with pattern-frame x, y, r, theta, L_z and rho.
- `same_azimuth_sample(...)`: n particles near one azimuth spread over a range of radii (the
  selection of Figs 4.10, 4.11: "initially all at the same azimuth, but at different radii").
- `test_particle_tracks(...)`: the same for test particles without pressure (Fig 4.10), moved
  in the potential with the leapfrog of galsph.potentials.orbits.
- `lz_jumps(track)`: for each tracked particle, the largest rise of L_z between two consecutive
  samples, L_z(2) - L_z(1), with the densities before and after (Fig 4.13).
- `arm_residence(track, ...)`: the lengths of the intervals a particle spends inside an arm
  band of arm phase (the "t_arm" of Section 4.7.2).
- `lz_distribution(lz, edges)`: the number of particles per L_z bin (Fig 4.14).
"""
import math

import numpy as np
import pandas as pd
import xarray as xr

from ..errors import InputError
from .pattern import (arm_phase, flow_azimuth, lz, pattern_omega, snapshot_potential,
                      snapshot_time, to_pattern_frame)


def tracks(snapshots, ids, spiral=None):
    """Time series of the particles `ids` over `snapshots` (Datasets, any order; sorted by
    time). Variables x, y (pattern frame, kpc), r (kpc), theta (clockwise, rad), lz
    (kpc km s-1), rho (Msun pc^-3), phase_arm (rad past the minimum upstream) on (time,
    particle)."""
    ids = np.asarray(ids)
    if ids.size == 0:
        raise InputError("tracks: no particles chosen")
    snaps = sorted(snapshots, key=snapshot_time)
    if spiral is None:
        spiral = snapshot_potential(snaps[0]).spiral
    omega = pattern_omega(spiral) if spiral is not None else 0.0
    out = {k: [] for k in ("x", "y", "r", "theta", "lz", "rho", "phase_arm")}
    times = []
    for ds in snaps:
        missing = np.setdiff1d(ids, ds["particle"].values)
        if missing.size:
            raise InputError(f"tracks: particle {int(missing[0])} is not in the snapshot at "
                             f"t = {snapshot_time(ds):g} Myr")
        sel = ds.sel(particle=ids)
        t = snapshot_time(ds)
        xp, yp = to_pattern_frame(sel["x"].values, sel["y"].values, t, omega)
        out["x"].append(xp)
        out["y"].append(yp)
        out["r"].append(np.hypot(xp, yp))
        out["theta"].append(flow_azimuth(xp, yp))
        out["lz"].append(lz(sel["x"].values, sel["y"].values, sel["vx"].values,
                            sel["vy"].values))
        out["rho"].append(sel["rho"].values)
        out["phase_arm"].append(arm_phase(spiral, xp, yp) if spiral is not None
                                else np.zeros_like(xp))
        times.append(t)
    units = {"x": "kpc", "y": "kpc", "r": "kpc", "theta": "rad", "lz": "kpc km s-1",
             "rho": "Msun pc-3", "phase_arm": "rad"}
    names = {"x": "x in the pattern frame", "y": "y in the pattern frame", "r": "radius",
             "theta": "clockwise azimuth in the pattern frame",
             "lz": "z angular momentum per unit mass (positive clockwise)",
             "rho": "SPH density", "phase_arm": "azimuth past the potential minimum upstream"}
    return xr.Dataset(
        {k: (("time", "particle"), np.asarray(v), {"units": units[k], "long_name": names[k]})
         for k, v in out.items()},
        coords={"time": ("time", np.asarray(times), {"units": "Myr"}),
                "particle": ("particle", ids)})


def same_azimuth_sample(x, y, ids, n=10, r_min=6.8, r_max=7.8, theta0=None, window_deg=1.0):
    """`n` particle ids near one clockwise azimuth theta0 (rad, default 0), spread evenly in
    radius over r_min..r_max: the closest particle to each of n evenly spaced radii among those
    within +-window_deg/2 of theta0. Pattern-frame positions in kpc."""
    x = np.asarray(x, dtype=float)
    y = np.asarray(y, dtype=float)
    ids = np.asarray(ids)
    theta0 = 0.0 if theta0 is None else float(theta0)
    r = np.hypot(x, y)
    dtheta = np.angle(np.exp(1j * (flow_azimuth(x, y) - theta0)))
    half = math.radians(window_deg) / 2
    cand = np.flatnonzero((np.abs(dtheta) <= half) & (r >= r_min) & (r <= r_max))
    if cand.size < n:
        raise InputError(f"same_azimuth_sample: only {cand.size} particles within "
                         f"{window_deg} degrees of theta0 between {r_min} and {r_max} kpc")
    chosen = []
    for rk in np.linspace(r_min, r_max, n):
        left = cand[~np.isin(cand, chosen)]
        chosen.append(int(left[np.argmin(np.abs(r[left] - rk))]))
    return ids[np.asarray(chosen)]


def test_particle_tracks(potential, x, y, vx, vy, t0, t1, every, dt=0.5):
    """Tracks of test particles (no pressure) from (x, y, vx, vy) at t0 (Myr, fixed frame, in
    the plane) to t1, sampled every `every` Myr: a Dataset like `tracks` (rho absent)."""
    pos = np.stack([x, y, np.zeros_like(np.asarray(x, dtype=float))], axis=1)
    vel = np.stack([vx, vy, np.zeros_like(np.asarray(vx, dtype=float))], axis=1)
    from ..potentials.orbits import integrate_orbits

    n_out = int(round((t1 - t0) / every))
    if n_out < 1 or not math.isclose(t0 + n_out * every, t1, rel_tol=1e-9, abs_tol=1e-9):
        raise InputError(f"test_particle_tracks: {t1 - t0} Myr is not a whole number of "
                         f"{every} Myr samples")
    spiral = potential.spiral
    omega = pattern_omega(spiral) if spiral is not None else 0.0
    rows = {k: [] for k in ("x", "y", "r", "theta", "lz", "phase_arm")}
    times = []
    for k in range(n_out + 1):
        t = t0 + k * every
        if k:
            pos, vel = integrate_orbits(potential, pos, vel, t - every, t, dt)
        xp, yp = to_pattern_frame(pos[:, 0], pos[:, 1], t, omega)
        rows["x"].append(xp)
        rows["y"].append(yp)
        rows["r"].append(np.hypot(xp, yp))
        rows["theta"].append(flow_azimuth(xp, yp))
        rows["lz"].append(lz(pos[:, 0], pos[:, 1], vel[:, 0], vel[:, 1]))
        rows["phase_arm"].append(arm_phase(spiral, xp, yp) if spiral is not None
                                 else np.zeros_like(xp))
        times.append(t)
    return xr.Dataset({k: (("time", "particle"), np.asarray(v)) for k, v in rows.items()},
                      coords={"time": ("time", np.asarray(times), {"units": "Myr"}),
                              "particle": ("particle", np.arange(pos.shape[0]))})


def lz_jumps(track):
    """Per particle of a `tracks` Dataset: the largest rise of L_z between consecutive samples,
    the times and densities either side. DataFrame with columns particle, t1, t2, lz1, lz2,
    dlz (kpc km s-1), rho1, rho2 (Msun pc^-3)."""
    lzv = track["lz"].values
    if lzv.shape[0] < 2:
        raise InputError("lz_jumps: needs at least two snapshots")
    d = np.diff(lzv, axis=0)
    k = np.argmax(d, axis=0)
    cols = np.arange(lzv.shape[1])
    t = track["time"].values
    rho = track["rho"].values
    return pd.DataFrame({"particle": track["particle"].values, "t1": t[k], "t2": t[k + 1],
                         "lz1": lzv[k, cols], "lz2": lzv[k + 1, cols], "dlz": d[k, cols],
                         "rho1": rho[k, cols], "rho2": rho[k + 1, cols]})


def arm_residence(track, phase_lo, phase_hi):
    """Lengths (Myr) of the complete intervals that tracked particles spend with their arm
    phase in [phase_lo, phase_hi) (radians past the potential minimum): intervals that begin
    and end inside the track. Each interval is counted as (number of samples) x sample
    spacing."""
    ph = track["phase_arm"].values
    t = track["time"].values
    if t.size < 3:
        raise InputError("arm_residence: needs at least three snapshots")
    dt = float(np.median(np.diff(t)))
    inside = (ph >= phase_lo) & (ph < phase_hi)
    lengths = []
    for j in range(inside.shape[1]):
        col = inside[:, j]
        k = 0
        while k < col.size:
            if col[k]:
                start = k
                while k < col.size and col[k]:
                    k += 1
                if start > 0 and k < col.size:  # complete: outside before and after
                    lengths.append((k - start) * dt)
            else:
                k += 1
    return np.asarray(lengths)


def lz_distribution(values, edges):
    """Number of particles per L_z bin (Fig 4.14): DataFrame lz_lo, lz_hi, lz_mid, n."""
    counts, edges = np.histogram(np.asarray(values, dtype=float), bins=edges)
    return pd.DataFrame({"lz_lo": edges[:-1], "lz_hi": edges[1:],
                         "lz_mid": 0.5 * (edges[1:] + edges[:-1]), "n": counts})
