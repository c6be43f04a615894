"""Zoom re-simulations of a section of a disk run (thesis Section 7.2, Fig 7.3).

results/disk/<zoom>/snapshot_<t>Myr.nc  one snapshot per output time of the global run from the
                                        zoom's start to its time (galsph zoom), with
                                        `refinement` and `parent` per particle
results/disk/<zoom>/zoom_report.csv     the coarse mass fraction inside the section at its time
results/figures/fig7_3.png|csv          Fig 7.3: the section in the global run beside its zoom
results/figures/fig7_3_numbers.csv      the section, factor, particle masses, peak column
                                        density and contamination, the thesis's beside ours
results/figures/zoom_convergence.png|csv  the CF1 clouds of one zoom's section against
                                        particle mass: its global run (K = 1) and the zooms
                                        of config zoom.convergence (`<zoom>-K<factor>`), with
                                        each zoom's wall time beside a global run's at its mass

One rule per zoom of config `zoom.runs`; each reads the two snapshots of its global run it needs
(at `start` and at `time`).  A killed zoom resumes from the checkpoints in its folder.  A zoom
is a run like the disk runs, by its name: config h2.runs and the clumps section take it (its H2
starts from its global run's: galsph h2 --initial).
"""

for _name, _zoom in ZOOM_RUNS.items():

    rule:
        name:
            f"zoom_{_name}"
        input:
            start=disk_snapshot(_zoom["run"], _zoom["start"]),
            time=disk_snapshot(_zoom["run"], _zoom["time"]),
        output:
            snapshots=[disk_snapshot(_name, t) for t in zoom_times(_zoom)],
            report=f"results/disk/{_name}/zoom_report.csv",
        log:
            stdout=f"logs/zoom/{_name}.log",
            table=f"results/disk/{_name}/run_log.csv",
        benchmark:
            f"logs/zoom/{_name}.benchmark.tsv"
        params:
            options=zoom_options(_zoom),
            run_dir=lambda wildcards, input: os.path.dirname(input.time),
            out_dir=lambda wildcards, output: os.path.dirname(output.report),
        threads: ZOOM["threads"]
        priority: LONG_CHAIN_PRIORITY
        resources:
            mem_mb=ZOOM["mem_mb"],
            runtime=ZOOM["runtime"],
        conda:
            "../envs/galsph.yaml"
        shell:
            "galsph zoom --run-dir {params.run_dir} {params.options} --out-dir {params.out_dir}"
            " --threads {threads} --no-progress > {log.stdout} 2>&1"


if ZOOM.get("fig7_3"):

    rule fig7_3:
        input:
            glob=disk_snapshot(ZOOM_RUNS[ZOOM["fig7_3"]]["run"], ZOOM_RUNS[ZOOM["fig7_3"]]["time"]),
            zoom=disk_snapshot(ZOOM["fig7_3"], ZOOM_RUNS[ZOOM["fig7_3"]]["time"]),
        output:
            png="results/figures/fig7_3.png",
            csv="results/figures/fig7_3.csv",
            numbers="results/figures/fig7_3_numbers.csv",
        log:
            "logs/figures/fig7_3.log",
        benchmark:
            "logs/figures/fig7_3.benchmark.tsv"
        threads: 1
        resources:
            mem_mb=ZOOM["mem_mb"],
            runtime=ZOOM["runtime"],
        conda:
            "../envs/galsph.yaml"
        shell:
            "python -m galsph.plots.ch4 fig7_3 --snapshots {input.glob} {input.zoom}"
            " --threads {threads} --out {output.png} > {log} 2>&1"


if zoom_convergence_on():
    _OF = ZOOM_RUNS[ZOOM_CONVERGENCE["of"]]

    rule zoom_convergence:
        input:
            global_catalogue=clump_path(_OF["run"], "cf1", _OF["time"]),
            zooms=[clump_path(n, "cf1", _OF["time"]) for n in ZOOM_CONVERGENCE_ZOOMS],
            reports=[f"results/disk/{n}/zoom_report.csv" for n in ZOOM_CONVERGENCE_ZOOMS],
        output:
            png="results/figures/zoom_convergence.png",
            csv="results/figures/zoom_convergence.csv",
            numbers="results/figures/zoom_convergence_numbers.csv",
        log:
            "logs/figures/zoom_convergence.log",
        benchmark:
            "logs/figures/zoom_convergence.benchmark.tsv"
        params:
            extent=" ".join(str(v) for v in zoom_section_extent(_OF)),
            phase="two-phase" if DISK_RUNS[_OF["run"]].get("two_phase") else "single-phase",
            min_particles=CLUMPS["min_particles"],
            cost_exponent=ZOOM_CONVERGENCE["cost_exponent"],
        threads: 1
        resources:
            mem_mb=2000,
            runtime=10,
        conda:
            "../envs/galsph.yaml"
        shell:
            "python -m galsph.plots.clouds zoom_convergence --global {input.global_catalogue}"
            " --zooms {input.zooms} --reports {input.reports} --extent {params.extent}"
            " --phase {params.phase} --min-particles {params.min_particles}"
            " --cost-exponent {params.cost_exponent} --out {output.png} > {log} 2>&1"
