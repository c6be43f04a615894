"""Molecular cloud catalogues of a disk snapshot with its H2 fraction (thesis Sections 6.2.1-6.2.2).

`cloud_catalogue(h2, snapshot, method, ...)`: the clumps that the grid finder CF1 or CF2
(galsph.analysis.clumps) picks out of the H2 of one snapshot, one row per clump on dimension
`clump`, with the particles of each clump (`member_clump`, dimension `particle`).

Choices (the thesis leaves them open, or says them in passing)
--------------------------------------------------------------
- H2 mass of a particle: m x f x F, with m the snapshot mass (Msun), f the `h2_fraction`
  (2 n(H2)/n_p, the fraction of the hydrogen nuclei, hence of the hydrogen mass, in H2) and F the
  H2 dataset's disk-mass factor. The particle mass is counted as hydrogen (hydrogen mass fraction
  X = 1), as the thesis does ("30 particles (corresponding to a total hydrogen mass of
  5000 Msun)", Section 6.2.1) and as `galsph h2` does for its `h2_mass`. A run that wants X < 1
  multiplies mass_h2 by X.
- The grid: square cells of `cell_pc` (5 pc, Section 6.2.2) from (x_min, y_min) of `extent`,
  rounded up to whole cells as `maps.column_density` does; the grid actually used is the
  attribute `grid_extent`.
- CF1 (Section 6.2.1: "the density in each grid cell is calculated and all the cells above a
  certain density threshold are selected"): the H2 mass of each particle goes wholly into the
  cell holding its centre; cells with at least `threshold` Msun of H2 (default 100 Msun, "each
  cell contains at least 100 Msun (of H2)", i.e. 4 Msun pc^-2 on 5 pc cells) are grouped by
  `clumps.cf1`. mass_h2 is the sum of the clump's cells, which is exactly the H2 mass of its
  member particles.
- CF2 ("The SPH densities are first smoothed onto a 2D grid"): the H2 column rendered through
  the kernel by `maps.column_density` (weights = f), times the cell area = H2 mass per cell;
  `threshold` is a column in g cm^-2 (default 0.001 g cm^-2 of H2, Section 6.2.2, = 4.79
  Msun pc^-2 = 120 Msun on a 5 pc cell; `units` converts), the clumps are `clumps.cf2`'s.
  mass_h2 is the sum of its cells (kernel mass from particles outside the clump included).
- Members (both methods): the particles whose centre lies in a cell of the clump (particles
  outside the grid belong to none). mass_gas is their total mass (x F), n_particles their count.
- x_centre, y_centre, r_eff_pc, n_cells, area_pc2, peak, touches_edge: from the cells
  (`clumps.clump_properties`; r_eff = sqrt(area / pi), area = n_cells x cell^2).
- r_34_pc (Section 6.2.2, Fig 6.9: "the radius which contains 3/4 of the total clump mass"):
  about the H2-mass-weighted centre of the members, the projected (x, y) radius within which the
  members hold 3/4 of their H2 mass (the clump mass of the thesis is H2): the radius of the first
  particle, in order of radius, at which the cumulative H2 mass reaches 3/4. For both methods.
  Fig 6.9 plots 0.75 mass_h2 against r_34_pc.
- sigma_kms: the gas-mass-weighted dispersion of the members' 3D velocities about their
  mass-weighted mean, divided by sqrt(3): a 1D dispersion. Bulk motion only (no thermal term);
  0 for a single particle, NaN for none.
- alpha_virial = 5 sigma^2 r / (G M) (eq 6.1) with M = mass_gas and r = r_34 for CF1 (the
  thesis's CF1 radius), r_eff for CF2 (its CF2 radius); attribute `alpha_radius` names it.
- arm: True where the clump centre lies in the gas's arm half of the arm spacing: the N-fold
  Fourier component (N the spiral's number of arms) of the gas mass on the centre's ring
  (radius +- ARM_RING_HALF_WIDTH, every particle of the snapshot) is positive at the centre's
  azimuth. The thesis does not say how it told arm from interarm clouds; the gas, not the
  potential, places the arms: the shock lies upstream of the potential minimum, and the
  potential's trough half (the definition used before) called all 20 clouds of the 50 K arm
  section interarm. One cloud adds little to the N-fold mode of a whole ring, so a dense
  interarm cloud stays interarm. N comes from the potential the snapshot records
  (`pattern.snapshot_potential`, an InputError if it records none); without a spiral every
  clump is interarm (False).
"""
import math
from pathlib import Path

import numpy as np
import xarray as xr

