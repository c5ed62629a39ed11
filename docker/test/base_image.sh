#!/usr/bin/env bash
# Makes docker.io/library/debian:bookworm-slim in podman's local store from
# Debian's own packages, for machines that reach Debian's mirror but no
# container registry: debootstrap's minbase of bookworm, with this machine's
# apt sources, imported as the image the Dockerfiles name. Skipped when the
# image is there already (a registry's pull, or an earlier run).
set -euo pipefail
cd "$(dirname "$0")/../.."
image=docker.io/library/debian:bookworm-slim
podman=(podman --runtime runc)
export CONTAINERS_CONF="${CONTAINERS_CONF:-$PWD/docker/containers.conf}"

if "${podman[@]}" image exists "$image"; then
  echo "base_image: $image is there already"
  exit 0
fi
mirror=$(scripts/debian_mirror.sh)
root=$(mktemp -d /var/tmp/phongd-bookworm.XXXXXX)
trap 'rm -rf "$root"' EXIT
echo "base_image: debootstrap --variant=minbase bookworm from $mirror"
debootstrap --variant=minbase bookworm "$root" "$mirror" > "$root.log" 2>&1 || { cat "$root.log" >&2; exit 1; }
rm -f "$root.log"
# The sources the machine itself uses (bookworm, its updates and security),
# as the official image names them in deb822 form.
rm -f "$root/etc/apt/sources.list"
mkdir -p "$root/etc/apt/sources.list.d"
if ls /etc/apt/sources.list.d/*.sources > /dev/null 2>&1; then
  cat /etc/apt/sources.list.d/*.sources > "$root/etc/apt/sources.list.d/debian.sources"
else
  grep -E '^deb ' /etc/apt/sources.list > "$root/etc/apt/sources.list"
fi
# What the slim image leaves out: package lists and caches.
rm -rf "$root"/var/lib/apt/lists/* "$root"/var/cache/apt/*.bin "$root"/var/cache/apt/archives/*.deb
tar -C "$root" -c . | "${podman[@]}" import --quiet - "$image" > /dev/null
echo "base_image: imported $image"
