"""Chapter 2 from small shock tubes: the run history, Table 2.1's ordering, the box length, the
source-term and Courant studies, and the table builders."""
import numpy as np
import pandas as pd
import pytest

from galsph.experiments import chapter2 as ch2
from galsph.experiments.shocktube import (BOUNDARY_LAYERS, clear_half_length,
                                          run_shocktube_history)

V0, RES = 5.0, 4  # Mach 10 at 4 particles per unit length: a second or two per run


@pytest.fixture(scope="module")
def offset_runs():
    """SPH and aXSPH on the offset lattice to t = 4/v0 (Table 2.1's v0 = 5 row)."""
    return {s: run_shocktube_history(s, "offset", "isothermal", V0, RES, 4 / V0, samples=8,
                                     half_length="auto")
            for s in ("sph", "axsph")}


def test_history(offset_runs):
    snap, hist = offset_runs["axsph"]
    assert hist.time.values[0] == 0.0 and hist.time.values[-1] == pytest.approx(4 / V0)
    assert np.allclose(hist.time.values, np.linspace(0, 4 / V0, 9), atol=1e-3 / V0)
    assert hist.crossed_fraction.dims == ("time", "stream", "depth")
    assert hist.sizes["depth"] == snap.layer.values.max() // 2 + 1 - BOUNDARY_LAYERS
    for name in hist.data_vars:
        assert "units" in hist[name].attrs and "long_name" in hist[name].attrs
    assert hist.attrs["status"] == snap.attrs["status"] == "completed"
    assert hist.alpha_max.values[0] == pytest.approx(0.1)  # alpha* at the start (Section 2.3)
    assert hist.alpha_max.values.max() > 1.0  # the switch has risen in the shock
    rho1 = 1 + V0 / ((-V0 + np.sqrt(V0 ** 2 + 4)) / 2)
    assert 0.2 * rho1 < hist.rho_shock.values[-1] < 1.5 * rho1
    assert np.all(np.diff(hist.particle_updates.values) >= 0)
    assert snap.attrs["half_length"] == clear_half_length("isothermal", V0, RES, 4 / V0,
                                                          5 / 3, 1.2)
    assert snap.attrs["boundary_clear_until"] >= 4 / V0


def test_axsph_penetrates_less_than_sph_on_the_offset_lattice(offset_runs):
    """Table 2.1 at v0 = 5: aXSPH lets fewer layers through than SPH (thesis: 3 < 5 at 2/v0,
    7 < 10 at 4/v0), neither halts the penetration between 2/v0 and 4/v0 (the failure study:
    at Mach 10 no scheme stops it on the offset lattice), and the table builder puts both
    beside the thesis's."""
    table, cells = ch2.penetration_table("table2.1", [h for _, h in offset_runs.values()])
    c = cells[cells.row == V0].set_index(["column", "t_v0"])
    assert c.loc[("axsph", 4), "ours"] < c.loc[("sph", 4), "ours"]
    assert c.loc[("axsph", 2), "ours"] <= c.loc[("sph", 2), "ours"]
    onset = ch2.penetration_onset(ch2.penetration_vs_mach([h for _, h in offset_runs.values()]))
    assert set(onset.first_mach_still_penetrating) == {2 * V0}
    assert c.loc[("sph", 2), "thesis"] == 5 and c.loc[("sph", 4), "thesis"] == 10
    assert c.loc[("axsph", 2), "thesis"] == 3 and c.loc[("axsph", 4), "thesis"] == 7
    assert set(cells.free_ours) == {8, 16} and set(cells.free_thesis) == {9, 18}
    assert list(table.columns[:5]) == ["v0", "SPH t=2/v0 ours", "SPH t=2/v0 thesis",
                                       "SPH t=4/v0 ours", "SPH t=4/v0 thesis"]
    row = table.set_index("v0").loc[V0]
    assert row["aXSPH t=4/v0 ours"] == c.loc[("axsph", 4), "ours"]
    assert row["aXSPH t=4/v0 thesis"] == 7 and np.isnan(row["XSPH t=4/v0 ours"])  # not run
    assert table.set_index("v0").loc[20.0, "SPH t=4/v0 thesis"] == 10


def test_thesis_box_kept_where_it_is_enough():
    """L = 4 for the Section 2.5 runs (Fig 2.8: v0 = 1, t = 1, resolution 11); Table 2.1's
    v0 = 1 run to t = 4/v0 needs L = 8 to keep the inflow layers off the shock."""
    assert clear_half_length("isothermal", 1.0, 11, 1.0, 5 / 3, 1.2) == 4.0
    assert clear_half_length("adiabatic", 10.0, 11, 0.1, 5 / 3, 1.2) == 4.0
    assert clear_half_length("isothermal", 1.0, 8, 4.0, 5 / 3, 1.2) == 8.0


@pytest.mark.parametrize("resolution", range(4, 13))
def test_auto_box_puts_the_streams_symmetric_about_x0(resolution):
    """Each stream holds whole layers at -/+(k + 1/2) d, so no particle starts on x = 0 and the
    fronts meet at x = 0 with the unaligned (d/2, d/2) stacking (Fig 2.7: with 5.5 at
    resolution 7 an odd layer count put the contact at -d/2, and 13 compressed layers of the
    x > 0 stream were counted as penetrating)."""
    from galsph.experiments.shocktube import shocktube_lattice

    for v0, t_v0 in ((1.0, 4.0), (5.0, 4.0), (10.0, 2.5), (20.0, 8.0)):
        half = clear_half_length("isothermal", v0, resolution, t_v0 / v0, 5 / 3, 1.2)
        pos, lab = shocktube_lattice("unaligned", resolution, half)
        x = pos[:, 0]
        assert np.sort(x[lab["stream"] > 0]) == pytest.approx(np.sort(-x[lab["stream"] < 0]))
        assert np.abs(x).min() == pytest.approx(0.5 / resolution)
        front = [pos[(lab["stream"] == s) & (np.abs(x) < 0.6 / resolution)] for s in (1, -1)]
        shift = (front[0][0, 1:] - front[1][:, 1:]) * resolution
        assert np.min(np.abs(np.abs(shift) % 1 - 0.5).sum(axis=1)) < 1e-9  # (d/2, d/2) apart


