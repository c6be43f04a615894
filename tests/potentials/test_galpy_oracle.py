"""The galactic potential (thesis Section 4.3) against galpy's independent implementations of
its three parts: LogarithmicHaloPotential (eq 4.10), PseudoIsothermalPotential (eq 4.11) and
SpiralArmsPotential (Cox & Gomez 2002, eq 4.12 with its z-dependence).  Skipped where galpy is
not installed (it is in the `test` extra).

galpy runs in its natural units with the length unit 1 kpc and the velocity unit 1 km/s, so
that potentials are in (km/s)^2, forces in (km/s)^2/kpc, G = 1 (a mass unit of 1/G Msun) and
the time unit is 1 kpc/(km/s) (`units.KPC_PER_KMS_IN_MYR` Myr).  galpy's disks turn
counter-clockwise and ours clockwise: our spiral at azimuth theta is galpy's at -theta, with the
same positive pattern speed."""
import math

import numpy as np
import pytest

from galsph import units
from galsph.potentials import GalacticPotential

potential = pytest.importorskip("galpy.potential")

POT = GalacticPotential()
RTOL = 1e-10


def points(n=400, seed=11):
    """Cylindrical R, azimuth theta (counter-clockwise), z (kpc) and t (Myr) over the disk's
    range and beyond, above and below the plane."""
    rng = np.random.default_rng(seed)
    return (rng.uniform(0.2, 20.0, n), rng.uniform(0.0, 2.0 * np.pi, n),
            rng.uniform(-2.0, 2.0, n), rng.uniform(-300.0, 300.0, n))


def galpy_disk():
    d = POT.disk
    return potential.LogarithmicHaloPotential(amp=d.v0 ** 2, core=d.rc, q=d.q)


def galpy_halo():
    h = POT.halo
    rho = h.rho_h / units.MSUN_KPC3_IN_MSUN_PC3 * units.G  # Msun kpc^-3 times G
    return potential.PseudoIsothermalPotential(amp=4.0 * math.pi * h.r_h ** 3 * rho, a=h.r_h)


def galpy_spiral():
    s = POT.spiral
    rho = float(units.number_density_to_msun_pc3(s.rho0, s.mean_mass)) * 1e9 * units.G
    return potential.SpiralArmsPotential(
        amp=4.0 * math.pi * rho, N=s.n_arms, alpha=math.radians(s.pitch_angle), r_ref=s.r0,
        phi_ref=0.0, Rs=s.rs, H=s.height, omega=s.omega * units.KPC_PER_KMS_IN_MYR, Cs=s.cn)


def galpy_acceleration(pot, r, theta, z, t, mirrored):
    """Cartesian acceleration of a galpy potential at our (R, theta, z, t); `mirrored`: our
    potential at theta is galpy's at -theta."""
    phi = -theta if mirrored else theta
    tau = t / units.KPC_PER_KMS_IN_MYR
    a_r = np.array([potential.evaluateRforces(pot, *p) for p in zip(r, z, phi, tau)])
    torque = np.array([potential.evaluatephitorques(pot, *p) for p in zip(r, z, phi, tau)])
    a_z = np.array([potential.evaluatezforces(pot, *p) for p in zip(r, z, phi, tau)])
    a_theta = (-torque if mirrored else torque) / r
    return (a_r * np.cos(theta) - a_theta * np.sin(theta),
            a_r * np.sin(theta) + a_theta * np.cos(theta), a_z)


def galpy_phi(pot, r, theta, z, t, mirrored):
    phi = -theta if mirrored else theta
    tau = t / units.KPC_PER_KMS_IN_MYR
    return np.array([potential.evaluatePotentials(pot, *p) for p in zip(r, z, phi, tau)])


CASES = {"disk": (POT.disk, galpy_disk, False), "halo": (POT.halo, galpy_halo, False),
         "spiral": (POT.spiral, galpy_spiral, True)}


@pytest.mark.parametrize("name", CASES)
def test_accelerations_match_galpy(name):
    ours, theirs, mirrored = CASES[name]
    r, theta, z, t = points()
    x, y = r * np.cos(theta), r * np.sin(theta)
    got = ours.acceleration(x, y, z, t)
    want = galpy_acceleration(theirs(), r, theta, z, t, mirrored)
    scale = np.max(np.abs(want))  # the spiral's force changes sign: compare on its own scale
    for a, b in zip(got, want):
        np.testing.assert_allclose(a, b, rtol=RTOL, atol=RTOL * scale)


@pytest.mark.parametrize("name", CASES)
def test_potentials_match_galpy(name):
    """The same values, up to the constant galpy's halo adds (ours is zero at the centre)."""
    ours, theirs, mirrored = CASES[name]
    r, theta, z, t = points()
    got = ours.phi(r * np.cos(theta), r * np.sin(theta), z, t)
    want = galpy_phi(theirs(), r, theta, z, t, mirrored)
    if name == "halo":
        want = want - galpy_phi(theirs(), np.array([1e-8]), np.zeros(1), np.zeros(1),
                                np.zeros(1), False)
    np.testing.assert_allclose(got, want, rtol=RTOL, atol=RTOL * np.max(np.abs(want)))


def test_total_force_and_rotation_curve_match_galpy():
    r, theta, z, t = points(200, seed=3)
    x, y = r * np.cos(theta), r * np.sin(theta)
    parts = [(galpy_disk(), False), (galpy_halo(), False), (galpy_spiral(), True)]
    want = np.sum([galpy_acceleration(p, r, theta, z, t, m) for p, m in parts], axis=0)
    got = np.array(POT.acceleration(x, y, z, t))
    np.testing.assert_allclose(got, want, rtol=RTOL, atol=RTOL * np.max(np.abs(want)))
    # the axisymmetric part's circular speed in the plane, against galpy's vcirc
    radii = np.linspace(1.0, 15.0, 15)
    axisymmetric = galpy_disk() + galpy_halo()
    vc = np.array([potential.vcirc(axisymmetric, R) for R in radii])
    a = GalacticPotential(spiral=False).acceleration(radii, np.zeros_like(radii), 0.0)[0]
    np.testing.assert_allclose(np.sqrt(-a * radii), vc, rtol=RTOL)
