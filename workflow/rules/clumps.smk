"""Molecular cloud catalogues (galsph clumps) and the cloud figures and tables of thesis
Sections 5.4 and 6.2.1-6.2.3.

results/clumps/<run>/<method>_t<time>.nc (+ .csv)   CF1 or CF2 at one snapshot (config clumps;
                                                    a zoom's over its own section only)
results/clumps/<run>/lv_t<time>.nc (+ .csv)         CF1 at the l-v threshold (config clumps.lv)
results/figures/fig6_{7,8,9,11}.png                 python -m galsph.plots.clouds
results/figures/fig6_{10,12}.png                    python -m galsph.plots.cloud_spectra
results/figures/fig5_{11..14}.png, fig6_13.png      python -m galsph.plots.lv
results/tables/cloud_spectra.csv                    the mass-spectrum slopes of every catalogue
results/tables/clumps_summary.csv                   the thesis's cloud numbers beside ours
results/tables/clumps_resolution.csv                the catalogues of clumps.resolution_runs
                                                    (one run at several N) against particle mass

Each catalogue is its own target, named by run, method and time, so changing one catalogue in
config clumps.catalogues builds that one and reruns only what reads it (the slopes and the
summary, which read them all).  The finder settings (cell, thresholds) are parameters of every
catalogue job.
"""

_CLUMP_WILDCARDS = dict(clumprun="[A-Za-z0-9_.-]+", method="cf1|cf2",
                        time=r"[0-9]+(\.[0-9]+)?")


rule clumps:
    input:
        h2=lambda w: h2_path(w.clumprun),
        snapshot=lambda w: clump_snapshot(w.clumprun, float(w.time)),
    output:
        nc="results/clumps/{clumprun}/{method}_t{time}.nc",
        csv="results/clumps/{clumprun}/{method}_t{time}.csv",
    log:
        "logs/clumps/{clumprun}/{method}_t{time}.log",
    benchmark:
        "logs/clumps/{clumprun}/{method}_t{time}.benchmark.tsv"
    wildcard_constraints:
        **_CLUMP_WILDCARDS,
    params:
        threshold=lambda w: CLUMPS["thresholds"][w.method],
        cell_pc=CLUMPS["cell_pc"],
        connectivity=CLUMPS["connectivity"],
        extent=lambda w: clump_extent_option(w.clumprun),
    threads: CLUMPS["threads"]
    resources:
        mem_mb=CLUMPS["mem_mb"],
        runtime=CLUMPS["runtime"],
    conda:
        "../envs/galsph.yaml"
    shell:
        "galsph clumps --h2 {input.h2} --snapshot {input.snapshot} --time {wildcards.time}"
        " --method {wildcards.method} --cell-pc {params.cell_pc} --threshold {params.threshold}"
        " --connectivity {params.connectivity} {params.extent} --threads {threads}"
        " --out {output.nc} > {log} 2>&1"


rule clumps_lv:
    input:
        h2=lambda w: h2_path(w.clumprun),
        snapshot=lambda w: clump_snapshot(w.clumprun, float(w.time)),
    output:
        nc="results/clumps/{clumprun}/lv_t{time}.nc",
        csv="results/clumps/{clumprun}/lv_t{time}.csv",
    log:
        "logs/clumps/{clumprun}/lv_t{time}.log",
    benchmark:
        "logs/clumps/{clumprun}/lv_t{time}.benchmark.tsv"
    wildcard_constraints:
        clumprun=_CLUMP_WILDCARDS["clumprun"],
        time=_CLUMP_WILDCARDS["time"],
    params:
        threshold=CLUMPS_LV["threshold"],
        cell_pc=CLUMPS["cell_pc"],
        connectivity=CLUMPS["connectivity"],
        extent=" ".join(str(v) for v in CLUMPS_LV["extent"]),
    threads: CLUMPS["threads"]
    resources:
        mem_mb=CLUMPS["mem_mb"],
        runtime=CLUMPS["runtime"],
    conda:
        "../envs/galsph.yaml"
    shell:
        "galsph clumps --h2 {input.h2} --snapshot {input.snapshot} --time {wildcards.time}"
        " --method cf1 --cell-pc {params.cell_pc} --threshold {params.threshold}"
        " --connectivity {params.connectivity} --extent {params.extent} --threads {threads}"
        " --out {output.nc} > {log} 2>&1"


# --- figures and tables -------------------------------------------------------------------------

