"""Boundary conditions per axis: open, periodic or reflective (mirror images).

A `Box` holds, for each of the three axes, a kind and the lower/upper walls.  The engine never
stores ghost particles.  Instead the neighbour walk also visits images of the real particles near a
wall: on a periodic axis the copies shifted by +-L, on a reflective axis the mirror images (the
image of particle j in the wall at w is 2w - x_j, with the normal velocity component reversed).
Both reproduce the "ghost particles continue the distribution" boundaries of thesis Section 2.3.
Between tree rebuilds particles may drift a little outside a periodic box; they are wrapped back
at the next rebuild, and the image search allows for the drift.

Numba code receives the box as small arrays: `kind` (int64, OPEN/PERIODIC/REFLECTIVE), `lo` and
`hi` (float64), and the table of image transforms (see `image_table`).
"""
from dataclasses import dataclass, field

import numpy as np
from numba import njit

OPEN, PERIODIC, REFLECTIVE = 0, 1, 2
KIND_CODES = {"open": OPEN, "periodic": PERIODIC, "reflective": REFLECTIVE}

# at most 3 mirror choices (none, low wall, high wall) on each of 3 axes
MAX_IMAGES = 27


@dataclass
class Box:
    """Simulation domain: `kinds` per axis (x, y, z), walls `lo` < `hi` where not open."""

    kinds: tuple = ("open", "open", "open")
    lo: tuple = (0.0, 0.0, 0.0)
    hi: tuple = (0.0, 0.0, 0.0)
    _arrays: tuple = field(default=None, init=False, repr=False, compare=False)

    def __post_init__(self):
        if len(self.kinds) != 3 or len(self.lo) != 3 or len(self.hi) != 3:
            raise ValueError("Box needs three kinds, three lower and three upper walls")
        for axis, kind in enumerate(self.kinds):
            if kind not in KIND_CODES:
                raise ValueError(f"unknown boundary kind {kind!r} on axis {'xyz'[axis]}: "
                                 f"choose from {', '.join(KIND_CODES)}")
            if kind != "open" and not self.hi[axis] > self.lo[axis]:
                raise ValueError(f"axis {'xyz'[axis]} is {kind} but hi <= lo "
                                 f"({self.hi[axis]} <= {self.lo[axis]})")
        kind = np.array([KIND_CODES[k] for k in self.kinds], dtype=np.int64)
        lo = np.asarray(self.lo, dtype=np.float64)
        hi = np.asarray(self.hi, dtype=np.float64)
        self._arrays = (kind, lo, hi) + image_table(kind, lo, hi)

    @classmethod
    def open(cls):
        return cls()

    def arrays(self):
        """(kind, lo, hi, image signs, image offsets) arrays for numba code."""
        return self._arrays

    def length(self, axis):
        return self.hi[axis] - self.lo[axis]

    def max_search_radius(self):
        """Largest pair reach for which no particle meets two copies of another (L/2)."""
        lengths = [self.length(a) for a in range(3) if self.kinds[a] == "periodic"]
        return 0.5 * min(lengths) if lengths else np.inf

    def as_dict(self):
        return {"kinds": list(self.kinds), "lo": [float(v) for v in self.lo],
                "hi": [float(v) for v in self.hi]}


def image_table(kind, lo, hi):
    """Signs and offsets of every possible image: image(x) = sign * x + offset per axis.

    Image m = c0 + 3 c1 + 9 c2 takes, on axis a, choice c_a = 0 (the particle itself), 1 (the
    image seen by a query near the low wall) or 2 (near the high wall): on a reflective axis the
    mirror in that wall, on a periodic axis the copy shifted by -L or +L.  Image 0 is the identity.
    """
    signs = np.ones((MAX_IMAGES, 3))
    offsets = np.zeros((MAX_IMAGES, 3))
    for m in range(MAX_IMAGES):
        for a in range(3):
            choice = (m // 3 ** a) % 3
            if choice == 0:
                continue
            if kind[a] == REFLECTIVE:
                signs[m, a] = -1.0
                offsets[m, a] = 2.0 * (lo[a] if choice == 1 else hi[a])
            elif kind[a] == PERIODIC:
                length = hi[a] - lo[a]
                offsets[m, a] = -length if choice == 1 else length
    return signs, offsets


@njit(cache=True, error_model="numpy")
def images_near(qlo, qhi, radius, kind, lo, hi, ids):
    """Images needed by a query box within `radius` of a wall; fills `ids`, returns the count.

    The identity (0) always comes first.
    """
    nopt = np.ones(3, dtype=np.int64)
    opt = np.zeros((3, 3), dtype=np.int64)
    for a in range(3):
        if kind[a] != OPEN:
            if qlo[a] - lo[a] < radius:
                opt[a, nopt[a]] = 1
                nopt[a] += 1
            if hi[a] - qhi[a] < radius:
                opt[a, nopt[a]] = 2
                nopt[a] += 1
    n = 0
    for i0 in range(nopt[0]):
        for i1 in range(nopt[1]):
            for i2 in range(nopt[2]):
                ids[n] = opt[0, i0] + 3 * opt[1, i1] + 9 * opt[2, i2]
                n += 1
    return n


@njit(cache=True, error_model="numpy")
def wrap_periodic(x, kind, lo, hi):
    """Map positions back into [lo, hi) on periodic axes (in place); returns True if any moved."""
    moved = False
    for a in range(3):
        if kind[a] != PERIODIC:
            continue
        length = hi[a] - lo[a]
        for i in range(x.shape[0]):
            if x[i, a] < lo[a] or x[i, a] >= hi[a]:
                x[i, a] = lo[a] + (x[i, a] - lo[a]) % length
                moved = True
    return moved
