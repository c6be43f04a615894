"""Self-gravity in the SPH engine: the Evrard (1988) collapse, resume bit for bit, refusals."""
import numpy as np
import pytest

from galsph.sph import Box, Simulation, SPHParameters
from galsph.sph.integrator import PER_PARTICLE


def evrard_sphere(n_side=16, theta=0.5, **options):
    """Evrard's adiabatic collapse in G = M = R = 1: rho ~ 1/r (a cubic lattice inside the unit
    sphere, stretched r -> r^(3/2)), at rest, u = 0.05 G M / R, gamma = 5/3."""
    g = (np.arange(n_side) + 0.5) / n_side * 2.0 - 1.0
    x = np.stack(np.meshgrid(g, g, g, indexing="ij"), axis=-1).reshape(-1, 3)
    r = np.linalg.norm(x, axis=1)
    x = x[r < 1.0]
    r = r[r < 1.0]
    x *= np.sqrt(r)[:, None]  # |x| -> r^(3/2): M(<r) ~ r^2
    n = x.shape[0]
    params = SPHParameters(ndim=3, eos="adiabatic", scheme="sph", alpha=1.0,
                           integrator="leapfrog", dt_max=0.05, gravitational_constant=1.0,
                           gravity_theta=theta, **options)
    return Simulation(x, np.zeros_like(x), np.full(n, 1.0 / n), params, u=0.05)


def collapse_energies(**options):
    """Total energy (kinetic + thermal + 1/2 sum m phi) after the first step (h solved) and at
    t = 0.8, and the kinetic energy then."""
    sim = evrard_sphere(**options)
    sim.advance_to(0.05)
    e0 = sim.total_energy()
    sim.advance_to(0.8)
    return e0, sim.total_energy(), 0.5 * np.sum(sim.mass * np.sum(sim.v ** 2, axis=1)), sim


def test_evrard_collapse_with_fixed_softening_conserves_energy():
    """The sphere falls in (Evrard 1988): by t = 0.8 a kinetic energy of 0.27 has come out of
    the potential, and with one fixed softening length the total energy is kept to 1e-3
    (measured 6e-4 at Courant 0.3, 4e-5 at 0.1), individual timesteps, tree theta = 0.5."""
    sim = evrard_sphere()
    # the analytic start: W = -2/3 G M^2 / R for rho ~ 1/r, U = 0.05
    assert sim.total_energy() == pytest.approx(-2.0 / 3.0 + 0.05, rel=0.03)
    e0, e1, kinetic, sim = collapse_energies(gravity_softening=0.05)
    assert kinetic > 0.2
    assert abs(e1 / e0 - 1.0) < 1e-3
    assert sim.timers["gravity"] > 0.0


def test_softening_by_h_loses_energy_to_the_missing_grad_h_terms():
    """Softened by each particle's h, the potential deepens as h shrinks in the collapse with no
    force doing that work (Price & Monaghan 2007's correction terms are absent, as the engine's
    SPH forces have no grad-h terms either): the total energy falls by 1.1% by t = 0.8,
    whatever the timestep (the same at Courant 0.1) or theta.  This bounds that error."""
    e0, e1, _, _ = collapse_energies()
    assert 0.0 < e1 / e0 - 1.0 < 0.015  # more bound (E < 0 and |E| grows)


def test_self_gravity_resumes_bit_for_bit(tmp_path):
    straight = evrard_sphere(n_side=10)
    straight.advance_to(0.2)
    first = evrard_sphere(n_side=10)
    first.advance_to(0.1)
    resumed = Simulation.load_checkpoint(first.save_checkpoint(tmp_path / "ck.h5"))
    resumed.advance_to(0.2)
    for name in PER_PARTICLE:
        assert np.array_equal(getattr(resumed, name), getattr(straight, name)), name


def test_self_gravity_needs_an_open_box():
    x = np.random.default_rng(0).uniform(0.0, 1.0, (200, 3))
    params = SPHParameters(gravitational_constant=1.0)
    with pytest.raises(ValueError, match="open on every axis"):
        Simulation(x, np.zeros_like(x), 1.0, params, cs=1.0,
                   box=Box(("periodic",) * 3, (0.0,) * 3, (1.0,) * 3))


@pytest.mark.parametrize("options, words", [({"gravitational_constant": 0.0}, "must be > 0"),
                                            ({"gravity_theta": 1.6}, "gravity_theta")])
def test_bad_gravity_parameters(options, words):
    with pytest.raises(ValueError, match=words):
        SPHParameters(**options)
