#!/usr/bin/env bash
# The reference ray caster's own time on the textbook sphere (512×512), at 1
# and 4×4 rays per pixel: the median of 5 `phongd compare` runs each.
#   bench/reference_times.sh [backend, default egl]
# PHONGD_BENCH_QUICK=1 (bench/figures.sh --quick): 1 run each, to check the
# script end to end quickly; not figures to publish.
set -euo pipefail
cd "$(dirname "$0")/.."
backend=${1:-egl}
referenceRuns=5
if [ "${PHONGD_BENCH_QUICK:-0}" = 1 ]; then referenceRuns=1; fi
scene=$(mktemp --suffix=.json)
trap 'rm -f "$scene"' EXIT
for samples in 1 4; do
  times=()
  for _ in $(seq "$referenceRuns"); do
    python3 - "$samples" > "$scene" <<'PY'
import json, sys
s = json.load(open("docs/textbook-sphere.json"))
s["render"] = {"shading": "phong", "reference_samples": int(sys.argv[1])}
print(json.dumps(s))
PY
    times+=("$(build/phongd compare "$scene" --backend "$backend" | python3 -c 'import json,sys; print(json.load(sys.stdin)["time_ms"]["reference"])')")
  done
  median=$(printf '%s\n' "${times[@]}" | sort -g | sed -n "$(( (referenceRuns + 1) / 2 ))p")
  echo "reference, ${samples}x${samples} rays per pixel: median of $referenceRuns = ${median} ms"
done
