"""Longitude-velocity view of the model's molecular clouds from a local standard of rest
(thesis Section 5.4, Figs 5.11-5.14 and 6.13).

`cloud_velocities(catalogue, snapshot)`: each clump's mass-weighted mean (vx, vy), km/s.
`lsr_view(x, y, vx, vy, lsr_xy, potential)`: (galactic longitude deg, V_LSR km/s, distance kpc).
`eighth_of_disk(x, y, centre_deg, width_deg)`: the 1/8-of-the-disk sample of Section 5.4.
`read_survey(path, l_column, v_column)`: an observed catalogue (longitude, V_LSR) from a CSV.

Conventions (the thesis names the LSRs, (0, 6.5) and (0, 10.5) kpc, and nothing else)
-------------------------------------------------------------------------------------
- The disk turns clockwise seen from +z (galsph.potentials.galactic): a circular orbit at
  (x, y) has velocity v_c(r) (y, -x) / r.  The Milky Way also turns clockwise seen from the
  north galactic pole, so +z is the north galactic pole here and the Milky Way's longitude
  applies unchanged: seen from +z, l = 0 points from the LSR to the galactic centre, l = 90 deg
  along the LSR's motion (its circular velocity), l increases counter-clockwise, in [0, 360).
  From (0, 6.5) kpc: l = 0 is -y, l = 90 is +x, l = 180 is +y, l = 270 is -x.
- The LSR moves on the circular orbit of the axisymmetric rotation curve at its radius:
  v_LSR = v_c(R0) (y0, -x0) / R0, v_c from `potential.circular_velocity` (the thesis potential
  when none is given).  V_LSR = (v_cloud - v_LSR) . n, n the unit vector from the LSR to the
  cloud (positive: receding).  For circular motion this is the standard
  V_LSR = (omega(R) - omega0) R0 sin l, omega = v_c / R.
- Velocities in the plane only (vz is not used: the LSR sits at z = 0, the clouds' z is small).
- A cloud's velocity is the mean of its member particles weighted by their gas mass (the
  snapshot's `mass`; the catalogue does not carry the per-particle H2 fraction).  Clumps with no
  member in the snapshot get NaN.
- The 1/8 of the disk (the thesis: "A section of 1/8 of the disk is selected as a sample", which
  section it does not say): a wedge of 45 deg of azimuth about the centre.  Azimuths here are
  the usual polar angle atan2(y, x) in degrees (counter-clockwise from +x).  The default wedge,
  DEFAULT_CENTRE_DEG = 67.5 (azimuths 45-90 deg), is the one that starts at the LSR's azimuth
  (90 deg for (0, 6.5) and (0, 10.5)) and extends 45 deg in the direction of rotation, i.e. the
  sector in front of the LSR.  From (0, 6.5) its clouds lie at 0 < l < 180 deg (the first and
  second quadrants, the northern sky that FCRAO, l = 102.49-141.54 deg, and Yang et al. 2002,
  "the northern plane", observe); the sector behind the LSR would put them at 180-360 deg.
"""
import math
from pathlib import Path

import numpy as np

from ..errors import InputError
from ..io import as_dataset

LSR_SUN = (0.0, 6.5)    # kpc, "comparable with the position of the Sun" (Fig 5.11)
LSR_EDGE = (0.0, 10.5)  # kpc, "as viewed from the edge of the disk" (Fig 5.11, 5.14)
DEFAULT_CENTRE_DEG = 67.5
DEFAULT_WIDTH_DEG = 45.0
TIME_ATOL = 1e-6  # Myr


def check_catalogue(cat):
    """InputError unless `cat` is a `galsph clumps` catalogue."""
    for v in ("x_centre", "y_centre", "mass_h2", "member_clump"):
        if v not in cat:
            raise InputError(f"catalogue: not a galsph clumps catalogue (lacks {v})")
    if "clump" not in cat.coords or "particle" not in cat.coords:
        raise InputError("catalogue: not a galsph clumps catalogue (no clump/particle "
                         "coordinate)")
    return cat


