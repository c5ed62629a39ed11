#!/usr/bin/env bash
# Installs everything phongd needs on Debian bookworm, fetches a current
# cpp-httplib and builds phongd into build/. Safe to run again: each step
# skips what is already done.
#
# --service-only: only what building the phongd binary needs (no test, bench
# or fuzz tools, no contract packages), and only that binary, Release, with the
# tests and benchmarks off: for serving alone (README.md), and the container
# image's build stage (docker/Dockerfile).
# --packages-only: stop after the Debian packages (the image's cached layer).
set -euo pipefail
cd "$(dirname "$0")/.."

service_only=0
packages_only=0
for argument in "$@"; do
  case "$argument" in
    --service-only) service_only=1 ;;
    --packages-only) packages_only=1 ;;
    *) echo "setup: unknown argument $argument (--service-only, --packages-only)" >&2; exit 2 ;;
  esac
done

SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"

# What building the phongd binary needs (xz-utils: cpp-httplib's tarball, below).
packages=(
  build-essential cmake pkg-config curl xz-utils
  libegl-dev libgl-dev libosmesa6-dev libgl1-mesa-dri libegl-mesa0
  libglm-dev libopenimageio-dev nlohmann-json3-dev libcli11-dev libspdlog-dev
  libdeflate-dev libssl-dev  # PNG deflate; SHA-256 for the ETag
  libtinygltf-dev libtinyobjloader-dev  # mesh objects from glTF and OBJ files (api/)
  prometheus-cpp-dev  # GET /metrics
)
# What the tests, benchmarks and tools need besides.
[ "$service_only" -eq 1 ] || packages+=(
  wrk openimageio-tools
  libgtest-dev libgmock-dev libbenchmark-dev
  clang libclang-rt-14-dev  # the libFuzzer target (ctest's SceneParserLibFuzzer)
  gnuplot-nox  # phongd bench --chart (docs/accuracy.md)
  podman runc debootstrap  # the container image's test (docker/test/container_image.sh)
  podman-compose aardvark-dns  # docker/compose.yaml (aardvark-dns: replicas found by name)
  slirp4netns uidmap  # podman run by a user who is not root
  git  # the commit the container test and bench/figures.sh build and report
  chromium fonts-liberation  # the playground's browser test (tests/browser), headless, with its fonts
  assimp-testmodels  # the asset corpus test (AssetCorpusGLTest): its glTF 2.0 and OBJ models
)
# Each of these came only as a recommend before the set-up took none (apt-get
# -s in a bare bookworm: 272 packages, none of the rest used by a test, a
# bench script or the build).

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
# The playground's bundle (web/) is built with node, and the contract test
# (tests/contract) runs on it: Debian's nodejs and npm, only where no node or
# npm is on PATH already (a newer one is kept).
command -v node > /dev/null || missing+=(nodejs)
command -v npm > /dev/null || missing+=(npm)

# cpp-httplib: bookworm's 0.11.4 has known CVEs, so the header comes from
# Debian's source tarball of a current release, pinned by its SHA-256 (and the
# SHA-256 of the httplib.h it holds; CMakeLists.txt refuses anything before
# 0.41). Where it comes from, in order:
#   1. .deps/cpp-httplib/httplib.h, already there (an earlier run; or a
#      reviewed header you put there yourself): used as it is;
#   2. the tarball cached in .deps/ by an earlier run (the container build's
#      context carries it), verified;
#   3. Debian's pool on this machine's own mirror (the one its apt sources
#      name), where it stays while any suite (unstable, testing,
#      trixie-backports) holds this version; then, where PHONGD_DEBIAN_ARCHIVE
#      names one, that archive's file by its SHA-1 (Debian's snapshot archive
#      keeps every file Debian ever had: PHONGD_DEBIAN_ARCHIVE=<its URL>/file).
# Whichever it is, the bytes must have the pinned SHA-256, so a new upload to
# Debian never changes a build; where none has the file any more, the set-up
# stops and says which file to put in .deps/.
httplib_tarball=cpp-httplib_0.41.0+ds.orig.tar.xz
httplib_tarball_sha256=7acb492bffdd95165677d22145c2c4890e6432c5ef53d0f781defe8dec48f567
httplib_tarball_sha1=8141d1f941015425d6499b93f2291401802fa7c3
httplib_sha256=e9112546cbae828180f72c2ae6da4bfd8d15ae38138bd99b898e5e30128acc28
httplib_dir=.deps/cpp-httplib
httplib_cache=.deps/$httplib_tarball
need_httplib=1
[ -f "$httplib_dir/httplib.h" ] && need_httplib=0

# An earlier version of this script left a permanent deb-src entry for unstable.
old_list=/etc/apt/sources.list.d/phongd-unstable-src.sources
if [ -f "$old_list" ]; then
  echo "setup: removing $old_list, left by an earlier setup.sh"
  $SUDO rm -f "$old_list"
  old_list_removed=1