from .. import units
from ..analysis import clumps as finders
from ..analysis import maps
from ..analysis.pattern import snapshot_potential
from ..errors import InputError
from ..io import (DATASET_KINDS, as_dataset, provenance, read_dataset,
                  refuse_other_products, require)
from .h2 import TIME_ATOL, h2_time_index

METHODS = ("cf1", "cf2")
DEFAULT_THRESHOLD = {"cf1": 100.0, "cf2": 1e-3}
THRESHOLD_UNITS = {"cf1": "Msun", "cf2": "g cm-2"}
ALPHA_RADIUS = {"cf1": "r_34_pc", "cf2": "r_eff_pc"}
ARM_RING_HALF_WIDTH = 0.1  # kpc: the ring of the arm flag, 200 pc wide as Fig 6.5's
ARM_DEFINITION = ("the N-fold Fourier component (N arms) of the gas mass on the clump "
                  "centre's ring (+- 100 pc) positive at its azimuth")
# what cloud_catalogue reads: from the H2 dataset, and from the disk snapshot
H2_KIND = "an H2 post-processing result (galsph h2)"
H2_VARIABLES = ("h2_fraction", "time", "particle")
SNAPSHOT_KIND = DATASET_KINDS["disk"]
SNAPSHOT_VARIABLES = ("particle", "x", "y", "vx", "vy", "vz", "mass", "h")
SNAPSHOT_ATTRS = ("time",)


def read_h2(h2, what="h2"):
    """The H2 dataset of `galsph h2` (a Dataset, or the path of one), checked for what
    cloud_catalogue reads (H2_VARIABLES); InputError naming what is missing."""
    if isinstance(h2, (str, Path)):
        return read_dataset(h2, H2_KIND, H2_VARIABLES)
    ds = as_dataset(h2, what)
    require(ds, what, H2_KIND, H2_VARIABLES)
    return ds


def read_snapshot(snapshot, what="snapshot"):
    """The disk snapshot (a Dataset, or the path of one), checked for what cloud_catalogue
    reads (SNAPSHOT_VARIABLES, SNAPSHOT_ATTRS); InputError naming what is missing."""
    if isinstance(snapshot, (str, Path)):
        ds = read_dataset(snapshot, SNAPSHOT_KIND, SNAPSHOT_VARIABLES, SNAPSHOT_ATTRS)
        refuse_other_products(ds, snapshot)
        return ds
    ds = as_dataset(snapshot, what)
    require(ds, what, SNAPSHOT_KIND, SNAPSHOT_VARIABLES, SNAPSHOT_ATTRS)
    refuse_other_products(ds, what)
    return ds


def grid_of(extent, cell_pc):
    """(x0, y0, cell_kpc, nx, ny) of the grid: checked extent (kpc) and cell (pc)."""
    try:
        cell_pc = float(cell_pc)
    except (TypeError, ValueError):
        raise InputError(f"cell_pc={cell_pc!r}: must be a positive number of pc") from None
    if not (math.isfinite(cell_pc) and cell_pc > 0):
        raise InputError(f"cell_pc={cell_pc!r}: must be a positive number of pc")
    x0, y0, dx, _, nx, ny = maps._grid(extent, cell_pc * 1e-3, None)
    if nx * ny > 64_000_000:
        raise InputError(f"a grid of {ny} x {nx} cells is too large")
    return x0, y0, dx, nx, ny


def threshold_msun_per_cell(method, threshold, cell_pc):
    """The threshold as H2 mass per cell (Msun): CF1's is already; CF2's is a column in
    g cm^-2, times the cell area."""
    if method == "cf1":
        return float(threshold)
    return float(threshold) / maps.MSUN_PC2_IN_G_CM2 * cell_pc ** 2


