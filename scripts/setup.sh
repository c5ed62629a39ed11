#!/usr/bin/env bash
# Installs everything phongd needs on Debian bookworm, fetches a current
# cpp-httplib and builds phongd into build/. Safe to run again: each step
# skips what is already done.
set -euo pipefail
cd "$(dirname "$0")/.."

SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"

packages=(
  build-essential cmake pkg-config dpkg-dev curl wrk
  libegl-dev libgl-dev libosmesa6-dev libgl1-mesa-dri libegl-mesa0
  libglm-dev libopenimageio-dev openimageio-tools nlohmann-json3-dev
  libgtest-dev libgmock-dev libbenchmark-dev libcli11-dev libspdlog-dev
  libdeflate-dev
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

# cpp-httplib: bookworm's 0.11.4 has known CVEs, so the header comes from the
# source package of Debian's unstable suite. The deb-src line reuses the mirror
# this machine's own apt configuration already names.
httplib_dir=.deps/cpp-httplib
need_httplib=1
[ -f "$httplib_dir/httplib.h" ] && need_httplib=0

if [ "${#missing[@]}" -gt 0 ] || [ "$need_httplib" -eq 1 ]; then
  if [ "$need_httplib" -eq 1 ]; then
    src_list=/etc/apt/sources.list.d/phongd-unstable-src.sources
    if [ ! -f "$src_list" ]; then
      # The mirror of the stanza (or line) that serves this release's main suite.
      codename=$(. /etc/os-release && echo "${VERSION_CODENAME:-}")
      mirror=$(awk -v codename="$codename" '
          /^[[:space:]]*$/ { if (uris != "" && match_suite) { print uris; exit } uris = ""; match_suite = 0; next }
          /^URIs:/ { uris = $2 }
          /^Suites:/ { for (i = 2; i <= NF; i++) if ($i == codename) match_suite = 1 }
          END { if (uris != "" && match_suite) print uris }' /etc/apt/sources.list.d/*.sources 2>/dev/null | head -n 1)
      if [ -z "$mirror" ] && [ -f /etc/apt/sources.list ]; then
        mirror=$(awk -v codename="$codename" '$1 == "deb" { for (i = 2; i < NF; i++) if ($i ~ /^[a-z]+:\/\// && $(i + 1) == codename) { print $i; exit } }' /etc/apt/sources.list)
      fi
      [ -n "$mirror" ] || { echo "setup: no Debian mirror found in apt's configuration" >&2; exit 1; }
      printf 'Types: deb-src\nURIs: %s\nSuites: unstable\nComponents: main\nSigned-By: /usr/share/keyrings/debian-archive-keyring.gpg\n' \
        "$mirror" | $SUDO tee "$src_list" > /dev/null
    fi
  fi
  $SUDO apt-get update -qq
  if [ "${#missing[@]}" -gt 0 ]; then
    DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq "${missing[@]}"
  fi
fi

if [ "$need_httplib" -eq 1 ]; then
  tmp=$(mktemp -d)
  (cd "$tmp" && apt-get source -qq cpp-httplib > /dev/null)
  header=$(find "$tmp" -maxdepth 2 -name httplib.h | head -n 1)
  [ -n "$header" ] || { echo "setup: cpp-httplib source has no httplib.h" >&2; exit 1; }
  mkdir -p "$httplib_dir"
  cp "$header" "$httplib_dir/httplib.h"
  cp "$(dirname "$header")/LICENSE" "$httplib_dir/LICENSE" 2>/dev/null || true
  rm -rf "$tmp"
fi

cmake -S . -B build -DCMAKE_BUILD_TYPE=Release > /dev/null
cmake --build build -j2
