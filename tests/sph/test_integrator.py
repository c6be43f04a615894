"""Time integration: convergence order, conservation, block timesteps, checkpoints, guards."""
import functools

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
    assert runs[0].n_woken == runs[1].n_woken > 0  # and the wake-up limiter
    for name in PER_PARTICLE:
        assert np.array_equal(getattr(runs[0], name), getattr(runs[1], name)), name


class _LogarithmicField:
    """phi = 1/2 ln(R^2 + 0.1^2) + 1/2 (z/0.5)^2 (code units): flat rotation curve, v_c ~ 1."""

    def acceleration(self, x, y, z, t):
        f = -1.0 / (x * x + y * y + 0.01)
        return f * x, f * y, -4.0 * z

    def phi(self, x, y, z):
        return 0.5 * np.log(x * x + y * y + 0.01) + 2.0 * z * z


def _lz(mass, x, v):
    return float(np.sum(mass * (x[:, 0] * v[:, 1] - x[:, 1] * v[:, 0])))


@functools.lru_cache(maxsize=None)
def _cold_ring(force_criterion, t_end):
    """A cold gas annulus (0.8 < R < 1.2, Mach ~30) on circular orbits, run to `t_end`;
    returns the run and its L_z at t = 0 (cached: the reference run serves both tests; they
    only read it)."""
    rng = np.random.default_rng(11)
    n = 2000
    r = np.sqrt(rng.uniform(0.8 ** 2, 1.2 ** 2, n))
    phi = rng.uniform(0.0, 2.0 * np.pi, n)
    x = np.stack([r * np.cos(phi), r * np.sin(phi), rng.normal(scale=0.02, size=n)], axis=1)
    vc = r / np.sqrt(r * r + 0.01)
    v = np.stack([-vc * np.sin(phi), vc * np.cos(phi), np.zeros(n)], axis=1)
    m = np.full(n, 1.0 / n)
    sim = Simulation(x, v, m, SPHParameters(integrator="leapfrog", dt_max=t_end / 16,
                                            force_criterion=force_criterion),
                     box=Box(), cs=0.03, external=_LogarithmicField())
    sim.advance_to(t_end)
    return sim, _lz(m, x, v)


@pytest.mark.parametrize("force_criterion,lz_tolerance", [("total", 1e-4), ("hydro", 3e-3)])
def test_force_criterion_on_a_cold_ring(force_criterion, lz_tolerance):
    """One orbit of a cold gas ring in a smooth axisymmetric field at 16 dt_max per orbit.
    With the field in the force criterion (total) the steps are set by the field and L_z is
    kept to 2e-5; with the SPH acceleration alone (hydro) the Courant condition sets them,
    about 40% fewer updates, and L_z drifts by ~1e-3 (pair forces between particles on
    different block steps are applied at different times); the ring itself moves by < h/20
    and its density by < 1% (measured: 2.3e-5, 1.1e-3, 39% fewer, h/60, 0.3%)."""
    sim, lz0 = _cold_ring(force_criterion, 2.0 * np.pi)
    assert abs(_lz(sim.mass, sim.x, sim.v) / lz0 - 1.0) < lz_tolerance
    if force_criterion == "total":
        return
    ref, _ = _cold_ring("total", 2.0 * np.pi)
    assert sim.particle_updates < 0.7 * ref.particle_updates
    o, o_ref = sim.sorted_by_id(), ref.sorted_by_id()
    d_r = np.hypot(sim.x[o, 0], sim.x[o, 1]) - np.hypot(ref.x[o_ref, 0], ref.x[o_ref, 1])
    assert np.median(np.abs(d_r)) < 0.05 * np.median(ref.h)
    assert np.median(sim.rho) == pytest.approx(np.median(ref.rho), rel=0.01)


def _sound_wave(alpha, n=12, t_end=1.0, **params):
    """A travelling isothermal sound wave (amplitude 1e-3 c, one wavelength across the periodic
    box, period 1) after `t_end`: v_x of the particles in id order, the exact v_x, the run."""
    amp, k = 1e-3, 2.0 * np.pi
    x0 = lattice(n)
    x = x0.copy()
    x[:, 0] = (x0[:, 0] + amp / k * np.cos(k * x0[:, 0])) % 1.0  # rho = 1 + amp sin(k x)
    v = np.zeros_like(x)
    v[:, 0] = amp * np.sin(k * x0[:, 0])
    p = SPHParameters(eos="isothermal", integrator="leapfrog", dt_max=0.05, alpha=alpha,
                      **params)
    sim = Simulation(x, v, np.full(n ** 3, 1.0 / n ** 3), p, box=periodic_box(), cs=1.0)
    sim.advance_to(t_end)
    exact = amp * np.sin(k * x0[:, 0] - k * t_end)
    return sim.v[sim.sorted_by_id(), 0] / amp, exact / amp, sim


@pytest.mark.parametrize("alpha", [1.0, 0.0])
def test_phantom_signal_speed_keeps_a_sound_wave(alpha):
    """Phantom's v_sig = c + beta max|mu| gives the alpha = 1 gas of the disks steps 2.2 times
    longer than Monaghan's c + h|div v| + 1.2 (alpha c + beta max|mu|), and the wave after one
    period differs between the two by < 1% of its amplitude, a small part of what the viscosity
    itself takes (22% at alpha = 1); at alpha = 0 the two criteria are the same.  (Measured:
    0.45% apart at 12^3 and 0.14% at 16^3, with half the updates; at alpha = 1 the phantom
    step turns unstable at C = 1, where the wave is 27% off: benchmarks/2026-12-18-signal-speed.)"""
    vm, exact, mon = _sound_wave(alpha, signal_speed="monaghan1989")
    vp, _, pha = _sound_wave(alpha, signal_speed="phantom")
    apart = np.sqrt(np.mean((vp - vm) ** 2))
    if alpha == 0.0:
        assert apart == 0.0 and pha.particle_updates == mon.particle_updates
        return
    assert pha.particle_updates < 0.55 * mon.particle_updates
    assert apart < 1e-2
    assert apart < 0.05 * np.sqrt(np.mean((vm - exact) ** 2))


def test_unknown_signal_speed_is_refused():
    with pytest.raises(ValueError, match="signal_speed='bogus'.*monaghan1989, phantom"):
        SPHParameters(signal_speed="bogus")
