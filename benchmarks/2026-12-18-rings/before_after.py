"""Issue 21: the Chapter 4-6 results of the default workflow before and after the new settling.

    python benchmarks/2026-12-18-rings/before_after.py BEFORE_DIR AFTER_DIR

BEFORE_DIR and AFTER_DIR are workflow folders (with results/) made at 456c08d (the old settling)
and with this issue's settling; both ran the settle, disk, H2, Chapter 4 and cloud targets of
config/config.yaml. Writes before_after.csv beside this script: every row of the summary tables
(the galsph column, before and after) and the ring measures of every disk run at 100, 200 and
the last time.
"""
import sys
from pathlib import Path

import pandas as pd

from galsph.io import read_csv
from galsph.plots.disk_rings import rings_table

HERE = Path(__file__).parent
TABLES = {  # table: columns that name a row
    "disk_summary": ["run"],
    "ch4_thesis_comparison": ["quantity", "galsph_run", "time_myr"],
    "ch6_two_phase": ["quantity", "time_myr"],
    "h2_summary": ["figure", "quantity"],
    "clumps_summary": ["quantity", "run", "method", "time_myr"],
}
DISK_COLUMNS = ["contrast", "peak_density_msun_pc3", "max_density_msun_pc3", "shock_offset_deg",
                "sigma_arm_kms", "clump_spacing_kpc", "arm_clumpiness", "spur_spacing_kpc"]
RING_COLUMNS = ["radial_max_over_min_6_9p5", "gap_depth", "A4_6_9p5"]


def table_rows(name, before, after):
    b, a = (read_csv(root / f"results/tables/{name}.csv") for root in (before, after))
    keys = TABLES[name]
    rows = []
    if name == "disk_summary":
        for _, rb in b.iterrows():
            ra = a[a["run"] == rb["run"]]
            for col in DISK_COLUMNS:
                rows.append({"table": name, "what": f"{rb['run']}: {col}", "before": rb[col],
                             "after": ra[col].iloc[0] if len(ra) else None})
        return rows
    a = a.set_index(keys)
    for _, rb in b.iterrows():
        key = tuple(rb[k] for k in keys)
        after_value = a.loc[key, "galsph"] if key in a.index else None
        if isinstance(after_value, pd.Series):
            after_value = after_value.iloc[0]
        rows.append({"table": name, "what": " | ".join(str(k) for k in key),
                     "thesis": rb.get("thesis"), "before": rb["galsph"], "after": after_value})
    return rows


def ring_rows(before, after):
    rows = []
    for label, root in (("before", before), ("after", after)):
        table, _ = rings_table(sorted(str(p) for p in root.glob("results/disk/*/snapshot_*.nc")))
        table = table[table["source"] == "galsph"]
        for run, g in table.groupby("run"):
            g = g.set_index("time_myr")
            for t in sorted({100.0, 200.0, float(g.index.max())} & set(g.index)):
                for col in RING_COLUMNS:
                    rows.append({"table": "disk_rings", "what": f"{run} at {t:g} Myr: {col}",
                                 label: g.loc[t, col]})
    frame = pd.DataFrame(rows)
    return frame.groupby(["table", "what"], sort=False, as_index=False).first().to_dict("records")


def main(argv=None):
    before, after = (Path(p) for p in (argv or sys.argv[1:]))
    rows = ring_rows(before, after)
    for name in TABLES:
        rows += table_rows(name, before, after)
    out = pd.DataFrame(rows, columns=["table", "what", "thesis", "before", "after"])
    out.to_csv(HERE / "before_after.csv", index=False)
    print(out.to_string(max_colwidth=70))


if __name__ == "__main__":
    main()
