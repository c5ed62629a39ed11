#!/usr/bin/env bash
# Regenerates every speed figure of README.md and docs/*.md at the current
# commit, in ONE run, each beside the baseline measured in that same run: the
# bare hand-written GL loop of bench/BareLoopBench.cpp. Figures taken on
# different days, loads or commits are not comparable; ratios within one run are.
#
# It writes:
#   docs/speed.md   every figure, generated whole (commit, machine, GL_RENDERER)
#   README.md       between <!-- figures:begin --> and <!-- figures:end -->: the
#                   "Measured" section
#   named blocks    <!-- figures:NAME:begin --> … <!-- figures:NAME:end -->, where
#                   a file has them:
#                     README.md             server-timing (the curl example), workers
#                     docs/accuracy.md      reference-times (and bench-fronts, below)
#                     docs/lights.md        area-light-samples
#                     docs/error-budget.md  budget-calibration, budget-cost
#                     docs/scene-format.md  png-settings, mesh-file-speed
#                   (a block whose markers are missing is reported and skipped;
#                   docs/speed.md has its figures all the same)
#
# What it runs (build/, rebuilt first so that it is the commit's code):
#   build/bench/phongd_bare_loop_bench   the baseline, EGL and OSMesa
#   build/bench/phongd_render_bench      phongd's frame by stage, PNG settings
#   build/bench/phongd_worker_bench      workers × LP_NUM_THREADS
#   build/bench/phongd_specialisation_bench   specialised programs against the general one
#   build/phongd serve + wrk             HTTP load at 1, 2, 8 connections, alternated
#                                        with the bare loop; server memory
#   build/phongd render                  whole process, Mesa's shader cache warm and cold
#   bench/accuracy_charts.sh             phongd bench: the charts and CSVs of
#                                        docs/accuracy.md (written by it, not with --no-write)
#   bench/stability_catalogue.sh         the stability catalogue's table and pictures
#                                        (docs/stability.md, docs/images/stability/)
#   bench/doc_pictures.py                every other picture of README.md and docs/
#                                        (docs/images/pictures.json); with the two
#                                        above, every file of docs/images/
#   bench/asset_corpus.sh                docs/assets.md's table: assimp-testmodels as file sets
#   bench/asset_pictures.sh              docs/assets.md's pictures: per-part materials, a texture
#   bench/reference_times.sh, bench/area_light_samples.sh   the docs' tables
#   bench/budget_calibration.py          the error model against the reference
#   build/bench/phongd_budget_bench      "auto" against the cheapest fixed setting
#   build/bench/phongd_mesh_file_bench   a mesh inline, as .glb, .gltf and OBJ: parse + render
#   bench/mesh_path_speed.py             the same triangles as a primitive, inline and as a .glb, served
#   build/bench/phongd_mesh_parse_bench  a mesh read as inline JSON and as a .glb, and planned: CPU time
#   docker/test/compose_failover.sh      docs/containers.md's compose block (where podman-compose is)
#   docker/test/image_sizes.sh           docs/containers.md's image sizes (the same)
#   bench/numeric_errors.sh, bench/depth_cost.sh   docs/stability.md's numerical fixes against
#                                        the build before them (PHONGD_BASELINE=that phongd)
#
# Load goes to 127.0.0.1 only, on a port the kernel picks, and every run is
# bounded in time (wrk -d SECONDS); the server is killed on exit, whatever happens.
#
#   bench/figures.sh [--quick] [--seconds N] [--alternations N] [--requests N]
#                    [--repetitions N] [--no-build] [--no-write] [--keep]
#
#   --quick          a smoke run of the script itself: 1 alternation, 2 s per wrk run,
#                    1 repetition, few requests; its output says it is one
#   --seconds N      length of each wrk run (default 10; 5 to 10 is sensible)
#   --alternations N bare loop / HTTP alternations, the median is reported (default 3)
#   --requests N     requests between the two memory readings (default 10000; at most
#                    120 s of them)
#   --repetitions N  benchmark repetitions, the median is reported (default 5)
#   --no-build       measure build/ as it is
#   --no-write       print docs/speed.md to stdout, write no file
#   --keep           keep the raw results (benchmark JSON, wrk output) and say where
set -euo pipefail
cd "$(dirname "$0")/.."

quick=0
seconds=10
alternations=3
requests=10000
repetitions=5
workerRepetitions=3
cliRuns=5
build=1
write=1
keep=0
while [ $# -gt 0 ]; do
  case "$1" in
    --quick) quick=1; seconds=2; alternations=1; requests=100; repetitions=1; workerRepetitions=1; cliRuns=3 ;;
    --seconds) seconds=$2; shift ;;
    --alternations) alternations=$2; shift ;;
    --requests) requests=$2; shift ;;
    --repetitions) repetitions=$2; workerRepetitions=$2; shift ;;
    --no-build) build=0 ;;
    --no-write) write=0 ;;
    --keep) keep=1 ;;
    -h|--help) sed -n '2,/^set -euo/p' "$0" | sed '$d; s/^# \{0,1\}//'; exit 0 ;;
    *) echo "figures.sh: unknown option $1 (--help lists them)" >&2; exit 2 ;;
  esac
  shift
done

log() { echo "figures: $*" >&2; }

# Whole numbers only, and wrk runs bounded: a typo must not load the machine for an hour.
for value in "$seconds" "$alternations" "$requests" "$repetitions"; do
  [[ "$value" =~ ^[1-9][0-9]*$ ]] || { log "not a positive whole number: $value"; exit 2; }
done
[ "$seconds" -le 60 ] || { log "--seconds $seconds: at most 60 s per wrk run"; exit 2; }

for tool in wrk curl python3 /usr/bin/time git; do
  command -v "$tool" > /dev/null || { log "needs $tool (scripts/setup.sh installs it)"; exit 1; }
done

# The commit measured, and whether the tree holds anything else.
commit=$(git rev-parse --short HEAD)
dirtyFiles=$(git status --porcelain | wc -l)
if [ "$dirtyFiles" -eq 0 ]; then treeState="clean"; else treeState="dirty: $dirtyFiles paths differ from the commit"; fi
log "measuring commit $commit ($treeState)"
[ "$dirtyFiles" -eq 0 ] || git status --porcelain | head -n 10 | sed 's/^/figures:   /' >&2

if [ "$build" -eq 1 ]; then
  log "building build/ (-j2)"
  cmake -S . -B build -DCMAKE_BUILD_TYPE=Release > /dev/null
  cmake --build build -j2 > /dev/null
fi
for binary in build/phongd build/bench/phongd_bare_loop_bench build/bench/phongd_render_bench build/bench/phongd_worker_bench \
    build/bench/phongd_specialisation_bench build/bench/phongd_budget_bench build/bench/phongd_mesh_file_bench \
    build/bench/phongd_mesh_parse_bench; do
  [ -x "$binary" ] || { log "no $binary: build phongd first"; exit 1; }
done