_CLOUDS = "python -m galsph.plots.clouds"
_SPECTRA = "python -m galsph.plots.cloud_spectra"
_LV = "python -m galsph.plots.lv"
_CLUMP_T = CLUMPS["time"]
_EXT = lambda e: " ".join(str(v) for v in e)  # noqa: E731
_MADE = clump_figures()

if "fig6_7" in _MADE:

    rule fig6_7:
        input:
            catalogue=clump_figure_catalogue("two", section=True),
            snapshot=clump_snapshot(clump_section_run("two"), _CLUMP_T),
            h2=h2_path(clump_section_run("two")),
        output:
            **clump_figure_outputs("fig6_7"),
        log:
            "logs/figures/fig6_7.log",
        benchmark:
            "logs/figures/fig6_7.benchmark.tsv",
        params:
            section=_EXT(CLUMPS["section"]),
            min_particles=CLUMPS["min_particles"],
        threads: 1
        resources:
            mem_mb=4000,
            runtime=10,
        conda:
            "../envs/galsph.yaml"
        shell:
            f"{_CLOUDS} fig6_7 --catalogue {{input.catalogue}} --snapshot {{input.snapshot}}"
            " --h2 {input.h2} --extent {params.section} --min-particles {params.min_particles}"
            " --out {output.png} > {log} 2>&1"

if "fig6_8" in _MADE:

    rule fig6_8:
        input:
            catalogue=clump_figure_catalogue("single", section=True),
            snapshot=clump_snapshot(clump_section_run("single"), _CLUMP_T),
            h2=h2_path(clump_section_run("single")),
        output:
            **clump_figure_outputs("fig6_8"),
        log:
            "logs/figures/fig6_8.log",
        benchmark:
            "logs/figures/fig6_8.benchmark.tsv",
        params:
            section=_EXT(CLUMPS["section"]),
            min_particles=CLUMPS["min_particles"],
        threads: 1
        resources:
            mem_mb=4000,
            runtime=10,
        conda:
            "../envs/galsph.yaml"
        shell:
            f"{_CLOUDS} fig6_8 --catalogue {{input.catalogue}} --snapshot {{input.snapshot}}"
            " --h2 {input.h2} --extent {params.section} --min-particles {params.min_particles}"
            " --out {output.png} > {log} 2>&1"

if "fig6_9" in _MADE:

    rule fig6_9:
        input:
            two_phase=clump_figure_catalogue("two"),
            single=clump_figure_catalogue("single"),
        output:
            **clump_figure_outputs("fig6_9"),
        log:
            "logs/figures/fig6_9.log",
        benchmark:
            "logs/figures/fig6_9.benchmark.tsv",
        params:
            quarter=_EXT(CLUMPS["quarter"]),
            min_particles=CLUMPS["min_particles"],
        threads: 1
        resources:
            mem_mb=2000,
            runtime=10,
        conda:
            "../envs/galsph.yaml"
        shell:
            f"{_CLOUDS} fig6_9 --two-phase {{input.two_phase}} --single {{input.single}}"
            " --extent {params.quarter} --min-particles {params.min_particles}"
            " --out {output.png} > {log} 2>&1"

if "fig6_11" in _MADE:

    rule fig6_11:
        input:
            catalogue=clump_figure_catalogue("two"),
            snapshot=clump_snapshot(CLUMP_TWO, _CLUMP_T),
        output:
            **clump_figure_outputs("fig6_11"),
        log:
            "logs/figures/fig6_11.log",
        benchmark:
            "logs/figures/fig6_11.benchmark.tsv",
        params:
            min_particles=CLUMPS["min_particles"],
        threads: 1
        resources:
            mem_mb=4000,
            runtime=10,
        conda:
            "../envs/galsph.yaml"
        shell:
            f"{_CLOUDS} fig6_11 --catalogue {{input.catalogue}} --snapshot {{input.snapshot}}"
            " --min-particles {params.min_particles} --out {output.png} > {log} 2>&1"

if "fig6_10" in _MADE:

    rule fig6_10:
        input:
            [clump_figure_catalogue("two"), clump_figure_catalogue("single")],
        output:
            **clump_figure_outputs("fig6_10"),
        log:
            "logs/figures/fig6_10.log",
        benchmark:
            "logs/figures/fig6_10.benchmark.tsv",
        params:
            min_particles=CLUMPS["min_particles"],
        threads: 1
        resources:
            mem_mb=2000,
            runtime=10,
        conda:
            "../envs/galsph.yaml"
        shell:
            f"{_SPECTRA} fig6_10 --catalogues {{input}} --min-particles {{params.min_particles}}"
            " --out {output.png} > {log} 2>&1"

