#!/bin/bash
# Measure sigma(r) of each run folder on every shocked-gas rule, at t = 0.3 (the sinusoidal
# potential's measurement time) or at --times T, as the workflow does.
# Usage: measure.sh OUTDIR [--times T] RUN_DIR...
set -euo pipefail
out=${1:?OUTDIR}; shift
times=0.3
if [ "${1:-}" = "--times" ]; then times=$2; shift 2; fi
mkdir -p "$out"
for run in "$@"; do
  galsph dispersion --run-dir "$run" --out "$out/$(basename "$run").csv" --times $times \
    --selection energy dense density --size-min 0.01 --size-max 1.0 --n-sizes 15 \
    --max-regions 50 --min-particles 10 --threads 1
done
