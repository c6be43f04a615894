"""Self-gravitating disks (thesis Section 7.2, Fig 7.1; issue 17).

results/figures/fig7_1.png|csv           Fig 7.1: the disk with self-gravity beside the same gas
                                         without it, and Toomre's Q(R) of each
results/figures/fig7_1_numbers.csv       Q(R), the arm measures and the mass in sinks
results/figures/gravity_collapse.png|csv the mass in sinks against time for several disk masses
results/figures/gravity_collapse_toomre.csv  Q(R) of each at its start

Config `gravity.fig7_1` names the self-gravitating run (of config disk.runs), the run without
self-gravity it is drawn beside and the time; `gravity.collapse` the runs (with sinks) of the
collapse chart.  The runs themselves are disk runs (workflow/rules/disk.smk) with
`self_gravity`, `disk_mass` and the sink options.
"""

if GRAVITY_FIG7_1:
    _F71 = GRAVITY_FIG7_1

    rule fig7_1:
        input:
            [disk_snapshot(_F71["run"], _F71["time"])]
            + ([disk_snapshot(_F71["compare"], _F71["time"])] if _F71.get("compare") else []),
        output:
            png="results/figures/fig7_1.png",
            csv="results/figures/fig7_1.csv",
            numbers="results/figures/fig7_1_numbers.csv",
        log:
            "logs/figures/fig7_1.log",
        benchmark:
            "logs/figures/fig7_1.benchmark.tsv"
        threads: 1
        resources:
            mem_mb=GRAVITY["mem_mb"],
            runtime=GRAVITY["runtime"],
        conda:
            "../envs/galsph.yaml"
        shell:
            "python -m galsph.plots.ch7 fig7_1 --snapshots {input} --out {output.png} > {log} 2>&1"


if GRAVITY["collapse"]:

    rule gravity_collapse:
        input:
            [disk_snapshot(name, t) for name in GRAVITY["collapse"]
             for t in disk_times(DISK_RUNS[name])],
        output:
            png="results/figures/gravity_collapse.png",
            csv="results/figures/gravity_collapse.csv",
            toomre="results/figures/gravity_collapse_toomre.csv",
        log:
            "logs/figures/gravity_collapse.log",
        benchmark:
            "logs/figures/gravity_collapse.benchmark.tsv"
        params:
            runs=" ".join(f"results/disk/{name}" for name in GRAVITY["collapse"]),
        threads: 1
        resources:
            mem_mb=GRAVITY["mem_mb"],
            runtime=GRAVITY["runtime"],
        conda:
            "../envs/galsph.yaml"
        shell:
            "python -m galsph.plots.ch7 collapse --runs {params.runs} --out {output.png}"
            " > {log} 2>&1"
