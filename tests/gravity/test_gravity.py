"""Self-gravity: the softened kernel against its analytic form, direct summation against Newton,
the tree against direct summation, a Plummer sphere in equilibrium and energy conservation."""
import math

import numba
import numpy as np
import pytest
from scipy import integrate

from galsph import units
from galsph.errors import InputError
from galsph.gravity import (GravityTree, direct_acceleration, direct_gravity, tree_acceleration,
                            tree_gravity)
from galsph.gravity.softening import kernel_shapes
from galsph.ics.plummer import plummer_enclosed_mass, plummer_sphere
from galsph.sph.kernel import kernel


def force_over_r(q):
    """f(q) of `softening`, through the kernel the engine evaluates."""
    return kernel_shapes(q, np.inf if q == 0.0 else 1.0 / q)[0]


def potential_shape(q):
    """g(q) of `softening`, through the kernel the engine evaluates."""
    return kernel_shapes(q, np.inf if q == 0.0 else 1.0 / q)[1]


def test_softened_force_is_the_pull_of_the_kernel_spread_mass():
    """f(q) q^3 = the mass the M4 kernel (eps = 1) encloses within q: the softened pair force
    is that of the particle's mass spread as in SPH (Price & Monaghan 2007)."""
    for q in [0.05, 0.3, 0.7, 0.999, 1.0, 1.3, 1.8, 1.999, 2.0, 2.5, 7.0]:
        enclosed, _ = integrate.quad(lambda s: 4.0 * math.pi * s * s * kernel(s, 1.0, 3), 0.0,
                                     min(q, 2.0), epsabs=1e-14, epsrel=1e-13,
                                     points=[1.0] if q > 1.0 else None)
        assert force_over_r(q) * q ** 3 == pytest.approx(enclosed, rel=1e-11, abs=1e-15), q


def test_softened_potential_is_the_integral_of_the_force():
    """dg/dq = q f(q), g continuous at q = 1 and 2, g = -1/q beyond 2, g(0) = -7/5."""
    for q in [0.2, 0.6, 0.95, 1.05, 1.5, 1.95, 2.05, 3.0]:
        d = 1e-6
        slope = (potential_shape(q + d) - potential_shape(q - d)) / (2.0 * d)
        assert slope == pytest.approx(q * force_over_r(q), rel=1e-8)
    for q in [1.0, 2.0]:
        assert potential_shape(q - 1e-12) == pytest.approx(potential_shape(q + 1e-12), abs=1e-10)
        assert force_over_r(q - 1e-12) == pytest.approx(force_over_r(q + 1e-12), abs=1e-10)
    assert potential_shape(0.0) == pytest.approx(-1.4, abs=1e-15)
    assert potential_shape(3.0) == -1.0 / 3.0


def test_direct_sum_is_newton_beyond_the_softening():
    pos = np.array([[0.0, 0.0, 0.0], [3.0, 4.0, 0.0]])
    mass = np.array([2e6, 5e5])
    acc, phi = direct_gravity(pos, mass, 0.1)
    r = 5.0
    assert acc[0] == pytest.approx(units.G * 5e5 / r ** 2 * np.array([0.6, 0.8, 0.0]), rel=1e-14)
    assert acc[1] == pytest.approx(-units.G * 2e6 / r ** 2 * np.array([0.6, 0.8, 0.0]),
                                   rel=1e-14)
    assert phi == pytest.approx([-units.G * 5e5 / r, -units.G * 2e6 / r], rel=1e-14)


def random_cloud(n, seed=1):
    rng = np.random.default_rng(seed)
    pos = rng.normal(0.0, 1.0, (n, 3))
    mass = rng.uniform(0.5, 2.0, n) * 1e4
    soft = rng.uniform(0.05, 0.5, n)
    return pos, mass, soft


def test_direct_sum_conserves_momentum_to_round_off():
    """Equal and opposite pair forces with unequal softening lengths: sum m a = 0."""
    pos, mass, soft = random_cloud(600)
    acc = direct_acceleration(pos, mass, soft)
    scale = np.sum(mass[:, None] * np.abs(acc))
    assert np.abs(np.sum(mass[:, None] * acc, axis=0)).max() < 1e-14 * scale


def test_tree_conserves_momentum_to_the_expansion_error():
    """The tree's forces are not pairwise: momentum is kept to about its force error."""
    pos, mass, soft = random_cloud(3000)
    acc = tree_acceleration(pos, mass, soft, theta=0.5)
    scale = np.sum(mass[:, None] * np.abs(acc))
    assert np.abs(np.sum(mass[:, None] * acc, axis=0)).max() < 1e-4 * scale


