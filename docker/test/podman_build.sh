#!/usr/bin/env bash
# podman build as the tests run it on a machine without a Docker engine:
# runc, no image pulled (docker/test/base_image.sh made the base), the host's
# network, Docker's format (the OCI format has no HEALTHCHECK). Where the host
# gives node or npm a CA bundle of its own (NODE_EXTRA_CA_CERTS, npm's cafile:
# a proxy that re-signs TLS), the build sees it too, or npm cannot reach its
# registry from inside.
#   docker/test/podman_build.sh [podman build options] CONTEXT
set -euo pipefail
options=(--pull=never --network host --format docker --quiet)
ca=${NODE_EXTRA_CA_CERTS:-}
[ -n "$ca" ] || ca=$(npm config get cafile 2> /dev/null || true)
if [ -n "$ca" ] && [ -f "$ca" ]; then
  options+=(-v "$(realpath "$ca"):/run/phongd-build/extra-ca.crt:ro"
            --build-arg NODE_EXTRA_CA_CERTS=/run/phongd-build/extra-ca.crt)
fi
exec podman --runtime runc build "${options[@]}" "$@"
