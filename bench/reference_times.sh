#!/usr/bin/env bash
# The textbook sphere (512×512): method × tessellation level → GL render time
# (median of 15, draw + readback) and interior error against the reference; then
# the reference's own time at 1 and 4×4 rays per pixel.
#   bench/textbook_accuracy.sh [backend, default egl]
# PHONGD_BENCH_QUICK=1 (bench/figures.sh --quick): two levels, 3 draws, 1 reference
# run, to check the script end to end quickly; not figures to publish.
set -euo pipefail
cd "$(dirname "$0")/.."
backend=${1:-egl}
levels="4 8 16 32 64 128"
repeat=15
referenceRuns=5
if [ "${PHONGD_BENCH_QUICK:-0}" = 1 ]; then levels="4 32"; repeat=3; referenceRuns=1; fi
scene=$(mktemp --suffix=.json)
trap 'rm -f "$scene"' EXIT
printf '| method | level | triangles | render ms | interior max | interior mean | all-pixel mean |\n|---|---|---|---|---|---|---|\n'
for level in $levels; do
  for method in flat gouraud phong; do
    python3 - "$level" "$method" > "$scene" <<'PY'
import json, sys
s = json.load(open("docs/textbook-sphere.json"))
s["render"] = {"shading": sys.argv[2], "tessellation": int(sys.argv[1])}
print(json.dumps(s))
PY
    build/phongd compare "$scene" --repeat "$repeat" --backend "$backend" | python3 -c '
import json, sys
d = json.load(sys.stdin); level = int(sys.argv[1]); i = d["interior"]; a = d["all"]
print("| %s | %d | %d | %.2f | %.4f (%.1f/255) | %.5f | %.5f |" % (d["method"], level, 4 * level * level - 4 * level,
      d["time_ms"]["method"], i["max_error"], 255 * i["max_error"], i["mean_error"], a["mean_error"]))' "$level"
  done
done
echo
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
