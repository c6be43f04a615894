"""Sink particles (Bate, Bonnell & Price 1995): what a merger conserves, the accretion and
formation criteria, a cold collapse that the sinks take in, and resume bit for bit."""
import numpy as np
import pytest

from galsph.sph import Simulation, SPHParameters
from galsph.sph.integrator import PER_PARTICLE
from galsph.sph.neighbours import KDTree
from galsph.sph.sinks import (SINK_ARRAYS, Sinks, failed_energy_test, forms_sink,
                              group_energies, within)


def totals(m, x, v, sinks):
    """Mass, momentum and angular momentum (orbital + spin) of gas and sinks."""
    mass = m.sum() + sinks.mass.sum()
    p = (m[:, None] * v).sum(0) + (sinks.mass[:, None] * sinks.v).sum(0)
    orbital = (m[:, None] * np.cross(x, v)).sum(0)
    orbital += (sinks.mass[:, None] * np.cross(sinks.x, sinks.v)).sum(0)
    return mass, p, orbital + sinks.spin.sum(0)


def test_forming_and_accreting_conserve_mass_momentum_and_angular_momentum():
    rng = np.random.default_rng(3)
    n = 40
    x, v = rng.normal(size=(n, 3)), rng.normal(size=(n, 3))
    m = rng.uniform(0.5, 1.5, n)
    acc, rate = rng.normal(size=(n, 3)), rng.normal(size=(n, 4))
    sinks = Sinks(1.0, 0.5, 0.25)
    left = np.ones(n, dtype=bool)
    before = totals(m, x, v, sinks)
    sinks.form(0, 0.0, np.arange(10), x, v, m, acc, rate)
    left[:10] = False
    after = totals(m[left], x[left], v[left], sinks)
    sinks.accrete(0, np.arange(10, 25), x, v, m, acc, rate)
    left[10:25] = False
    last = totals(m[left], x[left], v[left], sinks)
    for a, b, c in zip(before, after, last):
        np.testing.assert_allclose(b, a, rtol=0, atol=1e-12 * np.abs(a).max())
        np.testing.assert_allclose(c, a, rtol=0, atol=1e-12 * np.abs(a).max())
    assert sinks.n == 1 and sinks.n_accreted[0] == 25
    np.testing.assert_allclose(sinks.x[0], (m[:25, None] * x[:25]).sum(0) / m[:25].sum())


def test_group_energies_of_a_pair_on_a_circular_orbit():
    """Two unit masses 1 apart (Newtonian beyond 2 h), each moving at 1/2 perpendicular to the
    line joining them: E_grav = -G m^2 / d, E_kin = E_rot = 2 x 1/2 x 1/4; thermal 3/2 c^2 each."""
    x = np.array([[0.5, 0.0, 0.0], [-0.5, 0.0, 0.0]])
    v = np.array([[0.0, 0.5, 0.0], [0.0, -0.5, 0.0]])
    e_kin, e_th, e_rot, e_grav = group_energies(np.arange(2), x, v, np.ones(2),
                                                np.full(2, 0.1), np.full(2, 0.2), 2.0)
    assert (e_kin, e_th, e_rot) == pytest.approx((0.25, 0.4, 0.25))
    assert e_grav == pytest.approx(-2.0)
    assert forms_sink(e_kin, e_th, e_rot, e_grav)  # alpha = 0.2, beta = 0.125, E < 0
    assert not forms_sink(e_kin, 1.2, e_rot, e_grav)  # alpha = 0.6 > 1/2
    assert not forms_sink(1.8, 0.8, 1.8, e_grav)  # alpha + beta = 1.3 > 1
    assert not forms_sink(e_kin, e_th, e_rot, 0.0)
    # the test each fails, by name (the first in BBP95's order)
    assert failed_energy_test(e_kin, e_th, e_rot, e_grav) == ""
    assert failed_energy_test(e_kin, 1.2, e_rot, e_grav) == "alpha"
    assert failed_energy_test(1.8, 0.8, 1.8, e_grav) == "alpha+beta"
    assert failed_energy_test(1.7, 0.4, 0.25, e_grav) == "energy"  # alpha, beta pass; E > 0
    assert failed_energy_test(e_kin, e_th, e_rot, 0.0) == "bound"


def test_the_group_of_a_candidate_is_every_particle_within_the_radius():
    """`within` walks the kd-tree: the same indices, in index order, as testing every particle,
    on a clumped set and for radii from below a leaf's size to beyond the whole set."""
    rng = np.random.default_rng(8)
    x = np.concatenate([rng.normal(scale=0.05, size=(3000, 3)),
                        rng.uniform(-1, 1, size=(3000, 3))])
    x = np.ascontiguousarray(x[KDTree.build_order(x, 16)])
    tree = KDTree(x.shape[0], 16)
    tree.refit(x, np.full(x.shape[0], 0.01))
    for radius in (0.003, 0.02, 0.1, 0.5, 5.0):
        for centre in (x[0], x[4000], np.array([0.3, -0.2, 0.9]), np.array([3.0, 0.0, 0.0])):
            brute = np.flatnonzero(np.sum((x - centre) ** 2, axis=1) < radius ** 2)
            np.testing.assert_array_equal(within(x, centre, radius, *tree.arrays()), brute)


