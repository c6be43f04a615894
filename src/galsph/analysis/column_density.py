"""Column density maps of particle snapshots (thesis Figs 3.1-3.3, 3.8).

The thesis plots "logarithmic column density ... in units of particles per unit area". Each
particle is spread over the image plane with the 2D M4 kernel of its smoothing length (the
engine's kernel, galsph.sph.kernel), so the map integrates to the number of particles in the
window; a particle whose kernel is smaller than a pixel falls wholly into its pixel.
"""
import math

import numpy as np
from numba import njit

from ..sph.kernel import kernel


@njit(cache=True)
def _splat(x, y, h, x0, y0, dx, dy, nx, ny):
    grid = np.zeros((nx, ny))
    area = dx * dy
    for i in range(x.shape[0]):
        reach = 2.0 * h[i]
        i0 = int(math.floor((x[i] - reach - x0) / dx))
        i1 = int(math.floor((x[i] + reach - x0) / dx))
        j0 = int(math.floor((y[i] - reach - y0) / dy))
        j1 = int(math.floor((y[i] + reach - y0) / dy))
        if i1 - i0 <= 1 and j1 - j0 <= 1:
            a = int(math.floor((x[i] - x0) / dx))
            b = int(math.floor((y[i] - y0) / dy))
            if 0 <= a < nx and 0 <= b < ny:
                grid[a, b] += 1.0 / area
            continue
        for a in range(max(i0, 0), min(i1, nx - 1) + 1):
            px = x0 + (a + 0.5) * dx
            for b in range(max(j0, 0), min(j1, ny - 1) + 1):
                py = y0 + (b + 0.5) * dy
                r = math.sqrt((px - x[i]) ** 2 + (py - y[i]) ** 2)
                if r < reach:
                    grid[a, b] += kernel(r, h[i], 2)
    return grid


def column_density(x, y, h, x_range, y_range, npix=200):
    """Particles per unit area on an npix-wide grid over x_range x y_range (square pixels; the
    y direction gets as many as its extent needs). Returns (grid (nx, ny), x edges, y edges)."""
    x_range = tuple(map(float, x_range))
    y_range = tuple(map(float, y_range))
    d = (x_range[1] - x_range[0]) / npix
    ny = max(1, int(round((y_range[1] - y_range[0]) / d)))
    grid = _splat(np.ascontiguousarray(x, dtype=float), np.ascontiguousarray(y, dtype=float),
                  np.ascontiguousarray(h, dtype=float), x_range[0], y_range[0], d,
                  (y_range[1] - y_range[0]) / ny, npix, ny)
    return (grid, np.linspace(*x_range, npix + 1), np.linspace(*y_range, ny + 1))
