#!/bin/bash
# More runs of one scene, one after another on one thread, measured like run.sh's.
# Usage: seeds.sh OUTDIR SCENE N SEED...   (this study: sp-clumps0.1 at 50000 and 100000,
# seeds 2 3; at 200000, seeds 1 2 3)
set -euo pipefail
out=${1:?OUTDIR}; scene=${2:?SCENE}; n=${3:?N}; shift 3
mkdir -p "$out/dispersion" "$out/logs"
for seed in "$@"; do
  run=$out/runs/${scene}_n${n}_s$seed
  log=$out/logs/${scene}_n${n}_s$seed.log
  /usr/bin/time -f "%e s" galsph ch3-run --scene $scene --n $n --seed $seed --threads 1 \
    --no-progress --out-dir $run > $log 2>&1
  galsph dispersion --run-dir $run --out $out/dispersion/${scene}_n${n}_s$seed.csv \
    --size-min 0.01 --size-max 1.0 --n-sizes 15 --max-regions 50 --min-particles 10 \
    --threads 1 >> $log 2>&1
  echo "$scene $n seed $seed done: $(grep -E '^[0-9.]+ s' $log)"
done
