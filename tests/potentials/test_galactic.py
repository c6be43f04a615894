"""The galactic potential of thesis Section 4.3: gradients, the halo's mass, the rotation curve,
the spiral's orientation, symmetry and amplitude, and the Cox & Gomez (2002) formula."""
import math

import numpy as np
import pytest
from scipy.integrate import quad

from galsph import units
from galsph.ics.disk import circular_velocities
from galsph.potentials import CoxGomezSpiral, GalacticPotential, Halo, LogarithmicDisk

POT = GalacticPotential()
COMPONENTS = {"disk": POT.disk, "halo": POT.halo, "spiral": POT.spiral, "total": POT}


def random_points(n=300, seed=7):
    rng = np.random.default_rng(seed)
    r = rng.uniform(0.3, 15.0, n)
    th = rng.uniform(0.0, 2.0 * np.pi, n)
    return (r * np.cos(th), r * np.sin(th), rng.uniform(-1.5, 1.5, n),
            rng.uniform(-500.0, 500.0, n))


@pytest.mark.parametrize("name", COMPONENTS)
def test_acceleration_is_minus_gradient_of_phi(name):
    pot = COMPONENTS[name]
    x, y, z, t = random_points(2000)  # each point at its own time
    step = 1e-4
    fd = [-(pot.phi(x + dx, y + dy, z + dz, t) - pot.phi(x - dx, y - dy, z - dz, t)) / (2 * step)
          for dx, dy, dz in ((step, 0, 0), (0, step, 0), (0, 0, step))]
    scale = np.abs(fd).max()
    for a, f in zip(pot.acceleration(x, y, z, t), fd):
        np.testing.assert_allclose(a, f, rtol=1e-5, atol=1e-6 * scale)
    few = pot.acceleration(x[:10], y[:10], z[:10], t[:10])  # the one-thread kernels
    for a, b in zip(few, pot.acceleration(x, y, z, t)):
        np.testing.assert_array_equal(a, b[:10])
    np.testing.assert_array_equal(pot.phi(x[:10], y[:10], z[:10], t[:10]),
                                  pot.phi(x, y, z, t)[:10])


def test_total_is_the_sum_of_switchable_components():
    x, y, z, _ = random_points(50)
    t = 123.0
    parts = sum(c.phi(x, y, z, t) for c in POT.components)
    np.testing.assert_allclose(POT.phi(x, y, z, t), parts, rtol=1e-12)
    no_spiral = GalacticPotential(spiral=False)
    assert no_spiral.spiral is None and len(no_spiral.components) == 2
    np.testing.assert_allclose(no_spiral.phi(x, y, z, t),
                               POT.disk.phi(x, y, z) + POT.halo.phi(x, y, z), rtol=1e-12)
    assert GalacticPotential(disk=False, halo=False).acceleration(x, y, z, t)[0] == \
        pytest.approx(POT.spiral.acceleration(x, y, z, t)[0], rel=1e-12)
    rebuilt = GalacticPotential(**GalacticPotential(n_arms=2, halo=False).parameters())
    assert rebuilt.halo is None and rebuilt.spiral.n_arms == 2


def test_bad_parameters_are_refused():
    with pytest.raises(TypeError, match="n_armz"):
        GalacticPotential(n_armz=2)
    for bad in ({"n_arms": 0}, {"n_arms": 2.5}, {"pitch_angle": 90}, {"v0": -1}, {"r_h": 0},
                {"height": float("nan")}, {"cn": []}):
        with pytest.raises(ValueError):
            GalacticPotential(**bad)


def test_arrays_broadcast_and_keep_their_shape():
    x = np.linspace(5, 10, 12).reshape(3, 4)
    phi = POT.phi(x, 0.0, 0.1, 10.0)
    ax, ay, az = POT.acceleration(x, 1.0, 0.0, 10.0)
    assert phi.shape == ax.shape == ay.shape == az.shape == (3, 4)
    assert POT.phi(8.0, 0.0, 0.0).shape == ()


def test_halo_enclosed_mass_by_quadrature_and_the_potential_it_implies():
    halo = Halo()
    rho_kpc = lambda r: float(halo.density(r)) * 1e9  # noqa: E731  Msun kpc^-3
    for r in (0.5, 3.0, 7.8, 20.0, 100.0):
        mass, _ = quad(lambda s: 4 * np.pi * s * s * rho_kpc(s), 0.0, r, epsabs=0, epsrel=1e-11)
        assert float(halo.enclosed_mass(r)) == pytest.approx(mass, rel=1e-9)
        # the force attracts with G M(r) / r^2, along every direction
        for direction in (np.array([1, 0, 0]), np.array([0.6, 0, 0.8]), np.array([0, 0, -1.0])):
            a = np.array([float(c) for c in halo.acceleration(*(r * direction))])
            np.testing.assert_allclose(a, -units.G * mass / r ** 2 * direction, rtol=1e-9,
                                       atol=1e-12)
    # phi rises outwards from 0 at the centre and satisfies Poisson's equation
    r = np.array([0.0, 1e-4, 1.0, 10.0, 100.0])
    assert halo.phi(r, 0, 0)[0] == 0.0 and np.all(np.diff(halo.phi(r, 0, 0)) > 0)
    rng = np.random.default_rng(3)
    step = 1e-3
    for p in rng.uniform(-12, 12, (10, 3)):
        lap = sum(halo.phi(*(p + step * e)) + halo.phi(*(p - step * e)) - 2 * halo.phi(*p)
                  for e in np.eye(3)) / step ** 2
        assert float(lap) == pytest.approx(4 * np.pi * units.G * rho_kpc(np.linalg.norm(p)),
                                           rel=1e-4)


