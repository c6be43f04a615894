"""Column density maps of particle snapshots, integrated through the SPH kernel.

THE renderer of the disk figures (thesis Figs 4.4, 4.6, 4.17-4.21, 6.1, 6.2) and of the grid
clump finder CF2 of Section 6.2.1; one function, `column_density`.

API
---
``column_density(x, y, mass, h, extent, cell=None, shape=None, weights=None, mean=False,
threads=None) -> ColumnMap``

- ``x, y`` (kpc), ``mass`` (Msun), ``h`` (kpc): one entry per particle (any z: the map is the
  projection along z of the whole particle set).
- ``extent = (x_min, x_max, y_min, y_max)`` in kpc, and either ``cell`` (the side of a square
  cell, kpc; the extent is then rounded up to whole cells from x_min, y_min) or
  ``shape = (ny, nx)`` (cells in y and x).
- ``weights`` (optional, one per particle): map the column of ``weights * mass`` instead of
  ``mass`` (e.g. the H2 fraction gives the H2 column); with ``mean=True`` the map is the
  mass-weighted mean of ``weights`` along each line of sight, sum(m w W) / sum(m W) (NaN where
  no particle reaches).
- ``threads``: numba threads (default: numba's current setting).

``ColumnMap`` holds ``sigma`` (array (ny, nx), row = y, as ``imshow(origin="lower")`` wants; in
Msun pc^-2, or the units of ``weights`` with ``mean=True``), ``x_edges`` (nx + 1) and
``y_edges`` (ny + 1) in kpc, ``extent`` and ``cell_area_pc2``; ``x_centres``,
``y_centres``, ``g_cm2()`` (the thesis's unit, g cm^-2) and ``to_dataarray()``.

Method
------
A particle of mass m and smoothing length h at (x_i, y_i) contributes the line-of-sight
integral of the 3D M4 kernel (the engine's, galsph.sph.kernel),

    Sigma_i(R) = m F(R/h) / h^2,   F(q) = (1/pi) int w(sqrt(q^2 + s^2)) ds,

with int F(q) 2 pi q dq = 1 (F is tabulated once on 2001 points of 0 <= q <= 2 and
interpolated linearly). F is sampled at k x k points in each cell of the particle's footprint
(k = 1 when h is at least two cells, up to 8 for a kernel smaller than a cell, so that small
kernels are integrated over the cells rather than sampled at their centres) and the samples are
normalised to the particle's mass over its whole footprint, inside the extent or not. Hence:

- mass is conserved exactly: sum(sigma) x cell area = the sum over particles of the share of
  each kernel that falls inside the extent (the total mass, for particles well inside it);
- a particle smaller than every sample spacing lands wholly in its own cell (no particle is
  lost between sample points);
- for h much larger than a cell the map converges to the analytic column (tests: a uniform
  slab, a Gaussian blob).

Cells are written by one thread each (each numba thread fills a private grid over its chunk of
particles; the grids are summed), so the result does not depend on the thread count beyond
round-off in that final sum.
"""
import math
from dataclasses import dataclass

import numpy as np
from numba import njit, prange

from .. import units
from ..errors import InputError
from ..parallel import set_threads

# One Msun pc^-2 in g cm^-2 (about 2.09e-4).
MSUN_PC2_IN_G_CM2 = units.MSUN_KG * 1e3 / units.PC_CM ** 2
_NTAB = 2001
_MAX_SUB = 8


def _projected_table(n=_NTAB):
    """F(q) on n points of [0, 2]: the M4 kernel integrated along the line of sight."""
    q = np.linspace(0.0, 2.0, n)
    s = np.linspace(0.0, 2.0, 4001)  # half line of sight, doubled below (w is even in s)
    table = np.empty(n)
    for k, qk in enumerate(q):
        r = np.sqrt(qk * qk + s * s)
        a = np.clip(2.0 - r, 0.0, None)
        b = np.clip(1.0 - r, 0.0, None)
        w = 0.25 * a ** 3 - b ** 3
        table[k] = 2.0 * np.trapezoid(w, s) / math.pi
    table[-1] = 0.0
    # renormalise the quadrature so that int F 2 pi q dq = 1 on the table's own trapezoids
    table /= np.trapezoid(table * 2.0 * math.pi * q, q)
    return table


F_TABLE = _projected_table()


@njit(cache=True, inline="always")
def _f(q, table):
    if q >= 2.0:
        return 0.0
    u = q * (table.shape[0] - 1) / 2.0
    k = int(u)
    frac = u - k
    return table[k] * (1.0 - frac) + table[k + 1] * frac


