#!/usr/bin/env bash
# docs/containers.md's image sizes: the base, both stages of docker/Dockerfile
# and docker/nginx/ as podman stores them, and the runtime image's largest
# Debian packages. Builds what is missing (cached layers otherwise), so the
# sizes are those of this tree. Prints a Markdown block.
#   docker/test/image_sizes.sh
set -euo pipefail
cd "$(dirname "$0")/../.."
export CONTAINERS_CONF="${CONTAINERS_CONF:-$PWD/docker/containers.conf}"
podman=(podman --runtime runc)
docker/test/base_image.sh > /dev/null
docker/test/podman_build.sh --target build -f docker/Dockerfile -t localhost/phongd-build:latest . > /dev/null
docker/test/podman_build.sh -f docker/Dockerfile -t localhost/phongd:latest . > /dev/null
docker/test/podman_build.sh -f docker/nginx/Dockerfile -t localhost/phongd-nginx:latest . > /dev/null
size() { "${podman[@]}" image inspect --format '{{.Size}}' "$1" | awk '{ printf "%.0f MB", $1 / 1e6 }'; }
echo "| image | size |"
echo "| --- | --- |"
echo "| \`debian:bookworm-slim\` (debootstrap's minbase, \`docker/test/base_image.sh\`) | $(size docker.io/library/debian:bookworm-slim) |"
echo "| the build stage (\`--target build\`) | $(size localhost/phongd-build:latest) |"
echo "| **the runtime image** | **$(size localhost/phongd:latest)** |"
echo "| \`docker/nginx/\` | $(size localhost/phongd-nginx:latest) |"
echo
packages=$("${podman[@]}" run --rm --entrypoint dpkg-query localhost/phongd:latest -W -f='${Installed-Size} ${Package}\n')
total=$(awk '{ s += $1 } END { printf "%.0f", s / 1024 }' <<< "$packages")
count=$(grep -c . <<< "$packages")
largest=$(sort -rn <<< "$packages" | head -n 8 | awk '{ printf "%s%s %.0f MiB", (NR > 1 ? ", " : ""), $2, $1 / 1024 }')
echo "The runtime image holds $total MiB of $count Debian packages (dpkg's Installed-Size); the largest: $largest."
