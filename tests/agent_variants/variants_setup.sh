#!/usr/bin/env bash
# The fixture of the `variants` tests: fixed-seed variants of scenes/lift_up.yaml (12 across the
# four task families that must succeed and hold, 3 deliberate losses that must fail with
# held: false, and one regression case), and their grasp sets, made once so the variant tests only
# read them.
# Usage: variants_setup.sh WRENCHGRASP SOURCE_DIR OUT_DIR GRASP_DB_DIR
set -euo pipefail
bin=$1 src=$2 out=$3 db=$4
rm -rf "$out"
mkdir -p "$out" "$db"
"$bin" scenarios vary "$src/scenes/lift_up.yaml" --n 12 --objects 2 --seed 7 --out "$out/succeed"
"$bin" scenarios vary "$src/scenes/lift_up.yaml" --n 3 --objects 1 --seed 8 \
  --families slippery,heavy,pull --out "$out/fail"
# The regression case, variant 187 of the 430-variant set in README.md: its first grasp held the
# trial but drifted 8.6 mm there, then slid 11.8 mm along gravity in the run, where neither pads
# nor wrist can see it, and the agent reported a success physics calls not held. The trial now
# refuses a grasp that drifts beyond the hold bound over the safety factor (sim/task_trial.h).
"$bin" scenarios vary "$src/scenes/lift_up.yaml" --n 188 --objects 20 --seed 500 --out "$out/seed500"
mkdir -p "$out/regress"
cp "$out/seed500/push_0187.yaml" "$out/seed500/workcell.xml" "$out/regress/"
"$bin" bench agent "$out/succeed" "$out/fail" "$out/regress" --out "$out/bench" --grasp-db-dir "$db" \
  --jobs 2 --generate-only
