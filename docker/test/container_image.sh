#!/usr/bin/env bash
# The container image, built and run as a user would (ctest's ContainerImageGLTest):
# builds the image with podman, starts it with its port published on loopback,
# waits for /v1/ready, renders the textbook sphere through it and compares its
# pixels with the host binary's, checks that the service does not run as root,
# that it knows the commit it was built from, that its health check and
# /metrics answer, and that SIGTERM ends it with status 0 after the drain.
#
#   docker/test/container_image.sh [--full] [HOST_PHONGD]    (default build/phongd)
#
# By default the image is docker/Dockerfile's runtime stage with HOST_PHONGD
# and its plugin in it (docker/test/prebuilt.Dockerfile): the runtime's
# packages, user, health check and signals are the image's own, and nothing is
# compiled twice, so the suite's run stays short. --full builds the whole
# docker/Dockerfile, its build stage too (what a user's `podman build` does;
# bench/figures.sh's compose run builds it that way as well).
#
# This machine's ways (not the Dockerfile's, which builds as it is elsewhere):
# the base image from debootstrap where no registry is reachable
# (base_image.sh), runc as the runtime, no default ulimits (containers.conf),
# the build on the host's network. Prints the stages' sizes and the build time.
set -euo pipefail
cd "$(dirname "$0")/../.."
full=0
if [ "${1:-}" = --full ]; then full=1; shift; fi
host_phongd=$(realpath "${1:-build/phongd}")
export CONTAINERS_CONF="$PWD/docker/containers.conf"
podman=(podman --runtime runc)
image=localhost/phongd:test
name=phongd-image-test-$$
work=$(mktemp -d /tmp/phongd-image-test.XXXXXX)
cleanup() {
  "${podman[@]}" rm -f "$name" > /dev/null 2>&1 || true
  rm -rf "$work"
}
trap cleanup EXIT
fail() { echo "ContainerImageGLTest: FAIL: $*" >&2; "${podman[@]}" logs "$name" 2>&1 | tail -n 20 >&2 || true; exit 1; }

docker/test/base_image.sh

start=$(date +%s)
if [ "$full" -eq 1 ]; then
  commit=$(git rev-parse --short=12 HEAD)
  docker/test/podman_build.sh -f docker/Dockerfile -t "$image" . > /dev/null
  docker/test/podman_build.sh --target build -f docker/Dockerfile \
    -t localhost/phongd-build:test . > /dev/null  # the build stage, cached: only for its size
else
  # The commit the host's binary says it was built from ("-dirty" and all).
  commit=$("$host_phongd" --version | sed -n 's/.*(commit \([^)]*\)).*/\1/p')
  [ -n "$commit" ] || fail "$host_phongd --version names no commit"
  docker/test/podman_build.sh --target runtime -f docker/Dockerfile -t localhost/phongd-runtime:test . > /dev/null
  mkdir -p "$work/context/out/usr/local/bin" "$work/context/out/usr/local/lib/phongd"
  cp "$host_phongd" "$work/context/out/usr/local/bin/phongd"
  cp "$(dirname "$host_phongd")/libphongd_oiio.so" "$work/context/out/usr/local/lib/phongd/"
  PHONGD_COMMIT=$commit docker/test/podman_build.sh -f docker/test/prebuilt.Dockerfile -t "$image" \
    "$work/context" > /dev/null
fi
echo "ContainerImageGLTest: images built in $(( $(date +%s) - start )) s ($([ "$full" -eq 1 ] && echo full || echo "runtime stage + host binary"))"
"${podman[@]}" image ls --format '{{.Repository}}:{{.Tag}} {{.Size}}' | grep -E 'phongd(-build|-runtime)?:test' | sed 's/^/ContainerImageGLTest: size /'

