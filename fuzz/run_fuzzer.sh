#!/usr/bin/env bash
# Runs the libFuzzer target for a bounded time over a fresh copy of the seed
# corpus (the golden scenes, the documented ones, and fuzz/corpus: mesh files
# and scenes that carry them), and fails on any
# finding. Exits 77 (ctest: skipped) when the target could not be built.
#   fuzz/run_fuzzer.sh FUZZER SECONDS SEED_DIR...
set -euo pipefail
fuzzer=$1 seconds=$2
shift 2
if [ ! -x "$fuzzer" ]; then
  echo "SKIPPED: no libFuzzer target ($fuzzer): clang++ with libFuzzer was not found at configure time"
  exit 77
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/corpus" "$work/artifacts"
for dir in "$@"; do
  for kind in json glb gltf obj png jpg; do cp "$dir"/*."$kind" "$work/corpus/" 2>/dev/null || true; done
done
cd "$work"
# Two jobs would halve each one's time on a two-core machine; one, bounded.
"$fuzzer" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=65536 \
  -dict="$(dirname "$0")/scene.dict" -artifact_prefix="$work/artifacts/" -print_final_stats=1 \
  "$work/corpus" 2>&1 | grep -E "^#|INFO: seed|stat::|ERROR|SUMMARY|Done" | tail -n 25
status=${PIPESTATUS[0]}
if ls "$work/artifacts/"* > /dev/null 2>&1; then
  echo "findings:"; ls -l "$work/artifacts/"
  for f in "$work/artifacts/"*; do head -c 2000 "$f" | od -c | head -20; done
  exit 1
fi
exit "$status"
