#!/usr/bin/env bash
# The reference ray caster's own time on the textbook sphere (512×512), at 1
# and 4×4 rays per pixel: the median of 5 `phongd compare` runs each; and on
# the docs' two area-light scenes, below.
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
# The area-light scenes rendered by the reference alone (`phongd render` with
# "shading": "reference"), timed by wall clock and by the CPU time the process
# used: on a shared machine the second says more about the integral's own cost.
for name in light-disk light-rect; do
  python3 - "docs/scenes/$name.json" > "$scene" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
s["render"] = {"shading": "reference"}
print(json.dumps(s))
PY
  python3 - "$scene" "$referenceRuns" "$name" <<'PY'
import os, resource, statistics, subprocess, sys, tempfile, time
scene, runs, name = sys.argv[1], int(sys.argv[2]), sys.argv[3]
walls, cpus = [], []
with tempfile.TemporaryDirectory() as out:
    for _ in range(runs):
        before = resource.getrusage(resource.RUSAGE_CHILDREN)
        start = time.monotonic()
        subprocess.run(["build/phongd", "render", scene, "-o", os.path.join(out, "x.png")], check=True)
        walls.append(1000 * (time.monotonic() - start))
        after = resource.getrusage(resource.RUSAGE_CHILDREN)
        cpus.append(1000 * (after.ru_utime - before.ru_utime + after.ru_stime - before.ru_stime))
print(f"reference, docs/scenes/{name}.json (384x384, an area light integrated at every hit, 1x1 rays per pixel): "
      f"median of {runs} = {statistics.median(walls):.0f} ms, {statistics.median(cpus):.0f} ms of CPU time")
PY
done
