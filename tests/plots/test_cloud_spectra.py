"""Cloud mass spectra (galsph.plots.cloud_spectra) on synthetic clump catalogues with known
power-law masses: slopes recovered, particle cut and arm split respected, figures and CSVs
written, too few clumps -> NaN with a note, bad input -> one line, exit 2, nothing written."""
import math

import numpy as np
import pytest
import xarray as xr
from PIL import Image

from galsph.analysis.mass_spectrum import sample_power_law
from galsph.errors import InputError
from galsph.io import read_csv
from galsph.plots import cloud_spectra as cs, common

M_LOW = 1e3


def write_catalogue(path, run, method="cf1", alpha=2.35, n=400, n_small=60, arm_fraction=0.8,
                    time_myr=100.0, seed=0, n_snapshot=100000):
    """A catalogue of `n` clumps of > 30 particles with masses ~ M^-alpha above M_LOW, and
    `n_small` of <= 30 particles with masses below M_LOW (they must be cut); the first
    round(arm_fraction * n) of the big ones in the arms."""
    rng = np.random.default_rng(seed)
    big = sample_power_law(rng, n, alpha, M_LOW)
    small = rng.uniform(100.0, 0.9 * M_LOW, n_small)
    mass = np.concatenate([big, small])
    n_part = np.concatenate([rng.integers(31, 500, n), rng.integers(1, 31, n_small)])
    n_arm = int(round(arm_fraction * n))
    arm = np.concatenate([np.arange(n) < n_arm, rng.random(n_small) < 0.5])
    k = mass.size

    def var(v):
        return ("clump", np.asarray(v))

    ds = xr.Dataset(
        {"mass_h2": var(mass), "mass_gas": var(3 * mass), "n_particles": var(n_part),
         "r_eff_pc": var(np.full(k, 20.0)), "r_34_pc": var(np.full(k, 15.0)),
         "sigma_kms": var(np.full(k, 2.0)), "alpha_virial": var(np.full(k, 5.0)),
         "arm": var(arm), "touches_edge": var(np.zeros(k, bool)),
         "x_centre": var(rng.uniform(-10, 10, k)), "y_centre": var(rng.uniform(-10, 10, k))},
        coords={"clump": np.arange(1, k + 1)},
        attrs={"experiment": "clumps", "method": method, "run": run, "time_myr": time_myr,
               "n_particles": n_snapshot, "threshold": 100.0})
    ds.to_netcdf(path, engine="netcdf4")
    return path


@pytest.fixture(scope="module")
def cats(tmp_path_factory):
    base = tmp_path_factory.mktemp("cloud_spectra")
    return {"two": write_catalogue(base / "two.nc", "two-phase", alpha=2.35, seed=1),
            "single": write_catalogue(base / "single.nc", "T50", alpha=1.6, seed=2),
            "few": write_catalogue(base / "few.nc", "T50", method="cf2", n=3, n_small=5,
                                   seed=3),
            "empty": write_catalogue(base / "empty.nc", "two-phase", n=0, n_small=0, seed=4)}


def test_thesis_slope_mapping():
    assert cs.thesis_slope("two-phase", "cf1", 100, "all") == 2.35
    assert cs.thesis_slope("Two_Phase", "cf1", 100.3) == 2.35
    assert cs.thesis_slope("T50", "cf1", 100, "all") == 1.6
    assert cs.thesis_slope("anything", "cf1", 100) == 1.6
    assert cs.thesis_slope("two-phase", "cf2", 100) == 3.3
    assert cs.thesis_slope("single", "cf2", 100) == 2.6
    assert cs.thesis_slope("two-phase", "cf1", 200) == 2.15
    assert cs.thesis_slope("two-phase", "cf1", 100, "arm") == 2.25
    assert cs.thesis_slope("two-phase", "cf1", 100, "interarm") == 2.9
    for args in (("T50", "cf1", 200), ("two-phase", "cf2", 100, "arm"),
                 ("T50", "cf1", 100, "arm"), ("two-phase", "cf1", 150), ("two-phase", "cf1",
                                                                        "?")):
        assert math.isnan(cs.thesis_slope(*args))
    assert cs.phase_of("multi-phase") == cs.TWO_PHASE and cs.phase_of("T50") == cs.SINGLE_PHASE


def test_slopes_recover_alpha_and_respect_cuts(cats):
    table = cs.slopes_table([cs.load_catalogue(cats["two"]), cs.load_catalogue(cats["single"])])
    assert list(table.columns) == cs.SLOPE_COLUMNS and len(table) == 6
    for run, alpha in (("two-phase", 2.35), ("T50", 1.6)):
        rows = table[table.run == run].set_index("region")
        for region in cs.REGIONS:
            r = rows.loc[region]
            assert abs(r.alpha - alpha) < 3 * r.alpha_error, (run, region, r.alpha)
            assert r.m_min >= M_LOW  # the <= 30-particle clumps (all below M_LOW) are cut
            assert np.isfinite(r.binned_alpha) and np.isfinite(r.ks_distance)
        assert rows.loc["all", "n_clumps"] == 400  # the 60 small clumps are cut
        assert rows.loc["arm", "n_clumps"] == 320 and rows.loc["interarm", "n_clumps"] == 80
        assert rows.loc["all", "thesis_alpha"] == alpha
    two = table[table.run == "two-phase"].set_index("region")
    assert two.loc["arm", "thesis_alpha"] == 2.25 and two.loc["interarm", "thesis_alpha"] == 2.9
    assert table[table.run == "T50"].set_index("region").loc[["arm", "interarm"],
                                                             "thesis_alpha"].isna().all()


