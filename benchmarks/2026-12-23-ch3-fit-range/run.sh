#!/bin/bash
# Chapter 3 runs at N = 1e4 ... 1e5 (seed 1, one thread each, two at a time) and their sigma(r)
# with the workflow's measurement (galsph dispersion, 15 sizes 0.01-1, 50 regions, 10 particles),
# for the fit-range study (README.md). Usage: run.sh OUTDIR [NS...]
set -euo pipefail
out=${1:?OUTDIR}; shift
ns=${*:-10000 25000 50000 100000}
mkdir -p "$out"
jobs=()
for n in $ns; do
  for scene in st-m10-uniform st-m10-clumps0.1 sp-clumps0.1; do
    jobs+=("$scene $n")
  done
done
printf '%s\n' "${jobs[@]}" | sort -k2,2n | xargs -P 2 -L 1 bash -c '
  scene=$0; n=$1; run='"$out"'/runs/${scene}_n${n}_s1
  [ -f '"$out"'/dispersion/${scene}_n${n}_s1.csv ] && exit 0
  mkdir -p '"$out"'/dispersion '"$out"'/logs
  /usr/bin/time -f "%e s %M kB" galsph ch3-run --scene $scene --n $n --seed 1 --threads 1 \
    --no-progress --out-dir $run > '"$out"'/logs/${scene}_n${n}.log 2>&1
  galsph dispersion --run-dir $run --out '"$out"'/dispersion/${scene}_n${n}_s1.csv \
    --size-min 0.01 --size-max 1.0 --n-sizes 15 --max-regions 50 --min-particles 10 \
    --threads 1 >> '"$out"'/logs/${scene}_n${n}.log 2>&1
  echo "$scene $n done: $(grep -E "^[0-9.]+ s" '"$out"'/logs/${scene}_n${n}.log)"'
