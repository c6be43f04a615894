#!/bin/bash
# Fig 2.9 (isothermal Mach 20, t = 0.25, unaligned lattice) with and without the neighbour
# floor, four schemes, at RES (default 8), one thread per run, two runs at a time; then the
# ch2_neighbour_floor product. Run from the repository root:
#   bash benchmarks/2026-12-21-ch2-failures/fig2_9/fig2_9.sh [RES]
set -euo pipefail
res=${1:-8}
here=benchmarks/2026-12-21-ch2-failures/fig2_9
runs=$(mktemp -d)
for scheme in sph xsph asph axsph; do
  for floor in 0 30; do
    echo ".venv/bin/galsph shocktube --scheme $scheme --lattice unaligned --eos isothermal \
      --v0 10 --resolution $res --t-end 0.25 --min-neighbours $floor --threads 1 --no-progress \
      --out $runs/${scheme}_$floor.nc"
  done
done | xargs -P 2 -I{} bash -c "{}"
.venv/bin/galsph chapter2 ch2_neighbour_floor --snapshots $runs/*.nc --out $here/neighbour_floor_res$res.png
rm -rf "$runs"