def test_particle_cut_and_m_min(cats):
    ds = cs.load_catalogue(cats["two"])
    assert cs.clump_masses(ds, 30).size == 400
    assert cs.clump_masses(ds, 0).size == 460
    n = ds["n_particles"].values
    assert cs.clump_masses(ds, 100).size == int(np.sum(n > 100))
    fit = cs.region_fit(cs.clump_masses(ds, 30), m_min=3e3)
    assert fit["m_min"] == 3e3 and fit["n_fit"] == int(np.sum(cs.clump_masses(ds) >= 3e3))
    assert fit["n_clumps"] == 400 and np.isfinite(fit["alpha"])


def test_too_few_and_no_clumps(cats):
    table = cs.slopes_table([cs.load_catalogue(cats["few"]), cs.load_catalogue(cats["empty"])])
    assert table.alpha.isna().all() and table.alpha_error.isna().all()
    assert table.note.str.contains("fewer than 5").all()
    assert list(table.n_clumps[table.run == "T50"]) == [3, 2, 1]  # round(0.8 * 3) = 2 in the arms
    assert (table.n_clumps[table.run == "two-phase"] == 0).all()
    assert table[table.run == "T50"].thesis_alpha.iloc[0] == 2.6


def _check_figure(out, figure):
    assert out.is_file() and out.with_suffix(".csv").is_file()
    assert figure in Image.open(out).text["Title"]
    numbers = read_csv(common.numbers_path(out))
    assert list(numbers.columns) == common.NUMBER_COLUMNS
    return numbers, read_csv(out.with_suffix(".csv"))


def test_fig6_10(cats, tmp_path):
    out = tmp_path / "fig6_10.png"
    cs.fig6_10(cs.load_catalogue(cats["two"]), cs.load_catalogue(cats["single"]), out)
    numbers, plotted = _check_figure(out, "Fig 6.10")
    ml = numbers[numbers.quantity.str.contains(r"\(ML\)")]
    assert [float(x) for x in ml.thesis] == [2.35, 1.6]
    assert set(plotted.run) == {"two-phase", "T50"}
    assert plotted.groupby("run").n.sum().to_dict() == {"two-phase": 400, "T50": 400}
    assert np.isfinite(plotted.fit_dndm).all()


def test_fig6_12_and_empty_figure(cats, tmp_path):
    out = tmp_path / "fig6_12.png"
    cs.fig6_12(cs.load_catalogue(cats["two"]), out)
    numbers, plotted = _check_figure(out, "Fig 6.12")
    assert plotted.groupby("region").n.sum().to_dict() == {"arm": 320, "interarm": 80}
    ratio = numbers[numbers.quantity == "interarm : arm clouds"].iloc[0]
    assert float(ratio.galsph) == pytest.approx(0.25, rel=1e-3)
    assert ratio.thesis == pytest.approx(1 / 7, rel=1e-2)
    out = tmp_path / "empty.png"
    cs.fig6_12(cs.load_catalogue(cats["empty"]), out)  # no clumps: still a figure, NaN slopes
    numbers, _ = _check_figure(out, "Fig 6.12")
    assert numbers[numbers.quantity.str.contains(r"\(ML\)")].galsph.isna().all()


def test_cli_writes_products(cats, tmp_path):
    out = tmp_path / "cloud_spectra.csv"
    assert cs.main(["slopes", "--catalogues", str(cats["two"]), str(cats["few"]),
                    "--out", str(out)]) == 0
    assert len(read_csv(out)) == 6
    assert cs.main(["fig6_10", "--catalogues", str(cats["two"]), str(cats["single"]),
                    "--min-particles", "100", "--out", str(tmp_path / "f.png")]) == 0
    plotted = read_csv(tmp_path / "f.csv")
    n = xr.open_dataset(cats["two"])["n_particles"].values
    assert plotted[plotted.run == "two-phase"].n.sum() == int(np.sum(n > 100))


@pytest.mark.parametrize("argv", [
    ["fig6_10", "--catalogues", "{two}", "--out", "{out}/a.png"],  # one catalogue, needs two
    ["fig6_12", "--catalogues", "{two}", "{single}", "--out", "{out}/a.png"],
    ["slopes", "--catalogues", "{out}/missing.nc", "--out", "{out}/a.csv"],
    ["slopes", "--catalogues", "{notcat}", "--out", "{out}/a.csv"],
    ["slopes", "--catalogues", "{two}", "--out", "{out}/a.png"],
    ["slopes", "--catalogues", "{two}", "--m-min", "-1", "--out", "{out}/a.csv"],
    ["fig6_12", "--catalogues", "{two}", "{out}/missing.nc", "--out", "{out}/a.png"],
])
def test_cli_bad_input(cats, tmp_path, capsys, argv):
    notcat = tmp_path / "notcat.nc"
    xr.Dataset({"mass_h2": ("clump", np.ones(3))}).to_netcdf(notcat, engine="netcdf4")
    out = tmp_path / "out"
    out.mkdir()
    argv = [a.format(two=cats["two"], single=cats["single"], out=out, notcat=notcat)
            for a in argv]
    with pytest.raises(SystemExit) as exc:
        cs.main(argv)
    assert exc.value.code == 2
    err = capsys.readouterr().err
    assert len(err.strip().splitlines()) == 1 and err.startswith("galsph: error:")
    assert list(out.iterdir()) == []


def test_load_rejects_non_catalogue(tmp_path):
    path = tmp_path / "x.nc"
    xr.Dataset({"mass_h2": ("clump", np.ones(3))}, attrs={"experiment": "h2"}).to_netcdf(
        path, engine="netcdf4")
    with pytest.raises(InputError, match="not a galsph clumps catalogue"):
        cs.load_catalogue(path)
