"""The cloud figures and summary (galsph.plots.clouds) on tiny synthetic catalogues and
snapshots: each writes its PNG, CSV and numbers; the Sigma line and the M ~ r^k fit recover a
known surface density; bad input exits 2 and writes nothing."""
import math
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import xarray as xr
from PIL import Image

from galsph.io import read_csv
from galsph.plots import clouds

N = 600
T = 100.0


def snapshot(path, two_phase, seed=0):
    rng = np.random.default_rng(seed)
    x = rng.uniform(-9.5, 9.5, N)
    y = rng.uniform(-9.5, 9.5, N)
    temperature = np.where(np.arange(N) % 2 == 0, 100.0, 1e4) if two_phase else np.full(N, 50.0)
    ds = xr.Dataset(
        {"x": ("particle", x), "y": ("particle", y), "z": ("particle", np.zeros(N)),
         "vx": ("particle", np.zeros(N)), "vy": ("particle", np.zeros(N)),
         "vz": ("particle", np.zeros(N)), "mass": ("particle", np.full(N, 5e8 / N)),
         "rho": ("particle", np.full(N, 0.1)), "h": ("particle", np.full(N, 0.3)),
         "temperature": ("particle", temperature),
         "phase": ("particle", (temperature > 1000).astype(np.int8))},
        coords={"particle": np.arange(N)}, attrs={"time": T, "experiment": "disk"})
    ds.to_netcdf(path)
    return path


def h2(path, run):
    f = np.full((1, N), 0.2)
    ds = xr.Dataset({"h2_fraction": (("time", "particle"), f),
                     "disk_mass_factor": 1.0, "photodissociation_factor": 1.0},
                    coords={"time": [T], "particle": np.arange(N)},
                    attrs={"experiment": "h2", "run": run})
    ds.to_netcdf(path)
    return path


def catalogue(path, run, method="cf1", time=T, sigma=8.0, n_clumps=40, seed=1):
    """Clumps with 3/4 M_H2 = sigma pi r_34^2 exactly (radii 10-150 pc), centres spread over the
    disk, every third interarm; the first particles are the members of clump 1-3."""
    rng = np.random.default_rng(seed)
    r = np.geomspace(10, 150, n_clumps)
    mass = sigma * math.pi * r ** 2 / 0.75
    n_particles = np.linspace(5, 200, n_clumps).astype(int)
    xc = rng.uniform(-9, 9, n_clumps)
    yc = rng.uniform(-9, 9, n_clumps)
    xc[:3], yc[:3] = -7.2, -2.3  # in the default section and quarter
    member = np.zeros(N, dtype=np.int64)
    member[:60] = 1 + np.arange(60) % 3
    alpha = np.geomspace(50, 2, n_clumps)
    ds = xr.Dataset(
        {"mass_h2": ("clump", mass), "mass_gas": ("clump", 4 * mass),
         "n_particles": ("clump", n_particles), "r_34_pc": ("clump", r),
         "r_eff_pc": ("clump", 1.2 * r), "sigma_kms": ("clump", np.full(n_clumps, 2.0)),
         "alpha_virial": ("clump", alpha), "arm": ("clump", np.arange(n_clumps) % 3 != 0),
         "x_centre": ("clump", xc), "y_centre": ("clump", yc),
         "touches_edge": ("clump", np.zeros(n_clumps, dtype=bool)),
         "member_clump": ("particle", member)},
        coords={"clump": np.arange(1, n_clumps + 1), "particle": np.arange(N)},
        attrs={"experiment": "clumps", "method": method, "time_myr": time, "run": run,
               "n_particles": N, "threshold": 100.0})
    ds.to_netcdf(path)
    return path


