#!/usr/bin/env bash
# The speed and accuracy figures of the README's performance goals, for one build or for two
# side by side (before and after), measured in one sitting so that the machine's load is the
# same for both. Prints a Markdown table; asserts nothing about the figures.
#
#   scripts/perf_table.sh [--runs N] BUILD_DIR [BUILD_DIR_2]
#
# BUILD_DIR is a CMake build directory holding wrenchgrasp and bench/{gws,perception,grasps}_bench.
# Each build runs on its own checkout's scenes and models (the source directory in its
# CMakeCache.txt), so that a change to the workcell counts where it was made. The scenario is
# scenes/lift_up.yaml, its grasp set generated first when missing (by the first build, into this
# checkout's out/grasps, as the README's run command does). The figures:
#   run           wall time of `run scenes/lift_up.yaml`, median of N (default 5); from its
#                 reports the medians of B_plan's and B_tkex's wall time (B_tkex with its physics)
#                 and the final object pose error against the task's goal
#   start-up      `--help` and `sim scenes/lift_up.yaml --duration 0.1`, median of N
#   grasp set     bytes per grasp and the open + load of the scenario's set, with every plane
#                 and with the planes deferred, alone and with the selection (gws_bench)
#   perception    render + detection + localisation per frame (perception_bench)
#   generation    closings simulated per second on one core (grasps_bench, the default grid's
#                 sample) and the whole grid made by `grasps generate --jobs 1`, candidates per
#                 second
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
runs=5
if [ "${1:-}" = "--runs" ]; then runs="$2"; shift 2; fi
[ $# -ge 1 ] && [ $# -le 2 ] || { sed -n 2,20p "$0" >&2; exit 2; }
builds=() sources=()
for b in "$@"; do
  b="$(realpath "$b")"
  for exe in wrenchgrasp bench/gws_bench bench/perception_bench bench/grasps_bench; do
    [ -x "$b/$exe" ] || { echo "perf_table: no executable $b/$exe (build it first)" >&2; exit 2; }
  done
  src="$(sed -n 's/^CMAKE_HOME_DIRECTORY:INTERNAL=//p' "$b/CMakeCache.txt" 2>/dev/null)"
  [ -f "$src/scenes/lift_up.yaml" ] ||
    { echo "perf_table: $b/CMakeCache.txt names no checkout with scenes/lift_up.yaml" >&2; exit 2; }
  builds+=("$b") sources+=("$src")
done
command -v jq >/dev/null || { echo "perf_table: needs jq (Debian package jq)" >&2; exit 2; }
cd "$root"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
scene=scenes/lift_up.yaml

median() { sort -g | awk '{v[NR] = $1} END {print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2}'; }

# one timed run of "$@": its wall seconds appended to file $1 (the rest of the arguments the
# command), its stdout left in $tmp/out
timed() {
  local file="$1"
  shift
  local t0 t1
  t0=$(date +%s%N)
  "$@" >"$tmp/out" 2>"$tmp/err" ||
    { echo "perf_table: '$*' failed:" >&2; tail -n 5 "$tmp/err" >&2; exit 1; }
  t1=$(date +%s%N)
  echo "$(((t1 - t0) / 1000))e-6" >>"$file"
}
median_of() { printf '%.3f' "$(median <"$1")"; }

# counter NAME of the first benchmark whose name matches the regular expression BM in
# google-benchmark's console output F (counter F BM NAME), and a benchmark's wall time (bench_ms)
counter() {
  awk -v bm="^$2\$" -v name="$3" '$1 ~ bm {
    for (i = 2; i <= NF; ++i) if (index($i, name "=") == 1) { print substr($i, length(name) + 2); exit }
  }' "$1"
}
bench_ms() { awk -v bm="$2" '$1 == bm {print $2; exit}' "$1"; }
# "W ms wall, C ms CPU" of the median of the gws_bench benchmark matching BM, or n/a
gws_ms() {
  awk -v bm="^$1" '$1 ~ bm && $1 ~ /_median$/ {print $2 " ms wall, " $4 " ms CPU"; found = 1; exit}
    END {if (!found) print "n/a (not in this build)"}' "$tmp/gws"
}

# build k's wrenchgrasp on its own checkout's models and scenes: wg K ARGS..., the scenario's path
# in ARGS written $scene and given as build k's
wg() {
  local k="$1"
  shift
  WRENCHGRASP_DATA_DIR="${sources[$k]}" "${builds[$k]}/wrenchgrasp" "${@/#$scene/${sources[$k]}/$scene}"
}

# the scenario's grasp set, made once by the first build
wg 0 run "$scene" --report "$tmp/first.json" >/dev/null 2>"$tmp/err" ||
  { echo "perf_table: the first run failed:" >&2; tail -n 5 "$tmp/err" >&2; exit 1; }
db="$(jq -r .grasps.database "$tmp/first.json")"
[ -f "$db" ] || { echo "perf_table: the run names no grasp set ($db)" >&2; exit 1; }

