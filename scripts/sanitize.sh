#!/usr/bin/env bash
# Builds the unit tests with AddressSanitizer and UndefinedBehaviorSanitizer (gcc) in build-asan/
# and runs them; any sanitizer report fails the run. The long physics scenarios are left out: they
# take minutes even without instrumentation and exercise the same code as the unit tests.
#   scripts/sanitize.sh
set -euo pipefail
cd "$(dirname "$0")/.."
build="${WG_ASAN_BUILD:-build/asan}"
# The pure modules' unit tests (no MuJoCo: the instrumented build of sim and render would double
# the suite's time in CI; `WG_SANITIZE_SIM=1` adds the sim tests).
unit_tests=(core_test image_io_test robot_test grasp_test grasp_database_test perception_test ik_test
  collision_world_test joint_planner_test manipulation_planner_test agent_test)
if [ "${WG_SANITIZE_SIM:-0}" = 1 ]; then unit_tests+=(sim_hand_test sim_xml_test sim_task_trial_test); fi
if [ ! -f "$build/Makefile" ]; then
  # -O1 with line tables only: sanitizer reports keep file:line, and the instrumented build, which
  # CI makes from nothing, compiles in less time than at RelWithDebInfo (-O2, full -g). clang (the
  # fuzz build's compiler) compiles it 1.5-1.7x faster than gcc: 6.0 against 10.3 s for
  # wrench_space_test.cc, 5.3 against 7.9 s for joint_planner.cc.
  command -v clang++ >/dev/null || { echo "sanitize: clang++ is not installed (apt install clang)" >&2; exit 1; }
  cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DCMAKE_C_COMPILER=clang \
    -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_CXX_FLAGS_RELEASE="-O1 -g1" \
    -DCMAKE_C_FLAGS_RELEASE="-O1 -g1" -DWG_SANITIZE=address,undefined \
    -DWG_BUILD_BENCH=OFF >"$build-configure.log" 2>&1 || { cat "$build-configure.log"; exit 1; }
fi
cmake --build "$build" -j"${WG_JOBS:-2}" --target "${unit_tests[@]}" >"$build-build.log" 2>&1 ||
  { tail -n 40 "$build-build.log"; exit 1; }
# Tests left out under the sanitizers (they run uninstrumented in the main suite): the hundred
# seeded planner queries take 15 s uninstrumented and 110 s instrumented, a third of this script's
# time, and exercise the same code as the planner's other tests.
declare -A gtest_filter=([joint_planner_test]="-Planner.HundredSeededQueries*")
failed=()
for t in "${unit_tests[@]}"; do
  binary="$(find "$build/tests" -type f -name "$t" -perm -u+x | head -n 1)"
  [ -n "$binary" ] || { echo "sanitize: $t was not built" >&2; failed+=("$t"); continue; }
  if ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    "$binary" --gtest_filter="${gtest_filter[$t]:-*}" >"$build/$t.log" 2>&1; then
    echo "ok: $t: $(grep -m1 'PASSED' "$build/$t.log" | sed 's/^\[ *PASSED *\] *//')"
  else
    echo "FAIL: $t"
    tail -n 30 "$build/$t.log"
    failed+=("$t")
  fi
done
[ "${#failed[@]}" -eq 0 ] && echo "sanitize: ${#unit_tests[@]} unit test programs clean under ASan+UBSan"
[ "${#failed[@]}" -eq 0 ]
