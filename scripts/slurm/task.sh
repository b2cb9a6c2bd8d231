#!/usr/bin/env bash
# One Slurm job of a benchmark submitted by submit.sh (sbatch copies this file into the job, so the
# nodes need only the installed tree and the shared output folder).
#   task.sh generate N BINARY OUT DB INPUT...   array task: grasp sets of shard (index+1)/N
#   task.sh run N BINARY OUT DB INPUT...        array task: scenarios of shard (index+1)/N
#   task.sh merge 1 BINARY OUT DB INPUT...      the summary over OUT/reports (refuses gaps)
# N is passed, not read from SLURM_ARRAY_TASK_COUNT, so that a resubmitted single index still
# runs shard (index+1)/N. Each task records how it ended in OUT/slurm/status/<mode>_<index>
# ("exit 0", "exit 2", "killed by SIGTERM"), which submit.sh --status reads.
set -uo pipefail
mode="$1" n="$2" binary="$3" out="$4" db="$5"
shift 5
index="${SLURM_ARRAY_TASK_ID:-0}"
jobs="${SLURM_CPUS_PER_TASK:-1}"
status="$out/slurm/status/${mode}_${index}"
mkdir -p "$out/slurm/status"

args=(bench agent "$@" --out "$out" --grasp-db-dir "$db")
case "$mode" in
  generate) args+=(--generate-only --shard "$((index + 1))/$n" --jobs "$jobs") ;;
  run) args+=(--shard "$((index + 1))/$n" --jobs "$jobs") ;;
  merge) args+=(--summarise-only) ;;
  *)
    echo "task.sh: unknown mode '$mode'" >&2
    exit 2
    ;;
esac

child=""
on_signal() {
  echo "killed by SIG$1 (job ${SLURM_JOB_ID:-?} on $(hostname -s))" >"$status"
  [ -n "$child" ] && kill -TERM "$child" 2>/dev/null
  exit 143
}
trap 'on_signal TERM' TERM
trap 'on_signal INT' INT

echo "running (job ${SLURM_JOB_ID:-?} on $(hostname -s))" >"$status"
echo "task.sh: $mode $((index + 1))/$n: $binary ${args[*]}"
"$binary" "${args[@]}" &
child=$!
wait "$child"
code=$?
echo "exit $code" >"$status"
exit "$code"
