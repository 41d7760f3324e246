# `snakemake all --workflow-profile profiles/slurm`: each rule becomes a SLURM job
# (needs snakemake-executor-plugin-slurm, pinned in requirements.lock). Set your account/partition below.
executor: slurm
jobs: 50
latency-wait: 60
rerun-incomplete: true
show-failed-logs: true
default-resources:
  slurm_account: "your_account"
  slurm_partition: "your_partition"
  runtime: 30        # minutes; the longest rule here takes well under one
  mem_mb: 2000
  cpus_per_task: 1
