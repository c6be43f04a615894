"""The 3D Sedov-Taylor blast under block timesteps: the wake-up limiter (issue 20)."""
import functools

import numpy as np
import pytest

from galsph.experiments.sedov import (XI0, sedov_profile, sedov_radius, sedov_simulation,
                                      shock_radius)

T_END = 0.03


@functools.lru_cache(maxsize=None)
def _blast(**options):
    """18^3 particles to t = 0.03: (relative energy error, shock radius / Sedov's, run)."""
    sim = sedov_simulation(18, **options)
    sim.advance_to(0.0)
    e0 = sim.total_energy()
    sim.advance_to(T_END)
    return sim.total_energy() / e0 - 1.0, shock_radius(sim) / sedov_radius(T_END), sim


@pytest.mark.parametrize("gamma,xi0", [(5.0 / 3.0, XI0), (1.4, 1.0328)])
def test_self_similar_solution(gamma, xi0):
    """The integrated similarity equations give Sedov's constant (Kamm & Timmes 2007: 1.1517
    for gamma = 5/3, 1.0328 for 7/5), the strong-shock jump at lambda = 1 and an evacuated
    centre."""
    sol = sedov_profile(gamma)
    assert sol["xi0"] == pytest.approx(xi0, abs=2e-4)
    assert sol["rho"][-1] == pytest.approx((gamma + 1) / (gamma - 1), rel=1e-9)
    assert sol["u"][-1] == pytest.approx(0.8 / (gamma + 1), rel=1e-9)
    assert sol["p"][-1] == pytest.approx(0.32 / (gamma + 1), rel=1e-9)
    assert sol["rho"][0] < 1e-6 and np.all(np.diff(sol["rho"]) > 0)


@pytest.mark.parametrize("integrator", ["leapfrog", "rk2"])
def test_woken_blast_conserves_energy(integrator):
    """With the wake-up limiter and neighbouring steps at most a factor 2 apart the blast keeps
    its energy to 5e-4 (measured 1.0e-4 leapfrog, 1.2e-4 RK2; one global step 2.5e-4 and
    3.5e-4); without the wake-up, gas sleeping on long steps as the shock reaches it loses
    ~1e-2 (8.1e-2, -4.9e-3).  The shock lies where the global-step run puts it, 4.4% inside
    Sedov's radius at this resolution (2h = 0.13 against R = 0.28)."""
    woken, r_woken, sim = _blast(integrator=integrator, limiter_levels=1)
    asleep, _, _ = _blast(integrator=integrator, limiter_levels=1, wake_up=False)
    assert sim.n_woken > 0 and np.unique(sim.bin).size > 2
    assert abs(woken) < 5e-4
    assert abs(asleep) > 4e-3
    assert r_woken == pytest.approx(1.0, abs=0.07)


def test_default_limiter_on_the_blast():
    """The default limiter (neighbouring steps up to a factor 4 apart) with the wake-up: 7e-4
    (measured 6.8e-4, 72,700 updates against 153,000 for the factor 2 and 455,000 for one
    global step); without the wake-up, 8e-2."""
    woken, _, _ = _blast()
    asleep, _, _ = _blast(wake_up=False)
    assert abs(woken) < 1e-3
    assert abs(asleep) > 2e-2


def test_blast_resumes_bit_for_bit(tmp_path):
    """A blast checkpointed at t = 0.01, while steps are being cut short, and continued ends
    with every per-particle array equal to an uninterrupted run's."""
    from galsph.sph import Simulation
    from galsph.sph.integrator import PER_PARTICLE

    straight = sedov_simulation(12)
    straight.advance_to(0.02)
    first = sedov_simulation(12)
    first.advance_to(0.01)
    woken_before = first.n_woken
    path = first.save_checkpoint(tmp_path / "blast.h5")
    resumed = Simulation.load_checkpoint(path)
    resumed.advance_to(0.02)
    assert 0 < woken_before < straight.n_woken == resumed.n_woken
    for name in PER_PARTICLE:
        assert np.array_equal(getattr(resumed, name), getattr(straight, name)), name