"${podman[@]}" run -d --name "$name" -p 127.0.0.1::8080 -e PHONGD_DRAIN_MS=5000 "$image" > /dev/null
port=$("${podman[@]}" port "$name" 8080 | head -n 1 | sed 's/.*://')
[ -n "$port" ] || fail "no published port"
url="http://127.0.0.1:$port"
ready=0
for _ in $(seq 1 120); do
  if [ "$(curl -s -o /dev/null -w '%{http_code}' "$url/v1/ready" || true)" = 200 ]; then ready=1; break; fi
  [ "$("${podman[@]}" inspect --format '{{.State.Running}}' "$name")" = true ] || fail "the container stopped"
  sleep 0.5
done
[ "$ready" -eq 1 ] || fail "/v1/ready did not answer 200 within 60 s"

# The same pixels as the host's binary: both images decoded and compared by
# OpenImageIO's idiff, which fails on any difference.
status=$(curl -s -o "$work/container.png" -w '%{http_code}' -X POST -H 'Content-Type: application/json' \
  --data-binary @docs/textbook-sphere.json "$url/v1/render")
[ "$status" = 200 ] || fail "the render answered $status"
"$host_phongd" render docs/textbook-sphere.json -o "$work/host.png" 2> /dev/null
idiff -fail 0 -failpercent 0 -warn 0 "$work/host.png" "$work/container.png" > "$work/idiff.txt" ||
  { cat "$work/idiff.txt" >&2; fail "the container's image differs from the host's"; }
echo "ContainerImageGLTest: the container's textbook sphere has the host binary's pixels"

# Not root, inside (the image's user) and as the host sees the process.
user=$("${podman[@]}" top "$name" user huser | awk 'NR == 2 { print $1, $2 }')
case "$user" in
  "0 "* | *" 0" | root* | *" root") fail "the service runs as root ($user)" ;;
  "") fail "podman top named no process" ;;
esac
echo "ContainerImageGLTest: the service runs as user/host user: $user"
# User and group both phongd, 10001 (the ids docker/k8s/ names), not a system group.
ids=$("${podman[@]}" exec "$name" id)
[ "$ids" = "uid=10001(phongd) gid=10001(phongd) groups=10001(phongd)" ] || fail "the service's ids are $ids"

# The commit baked in (podman_build.sh's PHONGD_COMMIT: the tree's with
# --full, else the host binary's): in the image's label, and in what the
# service says of itself.
label=$("${podman[@]}" image inspect --format '{{index .Labels "org.opencontainers.image.revision"}}' "$image")
[ "$label" = "$commit" ] || fail "the image's revision label is '$label', not $commit"
info_commit=$(curl -fsS "$url/v1/info" | python3 -c 'import json, sys; print(json.load(sys.stdin)["commit"])')
[ "$info_commit" = "$commit" ] || fail "/v1/info says commit '$info_commit', not $commit"
# The scrape read whole first: `curl | grep -q` under pipefail fails when grep
# stops reading at its match before curl has written the rest.
metrics=$(curl -fsS "$url/metrics") || fail "/metrics did not answer"
grep -q "^phongd_build_info{.*commit=\"$commit\"" <<< "$metrics" || fail "phongd_build_info names no commit $commit"
"${podman[@]}" run --rm "$image" --version | grep -qF "(commit $commit)" || fail "phongd --version in the image names no commit $commit"
echo "ContainerImageGLTest: the image says commit $commit (label, /v1/info, phongd_build_info, --version)"

"${podman[@]}" healthcheck run "$name" > /dev/null || fail "the image's HEALTHCHECK failed"
metrics=$(curl -fsS "$url/metrics") || fail "/metrics did not answer"
grep -q '^phongd_http_requests_total{method="POST",route="/v1/render",status="200"} 1$' <<< "$metrics" ||
  fail "/metrics does not count the one render"

"${podman[@]}" kill --signal TERM "$name" > /dev/null
code=$(timeout 30 "${podman[@]}" wait "$name") || fail "no exit within 30 s of SIGTERM"
[ "$code" = 0 ] || fail "exit status $code after SIGTERM"
"${podman[@]}" logs "$name" 2>&1 | grep -q '"msg":"stopped"' || fail "no \"stopped\" in the log"
echo "ContainerImageGLTest: SIGTERM: exit status 0 after the drain"
echo "ContainerImageGLTest: passed"