def test_flat_rotation_curve_of_the_disk():
    disk = GalacticPotential(halo=False, spiral=False)
    r = np.array([20.0, 50.0, 200.0])
    vc = disk.circular_velocity(r)
    assert np.all(np.abs(vc / 220.0 - 1) < 1.5e-3)
    np.testing.assert_allclose(np.diff(vc) / vc[:-1], 0, atol=2e-3)
    # the circular speed agrees with the acceleration kernel: v^2 = -R a_R at z = 0
    for pot in (disk, GalacticPotential()):
        rr = np.linspace(1.0, 15.0, 8)
        ax = GalacticPotential(**{**pot.parameters(), "spiral": False}).acceleration(rr, 0, 0)[0]
        np.testing.assert_allclose(pot.circular_velocity(rr), np.sqrt(-rr * ax), rtol=1e-12)


def test_corotation_radius_and_rotation_speed():
    with_halo = GalacticPotential().corotation_radius()
    without = GalacticPotential(halo=False).corotation_radius()
    # the issue: ~13 kpc with the halo, ~11 without; the thesis "approximately 11 kpc"
    assert 12.5 < with_halo < 13.5 and 10.8 < without < 11.6
    for pot, rc in ((GalacticPotential(), with_halo), (GalacticPotential(halo=False), without)):
        assert float(pot.angular_velocity(rc)) == pytest.approx(pot.pattern_speed_kms_kpc,
                                                                rel=1e-9)
    assert 235 < float(POT.circular_velocity(8.0)) < 245
    with pytest.raises(ValueError):
        GalacticPotential(spiral=False).corotation_radius()


def ring_minimum(pot, r, t, near):
    """Azimuth of the potential minimum on the ring r nearest to `near` (fine grid)."""
    th = near + np.linspace(-0.5, 0.5, 20001) * 2 * np.pi / pot.n_arms
    phi = pot.phi(r * np.cos(th), r * np.sin(th), 0.0, t)
    return th[np.argmin(phi)]


def test_arms_trail_the_clockwise_rotation():
    sp = POT.spiral
    radii = np.array([6.0, 7.0, 8.0, 9.0])
    # follow one arm outwards from its minimum at r0 = 8 kpc, theta = 0
    arm = np.array([ring_minimum(sp, r, 0.0, np.log(r / 8.0) / np.tan(np.radians(15.0)))
                    for r in radii])
    for r, theta in zip(radii, arm):  # the arm is one of the minima `minimum_azimuths` lists
        gap = np.angle(np.exp(1j * (sp.minimum_azimuths(r) - theta)))
        assert np.min(np.abs(gap)) < 1e-3
    # the gas turns clockwise: L_z < 0
    x, y = radii, np.zeros_like(radii)
    vx, vy = circular_velocities(POT, x, y)
    lz = x * vy - y * vx
    assert np.all(lz < 0)
    # trailing: following an arm outwards, it falls behind the rotation (azimuth against L_z)
    assert np.all(np.sign(np.diff(arm)) == -np.sign(lz[0]))
    # pitch: the arm crosses circles at 15 degrees, tan(pitch) = dR / (R dtheta)
    pitch = np.degrees(np.arctan(np.diff(np.log(radii)) / np.diff(arm)))
    np.testing.assert_allclose(pitch, 15.0, rtol=1e-3)


def test_pattern_turns_clockwise_at_omega_p():
    sp = POT.spiral
    omega = sp.pattern_speed * 1e6  # rad/Myr
    r, t = 8.0, 20.0
    start = ring_minimum(sp, r, 0.0, 0.0)
    later = ring_minimum(sp, r, t, start - omega * t)
    assert later - start == pytest.approx(-omega * t, abs=1e-3)
    # d phi/dt = Omega_p d phi/dtheta everywhere: a rigid clockwise rotation
    x, y, z, tt = random_points(40)
    dt, dth = 1e-3, 1e-6
    dphi_dt = (sp.phi(x, y, z, tt + dt) - sp.phi(x, y, z, tt - dt)) / (2 * dt)
    th, rr = np.arctan2(y, x), np.hypot(x, y)
    plus = sp.phi(rr * np.cos(th + dth), rr * np.sin(th + dth), z, tt)
    minus = sp.phi(rr * np.cos(th - dth), rr * np.sin(th - dth), z, tt)
    np.testing.assert_allclose(dphi_dt, omega * (plus - minus) / (2 * dth), rtol=1e-5,
                               atol=1e-8)


