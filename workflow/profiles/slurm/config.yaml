# SLURM profile of the seal workflow (docs/cluster.md):
#   pip install -e ".[slurm]"
#   snakemake --profile workflow/profiles/slurm --configfile config/my-study.yaml
# Account and partition are the site's: add them on the command line,
#   --default-resources slurm_account=<account> slurm_partition=<partition>
# or in a profile of your own given after this one (--profile workflow/profiles/slurm
# --profile ~/.config/snakemake/site); see docs/cluster.md.
executor: slurm
jobs: 100
# a group job runs its jobs one after the other: it asks for one CPU, not one per job
cores: 1
# a job cancelled, pre-empted, timed out or killed on its node is submitted again, twice, with
# the wall time of its attempt (runtime below x attempt)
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

# Small jobs bundled into one SLURM job each: the mesh with the shaft, and the per-speed figures
# of all detailed speeds (docs/cluster.md, "A large sweep").
groups:
  - mesh=setup
  - shaft=setup
  - speed_figures=figures
group-components:
  - setup=2
  - figures=1000

# Per rule: wall time in minutes (x attempt), memory in MB, CPUs (every job is single-threaded).
# runtime = 3 x (slowest measured script time + 30 s of per-job cost), whole minutes;
# mem_mb = 2 x 185 MB (the job's two Snakemake processes) + 3 x largest measured script RSS,
# rounded up to 100 MB; measured on the test, default and envelope studies (docs/cluster.md):
# python workflow/cluster/resources.py results/<study> ... prints these lines.
set-resources:
  mesh: {runtime: "2 * attempt", mem_mb: 700, cpus_per_task: 1}
  shaft: {runtime: "2 * attempt", mem_mb: 700, cpus_per_task: 1}
  film: {runtime: "2 * attempt", mem_mb: 1200, cpus_per_task: 1}
  map_film: {runtime: "6 * attempt", mem_mb: 2000, cpus_per_task: 1}
  dynamics: {runtime: "2 * attempt", mem_mb: 1000, cpus_per_task: 1}
  study: {runtime: "2 * attempt", mem_mb: 800, cpus_per_task: 1}
  speed_figures: {runtime: "3 * attempt", mem_mb: 1100, cpus_per_task: 1}
  study_figures: {runtime: "3 * attempt", mem_mb: 900, cpus_per_task: 1}
