#!/usr/bin/env bash
# What reversed-Z with a float depth buffer, camera-relative coordinates and
# the other numerical fixes (docs/stability.md) cost on the textbook sphere:
# `phongd compare --repeat 30` reports the median draw + readback of 30
# frames; this runs it with BASELINE's phongd and with build/phongd in turn,
# ROUNDS times each on each backend, and prints the median of each side's
# medians and their ratio.
#   bench/depth_cost.sh BASELINE_PHONGD [rounds, default 5]
# PHONGD_BENCH_QUICK=1: 1 round, to check the script end to end.
set -euo pipefail
cd "$(dirname "$0")/.."
baseline=${1:?usage: bench/depth_cost.sh BASELINE_PHONGD [rounds]}
rounds=${2:-5}
if [ "${PHONGD_BENCH_QUICK:-0}" = 1 ]; then rounds=1; fi
methodMs() {
  "$1" compare docs/textbook-sphere.json --backend "$2" --repeat 30 |
    python3 -c 'import json,sys; print(json.load(sys.stdin)["time_ms"]["method"])'
}
median() { sort -g | sed -n "$(( (rounds + 1) / 2 ))p"; }
for backend in egl osmesa; do
  before=() after=()
  for _ in $(seq "$rounds"); do
    before+=("$(methodMs "$baseline" "$backend")")
    after+=("$(methodMs build/phongd "$backend")")
  done
  b=$(printf '%s\n' "${before[@]}" | median)
  a=$(printf '%s\n' "${after[@]}" | median)
  python3 -c "print('textbook sphere, $backend: baseline %.3f ms, this build %.3f ms, ratio %.3f (median of $rounds x median of 30 frames)' % ($b, $a, $a / $b))"
done
