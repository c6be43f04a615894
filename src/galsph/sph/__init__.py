"""The SPH engine of thesis Chapter 2 (numba, parallel over particles).

`Box` and `Simulation` are loaded on first use, so that the parameters (`SPHParameters`) can be
read, e.g. by the command line's options, without compiling or loading the engine."""
from .parameters import SCHEMES, SPHParameters

__all__ = ["Box", "Simulation", "SPHParameters", "SCHEMES"]


def __getattr__(name):
    if name == "Box":
        from .boundaries import Box

        return Box
    if name == "Simulation":
        from .integrator import Simulation

        return Simulation
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
