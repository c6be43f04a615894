"""galsph workflow: reproduces the runs of Dobbs (2007). See README.md."""
from snakemake.utils import validate


configfile: "config/config.yaml"


validate(config, "workflow/schemas/config.schema.yaml")


include: "workflow/rules/common.smk"
include: "workflow/rules/shocktube.smk"
include: "workflow/rules/figures_ch2.smk"
include: "workflow/rules/settle.smk"
include: "workflow/rules/disk.smk"
include: "workflow/rules/zoom.smk"
include: "workflow/rules/chapter3.smk"
include: "workflow/rules/h2.smk"
include: "workflow/rules/figures_ch4.smk"
include: "workflow/rules/clumps.smk"
include: "workflow/rules/gravity.smk"
include: "workflow/rules/stellar_disk.smk"


ALL_TARGETS = list(dict.fromkeys(
    shocktube_targets() + ch2_targets() + settle_targets() + disk_targets() + zoom_targets()
    + ch3_targets() + h2_targets() + ch4_targets() + clump_targets() + gravity_targets()
    + stellar_targets()))


include: "workflow/rules/report.smk"


rule all:
    input:
        ALL_TARGETS,
        "results/index.html",
    default_target: True
