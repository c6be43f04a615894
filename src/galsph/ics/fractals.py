"""Hierarchical fractal point distributions of Elmegreen (1997, ApJ 477, 196), thesis Section 3.2.2.

The algorithm has three parameters: the intrinsic length scale L, the number of points N placed
at each level and the number of levels H; the fractal dimension is D = log N / log L and the
distribution has N^H points. Level 1 places N points uniformly at random in a cube of unit side; at
each further level h = 2..H, N new points are placed uniformly at random in a cube of side
L^-(h-1) centred on each point of level h-1, which is then discarded. The points of level H are
the distribution. Nothing wraps: points near the edge spill a little beyond the first cube, and
the scaling into the thesis's cube then takes the full extent. This reading reproduces Table
3.1's filling factors (2.2D: ours 7-12% over seeds, thesis 10%; 2.7D: 22-23%, thesis 23%);
wrapping the points periodically into the unit cube would give 16% and 51%.

The thesis's fractals: 2.2D with L = 2.1, N = 5, H = 9 (~2 million points) and 2.7D with L = 2.5,
N = 12, H = 6 (~3 million), "scaled (equally) so each fractal fits inside a cube" of side 3
(`scale_into_cube`). Runs with fewer particles take a random subset of the full distribution
(`fractal_particles`), so that the same structure is sampled at every resolution.
"""
import math

import numpy as np

THESIS_FRACTALS = {"2.2D": {"L": 2.1, "N": 5, "H": 9}, "2.7D": {"L": 2.5, "N": 12, "H": 6}}


def fractal_dimension(L, N):
    """D = log N / log L (Section 3.2.2)."""
    return math.log(N) / math.log(L)


def elmegreen_fractal(L, N, H, seed):
    """The N^H points of an Elmegreen (1997) fractal, first level in the cube [-1/2, 1/2]^3."""
    if not L > 1.0:
        raise ValueError(f"L={L!r}: the length scale must exceed 1")
    if not (isinstance(N, (int, np.integer)) and N >= 2):
        raise ValueError(f"N={N!r}: the points per level must be an integer >= 2")
    if not (isinstance(H, (int, np.integer)) and H >= 1):
        raise ValueError(f"H={H!r}: the number of levels must be an integer >= 1")
    if N ** H > 5e7:
        raise ValueError(f"N^H = {N ** H}: too many points")
    rng = np.random.default_rng(seed)
    x = rng.uniform(-0.5, 0.5, size=(N, 3))
    for level in range(2, H + 1):
        side = L ** -(level - 1)
        offsets = rng.uniform(-0.5 * side, 0.5 * side, size=(x.shape[0], N, 3))
        x = (x[:, None, :] + offsets).reshape(-1, 3)
    return x


def scale_into_cube(x, lo, hi):
    """Scale the points equally in x, y, z (and shift them) so they fill the cube [lo, hi]^3
    along their longest extent, centred in the others."""
    x = np.asarray(x, dtype=float)
    xmin = x.min(axis=0)
    xmax = x.max(axis=0)
    scale = (hi - lo) / (xmax - xmin).max()
    centre = 0.5 * (xmin + xmax)
    return 0.5 * (lo + hi) + (x - centre) * scale


def fractal_particles(L, N, H, n_particles, seed, lo=-1.5, hi=1.5):
    """Particles of a fractal scaled into the cube [lo, hi]^3: all N^H points, or a random
    subset of n_particles of them (drawn with the same seed) when that is fewer."""
    x = scale_into_cube(elmegreen_fractal(L, N, H, seed), lo, hi)
    if n_particles is not None and n_particles < x.shape[0]:
        keep = np.random.default_rng([seed, 1]).choice(x.shape[0], n_particles, replace=False)
        x = x[np.sort(keep)]
    return x
