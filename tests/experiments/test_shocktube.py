"""The colliding-flow test of thesis Section 2.3 through its stage function."""
import numpy as np
import pytest

from galsph.errors import InputError
from galsph.experiments.shocktube import (MIN_NEIGHBOURS, isothermal_shock_speed,
                                         run_shocktube, run_shocktube_history)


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


def test_variable_alpha_stays_below_the_compression_bound_only_with_wake_up():
    """aSPH at Mach 40 (v0 = 20, offset lattice, to 4/v0). Under compression alone
    -div v = d ln rho / dt, so eq 2.12 without its decay lets alpha reach at most
    alpha* + ln(rho1/rho0) = 0.1 + ln(402) = 6.1 (eq 2.19). Without the block-step wake-up a
    particle asleep in a long step meets the shock and integrates its source over the whole
    step: alpha 10.4, the old Fig 2.5 failure. With it the peak is global stepping's, 3.3."""
    v0 = 20.0
    bound = 0.1 + 2.0 * np.log(v0 + isothermal_shock_speed(v0))
    peaks = {}
    for wake_up in (True, False):
        _, hist = run_shocktube_history("asph", "offset", "isothermal", v0, 4, 4.0 / v0,
                                        samples=20, half_length="auto", wake_up=wake_up)
        peaks[wake_up] = hist.alpha_max.values.max()
    assert bound == pytest.approx(6.1, abs=0.05)
    assert 2.0 < peaks[True] < bound < peaks[False]


def test_axsph_at_mach_40_completes_with_the_wake_up():
    """Table 2.1, aXSPH, v0 = 20: before the wake-up a particle asleep on a long step crossed
    the opposing stream's front, and eq 2.9 extrapolated its h from div v = +256 past the
    periodic box's limit (the h guard at t = 0.188). With it the run completes and no h grows
    above its start (benchmarks/2026-12-21-ch2-failures/h_guard)."""
    snap, hist = run_shocktube_history("axsph", "offset", "isothermal", 20.0, 4, 0.2,
                                       samples=4, half_length="auto", on_guard="record")
    assert hist.attrs["status"] == "completed"
    free = snap.boundary.values == 0  # (the held outer layers lack neighbours beyond them)
    assert snap.h.values[free].max() <= 1.2 / 4 * 1.001


def test_neighbour_floor_stops_the_xsph_column_runaway():
    """Fig 2.9's failure at 4 particles per unit length: XSPH, Mach 20, t = 0.25. The 100-fold
    compression is in x only; XSPH keeps the particles in x-columns, eq 2.7 shrinks h inside
    a column (8 neighbours) and the 3D sum over a line runs away to 25 times eq 2.19's density.
    Holding 30 neighbours (the tubes' default) keeps h across the columns: the plateau comes
    back to the analytic value within the smoothing of an unresolved layer."""
    from galsph.analysis.shocks import shock_state

    state = shock_state("isothermal", 10.0)
    plateau = {}
    for floor in (0, 30):  # 30: the tubes' default
        ds = run_shocktube("xsph", "unaligned", "isothermal", 10.0, 4, 0.25, half_length="auto",
                           **({"min_neighbours": 0} if floor == 0 else {}))
        inside = (np.abs(ds.x.values) < 0.5 * state["v_shock"] * 0.25) & (ds.boundary == 0)
        plateau[floor] = ds.rho.values[inside].mean() / state["rho1"]
        if floor:
            assert ds.attrs["neighbours_min"] >= floor
    assert plateau[0] > 5.0
    assert 0.3 < plateau[30] < 2.0
    assert ds.attrs["sph_min_neighbours"] == MIN_NEIGHBOURS == 30  # the tubes' default


@pytest.mark.parametrize("lattice", ["offset", "unaligned"])
def test_narrow_box_repeats_the_thesis_box(lattice):
    """The lattices of Fig 2.1 repeat with period d in y and z, so |y|, |z| < 1/2 (a quarter of
    the particles) holds the same tube as the thesis's |y|, |z| < 1: aSPH at Mach 10,
    resolution 8, the mean x, vx and alpha of every x-layer agree to 1e-6, and the density to
    the h iteration's h_tolerance^2 = 1e-6 (the two boxes sum in different orders)."""
    runs = {w: run_shocktube("asph", lattice, "isothermal", 5.0, 8, 0.06, half_width=w)
            for w in (1.0, 0.5)}
    assert runs[0.5].sizes["particle"] * 4 == runs[1.0].sizes["particle"]
    assert runs[0.5].attrs["half_width"] == 0.5

    def by_layer(ds, name):
        return ds[name].groupby(ds.layer).mean().values

    for name in ("x", "vx", "alpha", "rho"):
        assert np.allclose(by_layer(runs[0.5], name), by_layer(runs[1.0], name),
                           rtol=1e-6 if name != "rho" else 2e-6, atol=1e-9)
    assert runs[1.0].alpha.values.max() > 0.2  # the shock has switched alpha on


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
    (dict(half_width=0.3), "whole number"),  # 2.4 spacings of 1/4
    (dict(half_width=0.5), "too narrow"),    # at resolution 4, 2 SLACK h = 0.66 > 0.5
])
def test_bad_input_is_refused_before_running(bad, match):
    args = dict(scheme="sph", lattice="cubic", eos="isothermal", v0=1.0, resolution=4, t_end=0.1)
    args.update(bad)
    with pytest.raises(InputError, match=match):
        run_shocktube(**args)
