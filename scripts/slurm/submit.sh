#!/usr/bin/env bash
# Submits `wrenchgrasp bench agent` over scenario folders as Slurm jobs, using an installed tree
# (cmake --install build --prefix P) on a folder every node sees:
#   1. grasp-set generation, an array of G tasks (`--generate-only --shard i/G`): each distinct
#      grasp set is made by one task only, one SQLite file per object, so no file has two writers;
#   2. the runs, an array of N tasks (`--shard i/N --jobs C`), after 1 succeeded (afterok);
#   3. the merge (`--summarise-only`), after 2 succeeded: OUT/summary.json and OUT/summary.png.
#      It refuses (exit 2, naming them) scenarios without a report, so a shard that did not finish
#      is never summarised as complete.
#
# Usage:
#   submit.sh --prefix P --out OUT [--shards N] [--generate-shards G] [--grasp-db-dir D]
#             [--partition X] [--time T] [--cpus-per-task C] [--mem M] [--hold]
#             SCENARIO_DIR_OR_FILE...
#   submit.sh --out OUT --status          how every task ended; failed ones by name (exit 1)
#   submit.sh --out OUT --resubmit INDEX  rerun run-array index INDEX, then a new merge
#   submit.sh --out OUT --wait [SECONDS]  wait until no job of OUT is queued (default 3600 s)
# --hold submits every job held (release them with the scontrol line it prints). Defaults: N = 4, G = N, C = 1, D = OUT/grasps, P = the tree this script is installed in
# (P/share/wrenchgrasp/slurm). Reports appear in OUT/reports, job logs in OUT/slurm/logs. A task
# that failed or was cancelled leaves its shard's reports missing; resubmit its index, or run the
# same submit.sh again: reports and grasp sets that exist are kept, only what is missing runs.
set -uo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"

die() {
  echo "submit: $*" >&2
  exit 2
}

hold=() prefix="" out="" shards=4 gen_shards="" db="" action=submit resubmit_index="" wait_s=3600
sbatch_opts=()
inputs=()
while (($#)); do
  case "$1" in
    --prefix) prefix="${2:?--prefix needs a folder}" && shift ;;
    --out) out="${2:?--out needs a folder}" && shift ;;
    --shards) shards="${2:?}" && shift ;;
    --generate-shards) gen_shards="${2:?}" && shift ;;
    --grasp-db-dir) db="${2:?}" && shift ;;
    --partition | --time | --cpus-per-task | --mem) sbatch_opts+=("$1=${2:?$1 needs a value}") && shift ;;
    --hold) hold=(--hold) ;;
    --status) action=status ;;
    --resubmit) action=resubmit && resubmit_index="${2:?--resubmit needs an array index}" && shift ;;
    --wait)
      action=wait
      [[ "${2:-}" =~ ^[0-9]+$ ]] && wait_s="$2" && shift
      ;;
    -h | --help)
      sed -n '2,/^set -uo/p' "$0" | sed '$d; s/^# \{0,1\}//'
      exit 0
      ;;
    -*) die "unknown option '$1' (see --help)" ;;
    *) inputs+=("$1") ;;
  esac
  shift
done
[ -n "$out" ] || die "--out is required"
out="$(mkdir -p "$out" && cd "$out" && pwd)" || die "cannot make the output folder '$out'"
slurm_dir="$out/slurm"
record="$slurm_dir/submission.env" # the settings and job ids, for --status and --resubmit

need_sbatch() {
  command -v sbatch >/dev/null || die "sbatch not found: is this a Slurm login node (or SLURM_CONF set)?"
}

# submit_job VAR SBATCH_ARGS...: sets VAR to the job id (sbatch --parsable prints "id[;cluster]")
submit_job() {
  local var="$1" id
  shift
  id="$(timeout 60 sbatch --parsable "$@")" || die "sbatch failed: sbatch $*"
  printf -v "$var" '%s' "${id%%;*}"
}

save() { printf '%s=%q\n' "$1" "$2" >>"$record"; }

