"""The Sedov-Taylor blast wave in 3D: a test of energy conservation under block timesteps.

Energy E is deposited, kernel-weighted, on the particles around the centre of a periodic unit
box of cold uniform gas (rho = 1, gamma = 5/3, jittered cubic lattice).  The blast is
self-similar (Sedov 1959): its shock lies at

    R(t) = xi_0 (E t^2 / rho)^(1/5),    xi_0 = 1.1517 for gamma = 5/3,

and total energy (thermal + kinetic) is conserved.  With individual block steps the cold gas
ahead of the shock sits on the longest steps; unless it is woken when the shock reaches it
(Saitoh & Makino 2009; `SPHParameters.wake_up`), it sleeps through the shock's arrival and
energy is lost (issue 20).

Code units: box side 1, rho = 1, E = 1.
"""
import math

import numpy as np

from ..sph import Box, Simulation, SPHParameters
from ..sph.kernel import kernel_array

GAMMA = 5.0 / 3.0
XI0 = 1.1517  # Sedov's constant for gamma = 5/3 (Kamm & Timmes 2007); `sedov_profile` gives it too
BACKGROUND_U = 1e-6  # thermal energy per mass of the cold gas (total 1e-6 of E)


def sedov_radius(t, energy=1.0, rho=1.0):
    """Shock radius of the self-similar blast, R = xi_0 (E t^2 / rho)^(1/5)."""
    return XI0 * (energy * t * t / rho) ** 0.2


def sedov_profile(gamma=GAMMA, lam_min=1e-4, points=4000):
    """The self-similar blast: lambda = r/R and rho/rho_0, u/(R/t), P/(rho_0 (R/t)^2) behind the
    shock, and Sedov's constant xi_0 from the energy integral.

    With u = (r/t) V, rho = rho_0 G, c^2 = (r/t)^2 Z as functions of x = ln(r / t^(2/5)), the
    equations of mass, momentum and entropy (spherical, R ~ t^alpha, alpha = 2/5) become

        (V - alpha) G'/G + V' = -3V
        (V - alpha) V' + (Z/gamma)(Z'/Z + G'/G) = -V(V - 1) - 2Z/gamma
        (V - alpha)(Z'/Z + (1 - gamma) G'/G) = 2 - 2V,

    integrated inward from the strong-shock state V = 2 alpha/(gamma + 1),
    G = (gamma + 1)/(gamma - 1), Z = 2 gamma (gamma - 1) alpha^2/(gamma + 1)^2 at lambda = 1.
    Then E = 4 pi xi_0^5 E int_0^1 lambda^4 G (V^2/2 + Z/(gamma (gamma - 1))) d lambda fixes
    xi_0 (1.1517 for gamma = 5/3).
    """
    from scipy.integrate import solve_ivp, trapezoid

    alpha = 0.4

    def rates(x, y):
        v, lg, lz = y
        z = math.exp(lz)
        d = v - alpha
        # unknowns V', g = G'/G, q = Z'/Z
        a = np.array([[1.0, d, 0.0], [d, z / gamma, z / gamma], [0.0, (1.0 - gamma) * d, d]])
        b = np.array([-3.0 * v, -v * (v - 1.0) - 2.0 * z / gamma, 2.0 - 2.0 * v])
        return np.linalg.solve(a, b)

    y0 = [2.0 * alpha / (gamma + 1.0), math.log((gamma + 1.0) / (gamma - 1.0)),
          math.log(2.0 * gamma * (gamma - 1.0) * alpha ** 2 / (gamma + 1.0) ** 2)]
    xs = np.linspace(0.0, math.log(lam_min), points)
    sol = solve_ivp(rates, (0.0, xs[-1]), y0, t_eval=xs, rtol=1e-10, atol=1e-12)
    lam = np.exp(sol.t[::-1])
    v, g, z = sol.y[0][::-1], np.exp(sol.y[1][::-1]), np.exp(sol.y[2][::-1])
    integrand = lam ** 4 * g * (0.5 * v * v + z / (gamma * (gamma - 1.0)))
    xi0 = (4.0 * math.pi * trapezoid(integrand, lam)) ** -0.2
    return {"lambda": lam, "rho": g, "u": lam * v, "p": lam * lam * z * g / gamma, "xi0": xi0}


def sedov_simulation(n_side, energy=1.0, jitter=0.05, seed=1, hfact=1.2, **sph_options):
    """The blast's Simulation: n_side^3 particles in the periodic unit box, centred on 0.5.

    The energy goes to the particles within the kernel support 2h of the centre (h that of the
    lattice, hfact times its spacing), weighted by the M4 kernel W(r, h).  `sph_options` go to
    SPHParameters (default: standard SPH, alpha = 1, beta = 2, leapfrog, dt_max = 0.01).
    """
    rng = np.random.default_rng(seed)
    g = (np.arange(n_side) + 0.5) / n_side
    x = np.stack(np.meshgrid(g, g, g, indexing="ij"), axis=-1).reshape(-1, 3)
    x = (x + rng.normal(scale=jitter / n_side, size=x.shape)) % 1.0
    n = x.shape[0]
    mass = np.full(n, 1.0 / n)
    h = hfact / n_side
    w = kernel_array(np.linalg.norm(x - 0.5, axis=1), h, 3)
    u = BACKGROUND_U + energy * w / np.sum(mass * w)
    options = {"scheme": "sph", "alpha": 1.0, "integrator": "leapfrog", "eos": "adiabatic",
               "gamma": GAMMA, "dt_max": 0.01}
    options.update(sph_options)
    box = Box(("periodic",) * 3, (0.0, 0.0, 0.0), (1.0, 1.0, 1.0))
    return Simulation(x, np.zeros_like(x), mass, SPHParameters(**options), box=box, u=u,
                      h=np.full(n, h))


def shell_density(sim, edges):
    """Mean density of the particles in each radial shell about the centre."""
    r = np.linalg.norm(sim.x - 0.5, axis=1)
    total, _ = np.histogram(r, edges, weights=sim.rho)
    count, _ = np.histogram(r, edges)
    return np.where(count > 0, total / np.maximum(count, 1), np.nan)


def shock_radius(sim, bins=60):
    """Radius of the peak of the shell-averaged density (the shock, smoothed over ~2h)."""
    edges = np.linspace(0.0, 0.5, bins + 1)
    prof = shell_density(sim, edges)
    k = int(np.nanargmax(prof))
    return 0.5 * (edges[k] + edges[k + 1])
