"""Self-gravity (issue 17): softened direct summation and a Barnes-Hut tree.

pos (N, 3) in kpc, mass (N,) in Msun, soft (N,) in kpc (M4-kernel softening, `softening`), results
in (km/s)^2/kpc (acceleration) and (km/s)^2 (potential), G from `galsph.units`.
"""
from .direct import direct_acceleration, direct_gravity
from .tree import GravityTree, tree_acceleration, tree_gravity

__all__ = ["GravityTree", "direct_acceleration", "direct_gravity", "tree_acceleration",
           "tree_gravity"]
