"""The Chapter 4 / Section 6.2 rules: a tiny run of config/smoke.yaml, its summary table checked
against the stage function called directly on the same snapshots."""
import subprocess
import sys
from pathlib import Path

import pandas as pd
import yaml

from galsph.plots import ch4

REPO = Path(__file__).resolve().parents[1]
SNAKEMAKE = Path(sys.executable).parent / "snakemake"


def test_smoke_chapter4_products_match_direct_calls(tmp_path):
    configfile = REPO / "config" / "smoke.yaml"
    config = yaml.safe_load(configfile.read_text())
    targets = ["results/tables/disk_summary.csv", "results/tables/ch4_thesis_comparison.csv",
               "results/figures/fig4_16.png", "results/figures/ch4_convergence.png"]
    result = subprocess.run([str(SNAKEMAKE), *targets, "-s", str(REPO / "Snakefile"), "-d",
                             str(tmp_path), "--cores", "2", "--configfile", str(configfile)],
                            capture_output=True, text=True, timeout=900)
    assert result.returncode == 0, result.stderr
    for target in targets:
        assert (tmp_path / target).is_file()
    assert (tmp_path / "results/figures/fig4_16.csv").is_file()
    runs = config["disk"]["runs"]
    ring, spur = [], []
    for run in runs:  # the snapshot nearest 100 and 160 Myr: the last of these short runs
        last = f"snapshot_{float(run['t_end']):07.2f}Myr.nc"
        ring.append(ch4.Snap(tmp_path / "results/disk" / run["name"] / last))
        spur.append(ring[-1])
    direct = ch4.disk_summary(ring, spur, tmp_path / "logs/disk", config["disk"]["threads"])
    ran = pd.read_csv(tmp_path / "results/tables/disk_summary.csv")
    numeric = [c for c in direct.columns if pd.api.types.is_numeric_dtype(ran[c])
               and not c.startswith(("wall", "cpu"))]
    pd.testing.assert_frame_equal(ran[numeric], direct[numeric].astype(ran[numeric].dtypes),
                                  rtol=1e-5, check_exact=False)
    comparison = pd.read_csv(tmp_path / "results/tables/ch4_thesis_comparison.csv")
    assert {"quantity", "thesis", "galsph", "galsph_n"} <= set(comparison.columns)
