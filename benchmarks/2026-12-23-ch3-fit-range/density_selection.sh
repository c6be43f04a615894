#!/bin/bash
# The thesis's density rule beside our energy rule (galsph dispersion --selection density) on
# runs of run.sh. Usage: density_selection.sh OUTDIR RUN...  (RUN: <scene>_n<N>_s<seed>)
set -euo pipefail
out=${1:?OUTDIR}; shift
mkdir -p "$out/dispersion_density"
for r in "$@"; do
  galsph dispersion --run-dir $out/runs/$r --out $out/dispersion_density/$r.csv --size-min 0.01 \
    --size-max 1.0 --n-sizes 15 --max-regions 50 --min-particles 10 --threads 1 \
    --selection density > /dev/null
done
