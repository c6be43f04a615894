#!/usr/bin/env bash
# Fig 6.7's two-phase section (1.2 kpc about (-7.2, -2.3) kpc at 100 Myr) zoomed 60 ways
# (1e4 -> 167 Msun) from an earlier start T0: does its cloud count depend on how long the gas
# has been at the fine mass?  Run from a work folder holding the default's two-phase run and its
# H2 (results/disk/two-phase, results/h2/two-phase/...); writes OUT_DIR/start_time_study.csv.
#   bash start_time_study.sh WORK_DIR OUT_DIR [T0 ...]     (default T0: 80 50 20)
set -euo pipefail
work=$(cd "${1:?WORK_DIR}" && pwd); out=$(mkdir -p "${2:?OUT_DIR}" && cd "$2" && pwd); shift 2
cd "$work"
P=disk_mass_factor~1.0_photodissociation_factor~1.0.nc
[ $# -gt 0 ] || set -- 80 50 20
for t in "$@"; do
    run=$out/two-s$t
    galsph zoom --run-dir results/disk/two-phase --time 100 --start "$t" --centre -7.2 -2.3 \
        --size 1.2 --factor 60 --out-dir "$run" --threads 2 --no-progress
    galsph h2 --run-dir "$run" --initial "results/h2/two-phase/$P" --out "$out/h2-s$t.nc" \
        --threads 2 --no-progress
    galsph clumps --h2 "$out/h2-s$t.nc" --snapshot "$run/snapshot_0100.00Myr.nc" --time 100 \
        --method cf1 --cell-pc 5 --threshold 100 --extent -7.8 -6.6 -2.9 -1.7 --threads 2 \
        --out "$out/cf1-s$t.nc"
done
python - "$out" <<'PY'
import sys
from pathlib import Path
import pandas as pd
out = Path(sys.argv[1])
rows = []
for cat in sorted(out.glob("cf1-s*.csv")):
    t0 = float(cat.stem.split("-s")[1])
    c = pd.read_csv(cat, comment="#")
    big = c[c.n_particles > 30]
    rep = pd.read_csv(out / f"two-s{t0:g}" / "zoom_report.csv", comment="#").iloc[0]
    rows.append({"start_myr": t0, "zoom_wall_s": rep.wall_s, "coarse_mass_fraction":
                 rep.coarse_mass_fraction, "clouds_over_30": len(big), "thesis_clouds": 88,
                 "h2_in_clouds_msun": big.mass_h2.sum(), "largest_h2_msun": big.mass_h2.max(),
                 "interarm_over_30": int((~big.arm.astype(bool)).sum())})
t = pd.DataFrame(rows).sort_values("start_myr", ascending=False)
t.to_csv(out / "start_time_study.csv", index=False)
print(t.to_string(index=False))
PY