def test_an_odd_layer_count_is_refused():
    with pytest.raises(ch2.InputError, match="whole number"):
        run_shocktube_history("asph", "unaligned", "isothermal", 5.0, 7, 0.1, half_length=5.5)


def test_larger_source_term_cuts_penetration(offset_runs):
    """Table 2.2 / Section 2.4.2: ten times the source term of eq 2.12 raises the peak alpha
    several-fold and lets fewer layers through by t = 4/v0."""
    runs = [offset_runs["axsph"][1],
            run_shocktube_history("axsph", "offset", "isothermal", V0, RES, 4 / V0, samples=4,
                                  half_length="auto", source_factor=10.0)[1]]
    study = ch2.source_term_study(runs).set_index("source_factor")
    assert study.loc[10.0, "alpha_ratio"] > 3.0
    layers = [ch2._layers_at(h, 4)[0] for h in runs]
    assert layers[1] < layers[0]
    assert study.loc[10.0, "thesis_rho_change"] == pytest.approx(-1 / 3)


@pytest.mark.parametrize("integrator", ["rk2", "leapfrog"])
def test_default_courant_factor_is_stable_with_margin(integrator):
    """Mach 20 with the force criterion off: C = 0.3 (default) and 0.6 complete, C = 8 blows
    up and trips a guard (the timestep floor or, with leapfrog, first the h-too-large guard:
    which one sees the blow-up first is decided at round-off), and the run is recorded rather
    than lost."""
    def status(courant):
        snap, hist = run_shocktube_history("sph", "unaligned", "isothermal", 10.0, RES, 0.1,
                                           samples=4, half_length="auto",
                                           integrator=integrator, courant=courant,
                                           force_factor=1000.0, on_guard="record")
        assert snap.attrs["status"] == hist.attrs["status"]
        return hist.attrs

    assert status(0.3)["status"] == status(0.6)["status"] == "completed"
    bad = status(8.0)
    assert bad["status"] == "guard"
    assert ("timestep below the floor" in bad["guard_message"]
            or "too large for the periodic box" in bad["guard_message"])
    assert 0.0 < bad["guard_time"] < 0.1


def test_courant_limits_and_sampling_respect_the_guard():
    study = pd.DataFrame({"integrator": ["rk2"] * 4, "force_factor": [1000.0] * 4,
                          "courant": [0.3, 1.0, 3.0, 9.0],
                          "status": ["completed", "completed", "guard", "completed"]})
    limits = ch2.courant_limits(study).iloc[0]
    assert limits.first_guard_courant == 3.0 and limits.largest_stable_courant == 1.0
    assert limits.margin_over_default == pytest.approx(1.0 / 0.3)


def _history(scheme, v0, res, layers, rho_ratio, status="completed"):
    """A synthetic history whose last sample has `layers` whole layers past x = 0 in one
    stream and a shock density `rho_ratio` times eq 2.19's."""
    import xarray as xr

    from galsph.analysis.shocks import shock_state

    n_depth = 40
    frac = np.zeros((2, 2, n_depth))
    frac[1, 0, :layers] = 1.0
    t_end = 4.0 / v0
    attrs = {"scheme": scheme, "lattice": "unaligned", "eos": "isothermal", "v0": v0,
             "resolution": res, "t_end": t_end, "status": status, "cpu_time_s": 1.0,
             "wall_time_s": 1.0, "particle_updates": 10, "n_particles": 100}
    if status == "guard":
        attrs["guard_time"] = 0.5 * t_end
    times = [0.0, t_end] if status == "completed" else [0.0, 0.5 * t_end]
    rho = rho_ratio * shock_state("isothermal", v0)["rho1"]
    return xr.Dataset({"crossed_fraction": (("time", "stream", "depth"), frac),
                       "rho_shock": ("time", [1.0, rho])}, coords={"time": times}, attrs=attrs)


def test_failure_map_marks_each_criterion():
    """A run fails on a guard, on a shock density off eq 2.19 by more than x2 either way, or on
    more than a quarter of the free-streaming layers (16 at resolution 4, t = 4/v0) through;
    a duplicate cell from another sweep is dropped."""
    hists = [_history("sph", 1.0, 4, 0, 0.97), _history("sph", 5.0, 4, 4, 1.9),
             _history("sph", 10.0, 4, 5, 1.0), _history("sph", 20.0, 4, 0, 0.45),
             _history("sph", 40.0, 4, 0, 28.0), _history("axsph", 20.0, 4, 0, 1.0, "guard"),
             _history("sph", 1.0, 4, 9, 0.1)]
    df = ch2.failure_map(hists)
    got = dict(zip(zip(df.scheme, df.v0), df.fails))
    assert got == {("sph", 1.0): "", ("sph", 5.0): "", ("sph", 10.0): "penetration",
                   ("sph", 20.0): "density", ("sph", 40.0): "density", ("axsph", 20.0): "guard"}
    assert df.free_streaming_layers.unique().tolist() == [16]
    regions = ch2.failure_regions(df).set_index("scheme")
    assert regions.loc["sph", "first_failing_mach"] == 20.0
    assert regions.loc["axsph", "first_failing_mach_res4"] == 40.0
    with pytest.raises(ch2.InputError, match="failure map"):
        ch2.failure_map(hists, t_end_v0=2.0)