def test_accretion_takes_bound_gas_inside_the_radius_only():
    """Sink of mass 1 at the origin (G = 1, r_acc = 1): bound and inside is taken; unbound,
    outside, or bound with more angular momentum than a circular orbit at r_acc is not; inside
    two sinks' radii a particle goes to the sink it is bound to most."""
    sinks = Sinks(1.0, 1.0, 0.5)
    sinks.form(0, 0.0, np.array([0]), np.zeros((1, 3)), np.zeros((1, 3)), np.ones(1),
               np.zeros((1, 3)), np.zeros((1, 4)))
    x = np.array([[0.5, 0, 0], [0.5, 0, 0], [1.2, 0, 0], [0.9, 0, 0]], dtype=float)
    v = np.array([[0, 0.5, 0], [2.1, 0, 0], [0, 0, 0], [0, 1.3, 0]], dtype=float)
    gas, to = sinks.accretion_targets(np.arange(4), x, v, 1.0)
    assert gas.tolist() == [0] and to.tolist() == [0]
    sinks.form(1, 0.0, np.array([0]), np.array([[1.0, 0, 0]]), np.zeros((1, 3)),
               np.full(1, 4.0), np.zeros((1, 3)), np.zeros((1, 4)))
    gas, to = sinks.accretion_targets(np.arange(1), np.array([[0.45, 0, 0]]), np.zeros((1, 3)),
                                      1.0)
    assert to.tolist() == [1]  # -1/0.45 = -2.2 from sink 0, -4/0.55 = -7.3 from sink 1


def cold_sphere(n_side=12, cs=0.2, sink_density=8.0, sink_radius=0.1, **options):
    """A uniform isothermal sphere at rest, G = M = R = 1 (rho = 0.24, free fall 1.11), so cold
    (E_th/|E_grav| = 1.5 cs^2 / 0.6 = 0.1) that it collapses."""
    g = (np.arange(n_side) + 0.5) / n_side * 2.0 - 1.0
    x = np.stack(np.meshgrid(g, g, g, indexing="ij"), axis=-1).reshape(-1, 3)
    x = x[np.linalg.norm(x, axis=1) < 1.0]
    x += np.random.default_rng(1).normal(scale=0.01, size=x.shape)  # break the lattice
    n = x.shape[0]
    params = SPHParameters(ndim=3, eos="isothermal", scheme="sph", alpha=1.0,
                           integrator="leapfrog", dt_max=0.05, gravitational_constant=1.0,
                           sink_density=sink_density, sink_radius=sink_radius, **options)
    return Simulation(x, np.zeros_like(x), np.full(n, 1.0 / n), params, cs=cs)


@pytest.fixture(scope="module")
def collapsed():
    sim = cold_sphere()
    n0 = sim.n
    sim.advance_to(1.3)
    return sim, n0


def test_a_cold_collapse_makes_sinks_that_take_the_gas(collapsed):
    sim, n0 = collapsed
    s = sim.sinks
    assert s.n >= 1
    assert s.mass.sum() > 0.3
    assert sim.n + s.n_accreted.sum() == n0
    assert sim.total_mass() == pytest.approx(1.0, rel=1e-12, abs=0)
    # none at the start: the gas (rho = 0.24) must first fall in past the threshold of 8
    assert np.all(s.t_form > 0.5)
    p = sim.total_momentum()
    scale = np.sum(sim.mass * np.linalg.norm(sim.v, axis=1)) + np.sum(
        s.mass * np.linalg.norm(s.v, axis=1))
    assert np.linalg.norm(p) < 3e-3 * scale


def test_sinks_resume_bit_for_bit(tmp_path):
    straight = cold_sphere(n_side=10)
    straight.advance_to(1.3)
    assert straight.sinks.n >= 1
    first = cold_sphere(n_side=10)
    first.advance_to(1.2)
    assert first.sinks.n >= 1  # the checkpoint holds sinks
    resumed = Simulation.load_checkpoint(first.save_checkpoint(tmp_path / "ck.h5"))
    resumed.advance_to(1.3)
    for name in PER_PARTICLE:
        assert np.array_equal(getattr(resumed, name), getattr(straight, name)), name
    for name in SINK_ARRAYS:
        assert np.array_equal(getattr(resumed.sinks, name), getattr(straight.sinks, name)), name


@pytest.mark.parametrize("options, words", [
    ({"sink_density": 1.0, "sink_radius": 0.1}, "need self-gravity"),
    ({"sink_density": 1.0, "sink_radius": 0.1, "gravitational_constant": 1.0}, "leapfrog"),
    ({"sink_density": 1.0, "gravitational_constant": 1.0, "integrator": "leapfrog"},
     "sink_radius"),
    ({"sink_density": -1.0, "sink_radius": 0.1, "gravitational_constant": 1.0,
      "integrator": "leapfrog"}, "must be > 0"),
    ({"sink_softening": 0.0}, "sink_softening")])
def test_bad_sink_parameters(options, words):
    with pytest.raises(ValueError, match=words):
        SPHParameters(**options)
