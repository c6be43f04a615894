"""The SPH runs of the gas disk in the spiral potential (thesis Sections 4.5-4.6, 6.1), or in the
potential of a live stellar disk (a run with `stellar_disk`, Fig 7.2: its stars' snapshots are
inputs too).

results/disk/<run>/snapshot_<t>Myr.nc   one snapshot per output time (galsph disk)
results/disk/<run>/run_log.csv          wall time per Myr, passes, timestep bins, L_z (kept
                                        across a resume, so a log rather than an output)

One rule per run of config `disk.runs`, so that every snapshot is a named output: a figure
that needs the 100 Myr snapshot of one run depends on that file only, and changing one run's
settings reruns that run only.  A killed run resumes from the checkpoints kept in its folder.
"""

for _name, _run in DISK_RUNS.items():

    rule:
        name:
            f"disk_{_name}"
        input:
            ics=f"results/ics/{_run['ics']}.nc",
            stars=star_snapshots(_run["stellar_disk"]) if "stellar_disk" in _run else [],
        output:
            [disk_snapshot(_name, t) for t in disk_times(_run)],
        log:
            stdout=f"logs/disk/{_name}.log",
            table=f"results/disk/{_name}/run_log.csv",
        benchmark:
            f"logs/disk/{_name}.benchmark.tsv"
        params:
            options=disk_options(_run),
            out_dir=lambda wildcards, output: os.path.dirname(output[0]),
        threads: DISK["threads"]
        priority: LONG_CHAIN_PRIORITY
        resources:
            mem_mb=DISK["mem_mb"],
            runtime=DISK["runtime"],
        conda:
            "../envs/galsph.yaml"
        shell:
            "galsph disk --ics {input.ics} {params.options} --out-dir {params.out_dir}"
            " --threads {threads} --no-progress > {log.stdout} 2>&1"
