#!/usr/bin/env bash
# Start-up cost of every wrenchgrasp command: for each command line, the median over RUNS runs of
# the wall time and of the peak resident memory (/usr/bin/time's %M), printed as a Markdown table,
# after the number of shared libraries the binary loads and the dynamic loader's own time for
# `--help` (LD_DEBUG=statistics). Prints figures only; it asserts nothing about them.
#
#   scripts/startup_times.sh [BINARY] [RUNS]     (default build/wrenchgrasp, 5 runs)
#
# Run from anywhere; the scenario paths are relative to the repository's root.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
binary="$(realpath "${1:-$root/build/wrenchgrasp}")"
runs="${2:-5}"
[ -x "$binary" ] || { echo "startup_times: no executable $binary" >&2; exit 2; }
[ -x /usr/bin/time ] || { echo "startup_times: needs /usr/bin/time (Debian package time)" >&2; exit 2; }
cd "$root"
# a copied binary (e.g. an earlier build kept for comparison) finds the models through this
export WRENCHGRASP_DATA_DIR="${WRENCHGRASP_DATA_DIR:-$root}"
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT

commands=(
  "--help"
  "run --help" "sim --help" "render --help" "ik --help" "gws --help" "plan --help"
  "perceive --help" "grasps --help" "scenarios --help" "bench --help"
  "sim scenes/lift_up.yaml --duration 0.1"
  "render scenes/lift_up.yaml --out $out/render.png"
  "sim scenes/lift_up.yaml --duration 1 --video $out/video.mp4"
)

median() { sort -g | awk '{v[NR] = $1} END {print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2}'; }

echo "binary: $binary"
echo "shared libraries (ldd): $(ldd "$binary" | wc -l)"
cycles="$(LD_DEBUG=statistics "$binary" --help 2>&1 >/dev/null |
  sed -n 's/.*total startup time in dynamic loader: \([0-9]*\) cycles.*/\1/p' | head -n 1)"
echo "dynamic loader, --help: ${cycles:-?} cycles"
echo
echo "| command | wall s (median of $runs) | max RSS MiB (median) |"
echo "|---|---|---|"
for c in "${commands[@]}"; do
  : >"$out/wall" && : >"$out/rss"
  for ((i = 0; i < runs; ++i)); do
    # shellcheck disable=SC2086  # the command line is split into its words on purpose
    t0=$(date +%s%N)
    /usr/bin/time -f %M -o "$out/one" "$binary" $c >/dev/null 2>"$out/stderr" ||
      { echo "startup_times: '$c' failed:" >&2; cat "$out/stderr" >&2; exit 1; }
    t1=$(date +%s%N)
    echo "$(((t1 - t0) / 1000))e-6" >>"$out/wall"
    tail -n 1 "$out/one" >>"$out/rss"
  done
  wall=$(median <"$out/wall")
  rss=$(median <"$out/rss")
  printf '| `%s` | %.3f | %.0f |\n' "${c//$out\//}" "$wall" "$(echo "$rss / 1024" | bc -l)"
done
