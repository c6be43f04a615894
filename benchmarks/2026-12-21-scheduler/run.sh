#!/bin/bash
# usage: run.sh TAG [snakemake options], e.g. run.sh default; run.sh per10s --max-jobs-per-timespan 1000/10s
# Runs Snakefile (200 one-second jobs after 200 instant ones, 2 cores) in a scratch folder and
# prints the wall time and the CPU time of Snakemake and its jobs.
here=$(cd "$(dirname "$0")" && pwd); tag=$1; shift
d=$(mktemp -d); cp "$here/Snakefile" "$d"; cd "$d"; echo x > common.txt
/usr/bin/time -f "$tag wall %e s user %U s sys %S s" snakemake --cores 2 -q "$@" > /dev/null 2> log.txt
tail -1 log.txt; rm -rf "$d"
