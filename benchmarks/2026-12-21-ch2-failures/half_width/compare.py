"""Merge the runs of both boxes into comparison.csv (Tables 2.1 and 2.4 at resolution 8: layers
at 2/v0 and 4/v0, penetration distance, CPU) and profiles_comparison.csv (Figs 2.8-2.11)."""
import pandas as pd

KEYS = ["lattice", "scheme", "v0"]
narrow = pd.concat([pd.read_csv(f) for f in ("offset_w0.5.csv", "unaligned_w0.5.csv")])
# the thesis box: Table 2.1 from ../table2_1_res8 (3701d3f, the same engine), Table 2.4 here
cells = pd.read_csv("../table2_1_res8/table2_1_cells_floor30.csv", comment="#")
t21 = cells.pivot_table(index=["column", "row"], columns="t_v0", values="ours").reset_index()
t21.columns = ["scheme", "v0", "layers_t2", "layers_t4"]
runs = pd.read_csv("../table2_1_res8/runs_floor30.csv").rename(columns={"cpu_time_s": "cpu_s"})
t21 = t21.merge(runs, on=["scheme", "v0"]).assign(lattice="offset", rho_shock_t4=float("nan"))
full = pd.concat([t21] + [pd.read_csv(f) for f in ("unaligned_w1_a.csv", "unaligned_w1_b.csv")])
cols = ["layers_t2", "layers_t4", "distance_t4", "rho_shock_t4", "cpu_s"]
df = narrow[KEYS + cols].merge(full[KEYS + cols], on=KEYS, suffixes=("_narrow", "_thesis_box"))
for k in ("t2", "t4"):
    df[f"diff_{k}"] = df[f"layers_{k}_narrow"] - df[f"layers_{k}_thesis_box"]
df["cpu_ratio"] = df.cpu_s_thesis_box / df.cpu_s_narrow
df.sort_values(KEYS).to_csv("comparison.csv", index=False, float_format="%.6g")
same = (df.diff_t2 == 0) & (df.diff_t4 == 0)
print(df.sort_values(KEYS).to_string())
for lat, g in df.groupby("lattice"):
    print(lat, "cells equal:", int((g.diff_t2 == 0).sum() + (g.diff_t4 == 0).sum()), "of",
          2 * len(g), "| within one layer:",
          int((g.diff_t2.abs() <= 1).sum() + (g.diff_t4.abs() <= 1).sum()),
          "| CPU", round(g.cpu_s_thesis_box.sum()), "s against", round(g.cpu_s_narrow.sum()))
p = pd.read_csv("profiles_w0.5.csv").merge(pd.read_csv("profiles_w1.csv"),
                                         on=["figure", "scheme"],
                                         suffixes=("_narrow", "_thesis_box"))
p["l1_ratio"] = p.l1_narrow / p.l1_thesis_box
p["plateau_ratio"] = p.plateau_over_analytic_narrow / p.plateau_over_analytic_thesis_box
p.to_csv("profiles_comparison.csv", index=False, float_format="%.6g")
print(p[["figure", "scheme", "l1_narrow", "l1_thesis_box", "plateau_over_analytic_narrow",
         "plateau_over_analytic_thesis_box", "cpu_s_narrow", "cpu_s_thesis_box"]].to_string())
