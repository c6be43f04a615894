#!/bin/bash
# The group walk of galsph's tree gravity side by side with the per-particle walk it replaced
# (OLD, default ca827bc) and with pytreegrav, in one run on one machine:
#   bash run.sh [OLD]        (from this folder, with the project's .venv and pytreegrav installed)
# Writes accuracy_{old,new}.csv and cost_{old,new}.csv (benchmarks/2026-12-24-gravity/run.py,
# each revision's own copy) and points_{old,new}.csv (points.py: the live stellar disk's call).
set -euo pipefail
old=${1:-ca827bc}
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
py="$root/.venv/bin/python"
tree=$(mktemp -d)
trap 'rm -rf "$tree"' EXIT
git -C "$root" archive "$old" | tar -x -C "$tree"
for which in old new; do
    if [ $which = old ]; then src="$tree"; else src="$root"; fi
    run="$src/benchmarks/2026-12-24-gravity/run.py"
    PYTHONPATH="$src/src" "$py" "$run" accuracy --n 20000 --out "$here/accuracy_$which.csv"
    PYTHONPATH="$src/src" "$py" "$run" cost --max-n 1000000 --threads 2 \
        --accuracy "$here/accuracy_$which.csv" --out "$here/cost_$which.csv"
    PYTHONPATH="$src/src" "$py" "$here/points.py" --out "$here/points_$which.csv"
done
