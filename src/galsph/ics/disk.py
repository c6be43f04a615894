"""Initial conditions of the galactic gas disk, thesis Section 4.5 (pure functions on arrays).

Test particles start uniform in area between two radii on circular orbits of the axisymmetric
potential (clockwise seen from +z); after settling in the full potential (`galsph.experiments
.settle`) they become 3D SPH particles: Gaussian heights, velocity dispersions of a fraction of
the orbital speed in z and in the plane, equal masses, and a temperature (one value, or the
two-phase medium of Section 6.1). Every random draw takes a `numpy.random.Generator`.
"""
import math

import numpy as np

# Neighbours within 2h for h = hfact (m/rho)^(1/3) with hfact = 1.2 (eq 2.7): (4 pi/3) 2.4^3.
NEIGHBOURS_3D = 58


def annulus_positions(rng, n, r_in, r_out):
    """(x, y) of n points uniform in area in the annulus r_in <= R < r_out (kpc)."""
    r = np.sqrt(rng.uniform(r_in * r_in, r_out * r_out, n))
    theta = rng.uniform(0.0, 2.0 * math.pi, n)
    return r * np.cos(theta), r * np.sin(theta)


def circular_velocities(potential, x, y):
    """(vx, vy) of clockwise circular orbits of the axisymmetric part of `potential` at (x, y)."""
    r = np.hypot(x, y)
    vc = potential.circular_velocity(r)
    return vc * y / r, -vc * x / r


def gaussian_heights(rng, n, sigma):
    """z of n particles from a Gaussian of standard deviation sigma (kpc).

    The thesis defines the scale height as the half-thickness holding 2/3 of the mass
    (Section 4.5); for a Gaussian that is 0.967 sigma (`mass_scale_height`).
    """
    return rng.normal(0.0, sigma, n)


def mass_scale_height(z, fraction=2.0 / 3.0):
    """Half-thickness H such that |z| < H holds `fraction` of the particles (thesis Section 4.5)."""
    return float(np.quantile(np.abs(z), fraction))


def add_dispersion(rng, vx, vy, fraction):
    """(vx, vy, vz) with Gaussian velocities of standard deviation fraction * |v| added to each
    component, |v| the particle's in-plane (orbital) speed (thesis Section 4.5: 2.5 %)."""
    speed = np.hypot(vx, vy)
    sigma = fraction * speed
    return (vx + sigma * rng.standard_normal(speed.size),
            vy + sigma * rng.standard_normal(speed.size),
            sigma * rng.standard_normal(speed.size))


def two_phase_split(rng, n, cold_fraction=0.5):
    """Phase per particle, 0 cold and 1 warm: round(cold_fraction n) particles, chosen at random,
    are cold (thesis Section 6.1: half the mass cold, assigned at random)."""
    phase = np.ones(n, dtype=np.int8)
    phase[rng.permutation(n)[:round(cold_fraction * n)]] = 0
    return phase


def smoothing_lengths(pos, mass, hfact=1.2, neighbours=NEIGHBOURS_3D, workers=1,
                      chunk=100_000):
    """(h, rho): h = half the distance to the `neighbours`-th nearest other particle, and the
    density rho = mass (hfact / h)^3 that eq 2.7 ties to it (mass units per length unit^3).

    A starting guess for the engine, which solves h against the summed density itself. The
    neighbour search runs `chunk` particles at a time to bound its memory.
    """
    from scipy.spatial import cKDTree

    pos = np.asarray(pos, dtype=np.float64)
    k = min(neighbours, pos.shape[0] - 1)
    if k < 1:
        raise ValueError("smoothing lengths need at least two particles")
    tree = cKDTree(pos)
    h = np.empty(pos.shape[0])
    for start in range(0, pos.shape[0], chunk):
        dist, _ = tree.query(pos[start:start + chunk], k=[k + 1], workers=workers)
        h[start:start + chunk] = 0.5 * dist[:, 0]
    return h, np.asarray(mass) * (hfact / h) ** 3
