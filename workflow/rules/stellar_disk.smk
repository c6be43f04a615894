"""Live stellar disks and the gas in their potential (thesis Section 7.2, Fig 7.2).

results/stellar/<run>/stars_<t>Myr.nc    the N-body run of config stellar_disk.runs
                                         (galsph stellar-disk; t = 0: its initial conditions)
results/figures/fig7_2.png|csv           Fig 7.2: two-phase gas in the live disk, the stars,
                                         the gas of the fixed spiral beside them
results/figures/fig7_2_numbers.csv       arm number, pitch, amplitude and contrast of each
results/figures/fig7_2_modes.png|csv     the same measures against time

The gas runs are disk runs (workflow/rules/disk.smk) with `stellar_disk`, from initial
conditions settled without the spiral (config ics.sets `spiral: false`).  A killed N-body run
resumes from its last snapshot.
"""

for _name, _run in STELLAR_RUNS.items():

    rule:
        name:
            f"stellar_disk_{_name}"
        output:
            star_snapshots(_name),
        log:
            f"logs/stellar/{_name}.log",
        benchmark:
            f"logs/stellar/{_name}.benchmark.tsv"
        params:
            options=stellar_options(_run),
            out_dir=lambda wildcards, output: os.path.dirname(output[0]),
        threads: STELLAR["threads"]
        priority: LONG_CHAIN_PRIORITY
        resources:
            mem_mb=STELLAR["mem_mb"],
            runtime=STELLAR["runtime"],
        conda:
            "../envs/galsph.yaml"
        shell:
            "galsph stellar-disk {params.options} --out-dir {params.out_dir}"
            " --threads {threads} --no-progress > {log} 2>&1"


if STELLAR_FIG7_2:
    _F72 = STELLAR_FIG7_2
    _F72_STARS = DISK_RUNS[_F72["gas"]]["stellar_disk"]

    rule fig7_2:
        input:
            gas=disk_snapshot(_F72["gas"], _F72["time"]),
            stars=star_snapshot(_F72_STARS, _F72["time"]),
            compare=[disk_snapshot(_F72["compare"], _F72["time"])] if "compare" in _F72 else [],
        output:
            png="results/figures/fig7_2.png",
            csv="results/figures/fig7_2.csv",
            numbers="results/figures/fig7_2_numbers.csv",
        log:
            "logs/figures/fig7_2.log",
        benchmark:
            "logs/figures/fig7_2.benchmark.tsv"
        params:
            compare=lambda wildcards, input: f"--compare {input.compare}" if input.compare else "",
        threads: 1
        resources:
            mem_mb=GRAVITY["mem_mb"],
            runtime=GRAVITY["runtime"],
        conda:
            "../envs/galsph.yaml"
        shell:
            "python -m galsph.plots.ch7 fig7_2 --gas {input.gas} --stars {input.stars}"
            " {params.compare} --out {output.png} > {log} 2>&1"

    rule fig7_2_modes:
        input:
            gas=[disk_snapshot(_F72["gas"], t) for t in disk_times(DISK_RUNS[_F72["gas"]])],
            stars=star_snapshots(_F72_STARS),
            compare=([disk_snapshot(_F72["compare"], t)
                      for t in disk_times(DISK_RUNS[_F72["compare"]])]
                     if "compare" in _F72 else []),
        output:
            png="results/figures/fig7_2_modes.png",
            csv="results/figures/fig7_2_modes.csv",
        log:
            "logs/figures/fig7_2_modes.log",
        benchmark:
            "logs/figures/fig7_2_modes.benchmark.tsv"
        params:
            runs=(f"--gas-run results/disk/{_F72['gas']} --stars-run {stellar_dir(_F72_STARS)}"
                  + (f" --compare-run results/disk/{_F72['compare']}" if "compare" in _F72
                     else "")),
        threads: 1
        resources:
            mem_mb=GRAVITY["mem_mb"],
            runtime=GRAVITY["runtime"],
        conda:
            "../envs/galsph.yaml"
        shell:
            "python -m galsph.plots.ch7 spiral_modes {params.runs} --out {output.png}"
            " > {log} 2>&1"
