"""Colliding-flow shock tubes of thesis Sections 2.3-2.5: one netCDF snapshot per run, and its
history (max alpha, layers past x = 0, shock density against time).

Each sweep of config `shocktube.sweeps` is a Paramspace (workflow/rules/common.smk); its runs
are results/shocktube/<sweep>/<run>.nc and results/shocktube/<sweep>/history/<run>.nc, where
<run> spells out every option of the run.  A run stopped by an engine guard is recorded, not
failed: both files then carry status=guard with the guard's message (the Courant study of
Chapter 2 needs such runs); the Chapter 2 products report the status of every run they use.
"""


rule shocktube:
    output:
        snapshot="results/shocktube/{sweep}/{run}.nc",
        history="results/shocktube/{sweep}/history/{run}.nc",
    log:
        "logs/shocktube/{sweep}/{run}.log",
    benchmark:
        "logs/shocktube/{sweep}/{run}.benchmark.tsv"
    wildcard_constraints:
        sweep=r"[^/]+",
        run=r"[^/]+",
    params:
        options=shocktube_options,
        samples=config["shocktube"]["history_samples"],
    threads: config["shocktube"]["threads"]
    resources:
        mem_mb=config["shocktube"]["mem_mb"],
        runtime=config["shocktube"]["runtime"],
    conda:
        "../envs/galsph.yaml"
    shell:
        "galsph shocktube {params.options} --threads {threads} --no-progress"
        " --history {output.history} --history-samples {params.samples} --on-guard record"
        " --out {output.snapshot} > {log} 2>&1"
