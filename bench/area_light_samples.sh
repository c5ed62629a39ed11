#!/usr/bin/env bash
# The rectangle-over-plane scene (tests/golden/rect_over_plane.json, at 256×256,
# Phong shading): area-light samples M → GL render time (median of 15 draws +
# readbacks) and error against the reference, which integrates the light to 1e-4.
#   bench/area_light_samples.sh [backend, default egl]
# PHONGD_BENCH_QUICK=1 (bench/figures.sh --quick): two sample counts, 3 draws, to
# check the script end to end quickly; not figures to publish.
set -euo pipefail
cd "$(dirname "$0")/.."
backend=${1:-egl}
sampleCounts="1 4 16 64 256"
repeat=15
if [ "${PHONGD_BENCH_QUICK:-0}" = 1 ]; then sampleCounts="1 16"; repeat=3; fi
scene=$(mktemp --suffix=.json)
trap 'rm -f "$scene"' EXIT
printf '| samples | render ms | interior max | interior mean | all-pixel max | all-pixel mean | reference ms |\n|---|---|---|---|---|---|---|\n'
for samples in $sampleCounts; do
  python3 - "$samples" > "$scene" <<'PY'
import json, sys
s = json.load(open("tests/golden/rect_over_plane.json"))
s["image"].update({"width": 256, "height": 256})
s["lights"][0]["samples"] = int(sys.argv[1])
s["render"] = {"shading": "phong"}
print(json.dumps(s))
PY
  build/phongd compare "$scene" --repeat "$repeat" --backend "$backend" | python3 -c '
import json, sys
d = json.load(sys.stdin); i = d["interior"]; a = d["all"]
print("| %s | %.2f | %.4f (%.1f/255) | %.5f | %.4f | %.5f | %.0f |" % (sys.argv[1], d["time_ms"]["method"],
      i["max_error"], 255 * i["max_error"], i["mean_error"], a["max_error"], a["mean_error"], d["time_ms"]["reference"]))' "$samples"
done
