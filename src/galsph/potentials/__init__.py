"""External potentials: the galactic disk, halo and spiral of thesis Section 4.3, the sinusoidal
potential of eq 3.1 and the live stellar disk of Section 7.2, all implementing `Potential`
(base.py).

`GalacticPotential()` has the thesis defaults; `pot.phi(x, y, z, t)` is in (km/s)^2 and
`pot.acceleration(x, y, z, t)` in (km/s)^2/kpc for x, y, z in kpc and t in Myr.
"""
from .base import NO_POTENTIAL, Potential, potential_from
from .galactic import (NAMED_POTENTIALS, CoxGomezSpiral, GalacticPotential, Halo, LogarithmicDisk,
                       named_potential, potential_name)
from .live import LiveStellarDisk
from .sinusoid import SinusoidalPotential

__all__ = ["NAMED_POTENTIALS", "NO_POTENTIAL", "CoxGomezSpiral", "GalacticPotential", "Halo",
           "LiveStellarDisk", "LogarithmicDisk", "Potential", "SinusoidalPotential", "named_potential",
           "potential_from", "potential_name"]