# ------------------------------------------------------------------ tree against direct summation

def uniform_set(n, seed=2):
    rng = np.random.default_rng(seed)
    return rng.uniform(-1.0, 1.0, (n, 3)), np.full(n, 1e3), np.full(n, 0.02)


def clumped_set(n, seed=3):
    """A quarter of the mass uniform, the rest in 30 Plummer clumps 100 times denser."""
    rng = np.random.default_rng(seed)
    n_bg = n // 4
    parts = [rng.uniform(-1.0, 1.0, (n_bg, 3))]
    per = (n - n_bg) // 30
    for c in range(30):
        centre = rng.uniform(-0.8, 0.8, 3)
        p, _, _ = plummer_sphere(per if c < 29 else n - n_bg - 29 * per, 1.0, 0.03,
                                 seed=100 + c, r_max=0.3)
        parts.append(centre + p)
    pos = np.concatenate(parts)
    return pos, np.full(n, 1e3), np.full(n, 0.005)


def disk_set(n, seed=4):
    """An exponential disk (scale length 3 kpc, height 0.1 kpc, out to 10 kpc) of 1e9 Msun."""
    rng = np.random.default_rng(seed)
    r = np.empty(0)
    while r.size < n:
        x = rng.gamma(2.0, 3.0, 2 * n)  # R e^(-R/3): surface density exp(-R/3)
        r = np.concatenate([r, x[x < 10.0]])
    r = r[:n]
    phi = rng.uniform(0.0, 2.0 * np.pi, n)
    z = rng.laplace(0.0, 0.1, n)
    pos = np.column_stack([r * np.cos(phi), r * np.sin(phi), z])
    return pos, np.full(n, 1e9 / n), np.full(n, 0.05)


SETS = {"uniform": uniform_set, "clumped": clumped_set, "disk": disk_set}
# (median, 99th percentile) of |a_tree - a_direct| / |a_direct| allowed at each theta, for
# 2e4 particles: about 3 times the largest over the three sets measured
# (benchmarks/2026-12-25-group-walk/accuracy_new.csv; at theta = 0.5 the median is 1.2-3.5e-4).
ERROR_BOUNDS = {0.3: (2e-4, 1e-3), 0.5: (1e-3, 5e-3), 0.7: (3e-3, 1.5e-2), 1.0: (1.5e-2, 7e-2)}


@pytest.fixture(scope="module", params=list(SETS))
def particle_set(request):
    pos, mass, soft = SETS[request.param](20000)
    return request.param, pos, mass, soft, direct_acceleration(pos, mass, soft)


def relative_errors(acc, ref):
    return np.linalg.norm(acc - ref, axis=1) / np.linalg.norm(ref, axis=1)


@pytest.mark.parametrize("theta", sorted(ERROR_BOUNDS))
def test_tree_matches_direct_summation(particle_set, theta):
    name, pos, mass, soft, ref = particle_set
    err = relative_errors(tree_acceleration(pos, mass, soft, theta), ref)
    median, p99 = ERROR_BOUNDS[theta]
    assert np.median(err) < median, (name, theta, np.median(err))
    assert np.percentile(err, 99) < p99, (name, theta, np.percentile(err, 99))


def test_tree_error_falls_with_theta(particle_set):
    """A real expansion: the error shrinks as theta does (about as theta^4 for a quadrupole)."""
    name, pos, mass, soft, ref = particle_set
    medians = [np.median(relative_errors(tree_acceleration(pos, mass, soft, t), ref))
               for t in (1.0, 0.5, 0.25)]
    assert medians[0] > 4.0 * medians[1] > 16.0 * medians[2], (name, medians)


def test_tree_opening_everything_is_direct_summation():
    """theta -> 0 opens every node: the tree then sums the same pairs (in another order)."""
    pos, mass, soft = random_cloud(2000)
    acc, phi, work = tree_gravity(pos, mass, soft, theta=1e-6)
    ref, ref_phi = direct_gravity(pos, mass, soft)
    assert np.allclose(acc, ref, rtol=1e-11, atol=1e-13 * np.abs(ref).max())
    assert np.allclose(phi, ref_phi, rtol=1e-12)
    assert np.all(work == 2000)  # every other particle, and the particle's own leaf


def test_tree_potential_matches_direct():
    pos, mass, soft = uniform_set(5000)
    _, phi, _ = tree_gravity(pos, mass, soft, theta=0.5)
    _, ref = direct_gravity(pos, mass, soft)
    assert np.max(np.abs(phi / ref - 1.0)) < 1e-3


