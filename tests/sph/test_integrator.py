"""Time integration: convergence order, conservation, block timesteps, checkpoints, guards."""
import numpy as np
import pytest

from particles import clumpy, lattice, periodic_box
from galsph.errors import SimulationError
from galsph.experiments.shocktube import setup_shocktube
from galsph.sph import Box, Simulation, SPHParameters
from galsph.sph.integrator import PER_PARTICLE


def wavy_box(integrator="rk2", eos="adiabatic", **params):
    """512 particles in a periodic box with a smooth shearing velocity field."""
    x = lattice(8, jitter=0.05)
    v = np.zeros_like(x)
    v[:, 0] = 0.5 * np.sin(2 * np.pi * x[:, 1])
    v[:, 1] = 0.3 * np.sin(2 * np.pi * x[:, 2])
    kw = {"u": 1.0} if eos == "adiabatic" else {"cs": 1.0}
    p = SPHParameters(eos=eos, integrator=integrator, dt_max=0.05, **params)
    return Simulation(x, v, np.full(512, 1 / 512), p, box=periodic_box(), **kw)


def final_velocities(sim, t):
    sim.advance_to(t)
    return sim.v[sim.sorted_by_id()]


@pytest.mark.parametrize("integrator", ["rk2", "leapfrog"])
@pytest.mark.parametrize("scheme", ["sph", "asph"])
def test_second_order_convergence(integrator, scheme):
    """Halving the Courant factor (global steps) cuts the error at t = 0.4 by ~4."""
    kw = dict(scheme=scheme, timestepping="global", h_tolerance=1e-10)
    ref = final_velocities(wavy_box(integrator, courant=0.3 / 16, **kw), 0.4)
    errors = [np.abs(final_velocities(wavy_box(integrator, courant=c, **kw), 0.4) - ref).max()
              for c in (0.3, 0.15)]
    assert 3.3 < errors[0] / errors[1] < 4.8


@pytest.mark.parametrize("integrator", ["rk2", "leapfrog"])
def test_adiabatic_energy_conserved(integrator):
    """Total energy with viscous heating: |dE/E| < 2e-5 over t = 0.4 (~0.4 sound crossings) at
    the default Courant factor 0.3 (measured: 5e-6 rk2, 9e-6 leapfrog)."""
    sim = wavy_box(integrator, scheme="asph", alpha_init=1.0)
    sim.advance_to(0.0)
    e0 = sim.total_energy()
    sim.advance_to(0.4)
    assert abs(sim.total_energy() / e0 - 1) < 2e-5
    assert sim.u.mean() > 1.0  # viscosity heated the gas


@pytest.mark.parametrize("integrator", ["rk2", "leapfrog"])
def test_momentum_conserved_to_round_off(integrator, rng):
    """Global timesteps, no external force: sum m v is constant to round-off."""
    x = clumpy(1000)
    v = rng.normal(size=x.shape)
    p = SPHParameters(integrator=integrator, timestepping="global", scheme="axsph", dt_max=0.01)
    sim = Simulation(x, v, np.full(1000, 1e-3), p, box=periodic_box(), cs=1.0)
    p0 = sim.total_momentum()
    sim.advance_to(0.02)
    assert sim.n_evaluations > 10
    scale = np.sum(sim.mass * np.linalg.norm(sim.v, axis=1))
    assert np.all(np.abs(sim.total_momentum() - p0) < 1e-13 * scale)


def test_external_force_changes_momentum_by_impulse():
    """A pluggable constant field g: sum m v grows by M g t to round-off."""
    class Uniform:
        def acceleration(self, x, y, z, t):
            return np.full_like(x, 0.5), np.zeros_like(x), np.full_like(x, -1.0)

    sim = wavy_box("leapfrog", eos="isothermal", timestepping="global")
    sim.external = Uniform()
    p0 = sim.total_momentum()
    sim.advance_to(0.1)
    assert np.allclose(sim.total_momentum() - p0, [0.05, 0.0, -0.1], rtol=1e-12, atol=1e-14)