@pytest.fixture(scope="module")
def data(tmp_path_factory):
    base = tmp_path_factory.mktemp("clouds")
    return {
        "snap_two": snapshot(base / "two.nc", True), "snap_one": snapshot(base / "one.nc", False),
        "h2_two": h2(base / "h2_two.nc", "two-phase"), "h2_one": h2(base / "h2_one.nc", "T50"),
        "two": catalogue(base / "two_cf1.nc", "two-phase"),
        "one": catalogue(base / "one_cf1.nc", "T50", sigma=4.0, seed=2),
        "two_cf2": catalogue(base / "two_cf2.nc", "two-phase", "cf2"),
        "two_200": catalogue(base / "two_200.nc", "two-phase", time=200.0),
        "base": base,
    }


def _check(out, figure):
    out = Path(out)
    assert out.is_file() and out.with_suffix(".csv").is_file()
    numbers = read_csv(out.with_name(out.stem + "_numbers.csv"))
    assert {"figure", "quantity", "thesis", "galsph", "galsph_n"} <= set(numbers.columns)
    assert f"Fig {figure}" in Image.open(out).info["Title"]
    return numbers


def test_sigma_line_is_sigma_pi_r2():
    assert clouds.sigma_line(10.0) == pytest.approx(4 * math.pi * 100)
    np.testing.assert_allclose(clouds.sigma_line([1.0, 2.0], sigma=8.0), 8 * math.pi * np.array(
        [1.0, 4.0]))


def test_fit_recovers_known_surface_density():
    rng = np.random.default_rng(3)
    r = np.geomspace(5, 200, 50)
    m = 8.0 * math.pi * r ** 2 * np.exp(rng.normal(0, 0.05, r.size))
    fit = clouds.fit_mass_radius(r, m)
    assert fit["k"] == pytest.approx(2.0, abs=0.05)
    assert fit["sigma"] == pytest.approx(8.0, rel=0.05)
    assert fit["n"] == 50
    steep = clouds.fit_mass_radius(r, 3.0 * r ** 2.5)
    assert steep["k"] == pytest.approx(2.5) and steep["A"] == pytest.approx(3.0)
    empty = clouds.fit_mass_radius([], [])
    assert empty["n"] == 0 and math.isnan(empty["k"]) and math.isnan(empty["sigma"])


def test_fig6_9(data, tmp_path):
    out = tmp_path / "fig6_9.png"
    assert clouds.main(["fig6_9", "--two-phase", str(data["two"]), "--single", str(data["one"]),
                        "--out", str(out)]) == 0
    numbers = _check(out, "6.9")
    table = read_csv(out.with_suffix(".csv"))
    assert (table["n_particles"] >= 10).all()
    np.testing.assert_allclose(table["mass_plotted"], 0.75 * table["mass_h2"], rtol=1e-5)
    sig = numbers.set_index("quantity")["galsph"]
    assert float(sig["two-phase: surface density 3/4 M / (pi r_34^2) (geometric mean)"]) == \
        pytest.approx(8.0)
    assert float(sig["single-phase: surface density 3/4 M / (pi r_34^2) (geometric mean)"]) == \
        pytest.approx(4.0)
    assert float(sig["two-phase: fit M ~ r^k, exponent k (> 30 particles)"]) == pytest.approx(2.0)


@pytest.mark.parametrize("figure", ["fig6_7", "fig6_8"])
def test_section_figures(data, tmp_path, figure):
    key = "two" if figure == "fig6_7" else "one"
    out = tmp_path / f"{figure}.png"
    assert clouds.main([figure, "--catalogue", str(data[key]), "--snapshot",
                        str(data[f"snap_{key}"]), "--h2", str(data[f"h2_{key}"]), "--extent",
                        "-7.8", "-6.6", "-2.9", "-1.7", "--min-particles", "3",
                        "--out", str(out)]) == 0
    numbers = _check(out, figure.replace("fig", "").replace("_", "."))
    table = read_csv(out.with_suffix(".csv"))
    assert set(table["label"]) == {1, 2, 3}  # the clumps centred in the section
    n = numbers.set_index("quantity")["galsph"]
    kind = "two-phase" if figure == "fig6_7" else "single-phase"
    assert int(n[f"{kind}: clumps > 3 particles in the section"]) == 3


