# Found automatically by Snakemake (profiles/default beside the Snakefile or in the working
# directory); `--workflow-profile none` ignores it. Command-line options override it.
cores: 2
printshellcmds: true
rerun-incomplete: true
keep-going: false
show-failed-logs: true
# Snakemake re-runs its scheduler every second by default (max-jobs-per-timespan 100/1s), and
# every pass looks up the inputs of every ready job: on the default's 433 jobs that grew to a
# whole core of the two (py-spy: JobScheduler.update_input_sizes). A finished job wakes the
# scheduler anyway; one pass every 10 s besides that costs ~7 s of wall time on 400 one-second
# jobs (benchmarks/2026-12-21-scheduler).
max-jobs-per-timespan: "1000/10s"
# The ILP scheduler (Snakemake's default where PuLP is installed, as here) builds and solves a
# model of every ready job on every pass; the greedy one takes them by priority (the rules'
# `priority`) then input size. On benchmarks/2026-12-21-scheduler's 400 jobs Snakemake used
# 7.7 + 1.4 s of CPU greedy against 16.3 + 2.7 s ILP (2026-12-24, this VM).
scheduler: greedy
