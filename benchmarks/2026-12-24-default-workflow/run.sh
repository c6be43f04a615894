#!/bin/bash
# Time the default workflow from a clean folder: a fresh clone of REV, the README's first
# command under /usr/bin/time -v, then every job's Snakemake benchmark file gathered into CSV.
# Usage: run.sh REV WORKDIR   (nothing else should run meanwhile: it takes both cores ~1 h)
set -euo pipefail
rev=$1
work=$2
here=$(cd "$(dirname "$0")" && pwd)
repo=$(git -C "$here" rev-parse --show-toplevel)
rm -rf "$work"
git clone -q "$repo" "$work"
cd "$work"
git checkout -q "$rev"
date -u +"start %FT%TZ" > timing.txt
/usr/bin/time -v -o time_v.txt bash -c \
  "python3 -m venv .venv && .venv/bin/pip install -q -e . && .venv/bin/snakemake --cores 2" \
  > snakemake_stdout.txt 2> snakemake_stderr.txt
date -u +"end %FT%TZ" >> timing.txt
.venv/bin/python "$here/gather.py" logs "$work"
