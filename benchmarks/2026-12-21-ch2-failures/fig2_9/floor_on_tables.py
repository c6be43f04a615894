"""What the neighbour floor (min_neighbours 30) does to Tables 2.1 and 2.4 at resolution 4: the
layer counts of every cell with and without it, and which runs it binds in (issue 15's choice
of a Chapter 2 default).  Two processes, one thread each.

    .venv/bin/python benchmarks/2026-12-21-ch2-failures/fig2_9/floor_on_tables.py [RES]
"""
import pathlib
import sys
from multiprocessing import Pool

import pandas as pd

from galsph.experiments import chapter2 as ch2
from galsph.experiments.shocktube import run_shocktube_history

HERE = pathlib.Path(__file__).parent
RES = int(sys.argv[1]) if len(sys.argv) > 1 else 4


def one(args):
    lattice, scheme, v0, floor = args
    snap, hist = run_shocktube_history(scheme, lattice, "isothermal", v0, RES, 4.0 / v0,
                                       samples=40, half_length="auto", threads=1,
                                       min_neighbours=floor)
    return floor, hist.assign_attrs(neighbours_min=snap.attrs["neighbours_min"])


if __name__ == "__main__":
    jobs = [(lat, s, v0, f) for lat in ("offset", "unaligned") for s in ch2.SCHEMES
            for v0 in ch2.V0S for f in (0, 30)]
    with Pool(2) as pool:
        done = pool.map(one, jobs)
    rows = []
    for table in ("table2.1", "table2.4"):
        cells = {f: ch2.penetration_table(table, [h for g, h in done if g == f])[1]
                 for f in (0, 30)}
        both = cells[0].merge(cells[30], on=["table", "row", "column", "t_v0"],
                              suffixes=("_eq27", "_floor30"))
        rows.append(both[["table", "row", "column", "t_v0", "thesis_eq27", "ours_eq27",
                          "ours_floor30"]].rename(columns={"thesis_eq27": "thesis"}))
    out = pd.concat(rows, ignore_index=True)
    out["change"] = out.ours_floor30 - out.ours_eq27
    out.to_csv(HERE / f"floor_on_tables_res{RES}.csv", index=False)
    print(out.to_string())
    print("cells changed:", int((out.change != 0).sum()), "of", len(out),
          "; beyond one layer of the thesis without/with the floor:",
          int(((out.ours_eq27 - out.thesis).abs() > 1).sum()),
          int(((out.ours_floor30 - out.thesis).abs() > 1).sum()))
