"""potentials.base: every potential implements `Potential`, and the class name and parameters a
dataset records rebuild the same potential, bit for bit."""
import numpy as np
import pytest

from galsph.potentials import (CoxGomezSpiral, GalacticPotential, Halo, LogarithmicDisk,
                               Potential, SinusoidalPotential, potential_from)

POTENTIALS = [GalacticPotential(), GalacticPotential(n_arms=2, pitch_angle=20.0, halo=False),
              GalacticPotential(spiral=False, v0=200.0), LogarithmicDisk(q=0.8), Halo(),
              CoxGomezSpiral(pattern_speed=0.03), SinusoidalPotential(),
              SinusoidalPotential(amplitude=50.0, theta=30.0)]


@pytest.mark.parametrize("pot", POTENTIALS, ids=lambda p: p.class_name)
def test_the_recorded_class_and_parameters_rebuild_the_potential(pot):
    assert isinstance(pot, Potential)
    again = potential_from(pot.class_name, pot.parameters())
    assert type(again) is type(pot) and again.parameters() == pot.parameters()
    rng = np.random.default_rng(3)
    x, y, z = rng.uniform(-12.0, 12.0, (3, 500))
    t = rng.uniform(0.0, 300.0, 500)
    assert np.array_equal(again.phi(x, y, z, t), pot.phi(x, y, z, t))
    for a, b in zip(again.acceleration(x, y, z, t), pot.acceleration(x, y, z, t)):
        assert np.array_equal(a, b)


def test_a_class_that_is_not_a_potential_or_a_parameter_it_does_not_take_is_refused():
    with pytest.raises(ValueError, match="unknown potential class 'Plummer'; known: "
                                         "CoxGomezSpiral, GalacticPotential, Halo"):
        potential_from("Plummer", {})
    with pytest.raises(ValueError, match="SinusoidalPotential: .*'n_arms'"):
        potential_from("SinusoidalPotential", {"n_arms": 2})
    with pytest.raises(ValueError, match="GalacticPotential: .*unknown parameter"):
        potential_from("GalacticPotential", {"theta": 30.0})


def test_a_potential_must_give_phi_acceleration_and_parameters():
    class Partial(Potential):
        def phi(self, x, y, z, t=0.0):
            return 0.0 * x

    with pytest.raises(TypeError, match="abstract"):
        Partial()
    with pytest.raises(ValueError, match="unknown potential class 'Partial'"):
        potential_from("Partial", {})