def test_fig6_11(data, tmp_path):
    out = tmp_path / "fig6_11.png"
    assert clouds.main(["fig6_11", "--catalogue", str(data["two"]), "--snapshot",
                        str(data["snap_two"]), "--out", str(out)]) == 0
    numbers = _check(out, "6.11").set_index("quantity")
    table = read_csv(out.with_suffix(".csv"))
    assert (table["n_particles"] > 30).all()
    arm = table["arm"].astype(str) == "True"
    assert float(numbers.loc["interarm : arm clouds", "galsph"]) == pytest.approx(
        (~arm).sum() / arm.sum())


def test_clumps_summary(data, tmp_path):
    spectra = tmp_path / "spectra.csv"
    pd.DataFrame({"catalogue": [str(data["two"]), str(data["two"]), str(data["one"])],
                  "run": ["two-phase", "two-phase", "T50"], "method": ["cf1", "cf1", "cf1"],
                  "time_myr": [100, 100, 100], "subset": ["all", "arm", "all"],
                  "alpha": [2.4, 2.2, 1.7], "n": [30, 20, 10]}).to_csv(spectra, index=False)
    out = tmp_path / "summary.csv"
    cats = [str(data[k]) for k in ("two", "one", "two_cf2", "two_200")]
    assert clouds.main(["clumps_summary", "--catalogues", *cats, "--spectra", str(spectra),
                        "--lv", str(data["one"]), "--out", str(out)]) == 0
    table = read_csv(out)
    assert list(table.columns) == clouds.SUMMARY_COLUMNS
    rows = table.set_index(["quantity", "run", "method", "time_myr"])
    assert rows.loc[("mass spectrum slope alpha (Fig 6.10)", "two-phase", "cf1", 100),
                    "galsph"] == pytest.approx(2.4)
    assert rows.loc[("mass spectrum slope alpha, arm clouds (Fig 6.12)", "two-phase", "cf1",
                     100), "galsph"] == pytest.approx(2.2)
    interarm = rows.loc[("mass spectrum slope alpha, interarm clouds (Fig 6.12)", "two-phase",
                         "cf1", 100)]
    assert math.isnan(interarm["galsph"]) and "not in the spectra" in interarm["note"]
    most = rows.loc[("two-phase: most massive clump (H2)", "two-phase", "cf1", 200)]
    assert most["galsph"] == pytest.approx(8.0 * math.pi * 150 ** 2 / 0.75)
    assert rows.loc[("implied surface density 3/4 M / (pi r^2)", "T50", "cf1", 100),
                    "galsph"] == pytest.approx(4.0)
    assert rows.loc[("clouds in the l-v sample (Section 5.4)", "T50", "cf1", 100),
                    "galsph"] == 40
    # without the spectra the slope rows are NaN with a note
    out2 = tmp_path / "summary2.csv"
    assert clouds.main(["clumps_summary", "--catalogues", *cats, "--out", str(out2)]) == 0
    slopes = read_csv(out2)
    slopes = slopes[slopes["quantity"].str.startswith("mass spectrum slope")]
    assert len(slopes) == 7 and slopes["galsph"].isna().all()
    assert slopes["note"].str.contains("no --spectra").all()


