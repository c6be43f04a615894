"""Tables and figures of thesis Chapter 2 from the shock-tube runs (galsph chapter2).

results/tables/table2_<N>.csv (+ _cells.csv)   Tables 2.1-2.4, ours beside the thesis's per cell
results/tables/penetration_calibration.csv     free-streaming layer counts vs the thesis's 9, 18
                 (+ _spacing.csv)              the x-layer spacings that would give 9 and 18
results/figures/fig2_<N>.png (+ .csv, _numbers.csv)   Figs 2.1-2.11: what is plotted, and the
                                               numbers the thesis quotes beside ours
results/figures/ch2_*.png (+ .csv, _numbers.csv)      speed against accuracy (Mach 2, 20),
                                               penetration against Mach, Courant limits, source term

Each product reads every run of the sweeps listed for it in CH2_PRODUCTS (common.smk) and is
made when the config defines those sweeps.
"""


rule chapter2_table:
    input:
        snapshots=lambda wc: ch2_runs(wc, "snapshot"),
        histories=lambda wc: ch2_runs(wc, "history"),
    output:
        table="results/tables/{product}.csv",
        cells="results/tables/{product}_cells.csv",
    log:
        "logs/chapter2/{product}.log",
    benchmark:
        "logs/chapter2/{product}.benchmark.tsv",
    wildcard_constraints:
        product=r"table2_\d+",
    params:
        command=ch2_command,
    threads: 1
    resources:
        mem_mb=CH2["mem_mb"],
        runtime=CH2["runtime"],
    conda:
        "../envs/galsph.yaml"
    shell:
        "galsph chapter2 {params.command} --histories {input.histories}"
        " --out {output.table} > {log} 2>&1"


rule chapter2_calibration:
    input:
        histories=lambda wc: ch2_runs(wc, "history"),
    output:
        table="results/tables/{product}.csv",
        spacing="results/tables/{product}_spacing.csv",
    log:
        "logs/chapter2/{product}.log",
    benchmark:
        "logs/chapter2/{product}.benchmark.tsv",
    wildcard_constraints:
        product="penetration_calibration",
    params:
        command=ch2_command,
    threads: 1
    resources:
        mem_mb=CH2["mem_mb"],
        runtime=CH2["runtime"],
    conda:
        "../envs/galsph.yaml"
    shell:
        "galsph chapter2 {params.command} --histories {input.histories}"
        " --out {output.table} > {log} 2>&1"


rule chapter2_figure:
    input:
        snapshots=lambda wc: ch2_runs(wc, "snapshot"),
        histories=lambda wc: ch2_runs(wc, "history"),
    output:
        figure="results/figures/{product}.png",
        data="results/figures/{product}.csv",
        numbers="results/figures/{product}_numbers.csv",
    log:
        "logs/chapter2/{product}.log",
    benchmark:
        "logs/chapter2/{product}.benchmark.tsv"
    wildcard_constraints:
        product=r"fig2_\d+|ch2_\w+",
    params:
        command=ch2_command,
    threads: 1
    resources:
        mem_mb=CH2["mem_mb"],
        runtime=CH2["runtime"],
    conda:
        "../envs/galsph.yaml"
    shell:
        "galsph chapter2 {params.command} --snapshots {input.snapshots}"
        " --histories {input.histories} --out {output.figure} > {log} 2>&1"
