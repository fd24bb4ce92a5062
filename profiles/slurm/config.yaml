# Run the workflow on a SLURM cluster: `snakemake --profile profiles/slurm reproduce-all`.
# Each run becomes one SLURM job (snakemake-executor-plugin-slurm); edit the partition/account.
executor: slurm
jobs: 100
latency-wait: 60
retries: 0
default-resources:
  slurm_partition: "compute"
  slurm_account: ""
  runtime: 120            # minutes per job
  mem_mb: 8000
  cpus_per_task: 2
set-threads:
  run: 2
set-resources:
  book:
    runtime: 60
