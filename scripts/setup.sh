#!/usr/bin/env bash
# Installs everything phongd needs on Debian bookworm, fetches a current
# cpp-httplib and builds phongd into build/. Safe to run again: each step
# skips what is already done.
#
# --service-only: only what building the phongd binary needs (no test, bench
# or fuzz tools, no contract packages), and only that binary, Release, with the
# tests and benchmarks off: the container image's build stage (docker/Dockerfile).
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

# What building the phongd binary needs (dpkg-dev: apt-get source, below).
packages=(
  build-essential cmake pkg-config dpkg-dev curl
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
  chromium  # the playground's browser test (tests/browser), headless
  assimp-testmodels  # the asset corpus test (AssetCorpusGLTest): its glTF 2.0 and OBJ models
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
# The playground's bundle (web/) is built with node, and the contract test
# (tests/contract) runs on it: Debian's nodejs and npm, only where no node or
# npm is on PATH already (a newer one is kept).
command -v node > /dev/null || missing+=(nodejs)
command -v npm > /dev/null || missing+=(npm)

# cpp-httplib: bookworm's 0.11.4 has known CVEs, so the header comes from the
# source package of Debian's unstable suite, pinned: this version, and this
# SHA-256 of its httplib.h (CMakeLists.txt refuses anything before 0.41).
#
# The unstable deb-src index is read into a private apt state in a temporary
# folder (its own sources list, lists and cache; the system's keyring for
# Signed-By), used for the one `apt-get source`, and deleted: nothing is left
# in /etc/apt or /var/lib/apt. The mirror is the one this machine's apt
# configuration already names for its own release.
#
# When unstable moves past the pinned version, Debian's mirrors drop it and
# the fetch fails, saying so: a dependency of the HTTP server does not change
# under a build unnoticed. The remedy is to review the new version and update
# the two pins below (the failure prints the version now there), or, for a
# one-off build, PHONGD_HTTPLIB_ALLOW_NEWER=1 takes what unstable has (still
# verified by apt against Debian's signed index) and prints its SHA-256.
httplib_version=0.41.0+ds-3
httplib_sha256=e9112546cbae828180f72c2ae6da4bfd8d15ae38138bd99b898e5e30128acc28
httplib_dir=.deps/cpp-httplib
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
  # An image's build stage takes no recommended packages: it stays smaller.
  recommends=()
  [ "$service_only" -eq 0 ] || recommends=(--no-install-recommends)
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq "${recommends[@]}" "${missing[@]}"
fi
[ "$packages_only" -eq 0 ] || exit 0

if [ "$need_httplib" -eq 1 ]; then
  # The mirror of the stanza (or line) that serves this release's main suite.
  mirror=$(scripts/debian_mirror.sh)

  tmp=$(mktemp -d)
  trap 'rm -rf "$tmp"' EXIT
  mkdir -p "$tmp/sources.list.d" "$tmp/lists/partial" "$tmp/cache/archives/partial" "$tmp/src"
  printf 'Types: deb-src\nURIs: %s\nSuites: unstable\nComponents: main\nSigned-By: /usr/share/keyrings/debian-archive-keyring.gpg\n' \
    "$mirror" > "$tmp/sources.list.d/unstable-src.sources"
  private_apt=(
    -o Dir::Etc::SourceList=/dev/null
    -o Dir::Etc::SourceParts="$tmp/sources.list.d"
    -o Dir::State::Lists="$tmp/lists"
    -o Dir::Cache="$tmp/cache"
    -o APT::Sandbox::User="$(id -un)"
  )
  apt-get "${private_apt[@]}" update -qq
  wanted="cpp-httplib=$httplib_version"
  if ! (cd "$tmp/src" && apt-get "${private_apt[@]}" source -qq "$wanted" > /dev/null 2>&1); then
    available=$(apt-cache "${private_apt[@]}" showsrc cpp-httplib 2>/dev/null | awk '/^Version:/ { print $2 }' | sort -V | tail -n 1)
    if [ -n "${PHONGD_HTTPLIB_ALLOW_NEWER:-}" ] && [ -n "$available" ]; then
      echo "setup: cpp-httplib $httplib_version is gone from unstable; taking $available (PHONGD_HTTPLIB_ALLOW_NEWER)" >&2
      wanted="cpp-httplib=$available"
      httplib_sha256=""
      (cd "$tmp/src" && apt-get "${private_apt[@]}" source -qq "$wanted" > /dev/null)
    else
      cat >&2 <<MESSAGE
setup: cpp-httplib $httplib_version, the version phongd is pinned to, is no longer
in Debian unstable (it has ${available:-no cpp-httplib}). Review that version, then set
httplib_version and httplib_sha256 in scripts/setup.sh to it and to the SHA-256 of its
httplib.h; or, for this build only, run again with PHONGD_HTTPLIB_ALLOW_NEWER=1; or put
a reviewed httplib.h (0.41 or newer) in $httplib_dir/ yourself.
MESSAGE
      exit 1
    fi
  fi
  header=$(find "$tmp/src" -maxdepth 2 -name httplib.h | head -n 1)
  [ -n "$header" ] || { echo "setup: the cpp-httplib source has no httplib.h" >&2; exit 1; }
  actual=$(sha256sum "$header" | cut -d' ' -f1)
  if [ -z "$httplib_sha256" ]; then
    echo "setup: $wanted: httplib.h has SHA-256 $actual (not pinned)" >&2
  elif [ "$actual" != "$httplib_sha256" ]; then
    echo "setup: $wanted: httplib.h has SHA-256 $actual, not the pinned $httplib_sha256; refusing it" >&2
    exit 1
  fi
  mkdir -p "$httplib_dir"
  cp "$header" "$httplib_dir/httplib.h"
  cp "$(dirname "$header")/LICENSE" "$httplib_dir/LICENSE" 2>/dev/null || true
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

cmake -S . -B build -DCMAKE_BUILD_TYPE=Release > /dev/null
cmake --build build -j2