def _frame(h2, snap, time_myr):
    """The snapshot's arrays in id order with f at its time; the checks of the module (`h2`
    and `snap` have been through read_h2 and read_snapshot)."""
    if h2["h2_fraction"].dims != ("time", "particle"):
        raise InputError("h2: not an H2 dataset (needs h2_fraction on time x particle)")
    t_snap = float(snap.attrs.get("time", np.nan))
    if time_myr is None:
        time_myr = t_snap
    time_myr = float(time_myr)
    if not math.isfinite(time_myr):
        raise InputError(f"time {time_myr}: must be a finite number of Myr")
    k = h2_time_index(h2, time_myr)
    if not (math.isfinite(t_snap) and abs(t_snap - time_myr) <= TIME_ATOL):
        raise InputError(f"snapshot time {t_snap:g} Myr differs from the requested "
                         f"{time_myr:g} Myr")
    snap = snap.sortby("particle")
    f_all = h2["h2_fraction"].isel(time=k).sortby("particle")
    ids = snap["particle"].values
    if ids.shape != f_all["particle"].values.shape or np.any(ids != f_all["particle"].values):
        raise InputError("snapshot: its particles are not those of the H2 dataset")
    factor = float(h2["disk_mass_factor"]) if "disk_mass_factor" in h2.variables else 1.0
    frame = {v: snap[v].values.astype(np.float64) for v in ("x", "y", "vx", "vy", "vz", "h")}
    frame["mass"] = snap["mass"].values.astype(np.float64) * factor
    frame["f"] = f_all.values.astype(np.float64)
    frame["ids"] = ids
    frame["time"] = time_myr
    frame["factor"] = factor
    if not (np.all(np.isfinite(frame["x"])) and np.all(np.isfinite(frame["y"]))):
        raise InputError("snapshot: non-finite particle positions")
    if np.any(~np.isfinite(frame["f"])) or np.any(frame["f"] < 0) or np.any(frame["f"] > 1):
        raise InputError("h2: h2_fraction must lie in [0, 1]")
    return frame


def radius_enclosing(x, y, weight, fraction=0.75):
    """Projected radius about the weighted centre of (x, y) within which `fraction` of the
    total weight lies (the radius of the first point, by radius, at which the cumulative weight
    reaches it); NaN for no weight."""
    x, y, weight = (np.asarray(a, dtype=np.float64) for a in (x, y, weight))
    total = weight.sum()
    if x.size == 0 or not total > 0:
        return float("nan")
    xc = np.sum(weight * x) / total
    yc = np.sum(weight * y) / total
    r = np.hypot(x - xc, y - yc)
    order = np.argsort(r, kind="stable")
    cumulative = np.cumsum(weight[order])
    k = int(np.searchsorted(cumulative, fraction * total * (1.0 - 1e-12)))
    return float(r[order][min(k, r.size - 1)])


def velocity_dispersion_1d(vx, vy, vz, mass):
    """Mass-weighted 1D dispersion (km/s): the 3D dispersion about the weighted mean velocity
    divided by sqrt(3); NaN for no mass."""
    vx, vy, vz, mass = (np.asarray(a, dtype=np.float64) for a in (vx, vy, vz, mass))
    total = mass.sum()
    if not total > 0:
        return float("nan")
    var3 = 0.0
    for v in (vx, vy, vz):
        mean = np.sum(mass * v) / total
        var3 += np.sum(mass * (v - mean) ** 2) / total
    return float(math.sqrt(var3 / 3.0))


def virial_parameter(sigma_kms, r_pc, mass_msun):
    """alpha = 5 sigma^2 r / (G M) (eq 6.1) for sigma in km/s, r in pc, M in Msun."""
    sigma_kms, r_pc, mass_msun = (np.asarray(a, dtype=np.float64)
                                  for a in (sigma_kms, r_pc, mass_msun))
    with np.errstate(invalid="ignore", divide="ignore"):
        out = 5.0 * sigma_kms ** 2 * (r_pc * 1e-3) / (units.G * mass_msun)
    return np.where(mass_msun > 0, out, np.nan)


def arm_flags(n_arms, gas_x, gas_y, gas_mass, x, y, half_width=ARM_RING_HALF_WIDTH):
    """True where (x, y) lies in the arm half of the gas (see the module docstring): the
    n_arms-fold Fourier component of the gas mass (particles at gas_x, gas_y, kpc) on the ring
    |R - R(x, y)| < half_width is positive at the azimuth of (x, y); all False without arms
    (n_arms None)."""
    x = np.asarray(x, dtype=np.float64)
    y = np.asarray(y, dtype=np.float64)
    if n_arms is None or x.size == 0:
        return np.zeros(x.shape, dtype=bool)
    radius = np.hypot(gas_x, gas_y)
    order = np.argsort(radius, kind="stable")
    radius = radius[order]
    angle = n_arms * np.arctan2(gas_y, gas_x)[order]
    mass = np.asarray(gas_mass, dtype=np.float64)[order]
    cum_cos = np.concatenate([[0.0], np.cumsum(mass * np.cos(angle))])
    cum_sin = np.concatenate([[0.0], np.cumsum(mass * np.sin(angle))])
    r = np.hypot(x, y)
    lo = np.searchsorted(radius, r - half_width, side="left")
    hi = np.searchsorted(radius, r + half_width, side="right")
    a, b = cum_cos[hi] - cum_cos[lo], cum_sin[hi] - cum_sin[lo]
    at = n_arms * np.arctan2(y, x)
    return (a * np.cos(at) + b * np.sin(at)) > 0


