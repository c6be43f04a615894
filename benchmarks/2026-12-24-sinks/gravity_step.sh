#!/bin/bash
# The cost of self-gravity in a disk step, two revisions side by side on one machine: the
# default's 1e5-particle 100 K disk from its initial conditions, 0-2 Myr, 2 threads, with
# --self-gravity; each revision once to warm numba's cache, then alternately, three times each.
# Usage: gravity_step.sh OLD_REV NEW_REV ICS.nc OUT_DIR
set -euo pipefail
old=$1
new=$2
ics=$3
out=$4
here=$(cd "$(dirname "$0")" && pwd)
repo=$(git -C "$here" rev-parse --show-toplevel)
python=$repo/.venv/bin/python
mkdir -p "$out"
for rev in "$old" "$new"; do
  rm -rf "$out/tree-$rev"
  git -C "$repo" worktree add -f --detach "$out/tree-$rev" "$rev" > /dev/null
done
run() {  # run REV LABEL
  rm -rf "$out/run"
  PYTHONPATH="$out/tree-$1/src" "$python" -m galsph disk --ics "$ics" --temperature 100 \
    --t-end 2 --snapshot-every 2 --self-gravity --threads 2 --no-progress \
    --out-dir "$out/run" > /dev/null 2>&1
  tail -1 "$out/run/run_log.csv" | sed "s/^/$1,$2,/" >> "$out/runs.csv"
}
rm -f "$out/runs.csv"
run "$old" warm
run "$new" warm
for k in 1 2 3; do
  run "$old" "$k"
  run "$new" "$k"
done
header=$(head -1 "$out/run/run_log.csv")
sed -i "1i rev,repeat,$header" "$out/runs.csv"
for rev in "$old" "$new"; do
  git -C "$repo" worktree remove --force "$out/tree-$rev"
done