def test_clumps_resolution_orders_by_particle_number(data, tmp_path):
    """One row per catalogue, sorted by N within a method; the counts split at the cut and
    the resolved cut's mass is min_particles particle masses."""
    base = tmp_path
    paths = []
    for n_disk, m_p in ((4000, 250.0), (1000, 1000.0)):
        path = catalogue(base / f"n{n_disk}.nc", "T50")
        with xr.open_dataset(path) as ds:
            ds = ds.load()
        ds.attrs.update(n_particles=n_disk, particle_mass_msun=m_p)
        ds.to_netcdf(path)
        paths.append(str(path))
    out = tmp_path / "resolution.csv"
    assert clouds.main(["clumps_resolution", "--catalogues", *paths, "--out", str(out)]) == 0
    table = read_csv(out)
    assert list(table.columns) == clouds.RESOLUTION_COLUMNS
    assert list(table["n_disk_particles"]) == [1000, 4000]
    n_particles = np.linspace(5, 200, 40).astype(int)
    row = table.iloc[0]
    assert row["n_above_cut"] == (n_particles > 30).sum()
    assert row["n_10_to_cut"] == ((n_particles >= 10) & (n_particles <= 30)).sum()
    assert row["cut_msun"] == pytest.approx(30 * 1000.0)
    assert row["thesis_cut_msun"] == pytest.approx(5000.0)
    assert row["largest_h2_msun"] == pytest.approx(8.0 * math.pi * 150 ** 2 / 0.75)
    mass = 8.0 * math.pi * np.geomspace(10, 150, 40) ** 2 / 0.75
    assert row["above_cut_h2_msun"] == pytest.approx(mass[n_particles > 30].sum())


@pytest.mark.parametrize("case", ["not_catalogue", "missing", "bad_extent", "wrong_time",
                                  "bad_suffix"])
def test_bad_input_exits_2_and_writes_nothing(data, tmp_path, capsys, case):
    out = tmp_path / "fig.png"
    two, snap, h2_ = str(data["two"]), str(data["snap_two"]), str(data["h2_two"])
    section = ["--extent", "-7.8", "-6.6", "-2.9", "-1.7"]
    argv = {
        "not_catalogue": ["fig6_9", "--two-phase", snap, "--single", two, "--out", str(out)],
        "missing": ["fig6_11", "--catalogue", str(tmp_path / "no.nc"), "--snapshot", snap,
                    "--out", str(out)],
        "bad_extent": ["fig6_7", "--catalogue", two, "--snapshot", snap, "--h2", h2_,
                       "--extent", "1", "0", "0", "1", "--out", str(out)],
        "wrong_time": ["fig6_7", "--catalogue", str(data["two_200"]), "--snapshot", snap,
                       "--h2", h2_, *section, "--out", str(out)],
        "bad_suffix": ["clumps_summary", "--catalogues", two, "--out", str(tmp_path / "s.png")],
    }[case]
    with pytest.raises(SystemExit) as exit_:
        clouds.main(argv)
    assert exit_.value.code == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and err.startswith("galsph: error:")
    assert list(tmp_path.iterdir()) == []


SECTION = (-7.8, -6.6, -2.9, -1.7)


def section_catalogue(path, run, particle_mass, masses, n_particles, alpha, outside=3):
    """A CF1 catalogue whose clumps (H2 `masses`) lie in SECTION, plus `outside` large ones
    outside it, with the particle mass of its run."""
    k = len(masses)
    n = k + outside
    ds = xr.Dataset(
        {"mass_h2": ("clump", np.r_[masses, np.full(outside, 1e7)]),
         "n_particles": ("clump", np.r_[n_particles, np.full(outside, 500)]),
         "alpha_virial": ("clump", np.r_[alpha, np.full(outside, 0.1)]),
         "x_centre": ("clump", np.r_[np.linspace(-7.7, -6.7, k), np.full(outside, 5.0)]),
         "y_centre": ("clump", np.r_[np.full(k, -2.3), np.full(outside, 5.0)]),
         "arm": ("clump", np.ones(n, dtype=bool)),
         "r_34_pc": ("clump", np.full(n, 20.0)), "r_eff_pc": ("clump", np.full(n, 25.0)),
         "sigma_kms": ("clump", np.full(n, 2.0))},
        coords={"clump": np.arange(1, n + 1)},
        attrs={"experiment": "clumps", "method": "cf1", "time_myr": T, "run": run,
               "n_particles": 1000, "particle_mass_msun": particle_mass})
    ds.to_netcdf(path)
    return path


