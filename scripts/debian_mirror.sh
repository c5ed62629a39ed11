#!/usr/bin/env bash
# Prints the Debian mirror this machine's apt configuration names for its own
# release's main suite (a deb822 stanza in sources.list.d, else a one-line
# entry in sources.list); fails, saying so, where there is none.
set -euo pipefail
codename=$(. /etc/os-release && echo "${VERSION_CODENAME:-}")
mirror=$(awk -v codename="$codename" '
    /^[[:space:]]*$/ { if (uris != "" && match_suite) { print uris; exit } uris = ""; match_suite = 0; next }
    /^URIs:/ { uris = $2 }
    /^Suites:/ { for (i = 2; i <= NF; i++) if ($i == codename) match_suite = 1 }
    END { if (uris != "" && match_suite) print uris }' /etc/apt/sources.list.d/*.sources 2>/dev/null | head -n 1)
if [ -z "$mirror" ] && [ -f /etc/apt/sources.list ]; then
  mirror=$(awk -v codename="$codename" '$1 == "deb" { for (i = 2; i < NF; i++) if ($i ~ /^[a-z]+:\/\// && $(i + 1) == codename) { print $i; exit } }' /etc/apt/sources.list)
fi
[ -n "$mirror" ] || { echo "no Debian mirror found in apt's configuration" >&2; exit 1; }
echo "$mirror"