@pytest.mark.parametrize("kind", ["periodic", "reflective"])
def test_uniform_state_preserved(kind):
    x = lattice(10)
    sim = Simulation(x, np.zeros_like(x), np.full(1000, 1e-3), SPHParameters(dt_max=0.1),
                     box=Box((kind,) * 3, (0, 0, 0), (1, 1, 1)), cs=1.0)
    sim.advance_to(1.0)
    order = sim.sorted_by_id()
    assert np.abs(sim.v).max() < 1e-6
    assert np.abs(sim.x[order] - x).max() < 1e-7
    assert np.allclose(sim.rho, sim.rho.mean(), rtol=1e-6)


def small_shock(**options):
    sim, _ = setup_shocktube("asph", "unaligned", "isothermal", 5.0, 4, 0.2, **options)
    return sim


def test_block_timesteps_nest_and_spread():
    sim = small_shock()
    sim.advance_to(0.1)
    assert np.count_nonzero(sim.bin_histogram()) >= 3  # the shock needs several levels
    length = sim.ticks_per_dtmax >> sim.bin
    assert np.all(sim.tb % length == 0)  # every step starts on a multiple of its length


def test_individual_and_global_timesteps_agree():
    """Same shock with block and global steps: the density profiles agree to a few percent."""
    profiles = []
    for mode in ("individual", "global"):
        sim = small_shock(timestepping=mode)
        sim.advance_to(0.2)
        bins = np.linspace(-1.5, 1.5, 13)
        which = np.digitize(sim.x[:, 0], bins)
        profiles.append([sim.rho[which == k].mean() for k in range(1, len(bins))])
    assert np.allclose(profiles[0], profiles[1], rtol=0.03)


@pytest.mark.parametrize("integrator", ["rk2", "leapfrog"])
def test_checkpoint_resume_equals_uninterrupted(integrator, tmp_path):
    straight = small_shock(integrator=integrator)
    straight.advance_to(0.2)
    first = small_shock(integrator=integrator)
    first.advance_to(0.1)
    path = first.save_checkpoint(tmp_path / "ck.h5")
    resumed = Simulation.load_checkpoint(path)
    resumed.advance_to(0.2)
    assert resumed.n_evaluations == straight.n_evaluations
    for name in PER_PARTICLE:
        assert np.array_equal(getattr(resumed, name), getattr(straight, name)), name


def test_guard_non_finite_names_time_and_particle():
    class Broken:
        def acceleration(self, x, y, z, t):
            ax = np.zeros_like(x)
            if t > 0.05:
                ax[0] = np.nan
            return ax, np.zeros_like(x), np.zeros_like(x)

    sim = wavy_box("leapfrog", eos="isothermal", timestepping="global")
    sim.external = Broken()
    with pytest.raises(SimulationError,
                       match=r"t = 0\.0\d+: particle \d+: non-finite acceleration"):
        sim.advance_to(0.2)


def test_guard_timestep_floor():
    sim = small_shock(max_bin=3)
    with pytest.raises(SimulationError, match="timestep below the floor"):
        sim.advance_to(0.2)


def test_guard_collapsing_h():
    sim = small_shock(h_min=0.29)  # h starts at 0.3 and falls in the shock
    with pytest.raises(SimulationError, match="collapsed below the floor h_min"):
        sim.advance_to(0.2)


@pytest.mark.parametrize("scheme", ["asph", "axsph"])
def test_results_independent_of_thread_count(scheme):
    """Clumpy gas on block steps, with variable viscosity (and XSPH): 1 and 2 threads give
    every per-particle array bit for bit (each particle's sums are taken by one thread in a
    fixed order, whatever the thread count)."""
    import numba

    if numba.config.NUMBA_NUM_THREADS < 2:
        pytest.skip("needs a numba pool of at least 2 threads")
    rng = np.random.default_rng(7)
    x = clumpy(3000)
    v = rng.normal(scale=0.3, size=x.shape)
    runs = []
    before = numba.get_num_threads()
    try:
        for threads in (1, 2):
            numba.set_num_threads(threads)
            sim = Simulation(x, v, np.full(x.shape[0], 1.0 / x.shape[0]),
                             SPHParameters(scheme=scheme, integrator="leapfrog", dt_max=0.02),
                             box=periodic_box(), cs=1.0)
            sim.advance_to(0.04)
            runs.append(sim)
    finally:
        numba.set_num_threads(before)
    assert runs[0].n_evaluations == runs[1].n_evaluations > 2
    assert np.unique(runs[0].bin).size > 1  # block steps in use
    for name in PER_PARTICLE:
        assert np.array_equal(getattr(runs[0], name), getattr(runs[1], name)), name
