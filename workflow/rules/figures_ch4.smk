"""Figures and tables of the disk runs: thesis Chapter 4 (Sections 4.5-4.8) and the dynamics of
the two-phase disk (Section 6.2).

results/figures/fig4_{3..22}.png|csv   Figs 4.3-4.22 (4.7 and 4.12 drawn from data), each with
                                       the CSV it plots (fig4_11_numbers.csv: t_arm and the
                                       clump spacing estimate of Section 4.7.2;
                                       fig4_2{0,1}_members.csv: the clump traced)
results/figures/fig6_{1,2,3}.png|csv   Figs 6.1-6.3
results/tables/disk_summary.csv        one row per disk run: contrast, shock offset, peak
                                       density, in-arm dispersion, clump and spur spacing, N,
                                       simulated time, wall time
results/tables/ch6_two_phase.csv       the Section 6.2 findings beside ours
results/tables/ch4_thesis_comparison.csv  the findings of Chapter 4 and Section 6.2, ours beside
results/figures/ch4_convergence.png|csv   contrast and peak density against N and CPU time
results/figures/disk_rings.png|csv     rings or arms: Sigma(R) measures of every snapshot of every
                                       disk run against time, beside Phantom's 50 K disks

Config `chapter4.runs` names the disk run (config disk.runs) of each role (t50: the 50 K run,
tracks: the run with frequent snapshots, ...); each figure takes the snapshots of its roles
nearest the thesis's times, so a product depends only on the snapshots it reads, and a
product whose roles are not configured is not made.
"""

for _product, (_module, _spec, _extra, _options) in CH4_MADE.items():

    rule:
        name:
            f"ch4_{_product}"
        input:
            ch4_figure_inputs(_spec),
        output:
            png=f"results/figures/{_product}.png",
            csv=f"results/figures/{_product}.csv",
            extra=[f"results/figures/{e}" for e in _extra],
        log:
            f"logs/figures/{_product}.log",
        benchmark:
            f"logs/figures/{_product}.benchmark.tsv"
        params:
            module=_module,
            product=_product,
            options=f"{ch4_figure_options(_spec)} {_options}".strip(),
        threads: CH4["threads"]
        resources:
            mem_mb=CH4["mem_mb"],
            runtime=CH4["runtime"],
        conda:
            "../envs/galsph.yaml"
        shell:
            "python -m galsph.plots.{params.module} {params.product} --snapshots {input}"
            " {params.options} --threads {threads} --out {output.png} > {log} 2>&1"


rule ch4_fig4_10:
    input:
        settled_path(CH4["settled"]) if CH4.get("settled") else [],
    output:
        png="results/figures/fig4_10.png",
        csv="results/figures/fig4_10.csv",
    log:
        "logs/figures/fig4_10.log",
    benchmark:
        "logs/figures/fig4_10.benchmark.tsv",
    params:
        t_end=CH4["fig4_10_t_end"],
    threads: 1
    resources:
        mem_mb=CH4["mem_mb"],
        runtime=CH4["runtime"],
    conda:
        "../envs/galsph.yaml"
    shell:
        "python -m galsph.plots.ch4 fig4_10 --settled {input} --t-end {params.t_end}"
        " --out {output.png} > {log} 2>&1"


rule ch4_disk_summary:
    input:
        ring=[disk_snapshot(n, ch4_time(n, CH4["ring_time"])) for n in SPIRAL_RUNS],
        spur=[disk_snapshot(n, ch4_time(n, CH4["spur_time"])) for n in SPIRAL_RUNS],
    output:
        "results/tables/disk_summary.csv",
    log:
        "logs/tables/disk_summary.log",
    benchmark:
        "logs/tables/disk_summary.benchmark.tsv",
    params:
        ring_time=CH4["ring_time"],
        spur_time=CH4["spur_time"],
        disk_threads=DISK["threads"],
        benchmarks="logs/disk",
    threads: CH4["threads"]
    resources:
        mem_mb=CH4["mem_mb"],
        runtime=CH4["runtime"],
    conda:
        "../envs/galsph.yaml"
    shell:
        "python -m galsph.plots.ch4 disk_summary"
        " --ring-snapshots {input.ring} --spur-snapshots {input.spur}"
        " --benchmarks-dir {params.benchmarks} --run-threads {params.disk_threads}"
        " --threads {threads} --out {output} > {log} 2>&1"


rule ch6_two_phase:
    input:
        two_phase=ch4_snapshot("two_phase", 100) if "two_phase" in CH4_ROLES else [],
        single=ch4_snapshot("t50", 100) if "t50" in CH4_ROLES else [],
    output:
        "results/tables/ch6_two_phase.csv",
    log:
        "logs/tables/ch6_two_phase.log",
    benchmark:
        "logs/tables/ch6_two_phase.benchmark.tsv",
    threads: 1
    resources:
        mem_mb=CH4["mem_mb"],
        runtime=CH4["runtime"],
    conda:
        "../envs/galsph.yaml"
    shell:
        "python -m galsph.plots.ch6 ch6_two_phase --two-phase {input.two_phase}"
        " --single-phase {input.single} --out {output} > {log} 2>&1"


rule ch4_thesis_comparison:
    input:
        **ch4_comparison_inputs(),
    output:
        "results/tables/ch4_thesis_comparison.csv",
    log:
        "logs/tables/ch4_thesis_comparison.log",
    benchmark:
        "logs/tables/ch4_thesis_comparison.benchmark.tsv",
    params:
        roles=" ".join(f"{k}={v}" for k, v in sorted(CH4_ROLES.items())),
        optional=" ".join(f"--{k.replace('_', '-')} {v}"
                          for k, v in ch4_comparison_inputs().items() if k != "summary"),
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    conda:
        "../envs/galsph.yaml"
    shell:
        "python -m galsph.plots.ch4 ch4_comparison --summary {input.summary}"
        " --roles {params.roles} {params.optional} --out {output} > {log} 2>&1"


rule ch4_convergence:
    input:
        [disk_snapshot(n, ch4_time(n, CH4["ring_time"])) for n in CH4_CONVERGENCE],
    output:
        png="results/figures/ch4_convergence.png",
        csv="results/figures/ch4_convergence.csv",
    log:
        "logs/figures/ch4_convergence.log",
    benchmark:
        "logs/figures/ch4_convergence.benchmark.tsv",
    params:
        ring_time=CH4["ring_time"],
        disk_threads=DISK["threads"],
        benchmarks="logs/disk",
    threads: CH4["threads"]
    resources:
        mem_mb=CH4["mem_mb"],
        runtime=CH4["runtime"],
    conda:
        "../envs/galsph.yaml"
    shell:
        "python -m galsph.plots.ch4 ch4_convergence --snapshots {input}"
        " --benchmarks-dir {params.benchmarks} --run-threads {params.disk_threads}"
        " --threads {threads} --out {output.png} > {log} 2>&1"


rule ch4_disk_rings:
    input:
        [disk_snapshot(n, t) for n, run in SPIRAL_RUNS.items() for t in disk_times(run)],
    output:
        png="results/figures/disk_rings.png",
        csv="results/figures/disk_rings.csv",
    log:
        "logs/figures/disk_rings.log",
    benchmark:
        "logs/figures/disk_rings.benchmark.tsv",
    threads: 1
    resources:
        mem_mb=CH4["mem_mb"],
        runtime=CH4["runtime"],
    conda:
        "../envs/galsph.yaml"
    shell:
        "python -m galsph.plots.disk_rings --snapshots {input} --out {output.png} > {log} 2>&1"
