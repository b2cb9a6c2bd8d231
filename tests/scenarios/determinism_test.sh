#!/usr/bin/env bash
# Runs a scenario twice with the same seed and grasp set; the reports must be identical apart from
# wall-clock fields. Usage: determinism_test.sh WRENCHGRASP REPORT_COMPARE SCENARIO DB_DIR OUT_PREFIX
set -uo pipefail
binary="$1" compare="$2" scenario="$3" db="$4" out="$5"
mkdir -p "$(dirname "$out")"
for k in 1 2; do
  "$binary" run "$scenario" --grasp-db-dir "$db" --report "$out.$k.json" >/dev/null
  code=$?
  if [ "$code" -ge 2 ]; then
    echo "run $k ended with exit code $code"
    exit 1
  fi
done
if "$compare" "$out.1.json" "$out.2.json"; then
  echo "identical reports (wall-clock fields aside): $out.1.json $out.2.json"
else
  echo "the two runs differ in the fields above"
  exit 1
fi