@njit(cache=True)
def _footprint(xi, yi, hi, x0, y0, dx, dy):
    reach = 2.0 * hi
    i0 = int(math.floor((xi - reach - x0) / dx))
    i1 = int(math.floor((xi + reach - x0) / dx))
    j0 = int(math.floor((yi - reach - y0) / dy))
    j1 = int(math.floor((yi + reach - y0) / dy))
    return i0, i1, j0, j1


@njit(cache=True)
def _cell_weight(a, b, xi, yi, hi, x0, y0, dx, dy, nsub, table):
    """Sum of F(R/h) over nsub x nsub sample points of cell (a, b), divided by nsub^2."""
    total = 0.0
    for sa in range(nsub):
        px = x0 + (a + (sa + 0.5) / nsub) * dx
        ddx = (px - xi) / hi
        for sb in range(nsub):
            py = y0 + (b + (sb + 0.5) / nsub) * dy
            ddy = (py - yi) / hi
            q = math.sqrt(ddx * ddx + ddy * ddy)
            if q < 2.0:
                total += _f(q, table)
    return total / (nsub * nsub)


@njit(cache=True)
def _deposit_chunk(grid, top, x, y, h, value, start, stop, x0, y0, dx, dy, nx, ny, table):
    """Deposit particles start..stop-1 into `grid` (ny, nx); `top` (ny, nx) gets value-weighted
    sums when `value` has two rows (numerator: value[1], denominator: value[0])."""
    two = value.shape[0] == 2
    for i in range(start, stop):
        hi = h[i]
        i0, i1, j0, j1 = _footprint(x[i], y[i], hi, x0, y0, dx, dy)
        # fully outside the grid: nothing to deposit
        if i1 < 0 or j1 < 0 or i0 >= nx or j0 >= ny:
            continue
        d = min(dx, dy)
        nsub = 1
        if hi < 2.0 * d:
            nsub = min(_MAX_SUB, int(math.ceil(2.0 * d / hi)))
        norm = 0.0
        for a in range(i0, i1 + 1):
            for b in range(j0, j1 + 1):
                norm += _cell_weight(a, b, x[i], y[i], hi, x0, y0, dx, dy, nsub, table)
        if norm <= 0.0:
            a = int(math.floor((x[i] - x0) / dx))
            b = int(math.floor((y[i] - y0) / dy))
            if 0 <= a < nx and 0 <= b < ny:
                grid[b, a] += value[0, i]
                if two:
                    top[b, a] += value[1, i]
            continue
        for a in range(max(i0, 0), min(i1, nx - 1) + 1):
            for b in range(max(j0, 0), min(j1, ny - 1) + 1):
                wgt = _cell_weight(a, b, x[i], y[i], hi, x0, y0, dx, dy, nsub, table) / norm
                if wgt > 0.0:
                    grid[b, a] += wgt * value[0, i]
                    if two:
                        top[b, a] += wgt * value[1, i]



@njit(cache=True, parallel=True)
def _render(x, y, h, value, x0, y0, dx, dy, nx, ny, nchunk, table):
    n = x.shape[0]
    two = value.shape[0] == 2
    grids = np.zeros((nchunk, ny, nx))
    tops = np.zeros((nchunk if two else 1, ny, nx))
    for c in prange(nchunk):
        start = c * n // nchunk
        stop = (c + 1) * n // nchunk
        top = tops[c] if two else tops[0]
        _deposit_chunk(grids[c], top, x, y, h, value, start, stop, x0, y0, dx, dy, nx, ny,
                       table)
    grid = np.zeros((ny, nx))
    top = np.zeros((ny, nx))
    for c in range(nchunk):
        grid += grids[c]
        if two:
            top += tops[c]
    return grid, top


@dataclass(frozen=True)
class ColumnMap:
    """A column density map: `sigma[iy, ix]` over cells bounded by `x_edges`, `y_edges` (kpc).

    `units` is "Msun pc-2" for a column, or that of the weights for a mean map.
    """

    sigma: np.ndarray
    x_edges: np.ndarray
    y_edges: np.ndarray
    units: str = "Msun pc-2"

    @property
    def extent(self):
        return (float(self.x_edges[0]), float(self.x_edges[-1]), float(self.y_edges[0]),
                float(self.y_edges[-1]))

    @property
    def cell_area_pc2(self):
        return float((self.x_edges[1] - self.x_edges[0]) * (self.y_edges[1] - self.y_edges[0])
                     * 1e6)

    @property
    def x_centres(self):
        return 0.5 * (self.x_edges[1:] + self.x_edges[:-1])

    @property
    def y_centres(self):
        return 0.5 * (self.y_edges[1:] + self.y_edges[:-1])

    def g_cm2(self):
        """The column in g cm^-2 (the unit of the thesis's maps)."""
        if self.units != "Msun pc-2":
            raise ValueError("g_cm2: not a column density map")
        return self.sigma * MSUN_PC2_IN_G_CM2

    def to_dataarray(self, name="column_density"):
        import xarray as xr

        return xr.DataArray(self.sigma, dims=("y", "x"),
                            coords={"y": ("y", self.y_centres, {"units": "kpc"}),
                                    "x": ("x", self.x_centres, {"units": "kpc"})},
                            name=name, attrs={"units": self.units,
                                              "long_name": "column density (SPH kernel "
                                                           "integrated along z)"})


