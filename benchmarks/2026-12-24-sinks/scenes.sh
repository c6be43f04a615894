#!/bin/bash
# Fig 7.1 and the collapse chart at the default's resolution (1e5 particles): the 10^4 K disk
# of the default workflow (its initial conditions and its run without self-gravity, from a
# workflow folder) at 1, 2 and 5e9 Msun with self-gravity and sinks, 100 Myr, one thread each,
# two at a time; then `python -m galsph.plots.ch7` on them.
# Usage: scenes.sh WORKFLOW_DIR OUT_DIR
set -euo pipefail
wf=$1
out=$2
here=$(cd "$(dirname "$0")" && pwd)
repo=$(git -C "$here" rev-parse --show-toplevel)
galsph=$repo/.venv/bin/galsph
python=$repo/.venv/bin/python
mkdir -p "$out"
disk() {  # disk NAME MASS
  /usr/bin/time -f "$1 %e s wall %U s user %M kB" -a -o "$out/times.txt" \
    "$galsph" disk --ics "$wf/results/ics/T10000.nc" --temperature 10000 --t-end 100 \
    --snapshot-every 10 --self-gravity --disk-mass "$2" --sink-density 30 --sink-radius 50 \
    --threads 1 --no-progress --out-dir "$out/$1" > "$out/$1.log" 2>&1
}
rm -f "$out/times.txt"
disk G5e9 5e9 &
disk G2e9 2e9 &
wait
disk G1e9 1e9
"$python" -m galsph.plots.ch7 fig7_1 --snapshots "$out/G2e9/snapshot_0100.00Myr.nc" \
  "$wf/results/disk/T10000/snapshot_0100.00Myr.nc" --out "$out/fig7_1.png"
"$python" -m galsph.plots.ch7 collapse --runs "$out/G1e9" "$out/G2e9" "$out/G5e9" \
  --out "$out/gravity_collapse.png"
