#!/usr/bin/env bash
# docker/compose.yaml measured (docs/containers.md, "Measured"): three phongd
# replicas behind nginx, brought up by podman-compose; wrk through nginx
# while one replica is killed (SIGKILL) halfway, its answers counted by
# status; the playground page driven in Chromium through nginx; /metrics of
# every replica scraped before and after a load without a kill, against wrk's count; and the throughput of one replica alone. The
# image cache is off (PHONGD_CACHE_BYTES=0) so that every request renders.
# Traffic goes to loopback only: nginx's port is published on 127.0.0.1.
#
#   docker/test/compose_failover.sh [SECONDS]    (each wrk run; default 20)
set -euo pipefail
cd "$(dirname "$0")/../.."
seconds=${1:-20}
export CONTAINERS_CONF="$PWD/docker/containers.conf"
export PHONGD_CACHE_BYTES=0
export PHONGD_PUBLISHED_PORT=${PHONGD_PUBLISHED_PORT:-18080}
compose=(podman-compose -f docker/compose.yaml -p phongd)
url="http://127.0.0.1:$PHONGD_PUBLISHED_PORT"
single=phongd-single-$$
cleanup() {
  "${compose[@]}" down -t 15 > /dev/null 2>&1 || true
  podman rm -f "$single" > /dev/null 2>&1 || true
}
trap cleanup EXIT

docker/test/base_image.sh
# Built every time: the layers are cached, so an unchanged tree costs seconds,
# and a changed one is never measured through a stale image.
docker/test/podman_build.sh -f docker/Dockerfile -t localhost/phongd:latest . > /dev/null
docker/test/podman_build.sh -f docker/nginx/Dockerfile -t localhost/phongd-nginx:latest . > /dev/null
"${compose[@]}" up -d --no-build > /dev/null 2>&1

wait_ready() {  # url
  for _ in $(seq 1 240); do
    [ "$(curl -s -o /dev/null -w '%{http_code}' "$1/v1/ready" || true)" = 200 ] && return 0
    sleep 0.5
  done
  echo "compose_failover: $1 never became ready" >&2
  return 1
}
wait_ready "$url"
replicas=(phongd-1 phongd-2 phongd-3)
container() { podman ps --format '{{.Names}}' | grep -E "^phongd[_-]$1[_-]1$" | head -n 1; }
for r in "${replicas[@]}"; do
  c=$(container "$r"); [ -n "$c" ] || { echo "no container for $r" >&2; exit 1; }
  until podman exec "$c" curl -fsS -o /dev/null http://127.0.0.1:8080/v1/ready; do sleep 0.5; done
done
echo "compose_failover: ${replicas[*]} ready behind nginx at $url"

echo "== 0. the playground page through nginx (tests/browser/playground.js --base-url)"
if node tests/browser/playground.js --base-url "$url/" --screenshots "${PHONGD_SCREENSHOTS:-/tmp/phongd-compose-playground}" \
     > /tmp/phongd-compose-playground.txt 2>&1; then
  echo "through nginx: $(tail -n 1 /tmp/phongd-compose-playground.txt)"
else
  echo "playground: FAILED through nginx:" >&2
  tail -n 20 /tmp/phongd-compose-playground.txt >&2
  exit 1
fi
# Every replica's count of rendered answers, summed.
rendered() {
  local sum=0 c v
  for r in "$@"; do
    c=$(container "$r")
    v=$(podman exec "$c" curl -fsS http://127.0.0.1:8080/metrics |
        awk '/^phongd_http_requests_total\{method="POST",route="\/v1\/render",status="200"\}/ { print $2 }')
    sum=$(( sum + ${v:-0} ))
  done
  echo "$sum"
}
run_wrk() {  # url seconds
  wrk -t2 -c8 -d"$2"s --timeout 20s -s docker/test/count_statuses.lua "$1/v1/render"
}

echo "== 1. /metrics against wrk: ${seconds} s through nginx, no failure"
before=$(rendered "${replicas[@]}")
run_wrk "$url" "$seconds" | tee /tmp/phongd-wrk-metrics.txt | grep -E 'Requests/sec|statuses|errors|latency'
sleep 1  # the answers in flight when wrk stopped are counted by phongd, not by wrk
after=$(rendered "${replicas[@]}")
wrk_ok=$(awk -F'[ =]' '/^statuses:/ { print $3 }' /tmp/phongd-wrk-metrics.txt)
echo "metrics: the replicas counted $(( after - before )) renders answered 200; wrk counted $wrk_ok (at most 8 more: wrk's connections in flight at its end)"

echo "== 2. one replica killed halfway: ${seconds} s through nginx"
victim=$(container phongd-2)
run_wrk "$url" "$seconds" > /tmp/phongd-wrk-kill.txt &
wrk_pid=$!
sleep $(( seconds / 2 ))
podman kill --signal KILL "$victim" > /dev/null
echo "killed $victim (SIGKILL) at $(( seconds / 2 )) s"
wait "$wrk_pid"
grep -E 'Requests/sec|statuses|errors|latency' /tmp/phongd-wrk-kill.txt
nginx_log=$(podman logs "$(container nginx)" 2>&1)
# A request nginx sent to more than one replica has a list in upstream=.
echo "nginx: $(grep -c 'upstream=[^ ]*, ' <<< "$nginx_log" || true) requests retried on another replica; what failed:"
grep -oE 'connect\(\) failed \([0-9]+: [^)]*\)|upstream prematurely closed connection|upstream timed out|no live upstreams' <<< "$nginx_log" |
  sort | uniq -c || true
echo "the killed replica now: $(podman inspect --format '{{.State.Status}} (restarts: {{.RestartCount}})' "$victim")"
"${compose[@]}" down -t 15 > /dev/null 2>&1

echo "== 3. one replica alone, published on loopback: ${seconds} s"
podman run -d --name "$single" -p 127.0.0.1::8080 -e PHONGD_CACHE_BYTES=0 localhost/phongd:latest > /dev/null
single_url="http://127.0.0.1:$(podman port "$single" 8080 | head -n 1 | sed 's/.*://')"
wait_ready "$single_url"
run_wrk "$single_url" "$seconds" | grep -E 'Requests/sec|statuses|errors|latency'