def test_tree_does_not_depend_on_the_thread_count():
    pos, mass, soft = clumped_set(8000)
    before = numba.get_num_threads()
    try:
        numba.set_num_threads(1)
        one = tree_gravity(pos, mass, soft, 0.6)
        numba.set_num_threads(min(2, numba.config.NUMBA_NUM_THREADS))
        two = tree_gravity(pos, mass, soft, 0.6)
    finally:
        numba.set_num_threads(before)
    for a, b in zip(one, two):
        assert np.array_equal(a, b)


def test_active_particles_only():
    """Block timesteps: the inactive get zeros and no work; the active are walked in groups of
    their own (each group's box spans its active particles only), so they get the pull of a
    tree walk as accurate as the full one, and the same pull from a tree built afresh."""
    pos, mass, soft = uniform_set(4000)
    tree = GravityTree(pos, mass, soft)
    active = np.arange(4000) % 7 == 3
    part = tree.gravity(0.5, active)
    assert np.all(part[0][~active] == 0.0) and np.all(part[2][~active] == 0)
    assert np.all(part[2][active] > 0)
    again = GravityTree(pos, mass, soft).gravity(0.5, active)
    for a, b in zip(part, again):
        assert np.array_equal(a, b)
    ref, _ = direct_gravity(pos, mass, soft)
    median, p99 = ERROR_BOUNDS[0.5]
    err = relative_errors(part[0][active], ref[active])
    assert np.median(err) < median and np.percentile(err, 99) < p99


def test_massless_particles_feel_the_pull_and_exert_none():
    """Tracers (mass 0) clumped so tightly that whole leaves are massless: the walk skips those
    leaves, and every particle, tracers included, gets the direct sum's pull."""
    pos, mass, soft = uniform_set(3000)
    rng = np.random.default_rng(7)
    tracers = 0.5 + 1e-3 * rng.standard_normal((64, 3))
    pos = np.concatenate([pos, tracers])
    mass = np.concatenate([mass, np.zeros(64)])
    soft = np.full(len(pos), 0.02)
    acc, _, _ = tree_gravity(pos, mass, soft, 0.5)
    ref, _ = direct_gravity(pos, mass, soft)
    median, p99 = ERROR_BOUNDS[0.5]
    err = relative_errors(acc, ref)
    assert np.median(err) < median and np.percentile(err, 99) < p99


def test_pull_at_other_points_matches_direct_summation():
    """`at_points` (the stars' pull at the gas of a live disk, the gas's at the sinks): points
    not in the tree, sorted into groups of their own, get the direct sum's pull and potential
    within the tree's bounds; a softening that is not > 0 is refused."""
    pos, mass, soft = disk_set(8000)
    points = disk_set(3000, seed=11)[0]
    everything = np.concatenate([pos, points])
    ref_acc, ref_phi = direct_gravity(everything, np.concatenate([mass, np.zeros(3000)]),
                                      np.concatenate([soft, np.full(3000, 0.1)]))
    tree = GravityTree(pos, mass, soft)
    acc, phi = tree.at_points(points, 0.1, 0.5)
    median, p99 = ERROR_BOUNDS[0.5]
    err = relative_errors(acc, ref_acc[8000:])
    assert np.median(err) < median and np.percentile(err, 99) < p99
    assert np.max(np.abs(phi / ref_phi[8000:] - 1.0)) < 1e-3
    with pytest.raises(InputError, match="soft"):
        tree.at_points(points, 0.0)


@pytest.mark.parametrize("kwargs, words", [
    ({"soft": 0.0}, "soft"), ({"soft": -0.1}, "soft"), ({"mass": -1.0}, "mass"),
    ({"theta": 0.0}, "theta"), ({"theta": 1.6}, "theta"), ({"pos": np.zeros((5, 2))}, "pos"),
    ({"pos": np.full((5, 3), np.nan)}, "pos")])
def test_bad_input_is_refused(kwargs, words):
    args = {"pos": np.random.default_rng(0).normal(size=(5, 3)), "mass": 1.0, "soft": 0.1,
            "theta": 0.5} | kwargs
    with pytest.raises(InputError, match=words):
        tree_acceleration(**args)


# ------------------------------------------------------------------ the Plummer sphere

M_PLUMMER = 1e6  # Msun
A_PLUMMER = 0.01  # kpc
T_DYN = A_PLUMMER / math.sqrt(units.G * M_PLUMMER / A_PLUMMER)  # kpc/(km/s), ~0.47 Myr


