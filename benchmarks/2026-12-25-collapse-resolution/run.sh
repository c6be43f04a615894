#!/bin/bash
# Does the 5e9 Msun 10^4 K disk with self-gravity collapse at higher resolution? (issue 17)
# For each N: settle N test particles (the workflow's defaults), 3D ICs at 10^4 K as the
# default's T10000 set, then `galsph disk` at 5e9 Msun with self-gravity and sinks (30 cm^-3,
# 50 pc, the 1e5 scenes' settings) to T_END Myr on 2 threads; `densities.py` then tabulates
# the density distribution and the sinks of every snapshot.
# Usage: run.sh OUT_DIR T_END N [N ...]
set -euo pipefail
out=$1
t_end=$2
shift 2
here=$(cd "$(dirname "$0")" && pwd)
repo=$(git -C "$here" rev-parse --show-toplevel)
galsph=$repo/.venv/bin/galsph
mkdir -p "$out"
for n in "$@"; do
  t() { /usr/bin/time -f "n$n $1 %e s wall %U s user %M kB" -a -o "$out/times.txt" "${@:2}"; }
  t settle "$galsph" settle --n "$n" --n-arms 4 --seed 1 --threads 2 --no-progress \
    --out "$out/settled_n$n.nc" > "$out/settle_n$n.log" 2>&1
  t ics "$galsph" ics --settled "$out/settled_n$n.nc" --temperature 10000 --seed 1 \
    --scale-height 0.1 --dispersion 0.025 --threads 2 --out "$out/ics_n$n.nc" \
    > "$out/ics_n$n.log" 2>&1
  t disk "$galsph" disk --ics "$out/ics_n$n.nc" --temperature 10000 --t-end "$t_end" \
    --snapshot-every 5 --self-gravity --disk-mass 5e9 --sink-density 30 --sink-radius 50 \
    --threads 2 --no-progress --out-dir "$out/G5e9_n$n" > "$out/disk_n$n.log" 2>&1
done
"$repo/.venv/bin/python" "$here/densities.py" "$out"/G5e9_n* > "$out/densities.csv"
