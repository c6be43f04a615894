"""Gather the Snakemake benchmark files of a workflow run into one CSV per job and per folder.

Usage: python gather.py LOGS_DIR OUT_DIR
"""
import pathlib
import sys

import pandas as pd


def main(logs, out):
    rows = []
    for f in sorted(pathlib.Path(logs).rglob("*.benchmark.tsv")):
        b = pd.read_csv(f, sep="\t").iloc[0]
        job = str(f.relative_to(logs)).removesuffix(".benchmark.tsv")
        rows.append({"job": job, "wall_s": b["s"], "cpu_s": b["cpu_time"],
                     "max_rss_mb": b["max_rss"], "mean_load": b["mean_load"]})
    jobs = pd.DataFrame(rows).sort_values("wall_s", ascending=False)
    jobs.to_csv(pathlib.Path(out) / "default_workflow_jobs.csv", index=False)
    group = jobs.job.str.rsplit("/", n=1).str[0]
    groups = (jobs.groupby(group).agg(jobs=("job", "size"), wall_min=("wall_s", "sum"),
                                      cpu_min=("cpu_s", "sum"))
              .assign(wall_min=lambda d: d.wall_min / 60, cpu_min=lambda d: d.cpu_min / 60)
              .sort_values("wall_min", ascending=False).round(2))
    groups.to_csv(pathlib.Path(out) / "default_workflow_groups.csv")
    print(groups.head(15).to_string())
    print(f"{len(jobs)} jobs, {jobs.wall_s.sum() / 60:.1f} job-min wall, "
          f"{jobs.cpu_s.sum() / 60:.1f} job-min CPU")


if __name__ == "__main__":
    main(*sys.argv[1:])
