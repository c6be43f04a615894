#!/bin/bash
# The cost of the live disk, with nothing else running: the N-body step of 5e4 stars on 1 and
# 2 threads, and 10 Myr of the 1e5 two-phase gas from its start in the live disk against the
# fixed spiral (2 threads). OUT must hold the runs of run.sh (stars/, ics*.nc).
set -euo pipefail
out=${1:?OUT}
cd "$out"
for t in 1 2; do
  /usr/bin/time -f "stars threads=$t: %e s wall" galsph stellar-disk --n 50000 --t-end 10 \
    --dt 0.5 --snapshot-every 5 --out-dir "cost_stars_t$t" --threads $t --no-progress \
    2>&1 | tail -1
done
/usr/bin/time -f "gas live: %e s wall" galsph disk --ics ics_axisymmetric.nc --two-phase \
  --t-end 10 --snapshot-every 10 --out-dir cost_gas_live --stellar-disk stars --threads 2 \
  --no-progress 2>&1 | tail -1
/usr/bin/time -f "gas fixed: %e s wall" galsph disk --ics ics.nc --two-phase --t-end 10 \
  --snapshot-every 10 --out-dir cost_gas_fixed --threads 2 --no-progress 2>&1 | tail -1
tail -1 cost_gas_live/run_log.csv | cut -d, -f1-6
tail -1 cost_gas_fixed/run_log.csv | cut -d, -f1-6
