"""The Chapter 4 / Section 6.2 rules: the tiny run of config/smoke.yaml (the shared smoke run of
tests/conftest.py), its summary table checked against the stage function called directly on
the same snapshots."""
import pandas as pd
import yaml

from galsph.io import read_csv
from galsph.plots import ch4
from snakemake_runs import REPO


def test_smoke_chapter4_products_match_direct_calls(smoke_workflow):
    work = smoke_workflow
    configfile = REPO / "config" / "smoke.yaml"
    config = yaml.safe_load(configfile.read_text())
    targets = ["results/tables/disk_summary.csv", "results/tables/ch4_thesis_comparison.csv",
               "results/figures/fig4_16.png", "results/figures/ch4_convergence.png"]
    for target in targets:
        assert (work / target).is_file()
    assert (work / "results/figures/fig4_16.csv").is_file()
    # the runs of the fixed spiral: a run in a live stellar disk has no pattern to measure
    runs = [run for run in config["disk"]["runs"] if "stellar_disk" not in run]
    ring, spur = [], []
    for run in runs:  # the snapshot nearest 100 and 160 Myr: the last of these short runs
        last = f"snapshot_{float(run['t_end']):07.2f}Myr.nc"
        ring.append(ch4.Snap(work / "results/disk" / run["name"] / last))
        spur.append(ring[-1])
    direct = ch4.disk_summary(ring, spur, work / "logs/disk", config["disk"]["threads"])
    ran = read_csv(work / "results/tables/disk_summary.csv")
    numeric = [c for c in direct.columns if pd.api.types.is_numeric_dtype(ran[c])
               and not c.startswith(("wall", "cpu"))]
    pd.testing.assert_frame_equal(ran[numeric], direct[numeric].astype(ran[numeric].dtypes),
                                  rtol=1e-5, check_exact=False)
    comparison = read_csv(work / "results/tables/ch4_thesis_comparison.csv")
    assert {"quantity", "thesis", "galsph", "galsph_n"} <= set(comparison.columns)
