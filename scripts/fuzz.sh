#!/usr/bin/env bash
# Fuzzes the input readers (scenario, plan, contacts/wrenches) and the grasp database's row decoder
# (grasp_row) with libFuzzer under ASan and UBSan for a bounded time each, seeded from the shipped
# scenes/ and tests/fuzz/corpus/.
#   scripts/fuzz.sh [seconds per harness, default 60]
# The mutation seed is $WG_FUZZ_SEED (default 1): a run is repeatable up to how many inputs fit in
# the time.
# Fails on a crash, a hang (an input slower than 10 s), a leak or a sanitizer report; the input that
# did it is copied into tests/fuzz/corpus/<harness>/ so it stays a regression case (commit it).
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-60}"
build="${WG_FUZZ_BUILD:-build/fuzz}"
command -v clang++ >/dev/null || { echo "fuzz: clang++ is not installed (apt install clang)" >&2; exit 1; }
if [ ! -f "$build/Makefile" ]; then
  cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=clang \
    -DCMAKE_CXX_COMPILER=clang++ -DWG_FUZZ=ON -DWG_BUILD_TESTS=OFF -DWG_BUILD_BENCH=OFF \
    >"$build-configure.log" 2>&1 || { cat "$build-configure.log"; exit 1; }
fi
cmake --build "$build" -j"${WG_JOBS:-2}" --target fuzz_scenario fuzz_plan fuzz_contacts fuzz_grasp_row >"$build-build.log" 2>&1 ||
  { tail -n 40 "$build-build.log"; exit 1; }
failed=0
for harness in scenario plan contacts grasp_row; do
  work="$(mktemp -d)"
  seeds=(tests/fuzz/corpus/$harness)
  [ "$harness" = scenario ] && seeds+=(scenes/lift_up.yaml scenes/lift_rotate.yaml scenes/lift_up_push.yaml)
  [ "$harness" = plan ] && seeds+=(scenes/lift_up_top_grasp.plan.yaml scenes/lift_rotate_side_grasp.plan.yaml)
  seed_dir="$work/seeds"
  mkdir -p "$seed_dir" "$work/new"
  for s in "${seeds[@]}"; do [ -d "$s" ] && cp "$s"/* "$seed_dir"/ 2>/dev/null || cp "$s" "$seed_dir"/ 2>/dev/null || true; done
  echo "fuzz_$harness: ${seconds} s"
  if ! ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
    "$build/tests/fuzz/fuzz_$harness" -max_total_time="$seconds" -seed="${WG_FUZZ_SEED:-1}" -timeout=10 -rss_limit_mb=2048 \
    -max_len=8192 -artifact_prefix="$work/" -print_final_stats=1 "$work/new" "$seed_dir" \
    >"$work/log" 2>&1; then
    failed=$((failed + 1))
    tail -n 40 "$work/log"
    for a in "$work"/crash-* "$work"/timeout-* "$work"/leak-* "$work"/oom-*; do
      [ -f "$a" ] || continue
      cp "$a" "tests/fuzz/corpus/$harness/"
      echo "fuzz_$harness: reproducer saved as tests/fuzz/corpus/$harness/$(basename "$a")"
    done
  else
    grep -E "stat::number_of_executed_units|cov:" "$work/log" | tail -n 2 | sed "s/^/  /"
  fi
  rm -rf "$work"
done
[ "$failed" -eq 0 ] && echo "fuzz: no crash, hang, leak or sanitizer report"
[ "$failed" -eq 0 ]
