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


# A live stellar disk's snapshots (galsph stellar-disk --t-end): stars_<t>Myr.nc, t as above.
STAR_SNAPSHOT_GLOB = "stars_*Myr.nc"
STAR_SNAPSHOT_PATTERN = re.compile(r"^stars_(\d+(?:\.\d+)?)Myr\.nc$")


def star_snapshot_name(t_myr):
    """File name of a stellar-disk run's snapshot at t_myr Myr."""
    return f"stars_{float(t_myr):07.2f}Myr.nc"
