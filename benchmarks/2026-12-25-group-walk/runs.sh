#!/bin/bash
# What the group walk buys in runs, old and new revision side by side on one machine, with
# nothing else running (2 threads):
#   bash runs.sh OUT [OLD]
# OUT must hold the runs of ../2026-12-25-live-stellar-disk/run.sh (stars/, ics.nc,
# ics_axisymmetric.nc). For each revision: 10 Myr of the 5e4-star N-body disk, the first
# 10 Myr of the 1e5 two-phase gas in the live disk, and 2 Myr of the same gas (fixed spiral)
# with self-gravity, each after a short warm-up run that compiles it.  Each run's log is kept as OUT/<what>_<rev>/run_log.csv.
set -euo pipefail
out=$(cd "${1:?OUT}" && pwd)
old=${2:-ca827bc}
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
tree=$(mktemp -d)
trap 'rm -rf "$tree"' EXIT
git -C "$root" archive "$old" | tar -x -C "$tree"
cd "$out"
for which in old new; do
  if [ $which = old ]; then src="$tree/src"; else src="$root/src"; fi
  galsph=(env PYTHONPATH="$src" "$root/.venv/bin/python" -m galsph)
  rm -rf "stars_$which" "live_$which" "selfgrav_$which" warm
  # warm-up: the same commands on a short span, so that numba's compile is not timed
  "${galsph[@]}" stellar-disk --n 2000 --t-end 1 --dt 0.5 --snapshot-every 1 --out-dir warm/s \
    --threads 2 --no-progress > /dev/null 2>&1
  "${galsph[@]}" disk --ics ics_axisymmetric.nc --two-phase --t-end 0.5 --snapshot-every 0.5 \
    --out-dir warm/l --stellar-disk stars --threads 2 --no-progress > /dev/null 2>&1
  "${galsph[@]}" disk --ics ics.nc --two-phase --self-gravity --t-end 0.5 --snapshot-every 0.5 \
    --out-dir warm/g --threads 2 --no-progress > /dev/null 2>&1
  /usr/bin/time -f "$which stars: %e s wall" "${galsph[@]}" stellar-disk --n 50000 --t-end 10 \
    --dt 0.5 --snapshot-every 5 --out-dir "stars_$which" --threads 2 --no-progress \
    2>&1 | tail -1
  /usr/bin/time -f "$which gas live: %e s wall" "${galsph[@]}" disk --ics ics_axisymmetric.nc \
    --two-phase --t-end 10 --snapshot-every 10 --out-dir "live_$which" --stellar-disk stars \
    --threads 2 --no-progress 2>&1 | tail -1
  /usr/bin/time -f "$which gas self-gravity: %e s wall" "${galsph[@]}" disk --ics ics.nc --two-phase \
    --self-gravity --t-end 2 --snapshot-every 2 --out-dir "selfgrav_$which" --threads 2 \
    --no-progress 2>&1 | tail -1
done
for which in old new; do
  for what in live selfgrav; do
    echo "$what $which: $(tail -1 ${what}_$which/run_log.csv | cut -d, -f1-8)"
  done
done
