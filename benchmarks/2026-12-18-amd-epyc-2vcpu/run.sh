#!/usr/bin/env bash
# The side-by-side measurements of issue 13's closing note, in the order they were run, on the
# project's 2-vCPU AMD EPYC (znver3).  Baseline: 54f3e24, the issue's starting commit.
set -euo pipefail
cd "$(dirname "$0")/../.."
D=benchmarks/2026-12-18-amd-epyc-2vcpu
.venv/bin/python -m galsph.bench --baseline 54f3e24 --case uniform --n 100000 --threads 2 --repeats 5 --rounds 3 --out $D/uniform_1e5.csv
.venv/bin/python -m galsph.bench --baseline 54f3e24 --case uniform --n 1000000 --threads 2 --repeats 3 --rounds 2 --out $D/uniform_1e6.csv
.venv/bin/python -m galsph.bench --baseline 54f3e24 --case clumped --n 100000 --threads 1 --repeats 5 --rounds 2 --out $D/clumped_1e5_t1.csv
.venv/bin/python -m galsph.bench --baseline 54f3e24 --case clumped --n 100000 --threads 2 --repeats 5 --rounds 2 --out $D/clumped_1e5_t2.csv
.venv/bin/python -m galsph.bench --baseline 54f3e24 --disk --n 100000 --temperature 50 --threads 2 --rounds 2 --out $D/disk_1e5_50K.csv
.venv/bin/python -m galsph.bench --baseline 54f3e24 --disk --n 100000 --temperature 10000 --threads 2 --rounds 2 --out $D/disk_1e5_1e4K.csv
# the 1e6-particle 50 K disk, the current engine alone: 20 Myr after a 10 Myr start
.venv/bin/python -m galsph.bench --disk --n 1000000 --temperature 50 --threads 2 --warm-myr 10 --myr 20 --out $D/disk_1e6_50K.csv
# the disk's force criterion (galsph disk --force-criterion)
.venv/bin/python $D/disk_timestep_study.py $D/disk_timestep_study.csv
# the scaling chart
.venv/bin/python -m galsph.bench --scaling --baseline 54f3e24 --out $D/scaling.csv
