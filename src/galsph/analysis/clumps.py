"""Grid clump finders CF1 and CF2 of thesis Section 6.2.1, and the properties of their clumps.

Both finders work on a 2D map of H2 mass per cell (row = y, as `maps.column_density` gives it,
times the cell area) and return an integer label array of the map's shape: 0 is background,
clumps are 1..K. Neighbours are the 4 sides or the 8 sides and corners of a cell; the map does
not wrap around at its edges. A cell is selected when its value is at least `threshold` ("each
cell contains at least 100 Msun", Section 6.2.2), so a cell below it is background.

CF1 ("selects clumps solely using a density threshold"): the selected cells, grouped into
connected components. Labels follow the raster order of each clump's first cell.

CF2 ("based on the clumpfind method of Williams et al. (1994)"): the cells are taken in order of
decreasing value (ties in flat-index order, so the result is deterministic). A cell with no
labelled neighbour starts a new clump; one whose labelled neighbours all belong to one clump
joins it; one touching two or more clumps is assigned by `rule`. Clumps are numbered in the
order they start, so label 1 holds the highest peak and peaks do not increase with label.

The thesis does not say how CF2 assigns a cell that touches several clumps. We offer

- ``rule="highest"`` (default, our choice): the clump whose peak is highest (equal peaks: the
  lower label);
- ``rule="nearest"``: the Williams et al. (1994) rule, the clump whose peak is nearest to the
  cell (Euclidean distance in cells; equal distances: the higher peak, then the lower label).

Nor does the thesis say whether a CF2 cell claims its unlabelled neighbours at once ("the cell and
its neighbours (subsequently removed from the list)"); here every cell is assigned when its own
turn comes, as in Williams et al. (1994), so every selected cell ends in exactly one clump.

`clump_properties` measures each clump from its cells: the area is n_cells x cell^2 (the thesis's
CF2 area from "the maximum extent of the x and y coordinates" is not used) and
r_eff = sqrt(area / pi) (Heyer et al. 2001; Section 6.2.2).
"""
import math

import numpy as np
import pandas as pd
from numba import njit
from scipy import ndimage

from ..errors import InputError

RULES = ("highest", "nearest")


def _as_map(grid, who):
    """The map as a 2D float array; InputError if it is not 2D, is empty or is not finite."""
    grid = np.asarray(grid, dtype=float)
    if grid.ndim != 2 or grid.size == 0:
        raise InputError(f"{who}: grid must be a non-empty 2D array, got shape {grid.shape}")
    if not np.all(np.isfinite(grid)):
        raise InputError(f"{who}: grid has {int(np.sum(~np.isfinite(grid)))} non-finite values")
    return grid


def _check(grid, threshold, connectivity, who):
    """The map as a float array; InputError on a bad map, threshold or connectivity."""
    grid = _as_map(grid, who)
    if not (math.isfinite(threshold) and threshold >= 0.0):
        raise InputError(f"{who}: threshold must be finite and >= 0, got {threshold}")
    if connectivity not in (4, 8):
        raise InputError(f"{who}: connectivity must be 4 or 8, got {connectivity!r}")
    return grid


def cf1(grid, threshold, connectivity=8):
    """CF1 of thesis Section 6.2.1: cells with grid >= threshold, grouped into connected
    components (4- or 8-connectivity, no wrap-around). Returns int64 labels, 0 = background."""
    grid = _check(grid, threshold, connectivity, "cf1")
    structure = ndimage.generate_binary_structure(2, 1 if connectivity == 4 else 2)
    labels, _ = ndimage.label(grid >= threshold, structure=structure)
    return labels.astype(np.int64)