fi

if [ "${#missing[@]}" -gt 0 ] || [ -n "${old_list_removed:-}" ]; then
  $SUDO apt-get update -qq
fi
if [ "${#missing[@]}" -gt 0 ]; then
  # No recommended packages: what phongd, its tests and tools use is named
  # above (aardvark-dns, say, is only a recommend of podman's network stack),
  # and recommends would bring a desktop's worth (avahi, Qt, ImageMagick ...)
  # and upgrade packages the machine already has.
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
[ "$packages_only" -eq 0 ] || exit 0

if [ "$need_httplib" -eq 1 ]; then
  verified() { [ -f "$1" ] && [ "$(sha256sum "$1" | cut -d' ' -f1)" = "$httplib_tarball_sha256" ]; }
  if [ -f "$httplib_cache" ] && ! verified "$httplib_cache"; then
    echo "setup: $httplib_cache does not have the pinned SHA-256; fetching it again" >&2
    rm -f "$httplib_cache"
  fi
  if [ ! -f "$httplib_cache" ]; then
    mkdir -p .deps
    # The machine's own mirror, as its apt sources name it.
    urls=()
    if mirror=$(scripts/debian_mirror.sh 2> /dev/null); then
      urls+=("${mirror%/}/pool/main/c/cpp-httplib/$httplib_tarball")
    fi
    [ -z "${PHONGD_DEBIAN_ARCHIVE:-}" ] || urls+=("${PHONGD_DEBIAN_ARCHIVE%/}/$httplib_tarball_sha1")
    for url in "${urls[@]}"; do
      echo "setup: fetching $url"
      if curl -fsSL --retry 2 -o "$httplib_cache.partial" "$url" && verified "$httplib_cache.partial"; then
        mv "$httplib_cache.partial" "$httplib_cache"
        break
      fi
      rm -f "$httplib_cache.partial"
    done
    if [ ! -f "$httplib_cache" ]; then
      cat >&2 <<MESSAGE
setup: cpp-httplib's source $httplib_tarball (SHA-256 $httplib_tarball_sha256)
could not be fetched from ${urls[*]:-anywhere: apt names no mirror and PHONGD_DEBIAN_ARCHIVE is unset}.
Put that file, from any Debian mirror or Debian's snapshot archive, at $httplib_cache,
or a reviewed httplib.h (0.41 or newer) in $httplib_dir/, and run this again.
MESSAGE
      exit 1
    fi
  fi
  tmp=$(mktemp -d)
  trap 'rm -rf "$tmp"' EXIT
  tar -xJf "$httplib_cache" -C "$tmp" --wildcards '*/httplib.h' '*/LICENSE'
  header=$(find "$tmp" -maxdepth 2 -name httplib.h | head -n 1)
  [ -n "$header" ] || { echo "setup: $httplib_cache has no httplib.h" >&2; exit 1; }
  actual=$(sha256sum "$header" | cut -d' ' -f1)
  if [ "$actual" != "$httplib_sha256" ]; then
    echo "setup: the httplib.h of $httplib_cache has SHA-256 $actual, not the pinned $httplib_sha256; refusing it" >&2
    exit 1
  fi
  mkdir -p "$httplib_dir"
  cp "$header" "$(dirname "$header")/LICENSE" "$httplib_dir/"
  echo "setup: cpp-httplib's httplib.h from $httplib_cache"
fi

# npm packages, as each package-lock.json pins them: the playground's (web/:
# its bundler and charting library, which every build of phongd needs, and
# playwright-core for its browser test) and, but for --service-only, the
# contract test's. Each is skipped while its node_modules holds what its lock
# file installed.
npm_dirs=(web)
[ "$service_only" -eq 1 ] || npm_dirs+=(tests/contract)
for npm_dir in "${npm_dirs[@]}"; do
  lock_sha256=$(sha256sum "$npm_dir/package-lock.json" | cut -d' ' -f1)
  if [ "$(cat "$npm_dir/node_modules/.lock-sha256" 2>/dev/null)" != "$lock_sha256" ]; then
    npm ci --prefix "$npm_dir" --no-audit --no-fund --loglevel=error
    echo "$lock_sha256" > "$npm_dir/node_modules/.lock-sha256"
  fi
done

if [ "$service_only" -eq 1 ]; then
  cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DPHONGD_BUILD_TESTS=OFF -DPHONGD_BUILD_BENCH=OFF > /dev/null
  cmake --build build -j"$(nproc)" --target phongd
  exit 0
fi

# Tests and benchmarks on again where a --service-only run turned them off.
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DPHONGD_BUILD_TESTS=ON -DPHONGD_BUILD_BENCH=ON > /dev/null
cmake --build build -j2
