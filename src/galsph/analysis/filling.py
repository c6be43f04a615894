"""Volume filling factor (thesis Section 3.2, Table 3.1's F) and box-counting dimension.

F = N_full / N_total, where a grid of `grid`^3 cells is laid over the distribution's box and
N_full counts the cells that hold at least one particle; the thesis uses a 32^3 grid, "since this
gave a filling factor of almost 100% for the uniform distribution".

The box-counting dimension of a point set is the slope of log N(eps) against log(1/eps), N(eps)
the number of occupied cubes of side eps, used to check the fractals of `galsph.ics.fractals`
(D = log N / log L, Section 3.2.2).
"""
import numpy as np


def _cell_index(x, lo, hi, grid):
    lo = np.asarray(lo, dtype=float)
    hi = np.asarray(hi, dtype=float)
    idx = np.floor((np.asarray(x, dtype=float) - lo) / (hi - lo) * grid).astype(np.int64)
    inside = np.all((idx >= 0) & (idx < grid), axis=1)
    return idx[inside]


def filling_factor(x, lo, hi, grid=32):
    """Fraction of the grid^3 cells of the box [lo, hi) holding at least one of the points x."""
    idx = _cell_index(x, lo, hi, grid)
    flat = (idx[:, 0] * grid + idx[:, 1]) * grid + idx[:, 2]
    return np.unique(flat).size / grid ** 3


def box_counts(x, lo, hi, sides):
    """Occupied cubes N(eps) for each cube side eps in `sides` (cubes anchored at lo)."""
    x = np.asarray(x, dtype=float)
    lo = np.asarray(lo, dtype=float)
    hi = np.asarray(hi, dtype=float)
    out = []
    for eps in sides:
        idx = np.floor((x - lo) / eps).astype(np.int64)
        m = int(np.ceil((hi - lo).max() / eps)) + 2
        key = (idx[:, 0] * m + idx[:, 1]) * m + idx[:, 2]
        out.append(np.unique(key).size)
    return np.array(out)


def box_counting_dimension(x, lo, hi, sides):
    """Slope of log N(eps) against log(1/eps) over the cube sides `sides` (least squares)."""
    sides = np.asarray(sides, dtype=float)
    counts = box_counts(x, lo, hi, sides)
    return float(np.polyfit(np.log(1.0 / sides), np.log(counts), 1)[0])
