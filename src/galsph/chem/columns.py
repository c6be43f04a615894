"""The length L that turns a particle's H2 density into the column of eq 5.4, N(H2) = n(H2) L.

Section 5.1.1: "The column density N(H2) is found in the disk calculations by multiplying the
local H2 density by the scale height of the disk."  The thesis defines that scale height in
Section 4.5: "the disk scale height calculated as the height of the disk which contains 2/3 of
the local disk mass".  `local_scale_height` computes it per particle: the disk plane is cut into
square cells of side `cell` (kpc); in each cell H is the |z| (height above the mid-plane z = 0 of
the potential) below which `fraction` = 2/3 of the cell's gas mass lies.  A cell with fewer than
`min_particles` particles takes the value of the cell twice as wide that contains it, and so on
up to `levels` doublings; past that the whole disk's H.  The alternative `smoothing_length_column`
is the particle's own smoothing length.

All lengths in kpc; `KPC_CM` converts to cm.
"""
import math

import numpy as np
from numba import njit, prange

from ..errors import InputError

COLUMN_MODELS = ("scale-height", "smoothing-length")
SCALE_HEIGHT_FRACTION = 2.0 / 3.0  # Section 4.5


@njit(cache=True)
def _weighted_quantile(values, weights, q):
    """The smallest value v with sum(weights[values <= v]) >= q sum(weights)."""
    order = np.argsort(values)
    total = 0.0
    for i in range(weights.shape[0]):
        total += weights[i]
    target = q * total
    acc = 0.0
    for k in range(order.shape[0]):
        acc += weights[order[k]]
        if acc >= target * (1.0 - 1e-12):
            return values[order[k]]
    return values[order[-1]]


@njit(parallel=True, cache=True)
def _cell_heights(order, starts, absz, mass, fraction, min_particles, out, valid):
    """H of every cell (particles `order[starts[c]:starts[c+1]]`), written to its particles."""
    for c in prange(starts.shape[0] - 1):
        s, e = starts[c], starts[c + 1]
        if e - s < min_particles:
            continue
        idx = order[s:e]
        height = _weighted_quantile(absz[idx], mass[idx], fraction)
        for k in range(idx.shape[0]):
            out[idx[k]] = height
            valid[idx[k]] = True


def local_scale_height(x, y, z, mass, cell=0.25, fraction=SCALE_HEIGHT_FRACTION,
                       min_particles=16, levels=5):
    """Per-particle local disk scale height (kpc): see the module docstring."""
    x, y, z, mass = (np.ascontiguousarray(a, dtype=np.float64) for a in (x, y, z, mass))
    if not (cell > 0 and 0 < fraction < 1 and min_particles >= 1 and levels >= 0):
        raise InputError(f"scale height: cell={cell!r} kpc must be > 0, fraction={fraction!r} "
                         "in (0, 1), min_particles >= 1, levels >= 0")
    n = x.shape[0]
    absz = np.abs(z)
    result = np.full(n, np.nan)
    have = np.zeros(n, dtype=np.bool_)
    x0, y0 = x.min(), y.min()
    for level in range(levels + 1):
        size = cell * 2.0 ** level
        ix = np.floor((x - x0) / size).astype(np.int64)
        iy = np.floor((y - y0) / size).astype(np.int64)
        key = ix * (iy.max() + 1) + iy
        order = np.argsort(key, kind="stable")
        sorted_key = key[order]
        starts = np.flatnonzero(np.r_[True, sorted_key[1:] != sorted_key[:-1], True])
        out = np.full(n, np.nan)
        valid = np.zeros(n, dtype=np.bool_)
        _cell_heights(order, starts.astype(np.int64), absz, mass, float(fraction),
                      int(min_particles), out, valid)
        take = valid & ~have
        result[take] = out[take]
        have |= valid
        if have.all():
            break
    if not have.all():
        result[~have] = _weighted_quantile(absz, mass, float(fraction))
    return result


def smoothing_length_column(h):
    """The alternative column length: the particle's own smoothing length (kpc)."""
    return np.asarray(h, dtype=np.float64).copy()


def column_length(model, x, y, z, mass, h, **options):
    """Column length (kpc) of `model` ("scale-height" or "smoothing-length") for one frame."""
    if model == "scale-height":
        return local_scale_height(x, y, z, mass, **options)
    if model == "smoothing-length":
        return smoothing_length_column(h)
    raise InputError(f"column={model!r}: choose one of {', '.join(COLUMN_MODELS)}")


def gaussian_scale_height(sigma, fraction=SCALE_HEIGHT_FRACTION):
    """H of a Gaussian layer of standard deviation sigma: P(|z| < H) = fraction."""
    from scipy.special import erfinv

    return sigma * math.sqrt(2.0) * float(erfinv(fraction))
