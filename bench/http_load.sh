#!/usr/bin/env bash
# Load on loopback against POST /v1/render of the textbook sphere, beside the
# bare worker loop measured in the same run, and the server's resident memory
# before and after many requests. Bounded in time and count; loopback only.
#   bench/http_load.sh [seconds per wrk run, default 10] [requests for the memory check, default 10000]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-10}
requests=${2:-10000}
port=18080
scene=docs/textbook-sphere.json
lua=$(mktemp --suffix=.lua)
trap 'rm -f "$lua"; [ -n "${server:-}" ] && kill "$server" 2>/dev/null; true' EXIT

echo "== bare loop: render + encode, no HTTP (median of 5)"
build/bench/phongd_worker_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only 2>/dev/null \
  | grep median

build/phongd serve --port "$port" 2>/tmp/phongd-load.log &
server=$!
for _ in $(seq 100); do curl -sf "http://127.0.0.1:$port/v1/ready" >/dev/null && break; sleep 0.1; done

body=$(python3 -c 'import json,sys; print(json.dumps(open(sys.argv[1]).read()))' "$scene")
cat > "$lua" <<LUA
wrk.method = "POST"
wrk.headers["Content-Type"] = "application/json"
wrk.body = $body
LUA

echo "== wrk, POST /v1/render, ${seconds}s each"
for connections in 1 2 8; do
  echo "-- $connections connection(s)"
  wrk -t "$(( connections < 2 ? 1 : 2 ))" -c "$connections" -d "${seconds}s" --latency -s "$lua" \
      "http://127.0.0.1:$port/v1/render" | grep -E 'Requests/sec|50%|99%|Non-2xx'
done

rss() { awk '/VmRSS/ {print $2}' "/proc/$server/status"; }
echo "== resident memory (KiB) around about $requests requests"
before=$(rss)
# wrk runs for a time, not a count: long enough for the count at ~140 requests/s.
wrk -t 2 -c 2 -d "$(( requests / 140 + 1 ))s" -s "$lua" "http://127.0.0.1:$port/v1/render" | grep -E 'requests in'
after=$(rss)
echo "before $before KiB, after $after KiB"
