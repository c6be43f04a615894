"""Equations of state: isothermal with a per-particle sound speed, or adiabatic (gamma law).

    isothermal  P = c_s^2 rho            (c_s per particle, so a two-phase medium keeps its phases)
    adiabatic   P = (gamma - 1) rho u,   c = sqrt(gamma (gamma - 1) u)

The force loop needs P/rho^2 and c of every particle; `eos_pass` fills both.  With the pressure
switch of thesis Section 3.2.2 a particle feels and exerts pressure only while div v <= 0.  A
constant external pressure P_ext (the "constant pressure boundaries" of Section 3.2.1) enters as
P - P_ext in the pair terms: a uniform background exerts no force inside the gas, and a free
surface is held by P_ext, so an isothermal clump of density P_ext/c_s^2 is in equilibrium.
"""
import math

from numba import njit, prange


@njit(cache=True, error_model="numpy", parallel=True)
def eos_pass(rho, u, cs, divv, adiabatic, gamma, pressure_switch, p_ext, c, p_over_rho2):
    """Sound speed and (P - P_ext)/rho^2 of every particle."""
    for i in prange(rho.shape[0]):
        if adiabatic:
            c[i] = math.sqrt(gamma * (gamma - 1.0) * u[i]) if u[i] > 0.0 else 0.0
            p_over_rho2[i] = ((gamma - 1.0) * u[i] * rho[i] - p_ext) / (rho[i] * rho[i])
        else:
            c[i] = cs[i]
            p_over_rho2[i] = (cs[i] * cs[i] * rho[i] - p_ext) / (rho[i] * rho[i])
        if pressure_switch and divv[i] > 0.0:
            p_over_rho2[i] = 0.0
