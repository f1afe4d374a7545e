#!/bin/bash
# A viscon sweep on Slurm (docs/SWEEP_FORMAT.md): a job array with one shard per task, and a
# merge job that runs when every task has succeeded.
#
#   bash scripts/slurm/sweep.sbatch SPEC OUT N [SBATCH_OPTION...]
#
# run on a login node, submits `sbatch --array=0-(N-1)` of this script, whose task i runs
# `viscon sweep SPEC --shard i/N --out OUT --threads $SLURM_CPUS_PER_TASK`, then a job with
# `--dependency=afterok:ARRAY` that runs `viscon sweep merge OUT` (OUT/table.csv and
# OUT/table.json), and prints the two job ids ("array JOB merge JOB"). OUT must be on a file
# system every node sees; the task logs go to OUT/slurm-ARRAY_TASK.log. SBATCH_OPTIONs
# (--partition, --time, --cpus-per-task, ...) apply to both jobs. VISCON names the viscon
# tool (default: viscon on PATH); it is resolved once, at submission.
#
# A task that fails or is preempted can be resubmitted (`sbatch --array=i ...` or
# --requeue): it skips the cases its shard file holds. Exit status of a task: viscon's.
#SBATCH --job-name=viscon-sweep
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=1
set -euo pipefail

if [ -n "${SLURM_ARRAY_TASK_ID:-}" ]; then
  # An array task: one shard.
  spec=$1 out=$2 shards=$3
  exec "$VISCON" sweep "$spec" --shard "$SLURM_ARRAY_TASK_ID/$shards" --out "$out" \
    --threads "${SLURM_CPUS_PER_TASK:-1}" -q
fi
if [ "${VISCON_SWEEP_MERGE:-}" = 1 ]; then
  exec "$VISCON" sweep merge "$2"
fi

# Submission.
if [ $# -lt 3 ]; then
  echo "usage: bash $0 SPEC OUT N [SBATCH_OPTION...]" >&2
  exit 2
fi
spec=$1 out=$2 shards=$3
shift 3
case $shards in
  '' | *[!0-9]*) echo "sweep.sbatch: N: expected an integer in [1, 100000], got '$shards'" >&2; exit 2 ;;
esac
if [ "$shards" -lt 1 ] || [ "$shards" -gt 100000 ]; then
  echo "sweep.sbatch: N: expected an integer in [1, 100000], got '$shards'" >&2
  exit 2
fi
VISCON=$(command -v "${VISCON:-viscon}") || { echo "sweep.sbatch: the viscon tool is not on PATH (set VISCON)" >&2; exit 2; }
mkdir -p "$out"
spec=$(cd "$(dirname "$spec")" && pwd)/$(basename "$spec")
out=$(cd "$out" && pwd)
export VISCON
array=$(sbatch --parsable --array="0-$((shards - 1))" --output="$out/slurm-%A_%a.log" \
  --export=ALL "$@" "$0" "$spec" "$out" "$shards")
array=${array%%;*}
merge=$(sbatch --parsable --job-name=viscon-sweep-merge --dependency="afterok:$array" \
  --output="$out/slurm-%j-merge.log" --export=ALL,VISCON_SWEEP_MERGE=1 "$@" "$0" \
  "$spec" "$out" "$shards")
echo "array ${array} merge ${merge%%;*}"
