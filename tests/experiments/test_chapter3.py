"""Chapter 3 stage functions: scenes, settled clumps in pressure equilibrium, shocked gas."""
import numba
import numpy as np
import pytest
import xarray as xr

from galsph.errors import InputError
from galsph.experiments.chapter3 import (OBLIQUE, SOUND_SPEED, TABLE_3_1, initial_particles,
                                         scene_potential, scene_spec, settle, shocked_gas)
from galsph.ics.clumps import sphere_lattice
from galsph.potentials import SinusoidalPotential
from galsph.sph import Box, Simulation, SPHParameters


def test_scenes_follow_the_thesis():
    st = scene_spec("st-m20-clumps0.2")
    assert st["v0"] == pytest.approx(20 * SOUND_SPEED) and (st["alpha"], st["beta"]) == (2, 4)
    assert st["lo"] == (-2.0, -1.0, -1.0) and not st["pressure_switch"]
    sp = scene_spec("sp-fractal2.7")
    assert sp["v0"] == pytest.approx(15.0) and (sp["alpha"], sp["beta"]) == (1, 2)
    assert sp["lo"] == (-1.5,) * 3 and sp["pressure_switch"] and sp["t_measure"] == 0.3
    assert sp["t_thesis"] == 0.25 and 0.25 in sp["times"]
    ob = scene_spec("sp-oblique30-clumps0.1")
    assert ob["theta"] == 30.0 and ob["kinds"] == ("open", "open", "periodic")
    assert len(TABLE_3_1) == 12 and len(OBLIQUE) == 2
    with pytest.raises(InputError, match="scene"):
        scene_spec("sp-bubbles")


def test_clumpy_initial_conditions_match_table_3_1():
    """The clump count is calibrated on F at 2e5 particles; at fewer particles F is lower."""
    spec = scene_spec("sp-clumps0.2")
    x, mass, level, info = initial_particles(spec, 3000, seed=1)
    assert info["n_clumps"] > 10 and np.all(level == 0)
    assert abs(x.shape[0] - 3000) < 300


def _clump(n, p_ext):
    params = SPHParameters(alpha=1.0, beta=2.0, external_pressure=p_ext, dt_max=0.05)
    spacing = (4 / 3 * np.pi * 0.1 ** 3 / n) ** (1 / 3)
    x = sphere_lattice(0.1, spacing, np.random.default_rng(1))
    return x, spacing ** 3, params


def _radius_density(sim):
    r = np.sqrt((sim.x ** 2).sum(axis=1))
    inner = r < 0.05
    return np.sqrt((r ** 2).mean()), sim.rho[inner].mean()


@pytest.fixture
def one_thread():
    """Small runs are quicker on one thread (and immune to a busy machine)."""
    before = numba.get_num_threads()
    numba.set_num_threads(1)
    yield
    numba.set_num_threads(before)


@pytest.mark.parametrize("p_ext", [SOUND_SPEED ** 2, 0.0])
def test_settled_clump_stays_in_pressure_equilibrium(p_ext, one_thread):
    """A clump of density 1 settled under P_ext = c_s^2 keeps its size and density over a
    sound crossing (drift < 3%); without the external pressure the same clump expands."""
    x, m, params = _clump(600, SOUND_SPEED ** 2)
    x, h, _ = settle(x, m, params, Box.open(), crossings=2.0, segments=8, length=0.1)
    run = SPHParameters.from_dict({**params.as_dict(), "external_pressure": p_ext})
    sim = Simulation(x, np.zeros_like(x), m, run, h=h, cs=SOUND_SPEED)
    sim.advance_to(0.0)
    r0, rho0 = _radius_density(sim)
    sim.advance_to(0.35)  # ~ one sound crossing of the radius
    r1, rho1 = _radius_density(sim)
    if p_ext > 0:
        assert abs(r1 / r0 - 1) < 0.03 and abs(rho1 / rho0 - 1) < 0.03
        assert rho0 == pytest.approx(1.0, rel=0.1)
    else:
        assert r1 / r0 > 1.1


def _snapshot(v, x, rho, v0):
    n = len(v)
    ds = xr.Dataset({"x": ("particle", x), "y": ("particle", np.zeros(n)),
                     "z": ("particle", np.zeros(n)), "vx": ("particle", v),
                     "vy": ("particle", np.zeros(n)), "vz": ("particle", np.zeros(n)),
                     "rho": ("particle", rho)}, coords={"particle": np.arange(n)})
    ds.attrs["v0"] = v0
    return ds


def test_shocked_gas_is_gas_whose_energy_changed():
    """Shock tube (no potential): two particles kept +-v0, two were stopped in the shock, one
    was sped up by it."""
    v0 = 3.0
    initial = _snapshot(np.array([v0, -v0, v0, -v0, v0]), np.zeros(5), np.ones(5), v0)
    now = _snapshot(np.array([v0, -v0, 0.1, -0.2, 1.4 * v0]), np.zeros(5),
                    np.array([1.5, 1.0, 80.0, 60.0, 1.2]), v0)
    shocked, thr = shocked_gas(initial, now)
    assert shocked.tolist() == [False, False, True, True, True] and np.isnan(thr)
    dense, thr = shocked_gas(initial, now, "density")
    assert thr == 1.5 and dense.tolist() == [False, False, True, True, False]
    # the denser half of the shocked gas: at least its median density, 60
    half, thr = shocked_gas(initial, now, "dense")
    assert thr == 60.0 and half.tolist() == [False, False, True, True, False]
    none, thr = shocked_gas(initial, initial, "dense")
    assert not none.any() and np.isnan(thr)
    with pytest.raises(InputError, match="selection"):
        shocked_gas(initial, now, "velocity")


def test_a_scene_snapshot_names_its_potential():
    """The potential of a Chapter 3 snapshot from its attributes: the class and parameters it
    records, sinusoidal for a snapshot from before the class was recorded, none for a tube."""
    oblique = SinusoidalPotential(amplitude=50.0, theta=30.0)
    params = {f"potential_{k}": v for k, v in oblique.parameters().items()}
    for attrs in ({"potential_class": "SinusoidalPotential", **params}, params):
        assert scene_potential(attrs).parameters() == oblique.parameters()
    assert scene_potential({"potential_class": "none"}) is None
    assert scene_potential({}) is None
