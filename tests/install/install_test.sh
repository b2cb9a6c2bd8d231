#!/usr/bin/env bash
# The installed tree stands on its own: `cmake --install` into a temporary prefix, the prefix moved
# elsewhere (nothing about its location is compiled in), then the installed binary runs from an
# empty working folder with WRENCHGRASP_DATA_DIR unset: `sim` and `render` on the installed
# lift_up scenario, and `run` with a copy of the box's grasp set (made by the scenario tests'
# box_grasps fixture; copying it only saves the 20 s of generating it again). Then, with only the
# prefix's data folder taken away (source and build trees untouched), the binary must fail naming
# the paths it tried: so the runs above used the prefix, never the source or build tree.
# Usage: install_test.sh BUILD_DIR GRASP_DB_DIR
set -uo pipefail
build="$1" grasps="$2"
tmp="$(mktemp -d "${TMPDIR:-/tmp}/wg_install_test.XXXXXX")"
trap 'rm -rf "$tmp"' EXIT
fail() {
  echo "install test: $*" >&2
  exit 1
}

cmake --install "$build" --prefix "$tmp/staged" >"$tmp/install.log" 2>&1 ||
  { cat "$tmp/install.log"; fail "cmake --install failed"; }
mv "$tmp/staged" "$tmp/prefix"
prefix="$tmp/prefix"
bin="$prefix/bin/wrenchgrasp"
share="$prefix/share/wrenchgrasp"
for f in "$bin" "$share/models/lwr4plus.urdf" "$share/models/barrett_hand.xml" \
  "$share/scenes/lift_up.yaml" "$share/scenes/workcell.xml"; do
  [ -e "$f" ] || fail "the install lacks $f"
done
[ -e "$build/wrenchgrasp-data-dir" ] || fail "the build tree has no data marker (is $build a build tree?)"

mkdir -p "$tmp/work"
cd "$tmp/work" || exit 1
unset WRENCHGRASP_DATA_DIR
scene="$share/scenes/lift_up.yaml"

"$bin" sim "$scene" --duration 0.05 >sim.log 2>&1 || { cat sim.log; fail "installed sim failed"; }
"$bin" render "$scene" --out "$tmp/work/view.png" >render.log 2>&1 ||
  { cat render.log; fail "installed render failed"; }
[ -s view.png ] || fail "render wrote no image"

mkdir -p grasps
cp "$grasps"/*.sqlite grasps/ 2>/dev/null || fail "no grasp set in $grasps (the box_grasps fixture)"
"$bin" run "$scene" --grasp-db-dir grasps --report report.json >run.log 2>&1 ||
  { cat run.log; fail "installed run failed"; }
grep -q '"outcome": *"success"' report.json || fail "installed run did not succeed: $(head -c 400 report.json)"

# Without its data folder the binary names what it tried and does not reach for the source tree.
mkdir -p lone && cp -r "$share/scenes" lone/
mv "$share" "$share.away"
"$bin" sim lone/scenes/lift_up.yaml --duration 0.05 >missing.log 2>&1
code=$?
mv "$share.away" "$share"
[ "$code" -eq 2 ] || { cat missing.log; fail "without share/wrenchgrasp the exit code was $code, not 2"; }
grep -q "$prefix/share/wrenchgrasp" missing.log || { cat missing.log; fail "the error does not name the path tried"; }
grep -q "WRENCHGRASP_DATA_DIR" missing.log || { cat missing.log; fail "the error does not name WRENCHGRASP_DATA_DIR"; }

# The override points the same binary at a data folder anywhere.
WRENCHGRASP_DATA_DIR="$share" "$bin" sim lone/scenes/lift_up.yaml --duration 0.05 >override.log 2>&1 ||
  { cat override.log; fail "WRENCHGRASP_DATA_DIR did not serve as the data folder"; }
echo "installed to a temporary prefix, moved it, and ran sim, render and run from $tmp/work"