raw=$(mktemp -d /tmp/phongd-figures.XXXXXX)
server=""
stopServer() {
  if [ -n "$server" ]; then
    kill "$server" 2> /dev/null || true
    wait "$server" 2> /dev/null || true
    server=""
  fi
}
cleanUp() {
  stopServer
  if [ "$keep" -eq 1 ]; then log "raw results kept in $raw"; else rm -rf "$raw"; fi
}
trap cleanUp EXIT
trap 'exit 130' INT TERM

scene=docs/textbook-sphere.json
cpus=$(nproc)
started=$(date +%s)

# One benchmark run as JSON: runBench OUT.json [VAR=value …] BINARY [ARGS …].
# The benchmark's own stderr (the bare loop's image check) goes to OUT.log.
runBench() {
  local out=$1
  shift
  env "$@" --benchmark_format=json --benchmark_out_format=json --benchmark_out="$out" \
      --benchmark_repetitions="$currentRepetitions" --benchmark_report_aggregates_only=true \
      > /dev/null 2> "${out%.json}.log" || { log "benchmark failed: $*"; cat "${out%.json}.log" >&2; exit 1; }
}

# ---------------------------------------------------------------- the frame
log "bare loop and phongd_render_bench, EGL and OSMesa ($repetitions repetitions)"
currentRepetitions=$repetitions
for backend in egl osmesa; do
  # A fresh shader cache, so that first_frame_ms is a cold first frame.
  runBench "$raw/bare-$backend.json" PHONGD_BACKEND="$backend" MESA_SHADER_CACHE_DIR="$raw/cache-bare-$backend" \
      build/bench/phongd_bare_loop_bench
done
runBench "$raw/render.json" build/bench/phongd_render_bench
runBench "$raw/specialisation.json" build/bench/phongd_specialisation_bench

