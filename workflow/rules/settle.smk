"""Test-particle settling and SPH initial conditions of the disk (thesis Section 4.5), with the
potential and settling figures of Chapter 4 (Figs 4.1, 4.2).

results/settle/n<N>_arms<K>[_<potential>].nc   test particles settled in the K-armed potential
                                 (galsph settle; _corotation11: that named variant;
                                 _axisymmetric: the printed one without its spiral)
results/ics/<name>.nc            3D SPH initial conditions of config `ics.sets` (galsph ics)
results/figures/fig4_1.png|csv   disk + 10 x spiral potential (Fig 4.1)
results/figures/fig4_2.png|csv   settled test particles (Fig 4.2)
results/tables/potential.csv     the numbers Sections 4.3-4.5 quote about the potential, and ours
"""

rule settle:
    output:
        "results/settle/n{n}_arms{arms}{variant}.nc",
    log:
        "logs/settle/n{n}_arms{arms}{variant}.log",
    benchmark:
        "logs/settle/n{n}_arms{arms}{variant}.benchmark.tsv"
    wildcard_constraints:
        n=r"\d+",
        arms=r"\d+",
        variant=r"(_corotation11|_axisymmetric)?",
    params:
        potential=lambda wildcards: ("corotation11" if wildcards.variant == "_corotation11"
                                     else POTENTIAL),
        spiral=lambda wildcards: " --no-spiral" if wildcards.variant == "_axisymmetric" else "",
        switch_on=SETTLE["switch_on"],
        seed=SETTLE["seed"],
        dt=SETTLE["dt"],
        t_settle=(f"--t-settle {SETTLE['t_settle']}" if SETTLE["t_settle"] is not None
                  else ""),
        spiral_ramp=(f"--spiral-ramp {SETTLE['spiral_ramp']}"
                     if SETTLE["spiral_ramp"] is not None else ""),
    threads: SETTLE["threads"]
    priority: LONG_CHAIN_PRIORITY
    resources:
        mem_mb=SETTLE["mem_mb"],
        runtime=SETTLE["runtime"],
    conda:
        "../envs/galsph.yaml"
    shell:
        "galsph settle --n {wildcards.n} --n-arms {wildcards.arms} --seed {params.seed}"
        " --potential {params.potential}{params.spiral} --switch-on {params.switch_on}"
        " --dt {params.dt} {params.t_settle} {params.spiral_ramp} --threads {threads}"
        " --no-progress"
        " --out {output} > {log} 2>&1"


rule ics:
    input:
        ics_settled,
    output:
        "results/ics/{name}.nc",
    log:
        "logs/ics/{name}.log",
    benchmark:
        "logs/ics/{name}.benchmark.tsv"
    params:
        options=ics_options,
        seed=ICS["seed"],
        scale_height=ICS["scale_height"],
        dispersion=ICS["dispersion"],
    threads: ICS["threads"]
    priority: LONG_CHAIN_PRIORITY
    resources:
        mem_mb=ICS["mem_mb"],
        runtime=ICS["runtime"],
    conda:
        "../envs/galsph.yaml"
    shell:
        "galsph ics --settled {input} {params.options} --seed {params.seed}"
        " --scale-height {params.scale_height} --dispersion {params.dispersion}"
        " --threads {threads} --out {output} > {log} 2>&1"


rule fig4_1:
    output:
        png="results/figures/fig4_1.png",
        csv="results/figures/fig4_1.csv",
    log:
        "logs/figures/fig4_1.log",
    benchmark:
        "logs/figures/fig4_1.benchmark.tsv",
    params:
        spacing=SETTLE["fig4_1_spacing"],
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    conda:
        "../envs/galsph.yaml"
    shell:
        "python -m galsph.plots.ch4 fig4_1 --spacing {params.spacing} --out {output.png}"
        " > {log} 2>&1"


rule fig4_2:
    input:
        settled_path(SETTLE["fig4_2_n"]),
    output:
        png="results/figures/fig4_2.png",
        csv="results/figures/fig4_2.csv",
    log:
        "logs/figures/fig4_2.log",
    benchmark:
        "logs/figures/fig4_2.benchmark.tsv",
    params:
        shown=SETTLE["fig4_2_shown"],
    threads: 1
    resources:
        mem_mb=2000,
        runtime=10,
    conda:
        "../envs/galsph.yaml"
    shell:
        "python -m galsph.plots.ch4 fig4_2 --settled {input} --shown {params.shown}"
        " --out {output.png} > {log} 2>&1"


rule potential_table:
    output:
        "results/tables/potential.csv",
    log:
        "logs/tables/potential.log",
    benchmark:
        "logs/tables/potential.benchmark.tsv",
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    conda:
        "../envs/galsph.yaml"
    shell:
        "python -m galsph.plots.ch4 potential_table --out {output} > {log} 2>&1"
