# Cluster runs: snakemake --profile profiles/slurm --configfile config/thesis.yaml
# Needs snakemake-executor-plugin-slurm: pip install -e '.[cluster]' (the test extra has it
# too). Each job asks for its rule's threads, mem_mb and runtime (config/thesis.yaml sets them
# per stage). tests/test_slurm.py runs one sweep point through this profile on a one-node
# SLURM started on 127.0.0.1.
# TO FILL IN: slurm_account and slurm_partition below, for your cluster. Without an accounting
# database (no sacct), add `slurm-status-command: squeue`.
executor: slurm
jobs: 100
printshellcmds: true
rerun-incomplete: true
latency-wait: 60
default-resources:
  slurm_account: "FILL-IN-ACCOUNT"
  slurm_partition: "FILL-IN-PARTITION"
  mem_mb: 2000
  runtime: 60