submit() {
  [[ "$shards" =~ ^[1-9][0-9]*$ ]] || die "--shards must be a positive integer, not '$shards'"
  gen_shards="${gen_shards:-$shards}"
  [[ "$gen_shards" =~ ^[1-9][0-9]*$ ]] || die "--generate-shards must be a positive integer"
  ((${#inputs[@]})) || die "name at least one scenario folder or file"
  if [ -z "$prefix" ] && [ -x "$here/../../../bin/wrenchgrasp" ]; then prefix="$here/../../.."; fi
  [ -n "$prefix" ] || die "--prefix is required (the installed tree: cmake --install build --prefix P)"
  prefix="$(cd "$prefix" 2>/dev/null && pwd)" || die "no folder '$prefix'"
  local binary="$prefix/bin/wrenchgrasp"
  [ -x "$binary" ] || die "no installed binary $binary (cmake --install build --prefix $prefix)"
  db="${db:-$out/grasps}"
  db="$(mkdir -p "$db" && cd "$db" && pwd)" || die "cannot make the grasp folder '$db'"
  local abs=() p
  for p in "${inputs[@]}"; do
    [ -e "$p" ] || die "no scenario file or folder '$p'"
    abs+=("$(cd "$(dirname "$p")" && pwd)/$(basename "$p")")
  done
  need_sbatch
  retire_previous
  mkdir -p "$slurm_dir/logs" "$slurm_dir/status"
  rm -f "$slurm_dir/status/"*
  cp "$here/task.sh" "$slurm_dir/task.sh"
  local task="$slurm_dir/task.sh" logs="$slurm_dir/logs"
  local common=("${sbatch_opts[@]}" "${hold[@]}" --chdir="$out" --kill-on-invalid-dep=no)
  local gen run merge
  submit_job gen "${common[@]}" --job-name=wg-generate --array="0-$((gen_shards - 1))" \
    --output="$logs/generate_%A_%a.txt" "$task" generate "$gen_shards" "$binary" "$out" "$db" "${abs[@]}"
  submit_job run "${common[@]}" --job-name=wg-run --array="0-$((shards - 1))" \
    --dependency="afterok:$gen" --output="$logs/run_%A_%a.txt" \
    "$task" run "$shards" "$binary" "$out" "$db" "${abs[@]}"
  submit_job merge "${common[@]}" --job-name=wg-merge --dependency="afterok:$run" \
    --output="$logs/merge_%j.txt" "$task" merge 1 "$binary" "$out" "$db" "${abs[@]}"
  : >"$record"
  save binary "$binary"
  save db "$db"
  save shards "$shards"
  save gen_shards "$gen_shards"
  save gen_job "$gen"
  save run_jobs "$run"
  save merge_job "$merge"
  printf 'sbatch_opts=(%s)\n' "$(printf '%q ' "${sbatch_opts[@]}")" >>"$record"
  printf 'inputs=(%s)\n' "$(printf '%q ' "${abs[@]}")" >>"$record"
  echo "submitted to Slurm:"
  echo "  grasp sets: job $gen, array 0-$((gen_shards - 1)) (--generate-only --shard i/$gen_shards)"
  echo "  runs:       job $run, array 0-$((shards - 1)) (--shard i/$shards), after $gen"
  echo "  merge:      job $merge (--summarise-only), after $run"
  echo "results: $out/summary.json, $out/summary.png; reports in $out/reports; grasp sets in $db"
  echo "logs: $logs; watch: squeue -j $gen,$run,$merge; check: $0 --out $out --status"
  ((${#hold[@]} == 0)) || echo "held: scontrol release $gen,$run,$merge"
}

load() {
  [ -f "$record" ] || die "no submission recorded in $out (submit first)"
  # shellcheck disable=SC1090
  source "$record"
}

# The state of one job or array task: squeue's (state and reason) while it is queued, else what
# task.sh wrote when it ran, else what scontrol still knows (e.g. cancelled before it started).
task_state() { # JOB_OR_JOB_INDEX STATUS_FILE
  local live
  live="$(timeout 10 squeue -h -j "$1" -o '%T %r' 2>/dev/null | head -n1)"
  if [ -n "$live" ]; then echo "$live"; elif [ -f "$2" ]; then cat "$2"; else
    live="$(timeout 10 scontrol -o show job "$1" 2>/dev/null | grep -o 'JobState=[A-Z_]*' | head -n1)"
    echo "${live:-no record}, never started"
  fi
}

status() {
  load
  local bad=0 i s last_run="${run_jobs##* }"
  last_run="${last_run%%:*}"
  for ((i = 0; i < gen_shards; i++)); do
    s="$(task_state "${gen_job}_$i" "$slurm_dir/status/generate_$i")"
    report "grasp sets shard $((i + 1))/$gen_shards (job ${gen_job}_$i)" "$s" "generate_${gen_job}_$i" || bad=1
  done
  for ((i = 0; i < shards; i++)); do
    local job
    job="$(run_job_of "$i")"
    s="$(task_state "${job}_$i" "$slurm_dir/status/run_$i")"
    report "run shard $((i + 1))/$shards (job ${job}_$i)" "$s" "run_${job}_$i" || bad=1
  done
  s="$(task_state "$merge_job" "$slurm_dir/status/merge_0")"
  report "merge (job $merge_job, after $last_run)" "$s" "merge_$merge_job" || bad=1
  return "$bad"
}

# The run job that last took index i: a resubmission records "JOB:INDEX" in run_jobs.
run_job_of() {
  local job="${run_jobs%% *}" entry
  for entry in $run_jobs; do
    [ "${entry#*:}" = "$1" ] && [ "$entry" != "${entry#*:}" ] && job="${entry%%:*}"
  done
  echo "$job"
}

report() { # NAME STATE LOG_STEM; returns 1 when the task failed or can no longer run
  case "$2" in
    "exit 0" | COMPLETED*)
      echo "  ok      $1"
      return 0
      ;;
    *DependencyNeverSatisfied*)
      echo "  BLOCKED $1: waits for a task that failed (resubmit it)"
      return 1
      ;;
    PENDING* | RUNNING* | CONFIGURING* | COMPLETING* | "running"*)
      echo "  $(printf '%-7s' "${2%% *}") $1"
      return 0
      ;;
  esac
  echo "  FAILED  $1: $2; log $slurm_dir/logs/$3.txt"
  return 1
}

resubmit() {
  load
  [[ "$resubmit_index" =~ ^[0-9]+$ ]] && ((resubmit_index < shards)) ||
    die "--resubmit takes a run-array index 0..$((shards - 1)), not '$resubmit_index'"
  need_sbatch
  local task="$slurm_dir/task.sh" logs="$slurm_dir/logs" first_run="${run_jobs%% *}" run merge
  local common=("${sbatch_opts[@]}" --chdir="$out" --kill-on-invalid-dep=no)
  rm -f "$slurm_dir/status/run_$resubmit_index" "$slurm_dir/status/merge_0"
  submit_job run "${common[@]}" --job-name=wg-run --array="$resubmit_index" \
    --output="$logs/run_%A_%a.txt" "$task" run "$shards" "$binary" "$out" "$db" "${inputs[@]}"
  # the old merge waits on a dependency that can no longer be met; the new one waits for the
  # other tasks of the first array to end (afterany) and for this one to succeed (afterok)
  timeout 10 scancel "$merge_job" 2>/dev/null
  submit_job merge "${common[@]}" --job-name=wg-merge \
    --dependency="afterany:$first_run,afterok:$run" --output="$logs/merge_%j.txt" \
    "$task" merge 1 "$binary" "$out" "$db" "${inputs[@]}"
  save run_jobs "$run_jobs $run:$resubmit_index"
  save merge_job "$merge"
  echo "resubmitted run shard $((resubmit_index + 1))/$shards as job ${run}_$resubmit_index; merge: job $merge"
  echo "results: $out/summary.json once job $merge has run"
}

# The queued jobs of the recorded submission, one line "STATE REASON" each.
queued() {
  local ids="$gen_job,$merge_job" e
  for e in $run_jobs; do ids+=",${e%%:*}"; done
  timeout 10 squeue -h -j "$ids" -o '%T %r' 2>/dev/null
}

# Nothing left can run: no job runs, all wait on dependencies and one of them can never be met.
stuck() { # QUEUED_LINES
  ! grep -qv '^PENDING Dependency' <<<"$1" && grep -q DependencyNeverSatisfied <<<"$1"
}

# Waits until every job of the submission has ended, or nothing left can run (a merge after a
# failed task: seen twice, a second apart, since Slurm updates reasons a moment after a job ends);
# exit 1 after the time limit.
wait_jobs() {
  load
  local waited=0 q seen_stuck=0
  while q="$(queued)" && [ -n "$q" ]; do
    if stuck "$q"; then
      ((++seen_stuck >= 2)) && break
    else
      seen_stuck=0
    fi
    if ((waited >= wait_s)); then
      echo "submit: jobs still queued after $wait_s s:" >&2
      echo "$q" >&2
      exit 1
    fi
    sleep 1
    waited=$((waited + 1))
  done
}

# Before a new submission into the same OUT: jobs of the previous one that can never run are
# cancelled; any that still run or can run make this refuse (two writers of one report or set).
retire_previous() {
  [ -f "$record" ] || return 0
  (
    load
    q="$(queued)"
    [ -z "$q" ] && exit 0
    stuck "$q" || die "jobs of an earlier submission into $out are still queued (squeue; wait or scancel them)"
    ids="$gen_job,$merge_job"
    for e in $run_jobs; do ids+=",${e%%:*}"; done
    timeout 10 scancel ${ids//,/ }
    echo "cancelled the blocked jobs of the earlier submission ($ids)"
  ) || exit 2
}

case "$action" in
  submit) submit ;;
  status) status ;;
  resubmit) resubmit ;;
  wait) wait_jobs ;;
esac
