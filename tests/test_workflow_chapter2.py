"""The Chapter 2 rules: every table and figure of config/smoke.yaml (from the shared smoke run),
checked against the stage functions called directly."""
import pandas as pd
import xarray as xr
from PIL import Image

from galsph.experiments.chapter2 import penetration_table
from galsph.experiments.shocktube import run_shocktube_history
from galsph.io import read_csv, read_dataset

TABLES = ["table2_1", "table2_2", "table2_3", "table2_4"]
FIGURES = ["fig2_1", "fig2_2", "fig2_3", "fig2_4", "fig2_5", "fig2_6", "fig2_7", "fig2_8",
           "fig2_10", "ch2_speed_accuracy_mach2", "ch2_penetration_mach", "ch2_courant",
           "ch2_source_term", "ch2_failure_map",
           "ch2_neighbour_floor"]  # smoke.yaml has no sweeps for Figs 2.9, 2.11, Mach 20
VOLATILE = {"created", "wall_time_s", "cpu_time_s"}


def test_every_product_with_its_csvs(smoke_workflow):
    for t in TABLES:
        assert (smoke_workflow / f"results/tables/{t}.csv").is_file()
        assert (smoke_workflow / f"results/tables/{t}_cells.csv").is_file()
    for f in FIGURES:
        for suffix in (".png", ".csv", "_numbers.csv"):
            assert (smoke_workflow / f"results/figures/{f}{suffix}").is_file(), f + suffix
        caption = Image.open(smoke_workflow / f"results/figures/{f}.png").info["Description"]
        assert "thesis" in caption and ("resolution" in caption or "per unit length" in caption)
    cal = read_csv(smoke_workflow / "results/tables/penetration_calibration.csv")
    engine = cal[cal.source == "engine"].iloc[0]
    assert (engine.ours_t2, engine.ours_t4) == (8, 16)  # free streaming at resolution 4
    spacing = read_csv(smoke_workflow / "results/tables/penetration_calibration_spacing.csv")
    assert not spacing.holds_for_8.any()
    fails = read_csv(smoke_workflow / "results/figures/ch2_failure_map.csv")
    assert set(fails.v0) == {1.0, 5.0}  # the failure-map sweep and the Table 2.4 run


def test_table_equals_the_direct_call(smoke_workflow):
    histories = sorted((smoke_workflow / "results/shocktube/table2.1/history").glob("*.nc"))
    table, _ = penetration_table("table2.1", [read_dataset(p) for p in histories])
    written = read_csv(smoke_workflow / "results/tables/table2_1.csv")
    pd.testing.assert_frame_equal(written, table, check_dtype=False)


def test_new_run_options_reach_the_stage_function(smoke_workflow):
    """The calibration run (--alpha 0 --half-length auto --pressure-free) and its history equal
    run_shocktube_history called directly with the same options."""
    snap_path, = (smoke_workflow / "results/shocktube/calibration").glob("*.nc")
    snap = read_dataset(snap_path)
    hist = read_dataset(snap_path.parent / "history" / snap_path.name)
    a = snap.attrs
    direct_snap, direct_hist = run_shocktube_history(
        a["scheme"], a["lattice"], a["eos"], a["v0"], a["resolution"], a["t_end"],
        samples=hist.sizes["time"] - 1, threads=1, half_length="auto", alpha=0.0,
        pressure_free=True)
    xr.testing.assert_allclose(snap, direct_snap)
    xr.testing.assert_allclose(hist.drop_vars("wall_time"), direct_hist.drop_vars("wall_time"))
    stable = lambda attrs: {k: v for k, v in attrs.items() if k not in VOLATILE}  # noqa: E731
    assert stable(snap.attrs) == stable(direct_snap.attrs)
