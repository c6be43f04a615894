"""Chapter 3 figures and tables from small inputs."""
import numpy as np
import pandas as pd
import pytest

from galsph.plots import ch3


def test_analytic_figures_carry_their_slopes(tmp_path):
    """Figs 3.14 and 3.15: sigma ~ r^1 for every b and r2 (thesis Section 3.3.1)."""
    for name in ("fig3_14", "fig3_15"):
        fig, frame, caption = ch3.FIGURES[name]()
        slopes = frame.groupby("curve").slope.first()
        np.testing.assert_allclose(slopes, 1.0, atol=0.06)
        assert "thesis Fig" in caption
    fig, frame, _ = ch3.fig3_13()
    centre = frame.iloc[(frame.y - 0.0).abs().argmin()]
    assert centre.v == pytest.approx(0.0, abs=1e-2) and frame.v.max() == pytest.approx(1.0)


def test_main_writes_png_with_metadata_and_csv(tmp_path):
    from PIL import Image

    out = tmp_path / "fig3_12.png"
    assert ch3.main(["fig3_12", "--out", str(out)]) == 0
    assert (tmp_path / "fig3_12.csv").is_file()
    assert "Fig 3.12" in Image.open(out).info["Description"]


def _table(scene, n, slope, h=0.01):
    sizes = np.logspace(-2, 0, 15)
    t = ch3.scene_spec(scene)["t_measure"]
    return pd.DataFrame({"scene": scene, "seed": 1, "n_particles": n, "time": t,
                         "component": "x", "size": sizes, "sigma": 0.3 * sizes ** slope,
                         "selection": "energy", "h_shocked": h})


def test_run_slope_fits_from_resolved_sizes_to_fit_max():
    c = _table("sp-clumps0.1", 10000, 0.43)
    c.loc[c["size"] < 0.02, "sigma"] = 5.0  # unresolved sizes are left out of the fit
    a, e, n, lo, hi = ch3.run_slope(c, fit_min_h=2.0, fit_max=0.5)
    assert a == pytest.approx(0.43) and lo == pytest.approx(0.02) and hi == 0.5


def test_convergence_chart_collects_slopes(tmp_path):
    paths = []
    for n, slope in ((5000, 0.6), (10000, 0.5), (20000, 0.45)):
        p = tmp_path / f"d{n}.csv"
        _table("sp-clumps0.1", n, slope).to_csv(p, index=False)
        paths.append(p)
    fig, frame, _ = ch3.ch3_convergence(paths)
    fits = frame[frame.kind == "fit"].sort_values("n_particles")
    np.testing.assert_allclose(fits.slope, [0.6, 0.5, 0.45])
    local = frame[frame.kind == "local"]
    np.testing.assert_allclose(local.groupby("n_particles").slope.median(), [0.6, 0.5, 0.45])
    np.testing.assert_allclose(local.r_over_h, local["size"] / 0.01)


def test_figures_read_the_energy_rule_and_the_table_each_rule(tmp_path):
    """One dispersion table with a curve per shocked-gas rule: the figures' frame (and Table
    3.1's alpha_ours) holds the energy rule's curve only, each other rule is read on its own."""
    p, q = tmp_path / "d.csv", tmp_path / "e.csv"
    pd.concat([_table("sp-clumps0.1", 10000, 0.5),
               _table("sp-clumps0.1", 10000, 0.2).assign(selection="dense")]).to_csv(p, index=False)
    _table("sp-clumps0.1", 20000, 0.4).to_csv(q, index=False)
    fig, frame, _ = ch3.ch3_convergence([p, q])
    fits = frame[frame.kind == "fit"]
    energy = fits[fits.selection == "energy"].sort_values("n_particles")
    np.testing.assert_allclose(energy.slope, [0.5, 0.4])
    np.testing.assert_allclose(fits[fits.selection == "dense"].slope, [0.2])
    assert set(frame[frame.kind == "local"].selection) == {"energy"}
    keys = [("sp-clumps0.1", 1, 10000)]
    for rule, slope in (("energy", 0.5), ("dense", 0.2)):
        fits, _ = ch3._scene_slopes(ch3.load_dispersion([p], rule), "sp-clumps0.1", keys,
                                    ch3.FIT_MIN_H, ch3.FIT_MAX)
        assert [f[1] for f in fits] == [pytest.approx(slope)]
    assert ch3.load_dispersion([p], "density").empty


def test_convergence_chart_groups_seeds_by_the_n_asked_for(tmp_path):
    """Clumps give each seed a slightly different particle count: seeds 1 and 2 of a 1e4 run
    (9965 and 10037 particles) are one point of the slope against N."""
    paths = []
    for seed, n, slope in ((1, 9965, 0.5), (2, 10037, 0.4), (1, 20051, 0.45)):
        p = tmp_path / f"d{seed}_{n}.csv"
        _table("sp-clumps0.1", n, slope).assign(seed=seed).to_csv(p, index=False)
        paths.append(p)
    fig, frame, _ = ch3.ch3_convergence(paths)
    fits = frame[frame.kind == "fit"]
    assert sorted(fits.n_nominal.unique()) == [10000, 20000]
    assert fits[fits.n_nominal == 10000].slope.mean() == pytest.approx(0.45)
