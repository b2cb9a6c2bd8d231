#!/usr/bin/env bash
# The fixture of the `variants` tests: fixed-seed variants of scenes/lift_up.yaml (12 across the
# four task families that must succeed and hold, 3 deliberate losses that must fail with
# held: false), and their grasp sets, made once so the variant tests only read them.
# Usage: variants_setup.sh WRENCHGRASP SOURCE_DIR OUT_DIR GRASP_DB_DIR
set -euo pipefail
bin=$1 src=$2 out=$3 db=$4
rm -rf "$out"
mkdir -p "$out" "$db"
"$bin" scenarios vary "$src/scenes/lift_up.yaml" --n 12 --objects 2 --seed 7 --out "$out/succeed"
"$bin" scenarios vary "$src/scenes/lift_up.yaml" --n 3 --objects 1 --seed 8 \
  --families slippery,heavy,pull --out "$out/fail"
"$bin" bench agent "$out/succeed" "$out/fail" --out "$out/bench" --grasp-db-dir "$db" --jobs 2 \
  --generate-only