declare -A fig
# the timed commands take turns, build after build, so that a change in the machine's load
# during the sitting falls on every build alike (measured in blocks, the first block ran up to
# 50 % slower, whichever build it was)
for k in "${!builds[@]}"; do wg "$k" run "$scene" >/dev/null 2>&1; done  # warm caches
for ((i = 0; i < runs; ++i)); do
  for k in "${!builds[@]}"; do
    timed "$tmp/run.$k" wg "$k" run "$scene" --report "$tmp/r.json"
    jq -r '.timings.behaviours_wall_seconds.B_plan' "$tmp/r.json" >>"$tmp/bplan.$k"
    jq -r '[.behaviours[] | select(.behaviour == "B_tkex") | .wall_seconds_with_physics] | add' \
      "$tmp/r.json" >>"$tmp/btkex.$k"
    fig[$k, pose]=$(jq -r '.physics.final_pose_error |
      "\(.m * 1000 * 100 | round / 100) mm / \(.deg * 100 | round / 100) deg"' "$tmp/r.json")
    timed "$tmp/help.$k" wg "$k" --help
    timed "$tmp/sim.$k" wg "$k" sim "$scene" --duration 0.1
  done
done
for k in "${!builds[@]}"; do
  for f in run bplan btkex help sim; do fig[$k, $f]=$(median_of "$tmp/$f.$k"); done
done
for k in "${!builds[@]}"; do
  b="${builds[$k]}" src="${sources[$k]}"
  echo "perf_table: benchmarks of $b" >&2
  WG_GRASP_DB="$db" "$b/bench/gws_bench" --benchmark_filter='GraspSet(Load|Select)' \
    --benchmark_repetitions=3 --benchmark_report_aggregates_only=true >"$tmp/gws" 2>&1
  # builds before the deferred planes have one GraspSetLoad (all planes) and no GraspSetSelect
  fig[$k, load]=$(gws_ms 'BM_GraspSetLoad(/deferred:0)?/')
  fig[$k, load_deferred]=$(gws_ms 'BM_GraspSetLoad/deferred:1/')
  fig[$k, select]=$(gws_ms 'BM_GraspSetSelect/deferred:0/')
  fig[$k, select_deferred]=$(gws_ms 'BM_GraspSetSelect/deferred:1/')
  evaluated=$(counter "$tmp/gws" 'BM_GraspSetSelect/deferred:1/.*_median' evaluated)
  [ -n "$evaluated" ] && fig[$k, select_deferred]+=", $evaluated grasps evaluated"
  fig[$k, bytes]=$(counter "$tmp/gws" 'BM_GraspSetLoad.*_median' bytes_per_grasp)
  # builds before --timings-only refuse it and run the sweeps too
  "$b/bench/perception_bench" --benchmark_filter=SenseAndLocalise --timings-only >"$tmp/perc" 2>&1 ||
    "$b/bench/perception_bench" --benchmark_filter=SenseAndLocalise >"$tmp/perc" 2>&1
  fig[$k, perc]=$(printf '%s ms (render %.1f, detect %.1f)' "$(bench_ms "$tmp/perc" BM_SenseAndLocalise)" \
    "$(counter "$tmp/perc" BM_SenseAndLocalise render_ms)" "$(counter "$tmp/perc" BM_SenseAndLocalise detect_ms)")
  "$b/bench/grasps_bench" --benchmark_filter='BM_SimulateCandidate/20/0' >"$tmp/gen" 2>&1
  fig[$k, gen]=$(printf '%.1f' "$(counter "$tmp/gen" 'BM_SimulateCandidate/20/0/.*' items_per_second | sed 's|/s$||')")
  # the whole grid into a fresh database on one thread, as a user makes a set (rotated results,
  # where the build has them, count as done candidates)
  (cd "$src" && "$b/wrenchgrasp" grasps generate --scenario scenes/lift_up.yaml --db "$tmp/grid$k.sqlite" \
    --jobs 1 --json >"$tmp/grid.json" 2>/dev/null)
  fig[$k, gen_grid]=$(jq -r '"\(.candidates_per_second * 10 | round / 10) (\(.candidates) candidates, \(.grasps) grasps, \(.force_closure) force closure)"' "$tmp/grid.json")
done

row() {  # label, goal, key
  local line="| $1 | $2 |"
  for k in "${!builds[@]}"; do line+=" ${fig[$k, $3]} |"; done
  echo "$line"
}
echo "load average at the end: $(cut -d ' ' -f 1-3 /proc/loadavg)"
echo
header="| figure | goal |"
rule="|---|---|"
for b in "${builds[@]}"; do header+=" \`${b/#$root\//}\` |"; rule+="---|"; done
echo "$header"
echo "$rule"
row "\`run $scene\`, wall s (median of $runs)" "<= 1.0" run
row "its B_plan, wall s (median)" "" bplan
row "its B_tkex with physics, wall s (median)" "" btkex
row "its final object pose error" "<= 2 mm / 0.5 deg" pose
row "\`--help\`, wall s (median of $runs)" "<= 0.05" help
row "\`sim $scene --duration 0.1\`, wall s" "<= 0.2" sim
row "grasp set, bytes per grasp" "<= 4 k" bytes
row "open + load of the set ($(jq -r .grasps.G "$tmp/first.json") grasps, every plane), median of 3" "<= 50 ms" load
row "the same, planes deferred (as \`run\` and \`plan\` load)" "<= 50 ms" load_deferred
row "load + selection against gravity, every plane" "" select
row "load + selection, planes deferred" "" select_deferred
row "render + detect + localise per frame" "<= 10 ms" perc
row "grasp generation, closings simulated/s on one core (a sample of the grid)" "" gen
row "grasp generation of the whole grid, \`--jobs 1\`, candidates/s (wall)" ">= 100" gen_grid
