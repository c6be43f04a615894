"""Toomre's stability parameter of the gas disk against radius (Toomre 1964; thesis Section 7.2:
"when the Toomre criterion is satisfied, gas reaches sufficient densities in the spiral arms for
gravitational collapse"):

    Q(R) = c kappa / (pi G Sigma),     kappa^2 = R d(Omega^2)/dR + 4 Omega^2,

with Sigma the gas surface density in annuli, kappa the epicyclic frequency of the fixed
potential's axisymmetric part (disk + halo, `GalacticPotential.angular_velocity`, differentiated
by central differences) and c the gas's mass-weighted rms sound speed (Q_thermal) or
sqrt(c^2 + sigma_R^2) with the mass-weighted radial velocity dispersion sigma_R (Q_effective).
The gas alone, in the fixed stellar potential: a live stellar disk would lower Q further.
Q < 1 is unstable to axisymmetric collapse.  In the thesis's potential (kappa = 45 km/s/kpc
at 8 kpc) 10^4 K gas (c = 9.1 km/s) of 20 Msun pc^-2, the thesis's 5e9 Msun disk, which
"collapses rapidly in the spiral arms", has Q = 1.5 at 8 kpc (1.9-1.25 from 6 to 10 kpc),
and at 8 Msun pc^-2 (2e9 Msun, Fig 7.1) Q = 3.8: the arms, several times denser, take the
first below 1 and not the second.
"""
import numpy as np

from .. import units

R_EDGES = np.arange(5.0, 10.01, 0.25)  # kpc: the gas lies between 5 and 10 kpc


def epicyclic_frequency(potential, r, dr=1e-3):
    """kappa (km/s/kpc) of the potential's axisymmetric part at radii r (kpc)."""
    r = np.asarray(r, dtype=np.float64)
    omega2 = lambda s: potential.angular_velocity(s) ** 2  # noqa: E731
    d_omega2 = (omega2(r + dr) - omega2(r - dr)) / (2.0 * dr)
    return np.sqrt(r * d_omega2 + 4.0 * omega2(r))


def toomre_profile(x, y, vx, vy, mass, cs, potential, r_edges=R_EDGES):
    """Q against radius: a dict of arrays, one value per annulus of `r_edges` (kpc): r_kpc (the
    annulus centre), sigma_msun_pc2, kappa_kms_kpc, cs_kms, sigma_r_kms, q_thermal,
    q_effective (nan where an annulus holds fewer than 10 particles)."""
    r = np.hypot(x, y)
    with np.errstate(invalid="ignore", divide="ignore"):
        v_r = (x * vx + y * vy) / r
    centres = 0.5 * (r_edges[1:] + r_edges[:-1])
    area = np.pi * (r_edges[1:] ** 2 - r_edges[:-1] ** 2)  # kpc^2
    which = np.digitize(r, r_edges) - 1
    n = centres.size
    sigma, c_rms, disp = np.full(n, np.nan), np.full(n, np.nan), np.full(n, np.nan)
    for k in range(n):
        sel = which == k
        if np.count_nonzero(sel) < 10:
            continue
        m = mass[sel]
        sigma[k] = m.sum() / area[k]
        c_rms[k] = np.sqrt(np.sum(m * cs[sel] ** 2) / m.sum())
        mean = np.sum(m * v_r[sel]) / m.sum()
        disp[k] = np.sqrt(np.sum(m * (v_r[sel] - mean) ** 2) / m.sum())
    kappa = epicyclic_frequency(potential, centres)
    with np.errstate(invalid="ignore", divide="ignore"):
        scale = kappa / (np.pi * units.G * sigma)
    return {"r_kpc": centres, "sigma_msun_pc2": sigma * 1e-6, "kappa_kms_kpc": kappa,
            "cs_kms": c_rms, "sigma_r_kms": disp, "q_thermal": c_rms * scale,
            "q_effective": np.sqrt(c_rms ** 2 + disp ** 2) * scale}
