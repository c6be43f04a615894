"""The manifest's named targets and the report (config/figures.yaml).

`snakemake fig4_5` (any manifest id: fig2_1 ... fig6_13, table2_1 ... table3_1, and the extras'
ids) builds that product and only what it needs; `snakemake report` (part of `all`) writes
results/index.html, every manifest entry beside its thesis caption (galsph.report).
"""
for _id in named_target_ids(ALL_TARGETS, {r.name for r in workflow.rules}):

    rule:
        name:
            _id
        input:
            MANIFEST_OUTPUTS[_id],
        localrule: True


rule report:
    input:
        products=ALL_TARGETS,
        manifest=MANIFEST_PATH,
    output:
        "results/index.html",
    log:
        "logs/report.log",
    benchmark:
        "logs/report.benchmark.tsv"
    params:
        label=config["profile"],
    threads: 1
    resources:
        mem_mb=2000,
        runtime=10,
    conda:
        "../envs/galsph.yaml"
    shell:
        "python -m galsph.report --manifest {input.manifest} --out {output}"
        " --label {params.label:q} > {log} 2>&1"
