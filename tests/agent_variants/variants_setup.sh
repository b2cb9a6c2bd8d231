#!/usr/bin/env bash
# The fixture of the `variants` tests: fixed-seed variants of scenes/lift_up.yaml (12 across the
# four default task families and one of each of the other two, which must succeed and hold, 3
# deliberate losses that must fail with held: false, and four regression cases), and their grasp
# sets, made once so the variant tests only read them.
# Usage: variants_setup.sh WRENCHGRASP SOURCE_DIR OUT_DIR GRASP_DB_DIR
set -euo pipefail
bin=$1 src=$2 out=$3 db=$4
rm -rf "$out"
mkdir -p "$out" "$db"
# Copies variant OLD of the folder DIR to regress/NEW.yaml, its expect: block replaced by
# {EXPECT}; fails when the copy lacks PATTERN (the seed no longer gives the variant the case was
# made from).
regression_case() {
  local dir=$1 old=$2 new=$3 expect=$4 pattern=$5
  local file="$out/regress/$new.yaml"
  mkdir -p "$out/regress"
  sed -e "s/^expect: {outcome: \"success\", held: true}\$/expect: {$expect}/" \
    -e "s/^name: \"$old\"\$/name: \"$new\"/" "$out/$dir/$old.yaml" >"$file"
  if ! grep -qF "expect: {$expect}" "$file" || ! grep -qF "$pattern" "$file" ||
    ! grep -q "^name: \"$new\"\$" "$file"; then
    echo "variants_setup: $dir's $old is no longer the variant this case was made from" >&2
    exit 1
  fi
}
"$bin" scenarios vary "$src/scenes/lift_up.yaml" --n 12 --objects 2 --seed 7 --out "$out/succeed"
# The two families that are not a default, on the same seed and objects as the set above (object
# k depends on the seed and k only), so that they need no grasp set of their own.
"$bin" scenarios vary "$src/scenes/lift_up.yaml" --n 2 --objects 2 --seed 7 --families rotate_z,carry \
  --out "$out/more"
"$bin" scenarios vary "$src/scenes/lift_up.yaml" --n 3 --objects 1 --seed 8 \
  --families slippery,heavy,pull --out "$out/fail"
# The regression case, variant 187 of the 430-variant set in README.md: its first grasp held the
# trial but drifted 8.6 mm there, then slid 11.8 mm along gravity in the run, where neither pads
# nor wrist can see it, and the agent reported a success physics calls not held. The trial now
# refuses a grasp that drifts beyond the hold bound over the safety factor (sim/task_trial.h).
"$bin" scenarios vary "$src/scenes/lift_up.yaml" --n 188 --objects 20 --seed 500 --out "$out/seed500"
mkdir -p "$out/regress"
cp "$out/seed500/push_0187.yaml" "$out/seed500/workcell.xml" "$out/regress/"
# The second, variant 9 of seed 4243 turned 21.1 deg about x instead of 63.4 (scenarios vary turns
# 45-90 deg): its best grasp closes all three fingers outside the pads, and when the wrist could
# not judge the load either, B_grver failed a grasp that held. The trial now sets such a grasp
# aside under the pad test.
"$bin" scenarios vary "$src/scenes/lift_up.yaml" --n 10 --objects 8 --seed 4243 --out "$out/seed4243"
sed -e 's/angle: -63.4}/angle: -21.1}/' -e 's/^name: "rotate_x_0009"$/name: "rotate_x_0009_small"/' \
  "$out/seed4243/rotate_x_0009.yaml" >"$out/regress/rotate_x_0009_small.yaml"
if ! grep -q 'angle: -21.1}' "$out/regress/rotate_x_0009_small.yaml" ||
  ! grep -q '^name: "rotate_x_0009_small"$' "$out/regress/rotate_x_0009_small.yaml"; then
  echo "variants_setup: seed 4243's rotate_x_0009 is no longer the variant this case was made from" >&2
  exit 1
fi
# The third, variant 8 of seed 6060's rotate-y set: a box yawed -38.8 deg, to be turned -73 deg
# about world y, its top towards the arm. No grasp of its set can do that from where the box
# stands (the reach class of src/variants/README.md); the agent must set it down turned 38.7 deg
# and grasp it again (agent/regrasp.h), and the physics must find it held at the goal.
"$bin" scenarios vary "$src/scenes/lift_up.yaml" --n 9 --objects 5 --seed 6060 --families rotate_y \
  --out "$out/seed6060"
regression_case seed6060 rotate_y_0008 rotate_y_0008_regrasp \
  'outcome: "success", held: true, regrasp: true' 'angle: -73}'
# The fourth, variant 20 of seed 7717: a top grasp that held its trial while the box turned 4.5 deg
# in the hand, as it then did in the run, after the in-hand correction: the box ended 2.45 deg off
# its goal. B_plan now takes another grasp of the batch whose trial keeps the box within the
# task's tolerance, and the box must end within 2 mm / 0.5 deg.
"$bin" scenarios vary "$src/scenes/lift_up.yaml" --n 21 --objects 4 --object-mode new --seed 7717 \
  --families rotate_z,carry,rotate_x,rotate_y,push,lift --out "$out/seed7717"
regression_case seed7717 rotate_x_0020 rotate_x_0020_precise \
  'outcome: "success", held: true, max_final_pose_error_m: 0.002, max_final_pose_error_deg: 0.5' \
  'angle: 45.6}'
"$bin" bench agent "$out/succeed" "$out/more" "$out/fail" "$out/regress" --out "$out/bench" --grasp-db-dir "$db" \
  --jobs 2 --generate-only