def cloud_velocities(catalogue, snapshot):
    """Mass-weighted mean (vx, vy) in km/s of the member particles of each clump, in the order
    of the catalogue's `clump`; particles are paired by id (`particle`), in any order."""
    cat = check_catalogue(as_dataset(catalogue, "catalogue"))
    snap = as_dataset(snapshot, "snapshot")
    for v in ("vx", "vy", "mass"):
        if v not in snap:
            raise InputError(f"snapshot: not a disk snapshot (lacks {v})")
    if "particle" not in snap.coords:
        raise InputError("snapshot: not a disk snapshot (no particle coordinate)")
    t_cat = float(cat.attrs.get("time_myr", np.nan))
    t_snap = float(snap.attrs.get("time", np.nan))
    if math.isfinite(t_cat) and math.isfinite(t_snap) and abs(t_cat - t_snap) > TIME_ATOL:
        raise InputError(f"the snapshot is at {t_snap:g} Myr, the catalogue at {t_cat:g} Myr")
    clump_ids = np.asarray(cat["clump"].values)
    member = np.asarray(cat["member_clump"].values).astype(np.int64)
    cat_ids = np.asarray(cat["particle"].values)
    inside = member > 0
    member, cat_ids = member[inside], cat_ids[inside]
    if clump_ids.size == 0 and member.size == 0:  # a catalogue with no clouds
        return np.zeros(0), np.zeros(0)

    snap_ids = np.asarray(snap["particle"].values)
    order = np.argsort(snap_ids, kind="stable")
    sorted_ids = snap_ids[order]
    pos = np.searchsorted(sorted_ids, cat_ids)
    pos = np.minimum(pos, max(sorted_ids.size - 1, 0))
    if sorted_ids.size == 0 or np.any(sorted_ids[pos] != cat_ids):
        raise InputError("snapshot: it lacks particles that the catalogue puts in clumps")
    rows = order[pos]
    m = snap["mass"].values.astype(np.float64)[rows]
    vx = snap["vx"].values.astype(np.float64)[rows]
    vy = snap["vy"].values.astype(np.float64)[rows]

    if "x" in snap and "y" in snap:
        _check_positions(cat, clump_ids, member, snap["x"].values[rows], snap["y"].values[rows])

    corder = np.argsort(clump_ids, kind="stable")
    k = np.searchsorted(clump_ids[corder], member)
    k = np.minimum(k, max(clump_ids.size - 1, 0))
    if clump_ids.size == 0 or np.any(clump_ids[corder][k] != member):
        raise InputError("catalogue: member_clump names clumps that are not in `clump`")
    index = corder[k]
    n = clump_ids.size
    msum = np.bincount(index, weights=m, minlength=n)
    with np.errstate(invalid="ignore", divide="ignore"):
        mvx = np.bincount(index, weights=m * vx, minlength=n) / msum
        mvy = np.bincount(index, weights=m * vy, minlength=n) / msum
    bad = ~(msum > 0)
    mvx[bad] = np.nan
    mvy[bad] = np.nan
    return mvx, mvy


def _check_positions(cat, clump_ids, member, x, y):
    """InputError when member particles lie further from their clump's centre than a connected
    set of its n_cells cells can reach (the snapshot is not the catalogue's); skipped when the
    catalogue lacks n_cells or the cell_pc attribute."""
    if "n_cells" not in cat or "cell_pc" not in cat.attrs or member.size == 0:
        return
    cell = float(cat.attrs["cell_pc"]) * 1e-3
    lookup = {int(c): i for i, c in enumerate(clump_ids)}
    index = np.fromiter((lookup.get(int(m), -1) for m in member), dtype=np.int64,
                        count=member.size)
    if np.any(index < 0):
        raise InputError("catalogue: member_clump names clumps that are not in `clump`")
    xc = cat["x_centre"].values.astype(np.float64)[index]
    yc = cat["y_centre"].values.astype(np.float64)[index]
    reach = (cat["n_cells"].values.astype(np.float64)[index] + 1.0) * math.sqrt(2.0) * cell
    far = np.hypot(x - xc, y - yc) > reach * (1 + 1e-9) + 1e-9
    if np.any(far):
        raise InputError(f"snapshot: {int(far.sum())} of {far.size} clump members lie outside "
                         "their clump; is it the snapshot the catalogue was made from?")


def _lsr(lsr_xy, potential):
    try:
        x0, y0 = (float(c) for c in lsr_xy)
    except (TypeError, ValueError):
        raise InputError(f"lsr_xy={lsr_xy!r}: expected two numbers (kpc)") from None
    r0 = math.hypot(x0, y0)
    if not (math.isfinite(r0) and r0 > 0):
        raise InputError(f"lsr_xy={lsr_xy!r}: the LSR must be off the centre, at finite (x, y)")
    if potential is None:
        from ..potentials import GalacticPotential

        potential = GalacticPotential()
    v0 = float(potential.circular_velocity(r0))
    return x0, y0, r0, v0


def lsr_velocity(lsr_xy=LSR_SUN, potential=None):
    """(vx, vy) km/s of the LSR: the clockwise circular orbit at its radius."""
    x0, y0, r0, v0 = _lsr(lsr_xy, potential)
    return v0 * y0 / r0, -v0 * x0 / r0


