# SLURM profile of the seal workflow (docs/cluster.md):
#   pip install -e ".[slurm]"
#   snakemake --profile workflow/profiles/slurm --configfile config/my-study.yaml
# Account and partition are the site's: add them on the command line
#   --default-resources slurm_account=<account> slurm_partition=<partition>
# or in a profile of your own given after this one (--profile workflow/profiles/slurm --profile
# ~/.config/snakemake/site); see docs/cluster.md.
executor: slurm
jobs: 100
# each group job runs its jobs one after the other on one CPU (no group asks for more CPUs)
cores: 1
# a job cancelled, pre-empted or killed on its node is resubmitted twice; runtime grows each time
retries: 2
# a shared file system may show a job's output files on the submit host seconds late
latency-wait: 60
# after the submit host's Snakemake was killed, its unfinished jobs rerun
rerun-incomplete: true
# squeue works with and without an accounting database (sacct needs one, and without it the
# status query never ends); the plugin itself falls back to sacct where MinJobAge is shorter
# than 3 x the first status delay
slurm-status-command: squeue
slurm-init-seconds-before-status-checks: 10

# Small jobs bundled into one SLURM job each: the mesh with the shaft (1 s each), and the
# per-speed figures of all detailed speeds.
groups:
  - mesh=setup
  - shaft=setup
  - speed_figures=figures
group-components:
  - setup=2
  - figures=1000

# Per rule: wall time in minutes (x attempt), memory in MB, CPUs (every job is single-threaded).
# From the measured benchmarks; method in docs/cluster.md.
set-resources:
  mesh: {runtime: "5 * attempt", mem_mb: 1000, cpus_per_task: 1}
  shaft: {runtime: "5 * attempt", mem_mb: 1000, cpus_per_task: 1}
  film: {runtime: "5 * attempt", mem_mb: 1000, cpus_per_task: 1}
  map_film: {runtime: "5 * attempt", mem_mb: 1000, cpus_per_task: 1}
  dynamics: {runtime: "5 * attempt", mem_mb: 1000, cpus_per_task: 1}
  study: {runtime: "5 * attempt", mem_mb: 1000, cpus_per_task: 1}
  speed_figures: {runtime: "5 * attempt", mem_mb: 1000, cpus_per_task: 1}
  study_figures: {runtime: "5 * attempt", mem_mb: 1000, cpus_per_task: 1}
