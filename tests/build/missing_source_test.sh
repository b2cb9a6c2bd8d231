#!/usr/bin/env bash
# A listed source, test or benchmark that is missing must stop the configure with a message naming
# it, never drop code or a test from the build silently. Configures a copy of the source tree with
# one file deleted at a time.
set -euo pipefail
source_dir="$1"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
tar -C "$source_dir" --exclude=./build --exclude=./.git --exclude=./out -cf - . | tar -C "$tmp" -xf -
failures=0
for victim in src/core/pose.cc src/sim/tactile.cc render/tactile_inset.cc app/cmd_ik.cc \
  tests/core/pose_test.cc tests/sim/hand_test.cc bench/ik_bench.cc bench/ik.cmake; do
  mv "$tmp/$victim" "$tmp/$victim.away"
  if cmake -S "$tmp" -B "$tmp/build" -DCMAKE_BUILD_TYPE=Release >"$tmp/log" 2>&1; then
    echo "FAIL: configure succeeded without $victim"
    failures=$((failures + 1))
  elif ! grep -q "$(basename "$victim")" "$tmp/log"; then
    echo "FAIL: configure failed without $victim but did not name it:"
    tail -n 5 "$tmp/log"
    failures=$((failures + 1))
  else
    echo "ok: without $victim: $(grep -m1 "$(basename "$victim")" "$tmp/log" | sed 's/^ *//')"
  fi
  mv "$tmp/$victim.away" "$tmp/$victim"
  rm -rf "$tmp/build"
done
[ "$failures" -eq 0 ]
