#!/bin/bash
# Slurm job array template for a Monte Carlo study of planing-simulate: array task K of N runs
# shard K/N of the study and writes it to STUDY_DIR/shard_K (zero-padded); planing-merge
# joins the shards afterwards into the report a one-process run writes, byte for byte.
#
#   jobid=$(sbatch --parsable --array=0-15 scripts/cluster/monte_carlo.sbatch STUDY_DIR \
#           build/tools/planing-simulate --vessel ... --manoeuvre imo --monte-carlo 10000 \
#           --covariance .../fit_summary.json --seed 1)
#   sbatch --dependency=afterok:$jobid --wrap \
#           "build/tools/planing-merge STUDY_DIR/shard_* --output STUDY_DIR/merged"
#
# The array must run from 0 to N-1 (--array=0-15 for 16 shards; a throttle such as %4 is
# fine, a step is not). Every task runs the same planing-simulate command; this script adds
# --shard K/N, --threads (the CPUs Slurm gave the task) and --output, so the command must not
# carry those three flags. Paths must be valid on the compute nodes (a shared file system).
# Edit the #SBATCH lines below (or override them on the sbatch command line) for the site.
#
#SBATCH --job-name=planing-mc
#SBATCH --cpus-per-task=2
#SBATCH --time=01:00:00
#SBATCH --output=planing-mc_%A_%a.out
set -euo pipefail

if [ $# -lt 2 ]; then
  echo "usage: sbatch --array=0-(N-1) $0 STUDY_DIR PLANING_SIMULATE [ARGS...]" >&2
  exit 2
fi
study_dir=$1
shift
if [ -z "${SLURM_ARRAY_TASK_ID:-}" ]; then
  echo "$0: expected to run as a Slurm array task (sbatch --array=0-(N-1)), got no SLURM_ARRAY_TASK_ID" >&2
  exit 2
fi
first=${SLURM_ARRAY_TASK_MIN:-0}
last=${SLURM_ARRAY_TASK_MAX:?}
count=$((last + 1))
if [ "$first" != 0 ] || { [ -n "${SLURM_ARRAY_TASK_COUNT:-}" ] && [ "$SLURM_ARRAY_TASK_COUNT" != "$count" ]; }; then
  echo "$0: expected --array=0-(N-1) without a step, got tasks $first..$last (${SLURM_ARRAY_TASK_COUNT:-?} of them)" >&2
  exit 2
fi
for arg in "$@"; do
  case "$arg" in
    --shard|--shard=*|--output|--output=*|--threads|--threads=*)
      echo "$0: the command must not give $arg (the script sets --shard, --threads and --output)" >&2
      exit 2 ;;
  esac
done
shard_dir=$(printf '%s/shard_%04d' "$study_dir" "$SLURM_ARRAY_TASK_ID")
mkdir -p "$study_dir"
exec "$@" --shard "$SLURM_ARRAY_TASK_ID/$count" --threads "${SLURM_CPUS_PER_TASK:-1}" --output "$shard_dir"
