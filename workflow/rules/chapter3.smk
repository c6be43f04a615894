"""Thesis Chapter 3: shocks of uniform, clumpy and fractal gas and their velocity dispersion.

results/ch3/runs/<scene>_n<N>_s<seed>/t<time>.nc   snapshots of one run (galsph ch3-run)
results/ch3/dispersion/<scene>_n<N>_s<seed>.csv    sigma against size (galsph dispersion),
                                                   on each rule of dispersion.selections
results/ch3/mass_loading/<distribution>.csv        semi-analytic sigma(r) over seeds (Section 3.2.6)
results/figures/fig3_<k>.png|csv                   Figs 3.1-3.16
results/tables/table3_1.csv                        Table 3.1, our slopes beside the thesis's
results/tables/ch3_*.csv, results/figures/ch3_convergence.png|csv
                                                   cost of each scene, fractal dimensions and
                                                   filling factors, mass-loading slopes, eq 3.2,
                                                   slope against N and time
"""

include: "chapter3_helpers.smk"


rule ch3_run:
    output:
        directory("results/ch3/runs/{scene}_n{n}_s{seed}"),
    log:
        "logs/ch3/runs/{scene}_n{n}_s{seed}.log",
    benchmark:
        "logs/ch3/runs/{scene}_n{n}_s{seed}.benchmark.tsv"
    wildcard_constraints:
        scene=r"(st|sp)-[a-z0-9.-]+",
        n=r"\d+",
        seed=r"\d+",
    params:
        crossings=CH3["settle"]["crossings"],
        segments=CH3["settle"]["segments"],
    threads: CH3["threads"]
    resources:
        mem_mb=CH3["mem_mb"],
        runtime=CH3["runtime"],
    conda:
        "../envs/galsph.yaml"
    shell:
        "galsph ch3-run --scene {wildcards.scene} --n {wildcards.n} --seed {wildcards.seed}"
        " --settle-crossings {params.crossings} --settle-segments {params.segments}"
        " --threads {threads} --no-progress --out-dir {output} > {log} 2>&1"


rule ch3_dispersion:
    input:
        "results/ch3/runs/{run}",
    output:
        "results/ch3/dispersion/{run}.csv",
    log:
        "logs/ch3/dispersion/{run}.log",
    benchmark:
        "logs/ch3/dispersion/{run}.benchmark.tsv"
    params:
        d=CH3["dispersion"],
        selections=" ".join(CH3["dispersion"]["selections"]),
        los=lambda wildcards: (f"--los-step {CH3['dispersion']['los_step']}"
                               if "oblique" in wildcards.run else ""),
    threads: CH3["threads"]
    resources:
        mem_mb=CH3["mem_mb"],
        runtime=30,
    conda:
        "../envs/galsph.yaml"
    shell:
        "galsph dispersion --run-dir {input} --out {output} --size-min {params.d[size_min]}"
        " --size-max {params.d[size_max]} --n-sizes {params.d[n_sizes]}"
        " --max-regions {params.d[max_regions]} --min-particles {params.d[min_particles]}"
        " --selection {params.selections} {params.los} --threads {threads} > {log} 2>&1"


rule ch3_mass_loading:
    output:
        "results/ch3/mass_loading/{distribution}.csv",
    log:
        "logs/ch3/mass_loading/{distribution}.log",
    benchmark:
        "logs/ch3/mass_loading/{distribution}.benchmark.tsv"
    wildcard_constraints:
        distribution=r"clumps0\.1|fractal2\.2|fractal2\.7",
    params:
        ml=CH3["mass_loading"],
        n=lambda wildcards: (CH3["mass_loading"]["n_fractal"] or 0
                             if "fractal" in wildcards.distribution
                             else CH3["mass_loading"]["n"]),
        d=CH3["dispersion"],
    threads: CH3["threads"]
    resources:
        mem_mb=CH3["mem_mb"],
        runtime=60,
    conda:
        "../envs/galsph.yaml"
    shell:
        "galsph mass-loading --distribution {wildcards.distribution} --n {params.n}"
        " --seeds {params.ml[n_seeds]} --cell {params.ml[cell]}"
        " --size-min {params.d[size_min]} --size-max {params.d[size_max]}"
        " --n-sizes {params.d[n_sizes]} --max-regions {params.d[max_regions]}"
        " --min-particles {params.ml[min_cells]} --threads {threads}"
        " --out {output} > {log} 2>&1"


