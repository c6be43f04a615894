"""Running the workflow from tests: Snakemake on the repository's Snakefile in a work folder,
and the jobs a dry run plans."""
import re
import subprocess
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
SNAKEMAKE = Path(sys.executable).parent / "snakemake"


def snakemake(workdir, configfile, *args, timeout=600):
    """Snakemake with the repository's Snakefile in `workdir`, `configfile` over the default."""
    return subprocess.run([str(SNAKEMAKE), "-s", str(REPO / "Snakefile"), "-d", str(workdir),
                           *args, "--configfile", str(configfile)],
                          capture_output=True, text=True, timeout=timeout)


def planned(result):
    """{rule: [outputs]} of the jobs a dry run plans."""
    jobs, rule = {}, None
    for line in result.stdout.splitlines():
        m = re.match(r"^(?:local)?rule (\S+):$", line)
        if m:
            rule = m.group(1)
            continue
        m = re.match(r"^\s+output: (.+)$", line)
        if m and rule:
            jobs.setdefault(rule, []).extend(m.group(1).split(", "))
            rule = None
    return jobs