def report(path, factor, wall, global_wall, fraction=0.0):
    pd.DataFrame({"factor": [factor], "coarse_mass_fraction": [fraction], "wall_s": [wall],
                  "global_wall_s": [global_wall]}).to_csv(path, index=False)
    return path


@pytest.fixture
def convergence_inputs(tmp_path):
    """The global run (2500 Msun: no cloud above 30 particles in the section) and zooms at
    K = 8 and 27 (clouds of power-law masses, known bound fractions)."""
    rng = np.random.default_rng(5)
    cats, reports = {}, {}
    cats[1] = section_catalogue(tmp_path / "g.nc", "T50", 2500.0, [3e4, 2e4], [12, 8],
                                [3.0, 0.5])
    for k, n_clouds in ((8, 40), (27, 60)):
        m = 1e3 * (1 - rng.uniform(size=n_clouds)) ** (-1 / 0.7)  # dN/dM ~ M^-1.7
        alpha = np.where(np.arange(n_clouds) % 4 == 0, 0.5, 5.0)  # a quarter bound
        cats[k] = section_catalogue(tmp_path / f"z{k}.nc", f"T50-K{k}", 2500.0 / k, m,
                                    np.full(n_clouds, 40), alpha)
        reports[k] = report(tmp_path / f"r{k}.csv", k, 10.0 * k, 5.0)
    return cats, reports


def test_zoom_convergence_counts_the_section_clouds_and_costs_a_global_run(
        convergence_inputs, tmp_path):
    """Per particle mass: the clouds of > 30 particles centred in the section (never those
    outside), the largest, their H2, the bound fraction and the slope; the global run's cost
    at a zoom's mass is its own over the interval times K^p."""
    cats, reports = convergence_inputs
    out = tmp_path / "out" / "zoom_convergence.png"
    out.parent.mkdir()
    argv = ["zoom_convergence", "--global", str(cats[1]), "--zooms", str(cats[27]), str(cats[8]),
            "--reports", str(reports[27]), str(reports[8]), "--extent", *map(str, SECTION),
            "--cost-exponent", "1.5", "--out", str(out)]
    assert clouds.main(argv) == 0
    table = read_csv(out.with_suffix(".csv"))
    assert list(table.columns) == clouds.CONVERGENCE_COLUMNS
    assert list(table["factor"]) == [1, 8, 27]  # heaviest particles first
    assert list(table["clouds_over_cut"]) == [0, 40, 60]
    for k, row in zip((8, 27), table.iloc[1:].itertuples()):
        with xr.open_dataset(cats[k]) as ds:
            m = ds["mass_h2"].values[:row.clouds_over_cut]
        assert row.largest_cloud_h2_msun == pytest.approx(m.max(), rel=1e-5)  # CSV digits
        assert row.h2_in_clouds_msun == pytest.approx(m.sum(), rel=1e-5)
        assert row.bound_fraction == pytest.approx(np.mean(np.arange(len(m)) % 4 == 0))
        from galsph.plots.cloud_spectra import region_fit
        assert row.spectrum_slope == pytest.approx(region_fit(m)["alpha"], rel=1e-5)
        assert abs(row.spectrum_slope - 1.7) < 4 * row.spectrum_slope_error
        assert row.global_wall_s_extrapolated == pytest.approx(5.0 * k ** 1.5)
        assert row.zoom_wall_s == pytest.approx(10.0 * k)
    numbers = read_csv(out.with_name("zoom_convergence_numbers.csv")).set_index("quantity")
    near = numbers.loc["single-phase: clouds > 30 particles in the section at the particle "
                       "mass nearest the thesis's"]
    assert near["thesis"] == 23 and near["galsph"] == 60  # K = 27: 93 Msun, nearest 167
    # 40 -> 60 clouds: 20 > sqrt(100), not converged at the lightest pair
    assert math.isnan(numbers.loc["clouds_over_cut: converged from particle mass", "galsph"])