def cloud_catalogue(h2, snapshot, method, time_myr=None, extent=(-10.0, 10.0, -10.0, 10.0),
                    cell_pc=5.0, threshold=None, connectivity=8, rule="highest"):
    """The clump catalogue of one snapshot (see the module docstring); an xarray Dataset on
    dimension `clump` (coordinate: the finder's label) with `member_clump` on `particle`.

    `h2`: an H2 dataset of `galsph h2` (or its path); `snapshot`: the disk snapshot at
    `time_myr` (or its path; None: the snapshot's own time); `threshold`: Msun of H2 per cell for
    CF1 (default 100), g cm^-2 of H2 for CF2 (default 0.001).
    """
    if method not in METHODS:
        raise InputError(f"method={method!r}: choose one of {', '.join(METHODS)}")
    if connectivity not in (4, 8):
        raise InputError(f"connectivity={connectivity!r}: must be 4 or 8")
    if rule not in finders.RULES:
        raise InputError(f"rule={rule!r}: choose one of {', '.join(finders.RULES)}")
    if threshold is None:
        threshold = DEFAULT_THRESHOLD[method]
    try:
        threshold = float(threshold)
    except (TypeError, ValueError):
        raise InputError(f"threshold={threshold!r}: must be a positive number") from None
    if not (math.isfinite(threshold) and threshold > 0):
        raise InputError(f"threshold={threshold!r}: must be a positive number "
                         f"({THRESHOLD_UNITS[method]})")
    x0, y0, cell, nx, ny = grid_of(extent, cell_pc)
    cell_pc = float(cell_pc)
    h2 = read_h2(h2)
    snap = read_snapshot(snapshot)
    fr = _frame(h2, snap, time_myr)
    grid_extent = (x0, x0 + nx * cell, y0, y0 + ny * cell)
    m_h2 = fr["mass"] * fr["f"]

    # the cell of each particle's centre (-1: outside the grid)
    ix = np.floor((fr["x"] - x0) / cell).astype(np.int64)
    iy = np.floor((fr["y"] - y0) / cell).astype(np.int64)
    inside = (ix >= 0) & (ix < nx) & (iy >= 0) & (iy < ny)
    flat = np.where(inside, iy * nx + ix, -1)

    if method == "cf1":
        grid = np.bincount(flat[inside], weights=m_h2[inside], minlength=nx * ny)
        grid = grid.reshape(ny, nx)
        labels = finders.cf1(grid, threshold, connectivity)
    else:
        column = maps.column_density(fr["x"], fr["y"], fr["mass"], fr["h"], grid_extent,
                                     shape=(ny, nx), weights=fr["f"])
        grid = column.sigma * column.cell_area_pc2
        labels = finders.cf2(grid, threshold_msun_per_cell("cf2", threshold, cell_pc),
                             connectivity, rule)
    table = finders.clump_properties(labels, grid, cell, x0, y0)

    member = np.zeros(flat.shape, dtype=np.int64)
    member[inside] = labels.ravel()[flat[inside]]
    n = len(table)
    mass_gas = np.zeros(n)
    n_particles = np.zeros(n, dtype=np.int64)
    r_34 = np.full(n, np.nan)
    sigma = np.full(n, np.nan)
    order = np.argsort(member, kind="stable")
    bounds = np.searchsorted(member[order], table["label"].values, side="left")
    ends = np.searchsorted(member[order], table["label"].values, side="right")
    for j, (a, b) in enumerate(zip(bounds, ends)):
        idx = order[a:b]
        n_particles[j] = idx.size
        mass_gas[j] = fr["mass"][idx].sum()
        r_34[j] = radius_enclosing(fr["x"][idx], fr["y"][idx], m_h2[idx]) * 1e3
        sigma[j] = velocity_dispersion_1d(fr["vx"][idx], fr["vy"][idx], fr["vz"][idx],
                                          fr["mass"][idx])
    r_alpha = r_34 if method == "cf1" else table["r_eff_pc"].values
    alpha = virial_parameter(sigma, r_alpha, mass_gas)
    spiral = snapshot_potential(snap).spiral
    arm = arm_flags(spiral.n_arms if spiral is not None else None, fr["x"], fr["y"],
                    fr["mass"], table["x_centre_kpc"].values, table["y_centre_kpc"].values)

    def var(values, unit, long_name):
        return ("clump", np.asarray(values), {"units": unit, "long_name": long_name})

    data = {
        "mass_h2": var(table["mass"].values, "Msun", "H2 mass of the clump's cells"),
        "mass_gas": var(mass_gas, "Msun", "total mass of the member particles"),
        "n_particles": var(n_particles, "1", "number of member particles (centre in a clump "
                           "cell)"),
        "n_cells": var(table["n_cells"].values, "1", "number of grid cells"),
        "area_pc2": var(table["area_pc2"].values, "pc2", "area, n_cells x cell^2"),
        "x_centre": var(table["x_centre_kpc"].values, "kpc",
                        "x of the H2-mass-weighted centre of the cells"),
        "y_centre": var(table["y_centre_kpc"].values, "kpc",
                        "y of the H2-mass-weighted centre of the cells"),
        "r_eff_pc": var(table["r_eff_pc"].values, "pc", "effective radius sqrt(area / pi)"),
        "r_34_pc": var(r_34, "pc", "projected radius about the members' H2-weighted centre "
                       "holding 3/4 of their H2 mass (Fig 6.9)"),
        "sigma_kms": var(sigma, "km s-1", "mass-weighted 1D velocity dispersion of the members "
                         "(3D dispersion / sqrt(3))"),
        "alpha_virial": var(alpha, "1", f"virial parameter 5 sigma^2 r / (G M) (eq 6.1), "
                            f"r = {ALPHA_RADIUS[method]}, M = mass_gas"),
        "peak": var(table["peak"].values, "Msun", "largest H2 mass of a cell"),
        "touches_edge": var(table["touches_edge"].values.astype(bool), "1",
                            "a cell of the clump lies on the border of the grid"),
        "arm": var(arm.astype(bool), "1", "in a spiral arm: " + ARM_DEFINITION),
        "member_clump": ("particle", member, {"units": "1", "long_name":
                                             "clump label of the particle (0: none)"}),
    }
    coords = {"clump": ("clump", table["label"].values.astype(np.int64),
                        {"units": "1", "long_name": f"{method.upper()} clump label"}),
              "particle": ("particle", fr["ids"], {"units": "1", "long_name": "particle id"})}
    thr_cell = threshold_msun_per_cell(method, threshold, cell_pc)
    config = {"experiment": "clumps", "thesis_section": "6.2.1-6.2.2", "method": method,
              "time_myr": fr["time"], "extent": [float(v) for v in extent],
              "cell_pc": cell_pc, "threshold": threshold,
              "threshold_units": THRESHOLD_UNITS[method], "connectivity": int(connectivity),
              "rule": rule if method == "cf2" else None,
              "run": str(h2.attrs.get("run", ""))}
    attrs = {"experiment": "clumps", "thesis_section": "6.2.1-6.2.2", "method": method,
             "threshold": threshold, "threshold_units": THRESHOLD_UNITS[method],
             "threshold_msun_per_cell": thr_cell, "cell_pc": cell_pc,
             "extent": np.array([float(v) for v in extent]),
             "grid_extent": np.array(grid_extent), "grid_shape": np.array([ny, nx]),
             "time_myr": fr["time"], "run": str(h2.attrs.get("run", "")),
             "n_particles": int(fr["ids"].size), "n_clumps": int(n),
             "particle_mass_msun": _particle_mass(fr, grid_extent),
             "connectivity": int(connectivity), "rule": rule if method == "cf2" else "",
             "disk_mass_factor": fr["factor"],
             "photodissociation_factor": float(h2["photodissociation_factor"])
             if "photodissociation_factor" in h2.variables else 1.0,
             "hydrogen_mass_fraction": 1.0,
             "h2_mass": "particle mass x h2_fraction x disk_mass_factor",
             "alpha_radius": ALPHA_RADIUS[method], "alpha_mass": "mass_gas",
             "arm_definition": ARM_DEFINITION, **provenance(config)}
    return xr.Dataset(data, coords=coords, attrs=attrs)


def _particle_mass(fr, extent):
    """The median particle mass (Msun) inside the grid: the mass resolution of the
    catalogue, also where the particles differ in mass (a zoom's section among coarse gas)."""
    x, y = fr["x"], fr["y"]
    inside = (x >= extent[0]) & (x < extent[1]) & (y >= extent[2]) & (y < extent[3])
    mass = fr["mass"][inside] if inside.any() else fr["mass"]
    return float(np.median(mass)) if mass.size else 0.0


def catalogue_table(ds):
    """The per-clump variables of a catalogue as a pandas DataFrame (for CSV)."""
    names = [v for v in ds.data_vars if ds[v].dims == ("clump",)]
    return ds[names].to_dataframe().reset_index()