def test_plummer_sphere_pulls_as_its_analytic_mass():
    """Shell-averaged radial acceleration of a 2e4-particle Plummer sphere against G M(<r)/r^2
    of the mass sampled inside each particle's radius (the rest of the sphere pulls it nowhere,
    up to the sampling noise of the shell), and the sampled mass against the analytic M(<r)."""
    pos, _, mass = plummer_sphere(20000, M_PLUMMER, A_PLUMMER, seed=5)
    acc = tree_acceleration(pos, mass, 1e-4, theta=0.5)
    r = np.linalg.norm(pos, axis=1)
    a_r = -np.sum(acc * pos, axis=1) / r
    order = np.argsort(r)
    inside = np.empty_like(r)
    inside[order] = np.cumsum(mass[order]) - mass[order]
    newton = units.G * inside / r ** 2
    edges = A_PLUMMER * np.array([0.3, 0.5, 0.8, 1.2, 2.0, 3.0, 5.0])
    for lo, hi in zip(edges[:-1], edges[1:]):
        shell = (r >= lo) & (r < hi)
        assert np.mean(a_r[shell]) == pytest.approx(np.mean(newton[shell]), rel=0.01), (lo, hi)
        assert np.sum(mass[r < hi]) == pytest.approx(
            plummer_enclosed_mass(hi, M_PLUMMER, A_PLUMMER), rel=0.05), hi


def leapfrog(pos, vel, mass, soft, dt, steps, gravity):
    """Kick-drift-kick; returns the final state and the total energy at every step."""
    acc, phi = gravity(pos, mass, soft)
    energies = []
    for _ in range(steps):
        energies.append(0.5 * np.sum(mass * np.sum(vel * vel, axis=1)) + 0.5 * np.sum(mass * phi))
        vel = vel + 0.5 * dt * acc
        pos = pos + dt * vel
        acc, phi = gravity(pos, mass, soft)
        vel = vel + 0.5 * dt * acc
    energies.append(0.5 * np.sum(mass * np.sum(vel * vel, axis=1)) + 0.5 * np.sum(mass * phi))
    return pos, vel, np.array(energies)


def lagrangian_radii(pos, mass, fractions=(0.25, 0.5, 0.75)):
    r = np.linalg.norm(pos - np.average(pos, axis=0, weights=mass), axis=1)
    order = np.argsort(r)
    cum = np.cumsum(mass[order]) / mass.sum()
    return np.array([r[order][np.searchsorted(cum, f)] for f in fractions])


def test_plummer_sphere_stays_in_equilibrium_and_conserves_energy():
    """2000 particles for 4 dynamical times by direct summation: the Lagrangian radii keep
    their values (two-body relaxation takes ~30 crossing times at this N) and the total energy
    is kept to 1e-4 (kick-drift-kick, dt = T_DYN / 100)."""
    pos, vel, mass = plummer_sphere(2000, M_PLUMMER, A_PLUMMER, seed=6, r_max=10 * A_PLUMMER)
    soft = 0.05 * A_PLUMMER
    before = lagrangian_radii(pos, mass)
    direct = lambda p, m, s: direct_gravity(p, m, s)  # noqa: E731
    pos, vel, energy = leapfrog(pos, vel, mass, soft, T_DYN / 100, 400, direct)
    assert np.all(np.abs(lagrangian_radii(pos, mass) / before - 1.0) < 0.08)
    assert np.max(np.abs(energy / energy[0] - 1.0)) < 1e-4
    assert energy[0] < 0.0
    # the virial ratio of a Plummer sphere: 2T + W = 0 (W = -3 pi G M^2 / (32 a))
    assert energy[0] == pytest.approx(-3.0 * math.pi * units.G * M_PLUMMER ** 2
                                      / (64.0 * A_PLUMMER), rel=0.1)


def test_tree_keeps_the_energy_of_an_isolated_cloud():
    """The same sphere with the tree (theta = 0.5): its forces are not exactly conservative,
    so energy drifts, but by less than 1e-3 in 4 dynamical times."""
    pos, vel, mass = plummer_sphere(2000, M_PLUMMER, A_PLUMMER, seed=6, r_max=10 * A_PLUMMER)
    tree = lambda p, m, s: tree_gravity(p, m, s, 0.5)[:2]  # noqa: E731
    _, _, energy = leapfrog(pos, vel, mass, 0.05 * A_PLUMMER, T_DYN / 100, 400, tree)
    assert np.max(np.abs(energy / energy[0] - 1.0)) < 1e-3