def test_converged_from_is_the_heaviest_mass_of_the_agreeing_tail():
    rows = [{"particle_mass_msun": m, "largest_cloud_h2_msun": v}
            for m, v in zip((2500, 312, 167, 93, 39), (1e3, 4e4, 5e4, 5.2e4, 5.3e4))]
    assert clouds.converged_from(rows, "largest_cloud_h2_msun") == 167
    rows[-1]["largest_cloud_h2_msun"] = 8e4  # the lightest pair disagrees
    assert math.isnan(clouds.converged_from(rows, "largest_cloud_h2_msun"))
    counts = [{"particle_mass_msun": m, "clouds_over_cut": n}
              for m, n in zip((312, 167, 93), (14, 20, 22))]  # 6 > sqrt(34), 2 <= sqrt(42)
    assert clouds.converged_from(counts, "clouds_over_cut") == 167


@pytest.mark.parametrize("case", ["reports_count", "report_columns", "same_factor"])
def test_zoom_convergence_bad_input_exits_2_and_writes_nothing(convergence_inputs, tmp_path,
                                                               capsys, case):
    cats, reports = convergence_inputs
    out = tmp_path / "out"
    out.mkdir()
    bad = tmp_path / "bad.csv"
    pd.DataFrame({"factor": [8], "passed": [True]}).to_csv(bad, index=False)
    zooms, reps = {"reports_count": ([cats[8], cats[27]], [reports[8]]),
                   "report_columns": ([cats[8]], [bad]),
                   "same_factor": ([cats[8], cats[8]], [reports[8], reports[8]])}[case]
    argv = ["zoom_convergence", "--global", str(cats[1]), "--zooms", *map(str, zooms),
            "--reports", *map(str, reps), "--extent", *map(str, SECTION),
            "--out", str(out / "z.png")]
    with pytest.raises(SystemExit) as exit_:
        clouds.main(argv)
    assert exit_.value.code == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and err.startswith("galsph: error:")
    assert list(out.iterdir()) == []


def test_clumps_summary_takes_the_section_rows_from_the_section_run(data, tmp_path):
    """With --single-section-run (a zoom), Fig 6.8's section count comes from that run's
    catalogue, with its particle mass beside, and a slope row for the section's clouds; the
    whole-disk rows keep the global run."""
    zoom = section_catalogue(tmp_path / "zoom.nc", "T50-section", 167.0,
                             np.geomspace(1e4, 5e4, 21), np.full(21, 40), np.full(21, 2.0))
    spectra = tmp_path / "spectra.csv"
    pd.DataFrame({"run": ["T50-section"], "method": ["cf1"], "time_myr": [100],
                  "subset": ["all"], "alpha": [1.8], "n": [21]}).to_csv(spectra, index=False)
    out = tmp_path / "summary.csv"
    cats = [str(data["one"]), str(zoom)]
    assert clouds.main(["clumps_summary", "--catalogues", *cats, "--spectra", str(spectra),
                        "--single-section-run", "T50-section", "--out", str(out)]) == 0
    rows = read_csv(out).set_index(["quantity", "run"])
    count = rows.loc[("single-phase: clumps > 30 particles in the 1.2 kpc section (Figs 6.7-6.8)",
                      "T50-section")]
    assert count["galsph"] == 21 and float(count["thesis"]) == 23 and count["particle_msun"] == 167
    slope = rows.loc[("mass spectrum slope alpha, the clouds of the single-phase section "
                      "(Figs 6.7-6.8)", "T50-section")]
    assert slope["galsph"] == pytest.approx(1.8) and "whole disk" in slope["note"]
    assert ("single-phase: most massive clump (H2)", "T50") in rows.index
