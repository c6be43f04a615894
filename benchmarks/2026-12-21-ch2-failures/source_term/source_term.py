"""Table 2.2's shock density against the source factor of eq 2.12 (issue 15), at resolutions 4
and 8: the change of the shock density (mean density inside the analytic shocked region at
4/v0) and of the peak alpha, beside the thesis's -15% (x4) and "over one third" (x10).

    .venv/bin/python benchmarks/2026-12-21-ch2-failures/source_term/source_term.py [RES ...]
"""
import pathlib
import sys

import numpy as np
import pandas as pd

from galsph.analysis.shocks import shock_state
from galsph.experiments import chapter2 as ch2
from galsph.experiments.shocktube import run_shocktube_history

HERE = pathlib.Path(__file__).parent
V0 = 5.0


def main(resolutions):
    frames = []
    for res in resolutions:
        hists = [run_shocktube_history(s, "offset", "isothermal", V0, res, 4 / V0, threads=1,
                                       samples=40, half_length="auto", source_factor=f)[1]
                 for s in ("asph", "axsph") for f in (1.0, 2.0, 4.0, 10.0)]
        df = ch2.source_term_study(hists)
        df["rho_over_analytic"] = df.rho_shock / shock_state("isothermal", V0)["rho1"]
        df["cpu_time_s"] = [h.attrs["cpu_time_s"] for h in hists]
        print(df.to_string(), flush=True)
        frames.append(df)
    out = pd.concat(frames, ignore_index=True)
    out.to_csv(HERE / "source_term.csv", index=False)


if __name__ == "__main__":
    main([int(r) for r in sys.argv[1:]] or [4, 8])
