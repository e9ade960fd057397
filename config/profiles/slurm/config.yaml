# Snakemake 7 profile for a SLURM cluster (the built-in --slurm executor).
#   snakemake --profile config/profiles/slurm --config profile=paper
# Edit slurm_partition and slurm_account for your site. Runtimes (minutes) and
# memory come from each rule's resources (workflow/rules/*.smk), scaled for
# the paper profile; these are only the defaults for rules that set none.
slurm: true
jobs: 50
cores: 2
latency-wait: 120
rerun-incomplete: true
printshellcmds: true
keep-going: true
default-resources:
  - slurm_partition=main
  - slurm_account=granular
  - runtime=60
  - mem_mb=2000
# Jobs that take seconds (figures, exports, the report) run on the submit host.
# (localrules are declared in workflow/rules/common.smk)
