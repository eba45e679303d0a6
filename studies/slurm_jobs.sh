#!/bin/sh
# A study's job list (build/study_X --emit-jobs FILE) as a Slurm job array:
# task i runs line i of FILE, from the top folder of the checkout (a folder
# every node sees).  Resumable: a run whose results already carry the study's
# cache key is skipped (studies/run_job.sh), so the same array can be sent
# again after a failure or a time limit.
#   sbatch --array=1-$(wc -l < FILE) --chdir=. studies/slurm_jobs.sh FILE
# then, on any machine with the same build: build/study_X --collect.
#SBATCH --job-name=unifsi-study
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=1
#SBATCH --output=slurm-%A_%a.out
list=${1:?"usage: sbatch --array=1-N studies/slurm_jobs.sh JOB_LIST (from the top folder)"}
task=${SLURM_ARRAY_TASK_ID:?"not a Slurm array task (sbatch --array=1-N)"}
line=$(sed -n "${task}p" "$list")
if [ -z "$line" ]; then
    echo "slurm_jobs.sh: $list has no line $task" >&2
    exit 2
fi
case "$line" in
    "sh studies/run_job.sh "*) ;;
    *) echo "slurm_jobs.sh: line $task of $list is not a study job: $line" >&2; exit 2 ;;
esac
exec sh -c "$line"
