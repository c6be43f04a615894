"""A Plummer sphere in equilibrium (Plummer 1911), the test bed of self-gravity.

Density rho(r) = 3M/(4 pi a^3) (1 + r^2/a^2)^(-5/2), potential phi = -GM/sqrt(r^2 + a^2).
Positions and isotropic velocities are drawn from the distribution function as in Aarseth,
Henon & Wielen (1974): r = a (X^(-2/3) - 1)^(-1/2), and speed v = s v_esc(r) with
v_esc = sqrt(2GM) (r^2 + a^2)^(-1/4) and s drawn from g(s) ~ s^2 (1 - s^2)^(7/2) by rejection.
"""
import numpy as np

from .. import units


def plummer_sphere(n, total_mass, scale, seed=0, r_max=None):
    """Positions (n, 3) in kpc, velocities (n, 3) in km/s and masses (n,) in Msun of a Plummer
    sphere of `total_mass` Msun and scale radius `scale` kpc, centred at rest at the origin.
    `r_max` (kpc) redraws the rare particles further out (None: no cut)."""
    rng = np.random.default_rng(seed)
    r = np.empty(n)
    todo = np.arange(n)
    while todo.size:
        x = rng.uniform(0.0, 1.0, todo.size)
        rr = scale / np.sqrt(np.maximum(x, 1e-300) ** (-2.0 / 3.0) - 1.0)
        ok = np.isfinite(rr) & ((rr <= r_max) if r_max is not None else True)
        r[todo[ok]] = rr[ok]
        todo = todo[~ok]
    pos = r[:, None] * _isotropic(rng, n)
    s = np.empty(n)
    todo = np.arange(n)
    while todo.size:
        q = rng.uniform(0.0, 1.0, todo.size)
        y = rng.uniform(0.0, 0.1, todo.size)  # g(q) = q^2 (1 - q^2)^3.5 peaks at 0.092
        ok = y < q * q * (1.0 - q * q) ** 3.5
        s[todo[ok]] = q[ok]
        todo = todo[~ok]
    v_esc = np.sqrt(2.0 * units.G * total_mass) * (r * r + scale * scale) ** -0.25
    vel = (s * v_esc)[:, None] * _isotropic(rng, n)
    mass = np.full(n, total_mass / n)
    pos -= np.average(pos, axis=0, weights=mass)
    vel -= np.average(vel, axis=0, weights=mass)
    return pos, vel, mass


def _isotropic(rng, n):
    """n unit vectors uniform on the sphere."""
    cos_t = rng.uniform(-1.0, 1.0, n)
    phi = rng.uniform(0.0, 2.0 * np.pi, n)
    sin_t = np.sqrt(1.0 - cos_t * cos_t)
    return np.column_stack([sin_t * np.cos(phi), sin_t * np.sin(phi), cos_t])


def plummer_enclosed_mass(r, total_mass, scale):
    """M(<r) = M r^3 / (r^2 + a^2)^(3/2), Msun."""
    r = np.asarray(r, dtype=float)
    return total_mass * r ** 3 / (r * r + scale * scale) ** 1.5