# ---------------------------------------------------------------- HTTP
# startServer LOG [VAR=value …]: phongd serve on a port the kernel picks, ready;
# sets server (its pid), port and url. The image cache is off: every request
# of the same scene is rendered, which is what these figures measure.
startServer() {
  local serverLog=$1
  shift
  env "$@" build/phongd serve --host 127.0.0.1 --port 0 --cache-bytes 0 2> "$serverLog" &
  server=$!
  port=""
  for _ in $(seq 600); do
    port=$(python3 -c '
import json, sys
for line in open(sys.argv[1]):
    try: event = json.loads(line)
    except ValueError: continue
    if event.get("msg") == "listening": print(event["port"])' "$serverLog")
    [ -n "$port" ] && curl -sf --max-time 2 "http://127.0.0.1:$port/v1/ready" > /dev/null && break
    kill -0 "$server" 2> /dev/null || { log "phongd serve stopped:"; cat "$serverLog" >&2; exit 1; }
    sleep 0.05
  done
  [ -n "$port" ] || { log "phongd serve was not ready in 30 s"; exit 1; }
  url="http://127.0.0.1:$port"
}
startServer "$raw/server.log"
log "phongd serve on 127.0.0.1:$port"
curl -sf --max-time 5 "$url/v1/info" > "$raw/info.json"

# The README's example: the first 12 requests of a fresh server, one at a time.
for request in $(seq 12); do
  curl -sf --max-time 10 -X POST -H 'Content-Type: application/json' --data-binary @"$scene" \
       -o /dev/null -D "$raw/isolated-$request.headers" "$url/v1/render" \
    || { log "request $request of the fresh server failed"; exit 1; }
done

lua="$raw/post.lua"
body=$(python3 -c 'import json, sys; print(json.dumps(open(sys.argv[1]).read()))' "$scene")
printf 'wrk.method = "POST"\nwrk.headers["Content-Type"] = "application/json"\nwrk.body = %s\n' "$body" > "$lua"
runWrk() {  # runWrk CONNECTIONS SECONDS OUT
  wrk -t "$(( $1 < 2 ? 1 : 2 ))" -c "$1" -d "${2}s" --timeout 5s --latency -s "$lua" "$url/v1/render" > "$3"
  grep -q '^Requests/sec' "$3" || { log "wrk gave no result:"; cat "$3" >&2; exit 1; }
}

log "HTTP: $alternations alternation(s) of bare loop, worker loop and wrk at 1, 2, 8 connections, ${seconds} s each"
currentRepetitions=1
for alternation in $(seq "$alternations"); do
  runBench "$raw/alt-$alternation-bare.json" build/bench/phongd_bare_loop_bench --benchmark_filter='BM_BareFrame'
  runBench "$raw/alt-$alternation-worker.json" build/bench/phongd_worker_bench
  for connections in 1 2 8; do
    logLines=$(wc -l < "$raw/server.log")
    runWrk "$connections" "$seconds" "$raw/alt-$alternation-wrk-$connections.txt"
    # The server's own render times of these requests, from its log.
    tail -n +"$(( logLines + 1 ))" "$raw/server.log" > "$raw/alt-$alternation-log-$connections.jsonl"
  done
done

# Resident memory across many more requests: the count is reached by time, at
# the rate just measured with 2 connections, and never for more than
# maxMemorySeconds (the figure names the count actually served).
maxMemorySeconds=120
rss() { awk '/^VmRSS/ {print $2}' "/proc/$server/status"; }
rate=$(awk '/^Requests\/sec/ {print $2}' "$raw/alt-1-wrk-2.txt")
memorySeconds=$(python3 -c 'import math, sys; print(min(int(sys.argv[3]), max(2, math.ceil(float(sys.argv[1]) / max(float(sys.argv[2]), 1.0)))))' \
    "$requests" "$rate" "$maxMemorySeconds")
log "memory: about $requests requests ($memorySeconds s)"
rssBefore=$(rss)
runWrk 2 "$memorySeconds" "$raw/memory-wrk.txt"
rssAfter=$(rss)
echo "$rssBefore $rssAfter" > "$raw/memory.txt"
stopServer

# ---------------------------------------------------------------- the command line
# Mesa 22.3 honours MESA_SHADER_CACHE_DIR (it adds mesa_shader_cache/ below it;
# XDG_CACHE_HOME and MESA_SHADER_CACHE_DISABLE=true work too): a fresh, empty
# folder per run is a first run after installation; one folder filled by an
# unmeasured run first is every later run.
log "phongd render: $cliRuns runs each, shader cache cold and warm"
python3 - "$scene" "$raw/large.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
s["image"].update({"width": 4096, "height": 4096})
json.dump(s, open(sys.argv[2], "w"))
PY
timeRender() {  # timeRender KIND CACHE_DIR SCENE: one line "KIND wall_ms max_rss_kib"
  local start end
  start=$(date +%s%N)
  MESA_SHADER_CACHE_DIR="$2" /usr/bin/time -f '%M' -o "$raw/time.out" build/phongd render "$3" -o "$raw/x.png"
  end=$(date +%s%N)
  echo "$1 $(( (end - start) / 1000 )) $(tail -n 1 "$raw/time.out")" >> "$raw/cli.txt"
}
: > "$raw/cli.txt"
MESA_SHADER_CACHE_DIR="$raw/cache-warm" build/phongd render "$scene" -o "$raw/x.png"
for run in $(seq "$cliRuns"); do
  timeRender cold "$raw/cache-cold-$run" "$scene"
  timeRender warm "$raw/cache-warm" "$scene"
done
for run in $(seq "$(( quick ? 1 : 3 ))"); do timeRender large "$raw/cache-warm" "$raw/large.json"; done
if [ -z "$(find "$raw/cache-cold-1" -type f 2> /dev/null | head -n 1)" ]; then
  echo "Mesa wrote nothing to MESA_SHADER_CACHE_DIR: the cold runs may have used a warm cache" > "$raw/cache-warning.txt"
  log "warning: $(cat "$raw/cache-warning.txt")"
fi

# ---------------------------------------------------------------- start-up and a new variant
# What the warm-up buys and costs: a fresh server's time to /v1/ready, and its
# first and second request of a scene whose programs are not among the six it
# warms (a spot light), with Mesa's shader cache cold (fresh, empty) and warm.
log "phongd serve start-up and a variant not warmed: shader cache cold and warm"
python3 - "$scene" "$raw/spot.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
s["lights"] = [{"type": "spot", "position": [2, 2, 2], "direction": [-1, -1, -1], "cutoff": 25}]
json.dump(s, open(sys.argv[2], "w"))
PY
renderDuration() {  # renderDuration HEADERS: the render;dur of a response
  sed -n 's/.*render;dur=\([0-9.]*\).*/\1/p' "$1" | head -n 1
}
: > "$raw/startup.txt"
for run in $(seq "$(( quick ? 1 : 3 ))"); do
  for kind in cold warm; do
    cache="$raw/cache-serve-$kind"
    [ "$kind" = cold ] && cache="$raw/cache-serve-cold-$run"
    if [ "$kind" = warm ] && [ "$run" -eq 1 ]; then
      # Fill the warm cache: one unmeasured start and spot-light request.
      startServer "$raw/startup.log" MESA_SHADER_CACHE_DIR="$cache"
      curl -sf -o /dev/null -X POST -H 'Content-Type: application/json' --data-binary @"$raw/spot.json" "$url/v1/render"
      stopServer
    fi
    began=$(date +%s%N)
    startServer "$raw/startup.log" MESA_SHADER_CACHE_DIR="$cache"
    readyMs=$(( ($(date +%s%N) - began) / 1000000 ))
    curl -sf --max-time 10 -X POST -H 'Content-Type: application/json' --data-binary @"$raw/spot.json" \
         -o /dev/null -D "$raw/startup-1.headers" "$url/v1/render"
    stopServer
    echo "$kind $readyMs $(renderDuration "$raw/startup-1.headers")" >> "$raw/startup.txt"
  done
done

# ---------------------------------------------------------------- workers × llvmpipe threads
log "phongd_worker_bench: workers × LP_NUM_THREADS, EGL and OSMesa ($workerRepetitions repetitions)"
currentRepetitions=$workerRepetitions
for threads in $(printf '%s\n' 0 1 "$cpus" | sort -un); do
  for backend in egl osmesa; do
    runBench "$raw/workers-$threads-$backend.json" LP_NUM_THREADS="$threads" PHONGD_BACKEND="$backend" \
        build/bench/phongd_worker_bench
  done
done

# ---------------------------------------------------------------- the docs' tables
log "bench/reference_times.sh egl, bench/area_light_samples.sh egl"
# In a quick run they measure less (PHONGD_BENCH_QUICK): the point is that they still run.
PHONGD_BENCH_QUICK=$quick bench/reference_times.sh egl > "$raw/reference-times.txt"
if [ "$write" -eq 1 ]; then
  log "bench/accuracy_charts.sh: phongd bench over the docs' four scenes"
  if [ "$quick" -eq 1 ]; then bench/accuracy_charts.sh --no-build --quick; else bench/accuracy_charts.sh --no-build; fi
  log "bench/stability_catalogue.sh: the catalogue's table and pictures (docs/stability.md)"
  bench/stability_catalogue.sh --no-build
  log "bench/doc_pictures.py: the pictures of README.md and docs/ (docs/images/pictures.json)"
  python3 bench/doc_pictures.py
  log "bench/asset_corpus.sh: assimp-testmodels as file sets (docs/assets.md)"
  bench/asset_corpus.sh
  log "bench/asset_pictures.sh: real assets' pictures against the reference (docs/assets.md)"
  bench/asset_pictures.sh
else
  log "--no-write: bench/accuracy_charts.sh, bench/stability_catalogue.sh, bench/doc_pictures.py, bench/asset_corpus.sh and bench/asset_pictures.sh skipped (they write docs/ themselves)"
fi
PHONGD_BENCH_QUICK=$quick bench/area_light_samples.sh egl > "$raw/area-light-samples.txt"
log "bench/budget_calibration.py, build/bench/phongd_budget_bench (EGL)"
bench/budget_calibration.py --markdown --cache "$raw/budget-calibration.json" > "$raw/budget-calibration.txt"
if [ "$quick" -eq 1 ]; then budgetRepeats=1; else budgetRepeats=7; fi
PHONGD_BACKEND=egl build/bench/phongd_budget_bench --repeats "$budgetRepeats" > "$raw/budget-cost.txt"
log "build/bench/phongd_mesh_file_bench (EGL): a mesh inline, as .glb, .gltf and OBJ"
if [ "$quick" -eq 1 ]; then meshRepeats=1; else meshRepeats=11; fi
build/bench/phongd_mesh_file_bench --repeats "$meshRepeats" --backend egl > "$raw/mesh-file.txt"
log "bench/mesh_path_speed.py: the textbook primitive against the same triangles inline and as a .glb, served"
if [ "$quick" -eq 1 ]; then
  bench/mesh_path_speed.py --alternations 1 --requests 3 > "$raw/mesh-path-speed.txt"
else
  bench/mesh_path_speed.py > "$raw/mesh-path-speed.txt"
fi
log "build/bench/phongd_mesh_parse_bench: a mesh read as inline JSON and as a .glb, and planned"
build/bench/phongd_mesh_parse_bench --repeats "$meshRepeats" > "$raw/mesh-parse.txt"

# The reference through a BVH: a 101,760-triangle inline UV sphere (level 160
# of the tessellation's layout, no normals given) in the textbook's place.
python3 - "$scene" "$raw/inline-mesh.json" <<'PY'
import json, math, sys
s = json.load(open(sys.argv[1]))
stacks, slices = 160, 320
positions, indices = [], []
for j in range(stacks + 1):
    theta = math.pi * j / stacks
    for i in range(slices + 1):
        phi = 2 * math.pi * i / slices
        positions += [math.sin(theta) * math.sin(phi), math.cos(theta), math.sin(theta) * math.cos(phi)]
stride = slices + 1
for j in range(stacks):
    for i in range(slices):
        a = j * stride + i
        below = a + stride
        if j != 0: indices += [a, below, a + 1]
        if j != stacks - 1: indices += [a + 1, below, below + 1]
material = s["objects"][0]["material"]
s["objects"] = [{"type": "mesh", "positions": [round(p, 6) for p in positions], "indices": indices, "material": material}]
s["render"] = {"shading": "reference", "reference_samples": 1}
json.dump(s, open(sys.argv[2], "w"), separators=(",", ":"))
PY
: > "$raw/inline-mesh.txt"
for run in $(seq "$(( quick ? 1 : 3 ))"); do
  start=$(date +%s%N)
  MESA_SHADER_CACHE_DIR="$raw/cache-warm" build/phongd render "$raw/inline-mesh.json" -o "$raw/x.png" -v 2> "$raw/inline-mesh.log"
  end=$(date +%s%N)
  echo "$(( (end - start) / 1000 )) $(sed -n 's/.*draw \([0-9.]*\) ms.*/\1/p' "$raw/inline-mesh.log")" >> "$raw/inline-mesh.txt"
done

# ---------------------------------------------------------------- write
elapsed=$(( $(date +%s) - started ))
log "measured in $elapsed s; writing"
mkdir -p "$raw/blocks"
python3 - "$raw" "$commit" "$treeState" "$quick" "$seconds" "$alternations" "$repetitions" "$workerRepetitions" \
    "$cliRuns" "$cpus" "$elapsed" <<'PY'
import glob, json, os, re, statistics, sys

raw, commit, tree_state, quick, seconds, alternations, repetitions, worker_repetitions, cli_runs, cpus, elapsed = sys.argv[1:]
quick = quick == "1"
blocks = {}


def median(values):
    values = [v for v in values if v is not None]
    return statistics.median(values) if values else None


def bench_runs(path, pattern):
    """The benchmark entries of one JSON file whose run_name matches pattern."""
    data = json.load(open(path))
    return [b for b in data["benchmarks"] if re.search(pattern, b["run_name"])]


def bench_value(path, pattern, field):
    """The median of field: the median aggregate when there are repetitions, else the one run."""
    runs = bench_runs(path, pattern)
    medians = [b for b in runs if b.get("aggregate_name") == "median"]
    if medians:
        return medians[0].get(field)
    return median([b.get(field) for b in runs if b.get("run_type", "iteration") == "iteration"])


def bench_entries(path, pattern):
    """One entry per matching benchmark, in run order: its median aggregate, or its one run."""
    chosen = {}
    for b in bench_runs(path, pattern):
        if b.get("run_type") == "aggregate" and b.get("aggregate_name") != "median":
            continue
        chosen.setdefault(b["run_name"], b)
    return list(chosen.values())


def bench_label(path, pattern):
    runs = bench_runs(path, pattern)
    return runs[0].get("label", "") if runs else ""


def ms(value, digits=2):
    return "–" if value is None else f"{value:.{digits}f} ms"


def ratio(a, b):
    return "–" if a is None or not b else f"{a / b:.2f}"


def grouped(n):
    return f"{int(round(n)):,}"


def wrk_result(path):
    """requests/s, p50 and p99 in ms, requests, bad answers of one wrk output."""
    text = open(path).read()
    unit = {"us": 1e-3, "ms": 1.0, "s": 1e3, "m": 6e4}

    def latency(percent):
        m = re.search(rf"^\s*{percent}%\s+([0-9.]+)(us|ms|s|m)\s*$", text, re.M)
        return float(m.group(1)) * unit[m.group(2)] if m else None

    rps = re.search(r"^Requests/sec:\s+([0-9.]+)", text, re.M)
    count = re.search(r"^\s*(\d+) requests in", text, re.M)
    bad = re.search(r"Non-2xx or 3xx responses:\s+(\d+)", text)
    errors = re.search(r"Socket errors: connect (\d+), read (\d+), write (\d+), timeout (\d+)", text)
    return {"rps": float(rps.group(1)) if rps else None, "p50": latency(50), "p99": latency(99),
            "requests": int(count.group(1)) if count else 0,
            "bad": (int(bad.group(1)) if bad else 0) + (sum(map(int, errors.groups())) if errors else 0)}


def render_durations(path):
    """The render;dur of every /v1/render line of a server log."""
    durations = []
    for line in open(path):
        try:
            event = json.loads(line)
        except ValueError:
            continue
        m = re.search(r"render;dur=([0-9.]+)", event.get("timing", ""))
        if m and event.get("path") == "/v1/render":
            durations.append(float(m.group(1)))
    return durations


# ------------------------------------------------------------ machine
info = json.load(open(f"{raw}/info.json"))
gl = info.get("gl", {})
cpu_model = "?"
for line in open("/proc/cpuinfo"):
    if line.startswith("model name"):
        cpu_model = line.split(":", 1)[1].strip()
        break
bare = {b: f"{raw}/bare-{b}.json" for b in ("egl", "osmesa")}
osmesa_renderer = bench_label(bare["osmesa"], r"^BM_BareDrawReadback")
mode = (f"**A `--quick` smoke run** ({alternations} alternation, {seconds} s per wrk run, {repetitions} repetition): "
        "it checks the script, its figures are not for quoting.\n\n" if quick else "")

# ------------------------------------------------------------ the frame
rows = {}
for backend, path in bare.items():
    rows[backend] = {
        "bare_draw": bench_value(path, r"^BM_BareDrawReadback", "real_time"),
        "bare_draw_cpu": bench_value(path, r"^BM_BareDrawReadback", "cpu_time"),
        "bare_frame_cpu": bench_value(path, r"^BM_BareFrame/.*threads:1$", "cpu_time"),
        "bare_frame": bench_value(path, r"^BM_BareFrame/.*threads:1$", "real_time"),
        "bare_rate_1": bench_value(path, r"^BM_BareFrame/.*threads:1$", "items_per_second"),
        "bare_rate_2": bench_value(path, r"^BM_BareFrame/.*threads:2$", "items_per_second"),
        "difference": bench_value(path, r"^BM_BareDrawReadback", "max_diff_vs_phongd"),
        "differing": bench_value(path, r"^BM_BareDrawReadback", "pixels_differing"),
        "triangles": bench_value(path, r"^BM_BareDrawReadback", "triangles"),
        "level": bench_value(path, r"^BM_BareDrawReadback", "tessellation_level"),
        "first_frame": bench_value(path, r"^BM_BareDrawReadback", "first_frame_ms"),
    }
render = f"{raw}/render.json"
for backend, arg in (("egl", 0), ("osmesa", 1)):
    rows[backend]["draw"] = bench_value(render, rf"^BM_DrawReadback/{arg}(/|$)", "real_time")
    rows[backend]["readback"] = bench_value(render, rf"^BM_DrawReadback/{arg}(/|$)", "readback_ms")
    rows[backend]["draw_cpu"] = bench_value(render, rf"^BM_DrawReadback/{arg}(/|$)", "cpu_time")
    rows[backend]["frame"] = bench_value(render, rf"^BM_Frame/{arg}(/|$)", "real_time")
    rows[backend]["frame_cpu"] = bench_value(render, rf"^BM_Frame/{arg}(/|$)", "cpu_time")
encode = bench_value(render, r"^BM_EncodePng(/|$)", "real_time")
libpng = bench_value(render, r"^BM_EncodePngLibpngBaseline", "real_time")
e, o = rows["egl"], rows["osmesa"]

frame_table = f"""| the textbook sphere, 512×512 | EGL | ÷ bare | OSMesa | ÷ bare |
|---|---|---|---|---|
| bare loop: draw + readback | {ms(e['bare_draw'])} (CPU {ms(e['bare_draw_cpu'])}) | 1 | {ms(o['bare_draw'])} (CPU {ms(o['bare_draw_cpu'])}) | 1 |
| phongd: draw + readback | {ms(e['draw'])} (readback {ms(e['readback'])}; CPU {ms(e['draw_cpu'])}) | {ratio(e['draw'], e['bare_draw'])} (CPU {ratio(e['draw_cpu'], e['bare_draw_cpu'])}) | {ms(o['draw'])} ({ms(o['readback'])}; CPU {ms(o['draw_cpu'])}) | {ratio(o['draw'], o['bare_draw'])} (CPU {ratio(o['draw_cpu'], o['bare_draw_cpu'])}) |
| bare loop: whole frame (+ plain libpng) | {ms(e['bare_frame'])} (CPU {ms(e['bare_frame_cpu'])}) | 1 | {ms(o['bare_frame'])} (CPU {ms(o['bare_frame_cpu'])}) | 1 |
| phongd: whole frame (+ its PNG writer) | {ms(e['frame'])} (CPU {ms(e['frame_cpu'])}) | {ratio(e['frame'], e['bare_frame'])}; {ratio(e['frame'], e['bare_draw'])} of the bare draw + readback | {ms(o['frame'])} (CPU {ms(o['frame_cpu'])}) | {ratio(o['frame'], o['bare_frame'])}; {ratio(o['frame'], o['bare_draw'])} |

Times are wall-clock, one thread drawing; CPU is the whole process's CPU time a frame, llvmpipe's
rasterizer threads included. PNG encode alone (RGB, Sub filter): phongd's writer (libdeflate level 2)
{ms(encode)}, plain libpng (zlib level 1) {ms(libpng)} ({ratio(encode, libpng)}×)."""

frame_method = (f"`build/bench/phongd_render_bench` beside `build/bench/phongd_bare_loop_bench` (the same frame by a "
                f"hand-written GL loop: one program, one framebuffer, glReadPixels, plain libpng), "
                f"median of {repetitions}, one thread. The bare frame is phongd's to within "
                f"{int(e['difference'] or 0)}/255 (EGL) and {int(o['difference'] or 0)}/255 (OSMesa), "
                f"{int(e['differing'] or 0)} and {int(o['differing'] or 0)} pixels differing; both draw the same "
                f"{grouped(e['triangles'] or 0)} triangles (level {int(e['level'] or 0)}).")

# ------------------------------------------------------------ HTTP
alternation_rows = []
for a in range(1, int(alternations) + 1):
    bare_path, worker_path = f"{raw}/alt-{a}-bare.json", f"{raw}/alt-{a}-worker.json"
    row = {"bare1": bench_value(bare_path, r"threads:1$", "items_per_second"),
           "bare2": bench_value(bare_path, r"threads:2$", "items_per_second"),
           "worker1": bench_value(worker_path, r"threads:1$", "items_per_second"),
           "worker2": bench_value(worker_path, r"threads:2$", "items_per_second")}
    for c in (1, 2, 8):
        result = wrk_result(f"{raw}/alt-{a}-wrk-{c}.txt")
        result["ratio"] = result["rps"] / row["bare1" if c == 1 else "bare2"] if result["rps"] else None
        result["render"] = render_durations(f"{raw}/alt-{a}-log-{c}.jsonl")
        row[c] = result
    alternation_rows.append(row)


def alt_median(key, field=None):
    return median([(r[key][field] if field else r[key]) for r in alternation_rows])


bad_answers = sum(r[c]["bad"] for r in alternation_rows for c in (1, 2, 8))
http_table = f"""| | requests/s | p50 | p99 | ÷ bare loop |
|---|---|---|---|---|
| bare loop, 1 thread | {alt_median('bare1'):.1f} | | | |
| bare loop, 2 threads | {alt_median('bare2'):.1f} | | | |
| phongd worker loop (no HTTP), 1 worker | {alt_median('worker1'):.1f} | | | {ratio(alt_median('worker1'), alt_median('bare1'))} |
| phongd worker loop (no HTTP), 2 workers | {alt_median('worker2'):.1f} | | | {ratio(alt_median('worker2'), alt_median('bare2'))} |
"""
for c in (1, 2, 8):
    http_table += (f"| {c} connection{'s' if c > 1 else ''} | {alt_median(c, 'rps'):.1f} | {ms(alt_median(c, 'p50'), 1)} | "
                   f"{ms(alt_median(c, 'p99'), 1)} | {alt_median(c, 'ratio'):.2f}{' (of 1 thread)' if c == 1 else ''} |\n")
under_load = median([d for r in alternation_rows for d in r[2]["render"]])
http_method = (f"`phongd serve` on 127.0.0.1 ({info.get('workers')} workers, {gl.get('renderer', '?')} through "
               f"{info.get('backend', '?')}, the image cache off: `--cache-bytes 0`), wrk POSTing the textbook sphere "
               f"to `/v1/render` for {seconds} s per run; "
               f"{alternations} alternation{'s' if int(alternations) > 1 else ''} of the bare loop "
               f"(`phongd_bare_loop_bench`, 1 thread for the 1-connection row, 2 for the others), phongd's worker loop "
               f"(`phongd_worker_bench`: render + encode, no HTTP) and wrk at 1, 2 and 8 connections; medians of the "
               f"alternations, the ratio being the median of each alternation's own ratio."
               + (f" **{bad_answers} requests failed.**" if bad_answers else ""))

rss_before, rss_after = map(int, open(f"{raw}/memory.txt").read().split())
memory_requests = wrk_result(f"{raw}/memory-wrk.txt")["requests"]
memory_line = (f"Resident memory of the server across {grouped(memory_requests)} further requests: "
               f"{grouped(rss_before)} KiB before, {grouped(rss_after)} KiB after "
               f"({100.0 * (rss_after - rss_before) / rss_before:+.1f} %).")

# ------------------------------------------------------------ the command line
cli = {}
for line in open(f"{raw}/cli.txt"):
    kind, wall_us, rss_kib = line.split()
    cli.setdefault(kind, []).append((int(wall_us) / 1000.0, int(rss_kib)))


def cli_row(kind):
    runs = cli.get(kind, [])
    rss = [r for _, r in runs]
    return (f"{median([w for w, _ in runs]):.0f} ms", f"{min(rss) / 1024:.0f}–{max(rss) / 1024:.0f} MB") if runs else ("–", "–")


cache_warning = ""
if os.path.exists(f"{raw}/cache-warning.txt"):
    cache_warning = "\n\n**" + open(f"{raw}/cache-warning.txt").read().strip() + ".**"
cli_table = f"""| `phongd render` | whole process, median of {len(cli.get('warm', []))} | peak resident memory |
|---|---|---|
| the textbook sphere, Mesa's shader cache warm | {cli_row('warm')[0]} | {cli_row('warm')[1]} |
| the textbook sphere, shader cache cold (fresh and empty) | {cli_row('cold')[0]} | {cli_row('cold')[1]} |
| the same scene at 4096×4096, cache warm | {cli_row('large')[0]} (of {len(cli.get('large', []))}) | {cli_row('large')[1]} |{cache_warning}"""
cli_method = ("`build/phongd render docs/textbook-sphere.json -o x.png`, timed from outside (`date +%s%N`, "
              "peak RSS by `/usr/bin/time`), cold and warm runs alternated; cold: a fresh, empty "
              "`MESA_SHADER_CACHE_DIR` per run, as the first run after installation; warm: one filled beforehand. "
              "Most of the memory is Mesa and LLVM themselves (OpenImageIO is not loaded for a PNG).")

# ------------------------------------------------------------ start-up
startup = {}
for line in open(f"{raw}/startup.txt"):
    kind, ready, first = line.split()
    startup.setdefault(kind, []).append((float(ready), float(first)))


def startup_row(kind):
    runs = startup.get(kind, [])
    return [median([r[i] for r in runs]) for i in range(2)] if runs else [None] * 2


startup_table = "| Mesa's shader cache | start to `/v1/ready` | first spot-light request, render |\n|---|---|---|\n"
for kind, label in (("cold", "cold (fresh, empty)"), ("warm", "warm")):
    ready, first = startup_row(kind)
    startup_table += f"| {label} | {ms(ready, 0)} | {ms(first, 1)} |\n"
startup_method = (f"`phongd serve` started afresh ({info.get('workers')} workers, each warming its six programs), "
                  f"timed from launch to the first 200 of `/v1/ready`, then one POST of the textbook sphere lit by a spot "
                  f"light instead (a variant no worker warms: the worker compiles it then), its `Server-Timing: render`; median of "
                  f"{len(startup.get('warm', []))}, cold and warm alternated.")

# ------------------------------------------------------------ workers × llvmpipe threads
worker_table = "| workers × `LP_NUM_THREADS` | EGL | OSMesa |\n|---|---|---|\n"
thread_counts = sorted({0, 1, int(cpus)})
for workers in (1, 2):
    for threads in thread_counts:
        values = []
        for backend in ("egl", "osmesa"):
            v = bench_value(f"{raw}/workers-{threads}-{backend}.json", rf"threads:{workers}$", "items_per_second")
            values.append("–" if v is None else f"{v:.0f}")
        note = " (rasterize on the worker's thread)" if threads == 0 else (" (the default)" if workers == int(cpus) and threads == int(cpus) else "")
        worker_table += f"| {workers} × {threads}{note} | {values[0]} | {values[1]} |\n"
worker_method = (f"`build/bench/phongd_worker_bench` (render + PNG encode of the textbook sphere, frames/s over all "
                 f"workers, median of {worker_repetitions}), `LP_NUM_THREADS` and `PHONGD_BACKEND` set for each run.")

# ------------------------------------------------------------ specialised programs
special = f"{raw}/specialisation.json"
special_table = "| scene (draw + readback) | general program | specialised | general ÷ specialised | specialised ÷ bare |\n|---|---|---|---|---|\n"
for b in bench_entries(special, r"^specialised/"):
    name = b["run_name"].split("/")[1]
    general = bench_value(special, rf"^general/{re.escape(name)}(/|$)", "real_time")
    specialised = b["real_time"]
    versus_bare = ratio(specialised, e["bare_draw"]) if name == "textbook" else ""
    special_table += (f"| {name.replace('_', ' ')} | {ms(general)} | {ms(specialised)} | {ratio(general, specialised)} | "
                      f"{versus_bare} |\n")
special_method = (f"`build/bench/phongd_specialisation_bench` (the textbook sphere and variations of it, each "
                  f"drawn with the programs specialised to it and with the general program, nothing culled; "
                  f"`docs/programs.md` says what differs), {gl.get('renderer', '?')} through the default "
                  f"backend, median of {repetitions}; the textbook row is also divided by the bare loop's "
                  f"draw + readback (EGL) of the same run.")

# ------------------------------------------------------------ the cost of a light
# The same ring of point lights on both sides (bench::ringOfPointLights).
light_rows = {}
for count in (1, 4, 16):
    light_rows[count] = (bench_value(bare["egl"], rf"^BM_BareDrawReadbackLights/{count}(/|$)", "real_time"),
                         bench_value(special, rf"^specialised/point_lights_{count}(/|$)", "real_time"),
                         bench_value(special, rf"^general/point_lights_{count}(/|$)", "real_time"))


def per_light(column, more):
    low, high = light_rows[1][column], light_rows[more][column]
    return None if low is None or high is None else (high - low) / (more - 1)


light_table = "| point lights (draw + readback) | bare loop | phongd, specialised | ÷ bare | phongd, general |\n|---|---|---|---|---|\n"
for count, (bare_ms, special_ms, general_ms) in light_rows.items():
    light_table += f"| {count} | {ms(bare_ms)} | {ms(special_ms)} | {ratio(special_ms, bare_ms)} | {ms(general_ms)} |\n"
for more in (4, 16):
    b, p, g = per_light(0, more), per_light(1, more), per_light(2, more)
    light_table += (f"| each light past the first, 1 → {more} | {ms(b)} | {ms(p)} | {ratio(p, b)} | {ms(g)} |\n")
light_method = ("`BM_BareDrawReadbackLights` of `build/bench/phongd_bare_loop_bench` (EGL: the bare loop compiled for "
                "1, 4 or 16 point lights) beside `point_lights_N` of `build/bench/phongd_specialisation_bench`: the "
                f"same ring of N lights sharing the textbook light's intensity, median of {repetitions}.")

# ------------------------------------------------------------ PNG settings
encode_bytes = bench_value(render, r"^BM_EncodePng(/|$)", "png_bytes")
libpng_bytes = bench_value(render, r"^BM_EncodePngLibpngBaseline", "png_bytes")
png_table = f"""| encoder | encode | bytes |
|---|---|---|
| phongd's PngWriter: libdeflate level 2, Sub (served) | {ms(encode)} | {grouped(encode_bytes or 0)} |
| plain libpng: zlib level 1, Sub (`BM_EncodePngLibpngBaseline`) | {ms(libpng)} | {grouped(libpng_bytes or 0)} |

| libdeflate level | None | Sub | Up |
|---|---|---|---|
"""
sweep = {}
for b in bench_entries(render, r"^BM_PngWriterSettings/"):
    m = re.search(r"filter:(\d+)/level:(\d+)", b["run_name"])
    if m:
        sweep[(int(m.group(1)), int(m.group(2)))] = b
for level in sorted({level for _, level in sweep}):
    cells = []
    for png_filter in (0, 1, 2):
        b = sweep.get((png_filter, level))
        cells.append("–" if b is None else f"{b['real_time']:.2f} ms, {grouped(b.get('png_bytes', 0))} B")
    png_table += f"| {level}{' (served: Sub)' if level == 2 else ''} | " + " | ".join(cells) + " |\n"
png_method = (f"`BM_EncodePng`, `BM_EncodePngLibpngBaseline` and the filter × level sweep `BM_PngWriterSettings` of "
              f"`build/bench/phongd_render_bench`, the textbook sphere at 512×512, median of {repetitions}.")

# ------------------------------------------------------------ the docs' tables
reference_lines = [l for l in open(f"{raw}/reference-times.txt").read().splitlines() if l.startswith("reference")]
# The textbook sphere's Pareto front, from the CSV bench/accuracy_charts.sh wrote.
import csv
accuracy_table = "(bench/accuracy_charts.sh did not run: --no-write)"
if os.path.exists("docs/bench/textbook-sphere.csv"):
    bench_rows = [r for r in csv.DictReader(open("docs/bench/textbook-sphere.csv")) if r["pareto"] == "1"]
    accuracy_table = "| method | level | triangles | render ms | interior max |\n|---|---|---|---|---|\n" + "\n".join(
        "| %s | %s | %s | %.2f | %.2f/255 |" % (r["method"], r["level"] if r["method"] != "auto" else
                                                r["plan"].split("objects=")[-1] + " (auto, " + r["budget"] + ")",
                                                r["triangles"], float(r["render_ms"]), 255 * float(r["interior_max"]))
        for r in sorted(bench_rows, key=lambda r: float(r["render_ms"])))
mesh_runs = [tuple(map(float, l.split())) for l in open(f"{raw}/inline-mesh.txt") if len(l.split()) == 2]
mesh_bytes = os.path.getsize(f"{raw}/inline-mesh.json")
reference_times = "\n".join(f"- {l}" for l in reference_lines)
if mesh_runs:
    reference_times += (f"\n- a 101,760-triangle inline mesh (a UV sphere, normals computed), 512×512, 1 ray per\n"
                        f"  pixel, through its BVH: {median([d for _, d in mesh_runs]):.0f} ms of ray casting, "
                        f"{median([w for w, _ in mesh_runs]) / 1e6:.2f} s for the whole `phongd render`\n"
                        f"  including parsing {mesh_bytes / 1e6:.1f} MB of JSON (median of {len(mesh_runs)}).")
area_table = "\n".join(l for l in open(f"{raw}/area-light-samples.txt").read().splitlines() if l.startswith("|"))

# ------------------------------------------------------------ the Server-Timing example
def headers(n):
    lines = open(f"{raw}/isolated-{n}.headers").read().replace("\r", "").splitlines()
    status = lines[0]
    fields = {l.split(":", 1)[0].lower(): l.split(":", 1)[1].strip() for l in lines[1:] if ":" in l}
    return status, fields


status, fields = headers(12)
isolated = []
for n in range(2, 13):
    m = re.search(r"render;dur=([0-9.]+)", headers(n)[1].get("server-timing", ""))
    if m:
        isolated.append(float(m.group(1)))
server_timing = f"""    {status}
    Content-Type: {fields.get('content-type', '')}
    Server-Timing: {fields.get('server-timing', '')}
    X-Request-Id: {fields.get('x-request-id', '')}

(the 12th request of a fresh server, one at a time: an isolated frame renders in
{min(isolated):.0f}–{max(isolated):.0f} ms here; back to back under load, in about {under_load:.0f} ms — see "Measured")"""

draws = 3 if quick else 15  # the scripts' --repeat
stamp = f"`bench/figures.sh` at commit {commit} ({tree_state})"

# ------------------------------------------------------------ the blocks
blocks["figures"] = f"""{mode}Generated by {stamp} on this {cpus}-core machine ({gl.get('renderer', '?')}); every
figure, with how each was taken: [docs/speed.md](docs/speed.md). Each ratio divides by the bare
hand-written GL loop of the same frame, measured in the same run.

{frame_table}

{cli_table}

Under load (loopback, wrk, `/v1/render` of the textbook sphere, {info.get('workers')} workers, {seconds} s a run, median of {alternations}):

{http_table}
{memory_line}"""
blocks["server-timing"] = server_timing
blocks["workers"] = worker_table.rstrip("\n")
blocks["png-settings"] = png_table.rstrip("\n")
blocks["reference-times"] = reference_times
blocks["area-light-samples"] = area_table
mesh_lines = open(f"{raw}/mesh-file.txt").read().splitlines()
mesh_path = open(f"{raw}/mesh-path-speed.txt").read()
mesh_parse_lines = open(f"{raw}/mesh-parse.txt").read().splitlines()
mesh_parse = (f"`build/bench/phongd_mesh_parse_bench --repeats {1 if quick else 11}` at {commit}: " +
              next((l for l in mesh_parse_lines if "triangles" in l), "") + ".\n\n" +
              "\n".join(l if l.startswith("|") else "" for l in mesh_parse_lines[1:]).strip("\n") + "\n")
blocks["mesh-file-speed"] = (next((l for l in mesh_lines if "triangles" in l), "") +
                             f" (`phongd_mesh_file_bench` at {commit}):\n\n" +
                             "\n".join(l for l in mesh_lines if l.startswith("|")))
blocks["budget-calibration"] = (f"`bench/budget_calibration.py --markdown` at {commit}:\n\n" +
                                open(f"{raw}/budget-calibration.txt").read().rstrip("\n"))
blocks["budget-cost"] = (f"`build/bench/phongd_budget_bench --repeats {1 if quick else 7}` at {commit}, EGL on "
                         f"{gl.get('renderer', '?')} (ms: draw + readback, median):\n\n" +
                         open(f"{raw}/budget-cost.txt").read().rstrip("\n"))

speed = f"""# Speed figures

<!-- Generated by bench/figures.sh: do not edit, run it again. -->
{mode}Generated by {stamp}, in one run of {int(elapsed) // 60} min {int(elapsed) % 60} s, on this machine:
{cpu_model}, {cpus} cores; GL_RENDERER {gl.get('renderer', '?')} ({gl.get('version', '?')}) through
{info.get('backend', '?')}, and {osmesa_renderer or '?'} through OSMesa.

The baseline of every ratio is the bare loop, `bench/BareLoopBench.cpp`: the textbook frame by a
hand-written GL 3.3 loop (one program, the same {grouped(e['triangles'] or 0)}-triangle sphere, one RGBA8
framebuffer, glFinish, glReadPixels, plain libpng), measured in the same run as the figure it divides.

## The frame, stage by stage

{frame_method}

{frame_table}

The bare loop's first frame on a fresh context, with an empty shader cache (compile, link, llvmpipe's
JIT, draw): {ms(e['first_frame'], 0)} (EGL), {ms(o['first_frame'], 0)} (OSMesa). Its steady rate, frames/s:
{e['bare_rate_1']:.1f} with 1 thread and {e['bare_rate_2']:.1f} with 2 (EGL); {o['bare_rate_1']:.1f} and
{o['bare_rate_2']:.1f} (OSMesa).

## Under HTTP load

{http_method}

{http_table}
{memory_line}

The server's own render time (`Server-Timing: render`) under 2 connections, median: {ms(under_load, 1)};
isolated (requests 2–12 of a fresh server, one at a time): {min(isolated):.1f}–{max(isolated):.1f} ms.
The 12th:

{server_timing.split(chr(10) + chr(10))[0]}

## The command line

{cli_method}

{cli_table}

## Specialised programs

{special_method}

{special_table}
### The cost of a light

{light_method}

{light_table}
## Start-up, and a program not warmed

{startup_method}

{startup_table}
## Render workers × llvmpipe threads

{worker_method}

{worker_table}
## PNG settings

{png_method}

{png_table}
## The textbook sphere by method and tessellation

The Pareto front of `bench/accuracy_charts.sh` (`phongd bench`, EGL; its chart and every
run are in [accuracy.md](accuracy.md)), fastest first:

{accuracy_table}

The reference ray caster itself:

{reference_times}

## Area-light samples

`bench/area_light_samples.sh egl` (render time: median of {draws} draws + readbacks).

{area_table}

## The mesh path against the primitive path

<!-- figures:mesh-path-speed:begin -->
{mesh_path}<!-- figures:mesh-path-speed:end -->

Where the time goes (`perf record` of the server while each form is sent, and the server CPU
column): the primitive's CPU is mostly llvmpipe's rasteriser threads, then the render
worker's draw calls and the PNG encoding. A mesh uploaded once (`PUT /v1/meshes`) costs about
the same: its request is a 403-byte scene, its GL buffers are the mesh cache's, and the planner
takes its facts (normal turn, longest edge, area, and the pixels it covered in this view) from
the mesh-facts cache instead of walking its triangles. A `.glb` sent with each scene adds
cpp-httplib's reading of the multipart body, two SHA-256 passes (the file's bytes for the
scene's digest, the mesh's arrays for its content digest), copies of the file, and tinygltf's
reading of it (below). An inline mesh adds the reading of its decimal numbers, the most of
any form. The wall-time ratios move with the machine's load far more than the CPU ratios:
on a busy machine a request's wall time is mostly a wait for a core.

The same mesh read alone, and a frame of a larger one planned, in thread CPU time: the JSON by
nlohmann's reader alone, and with its long number arrays read ahead; the whole `parseScene`
(its depth check, the arrays' conversion and the mesh's digest besides); `loadGltf` of the
same mesh as a `.glb`; `planFrame` with the mesh not seen before (its facts measured) and seen
before (its facts kept).

{mesh_parse}"""
for name, text in blocks.items():
    if quick and name != "figures":  # that one says so in its text already
        text = "<!-- bench/figures.sh --quick: a smoke run, not figures to publish -->\n" + text
    open(f"{raw}/blocks/{name}.md", "w").write(text.rstrip("\n") + "\n")
open(f"{raw}/speed.md", "w").write(speed)
PY

# Replaces what lies between the lines <!-- figures:begin --> and
# <!-- figures:end --> of FILE (NAME empty), or <!-- figures:NAME:begin --> and
# <!-- figures:NAME:end -->, with the contents of CONTENT; the marker lines
# stay. Leaves FILE as it was and returns 1 when the markers are missing,
# repeated or out of order.
replaceBetweenMarkers() {
  python3 - "$1" "$2" "$3" <<'PY'
import sys
path, name, content = sys.argv[1:]
tag = "figures" + (":" + name if name else "")
begin, end = f"<!-- {tag}:begin -->", f"<!-- {tag}:end -->"
text = open(path).read()
if text.count(begin) != 1 or text.count(end) != 1 or text.index(begin) > text.index(end):
    sys.exit(1)
head, rest = text.split(begin)
_, tail = rest.split(end)
body = open(content).read().strip("\n")
open(path, "w").write(f"{head}{begin}\n{body}\n{end}{tail}")
PY
}

# docs/containers.md: three replicas behind nginx, one killed, against one
# alone (docker/test/compose_failover.sh), its output as it prints it.
# A failure there leaves its block as it was and says so; the figures above
# are written all the same.
if command -v podman-compose > /dev/null; then
  log "docker/test/compose_failover.sh $seconds"
  mkdir -p "$raw/blocks"
  if docker/test/compose_failover.sh "$seconds" > "$raw/failover.txt" 2>&1; then
    { echo '```'; grep -v 'level=error' "$raw/failover.txt"; echo '```'; } > "$raw/blocks/containers-failover.md"
  else
    log "docker/test/compose_failover.sh FAILED; docs/containers.md's failover block not rewritten:"
    tail -n 20 "$raw/failover.txt" >&2
  fi
  log "docker/test/image_sizes.sh"
  docker/test/image_sizes.sh 2> /dev/null > "$raw/blocks/containers-images.md" \
    || { log "docker/test/image_sizes.sh FAILED"; rm -f "$raw/blocks/containers-images.md"; }
fi

# docs/stability.md: the numerical fixes against the build before them, where
# PHONGD_BASELINE names a phongd built at that commit (docs/stability.md says which).
if [ -n "${PHONGD_BASELINE:-}" ]; then
  log "bench/numeric_errors.sh, bench/depth_cost.sh against $PHONGD_BASELINE"
  mkdir -p "$raw/blocks"
  { bench/numeric_errors.sh "$PHONGD_BASELINE"; echo; echo "Measured at commit $commit."; } > "$raw/blocks/numeric-before-after.md"
  { echo '```'; PHONGD_BENCH_QUICK=$quick bench/depth_cost.sh "$PHONGD_BASELINE"; echo '```';
    echo; echo "Measured at commit $commit by \`bench/depth_cost.sh\`."; } > "$raw/blocks/numeric-cost.md"
fi

if [ "$write" -eq 0 ]; then
  cat "$raw/speed.md"
else
  cp "$raw/speed.md" docs/speed.md
  log "wrote docs/speed.md"
  while read -r file name; do
    if replaceBetweenMarkers "$file" "$name" "$raw/blocks/${name:-figures}.md"; then
      log "rewrote $file: ${name:-figures}"
    else
      log "no <!-- figures${name:+:$name}:begin/end --> in $file: skipped (docs/speed.md has its figures)"
    fi
  done <<'BLOCKS'
README.md
README.md server-timing
README.md workers
docs/accuracy.md reference-times
docs/lights.md area-light-samples
docs/scene-format.md png-settings
docs/scene-format.md mesh-file-speed
docs/error-budget.md budget-calibration
docs/error-budget.md budget-cost
docs/containers.md containers-failover
docs/containers.md containers-images
docs/stability.md numeric-before-after
docs/stability.md numeric-cost
BLOCKS
fi
log "measured commit $commit ($treeState)"
if [ "$quick" -eq 1 ] && [ "$write" -eq 1 ]; then
  log "a --quick run: commit none of what it wrote (git checkout -- README.md docs; rm docs/speed.md)"
fi
