"""Physical constants and unit conversions, in one place.

Galactic runs (thesis Chapters 4-6) use kpc, km/s and Msun; times are quoted in Myr. The engine's
own time unit for those runs is kpc / (km/s) = `KPC_PER_KMS_IN_MYR` Myr (about 977.8 Myr).

Sources
-------
- G: CODATA 2018, 6.67430e-11 m^3 kg^-1 s^-2.
- Msun: IAU 2015 Resolution B3 nominal solar mass parameter GM_sun = 1.3271244e20 m^3 s^-2,
  divided by G.
- pc: IAU 2012 Resolution B2 (au = 149 597 870 700 m) and IAU 2015 Resolution B2
  (pc = 648000/pi au).
- yr: the Julian year, 365.25 d of 86400 s (IAU).
- m_H: the mass of the 1H atom, 1.00782503223 u (AME 2020), u = 1.66053906660e-27 kg
  (CODATA 2018).
- k_B: 1.380649e-23 J/K, exact in the 2019 SI.

Mean molecular weight
---------------------
`MU_GAS` = 1 is what galsph uses to turn a temperature into an isothermal sound speed
c_s = sqrt(k_B T / (mu m_H)) (see `sound_speed`). The thesis gives one number to check it by:
"for the 10^4 K case, the sound speed is ~10 km/s" (Section 4.8.1); mu = 1 gives 9.1 km/s,
neutral atomic gas with helium (mu = 14/11 = `MU_ATOMIC`, 10 He atoms per 100 H) would give
8.1 km/s. `MU_ATOMIC` is also the mean mass per H atom that Cox & Gomez (2002) use to turn their
arm density of "1 atom cm^-3" into a mass density.
"""
import math

import numpy as np

G_SI = 6.67430e-11  # m^3 kg^-1 s^-2
GM_SUN_SI = 1.3271244e20  # m^3 s^-2
MSUN_KG = GM_SUN_SI / G_SI  # 1.98841e30 kg
AU_M = 149_597_870_700.0
PC_M = 648_000.0 / math.pi * AU_M  # 3.0856776e16 m
KPC_M = 1e3 * PC_M
KPC_CM = 100.0 * KPC_M
PC_CM = 100.0 * PC_M
YR_S = 365.25 * 86400.0
MYR_S = 1e6 * YR_S
ATOMIC_MASS_UNIT_KG = 1.66053906660e-27
M_H_KG = 1.00782503223 * ATOMIC_MASS_UNIT_KG  # 1.6735328e-27 kg
M_H_G = 1e3 * M_H_KG
K_B_SI = 1.380649e-23  # J/K
K_B_CGS = 1e7 * K_B_SI  # erg/K

MU_ATOMIC = 14.0 / 11.0
MU_GAS = 1.0

# Gravitational constant in kpc (km/s)^2 / Msun (about 4.30092e-6).
G = G_SI * MSUN_KG / KPC_M / 1e6
# One kpc / (km/s) in Myr (about 977.79): the engine's time unit for galactic runs.
KPC_PER_KMS_IN_MYR = KPC_M / 1e3 / MYR_S
# Distance in kpc covered in one Myr at 1 km/s (about 1.0227e-3); also 1 km/s/kpc in rad/Myr.
KMS_MYR_IN_KPC = 1.0 / KPC_PER_KMS_IN_MYR
# One Msun / pc^3 in g / cm^3 (about 6.770e-23).
MSUN_PC3_IN_G_CM3 = MSUN_KG * 1e3 / PC_CM ** 3
# One Msun / kpc^3 in Msun / pc^3.
MSUN_KPC3_IN_MSUN_PC3 = 1e-9


def myr_to_code_time(t_myr):
    """Time in Myr -> engine time units of kpc / (km/s)."""
    return np.asarray(t_myr) / KPC_PER_KMS_IN_MYR


def code_time_to_myr(t_code):
    """Engine time in kpc / (km/s) -> Myr."""
    return np.asarray(t_code) * KPC_PER_KMS_IN_MYR


def rad_per_yr_to_kms_per_kpc(omega):
    """Angular velocity in rad/yr (as thesis Section 4.3 quotes Omega_p) -> km/s/kpc."""
    return np.asarray(omega) * 1e6 / KMS_MYR_IN_KPC


def msun_pc3_to_g_cm3(rho):
    """Density in Msun pc^-3 -> g cm^-3."""
    return np.asarray(rho) * MSUN_PC3_IN_G_CM3


def g_cm3_to_msun_pc3(rho):
    """Density in g cm^-3 -> Msun pc^-3."""
    return np.asarray(rho) / MSUN_PC3_IN_G_CM3


def number_density_to_msun_pc3(n_cm3, mu=MU_ATOMIC):
    """Number density of H atoms in cm^-3, each carrying mu m_H of gas, -> Msun pc^-3."""
    return np.asarray(n_cm3) * mu * M_H_G / MSUN_PC3_IN_G_CM3


def sound_speed(temperature, mu=MU_GAS):
    """Isothermal sound speed sqrt(k_B T / (mu m_H)) in km/s for a temperature in K.

    `mu` is the mean molecular weight, `MU_GAS` = 1 by default (see the module docstring).
    """
    temperature = np.asarray(temperature, dtype=np.float64)
    if np.any(~(temperature >= 0.0)):
        raise ValueError("temperatures must be >= 0 K")
    if not mu > 0:
        raise ValueError(f"mu={mu!r}: the mean molecular weight must be > 0")
    return np.sqrt(K_B_SI * temperature / (mu * M_H_KG)) / 1e3
