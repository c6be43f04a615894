#!/bin/bash
# The runs of this study (issue 17, part 2), one thread each, in OUT:
#   a live stellar disk of 5e4 stars (the model's defaults: 3e10 Msun, R_d = 3 kpc, Q = 1.3)
#   for 250 Myr; two-phase gas of 1e5 particles in its potential, from circular orbits of the
#   axisymmetric potential, for 200 Myr; the same gas (settled with the spiral, as the
#   workflow's two-phase run) in the fixed spiral for 200 Myr; Fig 7.2 and its chart.
set -euo pipefail
out=${1:?OUT}
mkdir -p "$out"
cd "$out"
galsph stellar-disk --n 50000 --t-end 250 --dt 0.5 --snapshot-every 5 --out-dir stars \
  --threads 1 --no-progress
galsph settle --n 100000 --no-spiral --out settled_axisymmetric.nc --threads 1
galsph ics --settled settled_axisymmetric.nc --two-phase --out ics_axisymmetric.nc
galsph settle --n 100000 --out settled.nc --threads 1
galsph ics --settled settled.nc --two-phase --out ics.nc
galsph disk --ics ics_axisymmetric.nc --two-phase --t-end 200 --snapshot-every 10 \
  --out-dir gas_live --stellar-disk stars --threads 1 --no-progress
galsph disk --ics ics.nc --two-phase --t-end 200 --snapshot-every 10 --out-dir gas_fixed \
  --threads 1 --no-progress
python -m galsph.plots.ch7 fig7_2 --gas gas_live/snapshot_0130.00Myr.nc \
  --stars stars/stars_0130.00Myr.nc --compare gas_fixed/snapshot_0130.00Myr.nc --out fig7_2.png
python -m galsph.plots.ch7 spiral_modes --gas-run gas_live --stars-run stars \
  --compare-run gas_fixed --out fig7_2_modes.png
