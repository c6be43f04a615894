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
