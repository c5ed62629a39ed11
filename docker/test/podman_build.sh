#!/usr/bin/env bash
# podman build as the tests run it on a machine without a Docker engine:
# runc, no image pulled (docker/test/base_image.sh made the base), the host's
# network, Docker's format (the OCI format has no HEALTHCHECK), and the
# commit the tree is at (PHONGD_COMMIT, where the caller sets none). Where the host gives node or npm a CA
# bundle of its own (NODE_EXTRA_CA_CERTS, npm's cafile: a proxy that re-signs
# TLS), the build gets it as the secret proxy-ca (docker/Dockerfile), or npm
# cannot reach its registry from inside.
#   docker/test/podman_build.sh [podman build options] CONTEXT
set -euo pipefail
options=(--pull=never --network host --format docker --quiet)
commit=${PHONGD_COMMIT:-$(git -C "$(dirname "$0")" rev-parse --short=12 HEAD 2> /dev/null || true)}
[ -z "$commit" ] || options+=(--build-arg "PHONGD_COMMIT=$commit")
ca=${NODE_EXTRA_CA_CERTS:-}
[ -n "$ca" ] || ca=$(npm config get cafile 2> /dev/null || true)
if [ -n "$ca" ] && [ -f "$ca" ]; then
  options+=(--secret "id=proxy-ca,src=$(realpath "$ca")")
fi
exec podman --runtime runc build "${options[@]}" "$@"
