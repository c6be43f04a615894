#!/bin/bash
# The runs of this study, one thread each (the second core ran another of them):
#   1. every row of Table 3.1 at 2.5e4, 5e4 and 1e5 (seed 1) through the workflow itself,
#      config conv.yaml over config/config.yaml, in a work folder OUT:
#        snakemake -s REPO/Snakefile -d OUT --configfile REPO/config/config.yaml conv.yaml \
#          --cores 1 results/tables/table3_1.csv results/figures/ch3_convergence.png
#      (its dispersion tables are measured on the three rules, chapter3.dispersion.selections);
#   2. more N and seeds of the sinusoidal-potential rows, and sp-clumps0.1 with the shock
#      tubes' viscosity (alpha = 2, beta = 4), by hand:
set -euo pipefail
out=${1:?OUTDIR}
mkdir -p "$out/runs" "$out/logs"
run() {  # scene N seed name-suffix [options of galsph ch3-run]
  local scene=$1 n=$2 seed=$3 tag=$4
  shift 4
  /usr/bin/time -f "%e s wall" galsph ch3-run --scene "$scene" --n "$n" --seed "$seed" \
    --out-dir "$out/runs/${scene}${tag}_n${n}_s${seed}" --threads 1 --no-progress "$@" \
    > "$out/logs/${scene}${tag}_n${n}_s${seed}.log" 2>&1
}
for seed in 2 3; do run sp-clumps0.1 100000 $seed ""; run sp-clumps0.1 200000 $seed ""; done
run sp-clumps0.2 200000 1 ""
run sp-nested 200000 1 ""
for n in 100000 200000; do run sp-clumps0.1 $n 1 -a2b4 --alpha 2 --beta 4; done
# then: measure.sh DISP RUN... (sinusoidal potential: t = 0.3; shock tubes: --times "...")
#       python slopes.py DISP slopes.csv; python table.py slopes.csv table.csv
# 3. (stop 39) the shock tubes' clumpy rows and the fractals at 2e5, seed 1:
#    for scene in st-m10-clumps0.1 st-m20-clumps0.1 st-m10-clumps0.2 st-m20-clumps0.2 \
#                 sp-fractal2.7 sp-fractal2.2; do run $scene 200000 1 ""; done
#    measured with measure.sh (--times 0.35 for Mach 10, 0.15 for Mach 20, 0.3 for the fractals)
# 4. (stop 40) seeds 2-5 of both fractals at 1e5, measured with measure.sh (t = 0.3):
#    for scene in sp-fractal2.7 sp-fractal2.2; do for seed in 2 3 4 5; do
#      run $scene 100000 $seed ""; done; done