def _grid(extent, cell, shape):
    try:
        x_min, x_max, y_min, y_max = (float(v) for v in extent)
    except (TypeError, ValueError):
        raise InputError(f"extent={extent!r}: must be (x_min, x_max, y_min, y_max) in kpc") \
            from None
    if not (all(math.isfinite(v) for v in (x_min, x_max, y_min, y_max))
            and x_max > x_min and y_max > y_min):
        raise InputError(f"extent={extent!r}: needs finite x_min < x_max and y_min < y_max")
    if (cell is None) == (shape is None):
        raise InputError("column_density: give either cell (kpc) or shape (ny, nx)")
    if cell is not None:
        cell = float(cell)
        if not (math.isfinite(cell) and cell > 0):
            raise InputError(f"cell={cell!r}: must be a positive size in kpc")
        nx = max(1, int(math.ceil((x_max - x_min) / cell - 1e-9)))
        ny = max(1, int(math.ceil((y_max - y_min) / cell - 1e-9)))
        dx = dy = cell
    else:
        try:
            ny, nx = (int(v) for v in shape)
        except (TypeError, ValueError):
            raise InputError(f"shape={shape!r}: must be (ny, nx)") from None
        if nx < 1 or ny < 1:
            raise InputError(f"shape={shape!r}: needs at least one cell in each direction")
        dx, dy = (x_max - x_min) / nx, (y_max - y_min) / ny
    if nx * ny > 64_000_000:
        raise InputError(f"a map of {ny} x {nx} cells is too large")
    return x_min, y_min, dx, dy, nx, ny


def column_density(x, y, mass, h, extent, cell=None, shape=None, weights=None, mean=False,
                   threads=None, weights_units="1"):
    """Column density of particles on a grid (see the module docstring); a ColumnMap."""
    x0, y0, dx, dy, nx, ny = _grid(extent, cell, shape)
    arrays = [np.ascontiguousarray(a, dtype=np.float64).ravel() for a in (x, y, mass, h)]
    n = arrays[0].shape[0]
    if any(a.shape[0] != n for a in arrays):
        raise InputError("column_density: x, y, mass and h must have the same length")
    x, y, m, h = arrays
    if n and not (np.all(np.isfinite(x)) and np.all(np.isfinite(y))):
        raise InputError("column_density: non-finite particle positions")
    if n and not (np.all(h > 0) and np.all(np.isfinite(h))):
        raise InputError("column_density: smoothing lengths must be positive and finite")
    if n and not np.all(np.isfinite(m)):
        raise InputError("column_density: non-finite particle masses")
    if weights is not None:
        weights = np.ascontiguousarray(weights, dtype=np.float64).ravel()
        if weights.shape[0] != n:
            raise InputError("column_density: weights must have one value per particle")
        if mean:
            value = np.stack([m, m * weights])
        else:
            value = (m * weights)[None, :]
    elif mean:
        raise InputError("column_density: mean=True needs weights")
    else:
        value = m[None, :]
    value = np.ascontiguousarray(value)
    import numba

    set_threads(threads)
    nchunk = max(1, min(numba.get_num_threads(), n))
    grid, top = _render(x, y, h, value, x0, y0, dx, dy, nx, ny, nchunk, F_TABLE)
    x_edges = x0 + dx * np.arange(nx + 1)
    y_edges = y0 + dy * np.arange(ny + 1)
    area_pc2 = dx * dy * 1e6
    if mean:
        with np.errstate(invalid="ignore", divide="ignore"):
            out = np.where(grid > 0, top / np.where(grid > 0, grid, 1.0), np.nan)
        return ColumnMap(out, x_edges, y_edges, units=weights_units)
    return ColumnMap(grid / area_pc2, x_edges, y_edges)


def projected_kernel(q):
    """F(q) of the module docstring (dimensionless; the column of a unit mass is F(R/h)/h^2)."""
    q = np.asarray(q, dtype=np.float64)
    u = np.clip(q, 0.0, 2.0) * (_NTAB - 1) / 2.0
    k = np.minimum(u.astype(np.int64), _NTAB - 2)
    frac = u - k
    out = F_TABLE[k] * (1.0 - frac) + F_TABLE[k + 1] * frac
    return np.where(q >= 2.0, 0.0, out)

