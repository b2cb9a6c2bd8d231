#!/usr/bin/env bash
# The cluster recipe end to end on a one-node Slurm cluster (scripts/slurm/local_cluster.sh):
#   - a suite of 4 variants of scenes/lift_up.yaml on one box, from an installed tree;
#   - `bench agent` in one process, the reference;
#   - submit.sh as 4-task arrays plus merge: the merged summary and every report equal the
#     reference, wall-clock fields aside (report_compare);
#   - again with one run task cancelled on purpose: --status names it, the merge does not run,
#     `--summarise-only` refuses the partial output naming the missing scenario; --resubmit of that
#     index completes it and the merge equals the reference again.
# The box's grasp set is copied from the scenario tests' fixture (it only saves generating it).
# Exit 77 (ctest: skipped) with the reason when Slurm cannot run here (not root, no packages).
# Usage: slurm_test.sh SOURCE_DIR BUILD_DIR REPORT_COMPARE GRASP_DB_DIR
set -uo pipefail
source_dir="$1" build="$2" compare="$3" grasps="$4"
cluster="$source_dir/scripts/slurm/local_cluster.sh"
submit="$source_dir/scripts/slurm/submit.sh"

tmp="$(mktemp -d "${TMPDIR:-/tmp}/wg_slurm_test.XXXXXX")"
chmod 0755 "$tmp" # munged wants every folder above its socket open to all
export WG_SLURM_STATE="$tmp/cluster"
export WG_SLURM_PORT="${WG_SLURM_TEST_PORT:-6837}" # away from a cluster started by hand
cleanup() {
  "$cluster" stop >/dev/null 2>&1
  rm -rf "$tmp"
}
trap cleanup EXIT
fail() {
  echo "slurm test: FAILED: $*" >&2
  exit 1
}
step() { echo "slurm test: $*"; }

"$cluster" start
code=$?
if [ "$code" -eq 4 ]; then
  echo "SKIPPED: Slurm cannot run here (see the message above)"
  exit 77
fi
[ "$code" -eq 0 ] || fail "the local cluster did not start (exit $code)"
eval "$("$cluster" env)"

cmake --install "$build" --prefix "$tmp/prefix" >"$tmp/install.log" 2>&1 ||
  { cat "$tmp/install.log"; fail "cmake --install"; }
bin="$tmp/prefix/bin/wrenchgrasp"
suite="$tmp/suite"
mkdir -p "$suite" "$tmp/grasps"
cp "$tmp/prefix/share/wrenchgrasp/scenes/workcell.xml" "$suite/"
for k in 0 1 2 3; do # one box, four lift heights and seeds
  sed -e "s/^name: lift_up$/name: lift_up_$k/" -e "s/^seed: 1$/seed: $((k + 1))/" \
    -e "s/{translate: \[0, 0, 0.10\]}/{translate: [0, 0, 0.$((8 + 2 * k))]}/" \
    "$tmp/prefix/share/wrenchgrasp/scenes/lift_up.yaml" >"$suite/lift_up_$k.yaml"
  grep -q "name: lift_up_$k" "$suite/lift_up_$k.yaml" || fail "could not write variant $k"
done
cp "$grasps"/*.sqlite "$tmp/grasps/" || fail "no grasp set in $grasps (the box_grasps fixture)"

step "reference: bench agent in one process"
"$bin" bench agent "$suite" --out "$tmp/single" --grasp-db-dir "$tmp/grasps" --jobs 2 \
  >"$tmp/single.log" 2>&1 || { cat "$tmp/single.log"; fail "single-process bench agent"; }

same_as_single() { # OUT: the merged summary and every report equal the reference's
  "$compare" "$tmp/single/summary.json" "$1/summary.json" || fail "$1/summary.json differs"
  for r in "$tmp/single/reports/"*.json; do
    "$compare" "$r" "$1/reports/$(basename "$r")" || fail "$1/reports/$(basename "$r") differs"
  done
}
job_of() { grep -o "$1: *job [0-9]*" "$2" | grep -o '[0-9]*$'; }

step "4-task arrays plus merge"
"$submit" --prefix "$tmp/prefix" --out "$tmp/array" --shards 4 --cpus-per-task 1 --time 10 \
  --grasp-db-dir "$tmp/grasps" "$suite" || fail "submit.sh"
"$submit" --out "$tmp/array" --wait 150 || fail "the jobs did not end"
"$submit" --out "$tmp/array" --status || fail "a task failed"
same_as_single "$tmp/array"

step "one run task cancelled on purpose, then resubmitted"
"$submit" --prefix "$tmp/prefix" --out "$tmp/killed" --shards 4 --cpus-per-task 1 --time 10 \
  --grasp-db-dir "$tmp/grasps" --hold "$suite" >"$tmp/submit.txt" || fail "submit.sh --hold"
gen="$(job_of "grasp sets" "$tmp/submit.txt")" run="$(job_of runs "$tmp/submit.txt")"
merge="$(job_of merge "$tmp/submit.txt")"
scancel "${run}_3" || fail "scancel ${run}_3"
scontrol release "$gen,$run,$merge" || fail "scontrol release"
"$submit" --out "$tmp/killed" --wait 150 || fail "the jobs did not end"
if "$submit" --out "$tmp/killed" --status >"$tmp/status.txt"; then
  cat "$tmp/status.txt"
  fail "--status reported success with a task cancelled"
fi
cat "$tmp/status.txt"
grep -q "FAILED  run shard 4/4 (job ${run}_3)" "$tmp/status.txt" || fail "--status does not name run shard 4/4"
grep -q "BLOCKED merge" "$tmp/status.txt" || fail "--status does not report the merge as blocked"
[ ! -e "$tmp/killed/summary.json" ] || fail "a summary was written with a shard missing"
"$bin" bench agent "$suite" --out "$tmp/killed" --grasp-db-dir "$tmp/grasps" --summarise-only \
  >"$tmp/partial.log" 2>&1
code=$?
[ "$code" -eq 2 ] || { cat "$tmp/partial.log"; fail "--summarise-only on partial output: exit $code, not 2"; }
grep -q lift_up_3 "$tmp/partial.log" || { cat "$tmp/partial.log"; fail "the refusal does not name lift_up_3"; }
"$submit" --out "$tmp/killed" --resubmit 3 || fail "--resubmit 3"
"$submit" --out "$tmp/killed" --wait 150 || fail "the resubmitted jobs did not end"
"$submit" --out "$tmp/killed" --status || fail "a task failed after the resubmission"
same_as_single "$tmp/killed"
step "merged results equal the single-process run, uninterrupted and after a resubmitted shard"
