"""The time-dependent potential of a live stellar disk (thesis Section 7.2, Fig 7.2): the rigid
part of the thesis potential plus the pull of the star particles of a `galsph stellar-disk` run.

The thesis's Fig 7.2 gas felt "a time-dependent spiral potential taken from an N-body
calculation" (Sellwood & Carlberg 1984); here the N-body run is `experiments.stellar_disk` and its
snapshots (every few Myr) are interpolated in time: between the snapshots at t_k and t_k+1 each
star moves on the cubic Hermite curve through its positions and velocities at both ends,
    x(t) = h00 x_k + h10 D v_k + h01 x_k+1 + h11 D v_k+1,   D = t_k+1 - t_k, s = (t - t_k)/D,
    h00 = 2s^3 - 3s^2 + 1, h10 = s^3 - 2s^2 + s, h01 = -2s^3 + 3s^2, h11 = s^3 - s^2,
continuous in position and velocity, with an error of order D^4 |d^4x/dt^4| / 384: for
D = 5 Myr a median of 1-2.4e-4 kpc and a 99th percentile of 3.5e-3 kpc against the run (the
worst stars within 0.3 kpc of the centre), where the softening is 0.1 kpc and a straight line
between the ends is about 100 times worse (tests/potentials/test_live.py).  The stars' pull at a
point is their Barnes-Hut tree (`galsph.gravity`, the run's theta and softening) built on those
positions, one tree per time asked for (the last is kept, so the engine's many calls at one time
share it).
Outside the run's time span the potential refuses (ValueError), so a gas run cannot outlast
its stars.
"""
import math
from pathlib import Path

import numpy as np

from .. import units
from ..names import STAR_SNAPSHOT_GLOB, STAR_SNAPSHOT_PATTERN
from .base import Potential
from .galactic import GalacticPotential


class LiveStellarDisk(Potential):
    """Rigid halo and disk plus the stars of the `galsph stellar-disk` run in folder `stars`.

    phi(x, y, z, t) in (km/s)^2, acceleration in (km/s)^2/kpc, x, y, z in kpc, t in Myr.
    `theta`: the opening angle of the stars' tree (default: the run's).
    """

    def __init__(self, stars, theta=None):
        import yaml

        from ..io import read_dataset

        self.stars = str(stars)
        folder = Path(stars)
        found = sorted((float(STAR_SNAPSHOT_PATTERN.match(p.name).group(1)), p)
                       for p in folder.glob(STAR_SNAPSHOT_GLOB)
                       if STAR_SNAPSHOT_PATTERN.match(p.name))
        if len(found) < 2:
            raise ValueError(f"{folder}: needs at least two stellar-disk snapshots "
                             f"({STAR_SNAPSHOT_GLOB}); found {len(found)}")
        self.times = np.array([t for t, _ in found])
        self.paths = [p for _, p in found]
        first = read_dataset(self.paths[0], "a stellar-disk snapshot",
                             ("x", "vx", "mass"), ("potential", "softening_kpc", "config"))
        run = yaml.safe_load(first.attrs["config"])
        self.rigid = GalacticPotential(**yaml.safe_load(first.attrs["potential"]))
        self.softening = float(first.attrs["softening_kpc"])
        self.theta = float(run["theta"] if theta is None else theta)
        self.mass = first["mass"].values.astype(np.float64)
        self._loaded = {}
        self._tree = (None, None)

    def parameters(self):
        return {"stars": self.stars, "theta": self.theta}

    def _snapshot(self, k):
        from ..io import read_dataset

        if k not in self._loaded:
            if len(self._loaded) >= 2:
                self._loaded.pop(max(self._loaded, key=lambda j: abs(j - k)))  # the farthest
            ds = read_dataset(self.paths[k])
            x = np.stack([ds[a].values for a in ("x", "y", "z")], axis=1).astype(np.float64)
            v = np.stack([ds[a].values for a in ("vx", "vy", "vz")], axis=1).astype(np.float64)
            if not math.isclose(float(ds.attrs["time"]), self.times[k], abs_tol=1e-6):
                raise ValueError(f"{self.paths[k]}: its time {ds.attrs['time']} Myr is not "
                                 "the one its name says")
            self._loaded[k] = (x, v)
        return self._loaded[k]

    def star_positions(self, t):
        """The stars' positions (N, 3) at t Myr, Hermite-interpolated between snapshots."""
        t = float(t)
        if not self.times[0] <= t <= self.times[-1] * (1 + 1e-12):
            raise ValueError(f"t = {t:g} Myr lies outside the stellar disk's run, "
                             f"{self.times[0]:g}-{self.times[-1]:g} Myr ({self.stars})")
        k = min(int(np.searchsorted(self.times, t, side="right")) - 1, len(self.times) - 2)
        (x0, v0), (x1, v1) = self._snapshot(k), self._snapshot(k + 1)
        span = self.times[k + 1] - self.times[k]
        s = (t - self.times[k]) / span
        d = span / units.KPC_PER_KMS_IN_MYR  # the interval in kpc / (km/s), as v is in km/s
        h00, h10 = 2 * s ** 3 - 3 * s ** 2 + 1, s ** 3 - 2 * s ** 2 + s
        h01, h11 = -2 * s ** 3 + 3 * s ** 2, s ** 3 - s ** 2
        return h00 * x0 + (h10 * d) * v0 + h01 * x1 + (h11 * d) * v1

    def _star_tree(self, t):
        from ..gravity.tree import GravityTree

        if self._tree[0] != float(t):
            self._tree = (float(t), GravityTree(self.star_positions(t), self.mass,
                                                self.softening))
        return self._tree[1]

    def _stars_at(self, x, y, z, t):
        points = np.stack(np.broadcast_arrays(*(np.asarray(c, dtype=np.float64)
                                                for c in (x, y, z))), axis=-1)
        shape = points.shape[:-1]
        acc, phi = self._star_tree(t).at_points(points.reshape(-1, 3), self.softening,
                                                self.theta)
        return acc.reshape(shape + (3,)), phi.reshape(shape)

    def acceleration(self, x, y, z, t=0.0):
        acc, _ = self._stars_at(x, y, z, t)
        ax, ay, az = self.rigid.acceleration(x, y, z, t)
        return ax + acc[..., 0], ay + acc[..., 1], az + acc[..., 2]

    def phi(self, x, y, z, t=0.0):
        _, phi = self._stars_at(x, y, z, t)
        return self.rigid.phi(x, y, z, t) + phi