if "fig6_12" in _MADE:

    rule fig6_12:
        input:
            clump_figure_catalogue("two"),
        output:
            **clump_figure_outputs("fig6_12"),
        log:
            "logs/figures/fig6_12.log",
        benchmark:
            "logs/figures/fig6_12.benchmark.tsv",
        params:
            min_particles=CLUMPS["min_particles"],
        threads: 1
        resources:
            mem_mb=2000,
            runtime=10,
        conda:
            "../envs/galsph.yaml"
        shell:
            f"{_SPECTRA} fig6_12 --catalogues {{input}} --min-particles {{params.min_particles}}"
            " --out {output.png} > {log} 2>&1"

if CLUMP_CATALOGUES:

    rule cloud_slopes:
        input:
            clump_catalogue_paths(),
        output:
            "results/tables/cloud_spectra.csv",
        log:
            "logs/tables/cloud_spectra.log",
        benchmark:
            "logs/tables/cloud_spectra.benchmark.tsv",
        params:
            min_particles=CLUMPS["min_particles"],
        threads: 1
        resources:
            mem_mb=2000,
            runtime=10,
        conda:
            "../envs/galsph.yaml"
        shell:
            f"{_SPECTRA} slopes --catalogues {{input}} --min-particles {{params.min_particles}}"
            " --out {output} > {log} 2>&1"

    rule clumps_summary:
        input:
            catalogues=clump_catalogue_paths(),
            spectra="results/tables/cloud_spectra.csv",
            lv=clump_lv_catalogues()[:1] if CLUMP_LV_SINGLE else [],
        output:
            "results/tables/clumps_summary.csv",
        log:
            "logs/tables/clumps_summary.log",
        benchmark:
            "logs/tables/clumps_summary.benchmark.tsv",
        params:
            lv=lambda w, input: f"--lv {input.lv}" if input.lv else "",
            runs=" ".join(f"--{k.replace('_', '-')} {v}" for k, v in
                          (("two_phase_run", CLUMPS["two_phase_run"]),
                           ("single_run", CLUMPS["single_run"]),
                           ("two_phase_section_run", clump_section_run("two")),
                           ("single_section_run", clump_section_run("single"))) if v),
            times=f"--time {CLUMPS['time']} --late-time {CLUMPS['late_time']}",
            section=_EXT(CLUMPS["section"]),
            quarter=_EXT(CLUMPS["quarter"]),
            min_particles=CLUMPS["min_particles"],
        threads: 1
        resources:
            mem_mb=4000,
            runtime=10,
        conda:
            "../envs/galsph.yaml"
        shell:
            f"{_CLOUDS} clumps_summary --catalogues {{input.catalogues}}"
            " --spectra {input.spectra} {params.lv} {params.runs} {params.times}"
            " --section {params.section} --quarter {params.quarter}"
            " --min-particles {params.min_particles} --out {output} > {log} 2>&1"


for _fig, _run in clump_lv_figures():

    rule:
        name:
            _fig
        input:
            catalogue=clump_lv_path(_run, CLUMPS_LV["time"]),
            snapshot=clump_snapshot(_run, CLUMPS_LV["time"]),
        output:
            **clump_figure_outputs(_fig),
        log:
            f"logs/figures/{_fig}.log",
        benchmark:
            f"logs/figures/{_fig}.benchmark.tsv"
        params:
            figure=_fig,
        threads: 1
        resources:
            mem_mb=4000,
            runtime=10,
        conda:
            "../envs/galsph.yaml"
        shell:
            f"{_LV} {{params.figure}} --catalogue {{input.catalogue}}"
            " --snapshot {input.snapshot} --out {output.png} > {log} 2>&1"

if CLUMP_RESOLUTION:

    rule clumps_resolution:
        input:
            clump_resolution_paths(),
        output:
            "results/tables/clumps_resolution.csv",
        log:
            "logs/tables/clumps_resolution.log",
        benchmark:
            "logs/tables/clumps_resolution.benchmark.tsv",
        params:
            min_particles=CLUMPS["min_particles"],
        threads: 1
        resources:
            mem_mb=2000,
            runtime=10,
        conda:
            "../envs/galsph.yaml"
        shell:
            f"{_CLOUDS} clumps_resolution --catalogues {{input}}"
            " --min-particles {params.min_particles} --out {output} > {log} 2>&1"