def lsr_view(x, y, vx, vy, lsr_xy=LSR_SUN, potential=None):
    """(longitude_deg, v_lsr_kms, distance_kpc) of objects at (x, y) kpc moving at (vx, vy)
    km/s, seen from the LSR at lsr_xy (see the module docstring for the conventions).
    Longitude in [0, 360); an object at the LSR itself has longitude and V_LSR NaN."""
    x, y, vx, vy = np.broadcast_arrays(*(np.asarray(a, dtype=np.float64)
                                         for a in (x, y, vx, vy)))
    x0, y0, r0, v0 = _lsr(lsr_xy, potential)
    ucx, ucy = -x0 / r0, -y0 / r0          # towards the centre: l = 0
    urx, ury = y0 / r0, -x0 / r0           # along the LSR's motion: l = 90 deg
    dx, dy = x - x0, y - y0
    dist = np.hypot(dx, dy)
    along_c = dx * ucx + dy * ucy
    along_r = dx * urx + dy * ury
    lon = np.degrees(np.arctan2(along_r, along_c)) % 360.0
    lon = np.where(lon >= 360.0, 0.0, lon)
    with np.errstate(invalid="ignore", divide="ignore"):
        nx, ny = dx / dist, dy / dist
    vlx, vly = v0 * urx, v0 * ury
    v_lsr = (vx - vlx) * nx + (vy - vly) * ny
    here = ~(dist > 0)
    lon = np.where(here, np.nan, lon)
    v_lsr = np.where(here, np.nan, v_lsr)
    return lon, v_lsr, dist


def azimuth_deg(x, y):
    """Polar angle atan2(y, x) in degrees, in [0, 360)."""
    a = np.degrees(np.arctan2(np.asarray(y, dtype=np.float64), np.asarray(x, dtype=np.float64)))
    return np.mod(a, 360.0)


def eighth_of_disk(x, y, centre_deg=DEFAULT_CENTRE_DEG, width_deg=DEFAULT_WIDTH_DEG):
    """True for the points whose azimuth atan2(y, x) lies within width_deg / 2 of centre_deg
    (the half-open wedge [centre - w/2, centre + w/2)); default the 45-90 deg wedge in front of
    the LSRs at (0, 6.5) and (0, 10.5) (module docstring)."""
    try:
        centre_deg, width_deg = float(centre_deg), float(width_deg)
    except (TypeError, ValueError):
        raise InputError("eighth_of_disk: centre_deg and width_deg must be numbers") from None
    if not (math.isfinite(centre_deg) and math.isfinite(width_deg) and 0 < width_deg <= 360):
        raise InputError(f"eighth_of_disk: width_deg={width_deg!r} must lie in (0, 360] and "
                         "centre_deg be finite")
    offset = np.mod(azimuth_deg(x, y) - (centre_deg - width_deg / 2.0), 360.0)
    return offset < width_deg


def in_longitude_range(lon, l_range=None):
    """True for longitudes within [l_min, l_max] (deg, taken mod 360; l_min > l_max wraps
    through 0); all finite longitudes when l_range is None."""
    lon = np.asarray(lon, dtype=np.float64)
    ok = np.isfinite(lon)
    if l_range is None:
        return ok
    lo, hi = (float(v) % 360.0 for v in l_range)
    if lo <= hi:
        return ok & (lon >= lo) & (lon <= hi)
    return ok & ((lon >= lo) | (lon <= hi))


def read_survey(path, l_column="l", v_column="v"):
    """An observed cloud catalogue from a CSV file: a DataFrame with columns `l` (deg, in
    [0, 360)) and `v` (V_LSR, km/s), rows with a missing value dropped.  Lines starting with
    '#' are comments.  InputError if the file cannot be read, lacks a column or holds
    non-numbers."""
    import pandas as pd

    path = Path(path)
    if not path.is_file():
        raise InputError(f"survey: no such file: {path}")
    try:
        frame = pd.read_csv(path, comment="#", skipinitialspace=True)
    except Exception as exc:  # pandas raises ParserError, UnicodeDecodeError, EmptyDataError...
        raise InputError(f"survey {path}: not a readable CSV table ({exc})".replace("\n", " ")
                         ) from None
    frame.columns = [str(c).strip() for c in frame.columns]
    missing = [c for c in (l_column, v_column) if c not in frame.columns]
    if missing:
        have = ", ".join(frame.columns) or "none"
        raise InputError(f"survey {path}: no column {', '.join(missing)} (it has {have}); "
                         "name them with --survey-l / --survey-v")
    out = {}
    for name, col in (("l", l_column), ("v", v_column)):
        values = pd.to_numeric(frame[col], errors="coerce")
        if (values.isna() & frame[col].notna()).any():
            raise InputError(f"survey {path}: column {col} holds values that are not numbers")
        out[name] = values.to_numpy(dtype=np.float64)
    result = pd.DataFrame(out).dropna().reset_index(drop=True)
    result["l"] = np.mod(result["l"].to_numpy(), 360.0)
    return result