rule ch3_product:
    input:
        unpack(ch3_product_inputs),
    output:
        png="results/figures/{product}.png",
        csv="results/figures/{product}.csv",
    log:
        "logs/figures/{product}.log",
    benchmark:
        "logs/figures/{product}.benchmark.tsv",
    wildcard_constraints:
        product=r"fig3_\d+|ch3_convergence",
    params:
        fit=CH3["dispersion"],
        analytic=CH3["analytic"],
    threads: 1
    resources:
        mem_mb=CH3["mem_mb"],
        runtime=30,
    conda:
        "../envs/galsph.yaml"
    shell:
        "python -m galsph.plots.ch3 {wildcards.product} --runs {input.runs}"
        " --dispersion {input.disp} --mass-loading {input.ml}"
        " --fit-min-h {params.fit[fit_min_h]} --fit-max {params.fit[fit_max]}"
        " --n-collisions {params.analytic[n_collisions]} --seed {params.analytic[seed]}"
        " --out {output.png} > {log} 2>&1"


rule ch3_table3_1:
    input:
        runs=lambda wildcards: [f"results/ch3/runs/{r}" for r in ch3_runs(CH3_TABLE_SCENES)],
        disp=lambda wildcards: ch3_disp(CH3_TABLE_SCENES),
    output:
        "results/tables/table3_1.csv",
    log:
        "logs/tables/table3_1.log",
    benchmark:
        "logs/tables/table3_1.benchmark.tsv",
    params:
        fit=CH3["dispersion"],
    threads: 1
    resources:
        mem_mb=CH3["mem_mb"],
        runtime=30,
    conda:
        "../envs/galsph.yaml"
    shell:
        "python -m galsph.plots.ch3 table3_1 --runs {input.runs} --dispersion {input.disp}"
        " --fit-min-h {params.fit[fit_min_h]} --fit-max {params.fit[fit_max]}"
        " --out {output} > {log} 2>&1"


rule ch3_cost:
    input:
        runs=lambda wildcards: [f"results/ch3/runs/{r}" for r in ch3_runs()],
    output:
        "results/tables/ch3_cost.csv",
    log:
        "logs/tables/ch3_cost.log",
    benchmark:
        "logs/tables/ch3_cost.benchmark.tsv",
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    conda:
        "../envs/galsph.yaml"
    shell:
        "python -m galsph.plots.ch3 ch3_cost --runs {input.runs} --out {output} > {log} 2>&1"


rule ch3_fractals:
    output:
        "results/tables/ch3_fractals.csv",
    log:
        "logs/tables/ch3_fractals.log",
    benchmark:
        "logs/tables/ch3_fractals.benchmark.tsv",
    params:
        seeds=CH3["mass_loading"]["n_seeds"],
    threads: 1
    resources:
        mem_mb=CH3["mem_mb"],
        runtime=30,
    conda:
        "../envs/galsph.yaml"
    shell:
        "python -m galsph.plots.ch3 ch3_fractals --n-seeds {params.seeds} --out {output}"
        " > {log} 2>&1"


rule ch3_mass_loading_table:
    input:
        ml=[f"results/ch3/mass_loading/{d}.csv" for d in CH3_ML],
        disp=lambda wildcards: ch3_disp(["sp-clumps0.1", "sp-fractal2.2", "sp-fractal2.7"]),
    output:
        "results/tables/ch3_mass_loading.csv",
    log:
        "logs/tables/ch3_mass_loading.log",
    benchmark:
        "logs/tables/ch3_mass_loading.benchmark.tsv",
    params:
        fit=CH3["dispersion"],
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    conda:
        "../envs/galsph.yaml"
    shell:
        "python -m galsph.plots.ch3 ch3_mass_loading --mass-loading {input.ml}"
        " --dispersion {input.disp} --fit-min-h {params.fit[fit_min_h]}"
        " --fit-max {params.fit[fit_max]} --out {output} > {log} 2>&1"
