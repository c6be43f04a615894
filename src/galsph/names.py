"""File names shared by the engine and the workflow's rules, defined once (no heavy imports, so
that `workflow/rules/common.smk` can import them when Snakemake parses the Snakefile)."""
import re

# A disk run's snapshots (galsph disk, galsph zoom, the synthetic disks): snapshot_<t>Myr.nc,
# t in Myr written as 0100.00.
SNAPSHOT_GLOB = "snapshot_*Myr.nc"
SNAPSHOT_PATTERN = re.compile(r"^snapshot_(\d+(?:\.\d+)?)Myr\.nc$")


def snapshot_name(t_myr):
    """File name of a disk run's snapshot at t_myr Myr."""
    return f"snapshot_{float(t_myr):07.2f}Myr.nc"
