"""The colliding-flow test of thesis Section 2.3 through its stage function."""
import numpy as np
import pytest

from galsph.errors import InputError
from galsph.experiments.shocktube import isothermal_shock_speed, run_shocktube


@pytest.mark.parametrize("signal_speed", ["monaghan1989", "phantom"])
def test_isothermal_plateau_matches_jump_conditions(signal_speed):
    """v0 = 1 c_s (Mach 2), unaligned lattice: the shocked gas has rho1/rho0 = 1 + v0/v with
    v = (-v0 + sqrt(v0^2 + 4))/2 (eqs 2.19-2.20), i.e. 2.618, and is at rest; with either
    signal speed of the Courant condition (phantom's takes 46% fewer updates, and its plateau
    density is 0.1% from monaghan1989's)."""
    ds = run_shocktube("sph", "unaligned", "isothermal", 1.0, 6, 1.0, signal_speed=signal_speed)
    v = isothermal_shock_speed(1.0)
    plateau = np.abs(ds.x.values) < 0.5 * v * 1.0
    rho1 = ds.rho.values[plateau].mean()
    assert rho1 == pytest.approx(1.0 + 1.0 / v, rel=0.05)
    assert np.abs(ds.vx.values[plateau]).mean() < 0.05
    upstream = (ds.x.values < -1.5) & (ds.boundary.values == 0)
    assert ds.rho.values[upstream].mean() == pytest.approx(1.0, rel=0.01)
    assert ds.vx.values[upstream].mean() == pytest.approx(1.0, rel=0.01)


def test_snapshot_schema():
    ds = run_shocktube("axsph", "offset", "adiabatic", 2.0, 4, 0.1)
    for name in ("x", "y", "z", "vx", "vy", "vz", "mass", "rho", "h", "alpha", "u", "layer",
                 "stream", "boundary"):
        assert name in ds and ds[name].dims == ("particle",)
        assert "units" in ds[name].attrs and "long_name" in ds[name].attrs
    assert np.array_equal(ds.particle.values, np.arange(ds.sizes["particle"]))
    assert ds.attrs["time"] == pytest.approx(0.1) and ds.attrs["time_units"] == "1"
    assert ds.attrs["scheme"] == "axsph" and ds.attrs["mach"] == 4.0
    assert "sph_epsilon" in ds.attrs and "config" in ds.attrs and "git_commit" in ds.attrs
    assert np.all(ds.u.values > 0) and ds.alpha.values.max() > 0.1  # the switch switched on
    # the held boundary layers kept their inflow speed (sqrt(gamma) c_s units)
    held = ds.boundary.values == 1
    assert np.allclose(np.abs(ds.vx.values[held]), 2.0 * np.sqrt(5.0 / 3.0))


@pytest.mark.parametrize("bad,match", [
    (dict(scheme="gsph"), "unknown scheme"),
    (dict(lattice="hexagonal"), "lattice"),
    (dict(v0=-1.0), "v0"),
    (dict(resolution=1), "resolution"),
    (dict(epsilon=2.0), "epsilon"),
    (dict(alpha_ini=1.0), "alpha_ini"),
])
def test_bad_input_is_refused_before_running(bad, match):
    args = dict(scheme="sph", lattice="cubic", eos="isothermal", v0=1.0, resolution=4, t_end=0.1)
    args.update(bad)
    with pytest.raises(InputError, match=match):
        run_shocktube(**args)
