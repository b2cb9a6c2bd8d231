#!/usr/bin/env bash
# Fails when a C++ source of the project does not match .clang-format (Debian's clang-format 14),
# listing each file that differs. `scripts/check_format.sh --fix` rewrites them instead.
set -euo pipefail
cd "$(dirname "$0")/.."
command -v clang-format >/dev/null || { echo "check_format: clang-format is not installed" >&2; exit 1; }
mapfile -t files < <(find src app render tests bench -name '*.cc' -o -name '*.h' | sort)
if [ "${1:-}" = "--fix" ]; then
  clang-format -i "${files[@]}"
  exit 0
fi
# one clang-format process for all files (one per file costs ~0.1 s each in start-up); its
# diagnostics name each file that differs
report="$(clang-format --dry-run -Werror "${files[@]}" 2>&1)" && status=0 || status=$?
mapfile -t bad < <(grep -oE '^[^:[:space:]]+\.(cc|h):[0-9]+:[0-9]+: error' <<<"$report" | cut -d: -f1 | sort -u)
for f in "${bad[@]}"; do echo "not formatted: $f (run scripts/check_format.sh --fix)"; done
if [ "$status" -ne 0 ] && [ "${#bad[@]}" -eq 0 ]; then
  echo "check_format: clang-format failed:" >&2
  echo "$report" | head -n 20 >&2
  exit 1
fi
echo "check_format: ${#files[@]} files, ${#bad[@]} not formatted"
[ "${#bad[@]}" -eq 0 ]
