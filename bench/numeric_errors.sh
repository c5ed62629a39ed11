#!/usr/bin/env bash
# The before/after table of docs/stability.md, "Numerical failures, fixed":
# the interior mean error against the reference of each depth and coordinate
# scene of tests/stability/, with BASELINE's phongd and with build/phongd, on
# EGL and on OSMesa (`phongd compare`, interior mean_error × 255).
#   bench/numeric_errors.sh BASELINE_PHONGD
set -euo pipefail
cd "$(dirname "$0")/.."
baseline=${1:?usage: bench/numeric_errors.sh BASELINE_PHONGD}
interiorMean() {
  "$1" compare "tests/stability/$2" --backend "$3" |
    python3 -c 'import json,sys; print("%.3f/255" % (json.load(sys.stdin)["interior"]["mean_error"] * 255))'
}
echo "| scene | backend | before | after |"
echo "|---|---|---|---|"
for scene in depth_near_1e-4.json depth_near_1e-5.json far_from_origin.json far_from_origin_near_0.5.json; do
  for backend in egl osmesa; do
    echo "| $scene | $backend | $(interiorMean "$baseline" "$scene" "$backend") | $(interiorMean build/phongd "$scene" "$backend") |"
  done
done