def test_spiral_is_symmetric_in_z_and_fades_with_height():
    x, y, z, t = random_points(200)
    sp = POT.spiral
    np.testing.assert_array_equal(sp.phi(x, y, z, t), sp.phi(x, y, -z, t))
    a_up, a_down = sp.acceleration(x, y, z, t), sp.acceleration(x, y, -z, t)
    np.testing.assert_array_equal(a_up[0], a_down[0])
    np.testing.assert_array_equal(a_up[2], -a_down[2])
    assert np.all(sp.acceleration(x, y, 0.0 * z, t)[2] == 0.0)
    th = np.linspace(0, 2 * np.pi, 2000)
    swing = [np.ptp(sp.phi(8 * np.cos(th), 8 * np.sin(th), h)) for h in (0.0, 0.1, 0.3, 1.0)]
    assert np.all(np.diff(swing) < 0)


def test_n_arms_symmetry():
    two = GalacticPotential(n_arms=2).spiral
    x, y, z, t = random_points(50)
    np.testing.assert_allclose(two.phi(x, y, z, t), two.phi(-x, -y, z, t), rtol=1e-9, atol=1e-9)
    four = POT.spiral
    np.testing.assert_allclose(four.phi(x, y, z, t), four.phi(-y, x, z, t), rtol=1e-9, atol=1e-9)


def cox_gomez_2002(r, theta, z, t):
    """Cox & Gomez (2002) eq 8 written out with literature constants, for the thesis parameters
    (N = 4, alpha = 15 deg, r0 = 8, Rs = 7, H = 0.18 kpc, rho0 = 1 atom cm^-3 of 14/11 m_H),
    with phi_p(r0) = -Omega_p t (clockwise pattern). Returns (km/s)^2."""
    g_cgs = 6.674e-8
    rho0 = 14.0 / 11.0 * 1.6735e-24  # g cm^-3
    kpc = 3.0857e21  # cm
    n_arms, alpha, r0, rs, h = 4, math.radians(15.0), 8.0, 7.0, 0.18
    omega = 2e-8 * 1e6  # rad/Myr
    cn = (8 / (3 * math.pi), 0.5, 8 / (15 * math.pi))
    gamma = n_arms * (theta + omega * t - np.log(r / r0) / math.tan(alpha))
    total = 0.0
    for n, c in enumerate(cn, start=1):
        k = n * n_arms / (r * math.sin(alpha))
        b = k * h * (1 + 0.4 * k * h)
        d = (1 + k * h + 0.3 * (k * h) ** 2) / (1 + 0.3 * k * h)
        total = total + c / (k * d) * np.cos(n * gamma) / np.cosh(k * z / b) ** b
    # 4 pi G H rho0 in cgs per kpc, times total in kpc: cm^2/s^2 -> (km/s)^2
    return -4 * math.pi * g_cgs * (h * kpc) * rho0 * np.exp(-(r - r0) / rs) * total * kpc / 1e10


def test_spiral_matches_cox_gomez_formula():
    x, y, z, t = random_points(100)
    r, theta = np.hypot(x, y), np.arctan2(y, x)
    np.testing.assert_allclose(POT.spiral.phi(x, y, z, t), cox_gomez_2002(r, theta, z, t),
                               rtol=2e-3, atol=1e-6)


def test_spiral_amplitude_at_8_kpc_against_the_thesis():
    th = np.linspace(0, 2 * np.pi, 3600, endpoint=False)
    swing = np.ptp(POT.spiral.phi(8 * np.cos(th), 8 * np.sin(th), 0.0))
    # Section 4.3: "equivalent to ~200 km^2 s^-2 ... an increase of 20 km/s as gas falls from
    # the top to the bottom of the potential well"
    assert 180 < swing < 250
    assert 19 < math.sqrt(2 * swing) < 23


def test_components_build_alone():
    assert LogarithmicDisk(v0=200).phi(0.0, 0.0, 0.0) == pytest.approx(0.0)
    assert CoxGomezSpiral(n_arms=2).parameters()["n_arms"] == 2
    assert np.all(np.isfinite(CoxGomezSpiral().acceleration(0.0, 0.0, 0.3)))


def test_named_potentials_and_their_names():
    from galsph.potentials import NAMED_POTENTIALS, named_potential, potential_name

    for name in NAMED_POTENTIALS:
        assert potential_name(GalacticPotential(**named_potential(name))) == name
    assert potential_name(GalacticPotential(n_arms=2)) == "printed"  # Fig 4.8's two arms
    assert potential_name(GalacticPotential(v0=200.0)) is None
    c11 = GalacticPotential(**named_potential("corotation11"))
    assert c11.halo is None and c11.disk.v0 == 214.9
    assert c11.corotation_radius() == pytest.approx(10.94, abs=0.01)  # the thesis's "~11 kpc"
    assert GalacticPotential().corotation_radius() == pytest.approx(13.08, abs=0.01)
    with pytest.raises(ValueError, match="corotation8"):
        named_potential("corotation8")
