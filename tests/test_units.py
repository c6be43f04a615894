"""Constants and conversions of galsph.units against values quoted in the literature."""
import math

import numpy as np
import pytest

from galsph import units


def test_constants_match_quoted_values():
    assert units.G == pytest.approx(4.3009e-6, rel=1e-4)  # kpc (km/s)^2 / Msun
    assert units.KPC_PER_KMS_IN_MYR == pytest.approx(977.79, rel=1e-5)
    assert units.KMS_MYR_IN_KPC * units.KPC_PER_KMS_IN_MYR == pytest.approx(1.0)
    assert units.MSUN_PC3_IN_G_CM3 == pytest.approx(6.77e-23, rel=2e-3)
    assert units.MSUN_KG == pytest.approx(1.989e30, rel=1e-3)
    assert units.PC_M == pytest.approx(3.0857e16, rel=1e-4)
    assert units.M_H_G == pytest.approx(1.6735e-24, rel=1e-4)


def test_conversions_round_trip_and_thesis_numbers():
    rho = np.array([1e-3, 0.5, 2.5])
    np.testing.assert_allclose(units.g_cm3_to_msun_pc3(units.msun_pc3_to_g_cm3(rho)), rho)
    t = np.array([0.0, 100.0, 300.0])
    np.testing.assert_allclose(units.code_time_to_myr(units.myr_to_code_time(t)), t)
    # Section 4.7.1: "a density of 100 cm^-3 corresponds to just less than 5 Msun pc^-3",
    # true for 100 particles of 2 m_H (molecules) per cm^3
    assert 4.9 < float(units.number_density_to_msun_pc3(100.0, mu=2.0)) < 5.0
    # Cox & Gomez: 1 atom cm^-3 of 14/11 m_H = 2.13e-24 g cm^-3
    assert float(units.msun_pc3_to_g_cm3(units.number_density_to_msun_pc3(1.0))) == \
        pytest.approx(2.13e-24, rel=2e-3)
    # 2e-8 rad/yr (Section 4.3) in km/s/kpc
    assert float(units.rad_per_yr_to_kms_per_kpc(2e-8)) == pytest.approx(19.556, rel=1e-4)


def test_sound_speed():
    # c_s = sqrt(k T / (mu m_H)): 9.08 km/s at 1e4 K for mu = 1 (thesis: "~10 km/s")
    assert float(units.sound_speed(1e4)) == pytest.approx(9.083, rel=1e-3)
    assert units.MU_GAS == 1.0
    cs = units.sound_speed(np.array([10.0, 40.0]), mu=units.MU_ATOMIC)
    assert cs[1] / cs[0] == pytest.approx(2.0)
    assert float(units.sound_speed(100.0, mu=4.0)) == pytest.approx(
        float(units.sound_speed(25.0, mu=1.0)))
    assert math.isclose(float(units.sound_speed(0.0)), 0.0)
    for bad in (-1.0, float("nan")):
        with pytest.raises(ValueError):
            units.sound_speed(bad)
    with pytest.raises(ValueError):
        units.sound_speed(100.0, mu=0.0)