@njit(cache=True)
def _clumpfind(grid, order, threshold, connectivity, nearest):
    """Labels of CF2: `order` lists flat indices by decreasing value (see module docstring)."""
    ny, nx = grid.shape
    labels = np.zeros((ny, nx), dtype=np.int64)
    peak = np.empty(order.shape[0])
    peak_iy = np.empty(order.shape[0], dtype=np.int64)
    peak_ix = np.empty(order.shape[0], dtype=np.int64)
    touched = np.empty(8, dtype=np.int64)
    n_clumps = 0
    for idx in order:
        iy = idx // nx
        ix = idx - iy * nx
        value = grid[iy, ix]
        if value < threshold:
            break  # all later cells are lower
        n_touched = 0
        for dy in range(-1, 2):
            for dx in range(-1, 2):
                if (dy == 0 and dx == 0) or (connectivity == 4 and dy != 0 and dx != 0):
                    continue
                jy = iy + dy
                jx = ix + dx
                if jy < 0 or jy >= ny or jx < 0 or jx >= nx:
                    continue
                lab = labels[jy, jx]
                if lab == 0:
                    continue
                new = True
                for t in range(n_touched):
                    if touched[t] == lab:
                        new = False
                if new:
                    touched[n_touched] = lab
                    n_touched += 1
        if n_touched == 0:
            n_clumps += 1
            labels[iy, ix] = n_clumps
            peak[n_clumps - 1] = value
            peak_iy[n_clumps - 1] = iy
            peak_ix[n_clumps - 1] = ix
            continue
        best = touched[0]
        for t in range(1, n_touched):
            lab = touched[t]
            if nearest:
                d_lab = (peak_iy[lab - 1] - iy) ** 2 + (peak_ix[lab - 1] - ix) ** 2
                d_best = (peak_iy[best - 1] - iy) ** 2 + (peak_ix[best - 1] - ix) ** 2
                if d_lab != d_best:
                    if d_lab < d_best:
                        best = lab
                    continue
            if peak[lab - 1] > peak[best - 1] or (peak[lab - 1] == peak[best - 1] and lab < best):
                best = lab
        labels[iy, ix] = best
    return labels


def cf2(grid, threshold, connectivity=8, rule="highest"):
    """CF2 of thesis Section 6.2.1, clumpfind after Williams et al. (1994); `rule` ("highest"
    or "nearest") assigns a cell touching several clumps. Returns int64 labels, 0 = background."""
    grid = _check(grid, threshold, connectivity, "cf2")
    if rule not in RULES:
        raise InputError(f"cf2: rule must be one of {RULES}, got {rule!r}")
    order = np.argsort(-grid.ravel(), kind="stable")
    return _clumpfind(grid, order, float(threshold), int(connectivity), rule == "nearest")


def clump_properties(labels, grid, cell_kpc, x0, y0):
    """One row per clump label 1..K of `labels` (Section 6.2.2): label, n_cells, mass (sum of the
    grid, mass per cell), area_pc2, r_eff_pc = sqrt(area / pi), x_centre_kpc, y_centre_kpc (the
    mass-weighted centre of the cell centres x0 + (ix + 0.5) cell, y0 + (iy + 0.5) cell; NaN for
    a clump of zero mass), peak (largest cell value) and touches_edge (a cell on the border)."""
    grid = _as_map(grid, "clump_properties")
    labels = np.asarray(labels)
    if labels.shape != grid.shape:
        raise InputError(f"clump_properties: labels {labels.shape} and grid {grid.shape} must "
                         "have one shape")
    if not np.issubdtype(labels.dtype, np.integer) or labels.min() < 0:
        raise InputError("clump_properties: labels must be non-negative integers")
    if not (math.isfinite(cell_kpc) and cell_kpc > 0.0):
        raise InputError(f"clump_properties: cell_kpc must be > 0, got {cell_kpc}")
    ny, nx = grid.shape
    flat = labels.ravel()
    n_labels = int(flat.max(initial=0)) + 1
    iy, ix = np.indices(grid.shape)
    x_kpc = x0 + (ix.ravel() + 0.5) * cell_kpc
    y_kpc = y0 + (iy.ravel() + 0.5) * cell_kpc
    mass = grid.ravel()
    n_cells = np.bincount(flat, minlength=n_labels)
    clump_mass = np.bincount(flat, weights=mass, minlength=n_labels)
    with np.errstate(invalid="ignore", divide="ignore"):
        x_centre = np.bincount(flat, weights=mass * x_kpc, minlength=n_labels) / clump_mass
        y_centre = np.bincount(flat, weights=mass * y_kpc, minlength=n_labels) / clump_mass
    peak = np.full(n_labels, -np.inf)
    np.maximum.at(peak, flat, mass)
    border = np.zeros(grid.shape, dtype=bool)
    border[0, :] = border[-1, :] = border[:, 0] = border[:, -1] = True
    on_edge = np.bincount(flat[border.ravel()], minlength=n_labels) > 0
    found = np.flatnonzero(n_cells)
    found = found[found > 0]
    area_pc2 = n_cells[found] * (cell_kpc * 1e3) ** 2
    return pd.DataFrame({
        "label": found.astype(np.int64),
        "n_cells": n_cells[found].astype(np.int64),
        "mass": clump_mass[found],
        "area_pc2": area_pc2,
        "r_eff_pc": np.sqrt(area_pc2 / math.pi),
        "x_centre_kpc": x_centre[found],
        "y_centre_kpc": y_centre[found],
        "peak": peak[found],
        "touches_edge": on_edge[found],
    })
