#!/usr/bin/env bash
# Runs the libFuzzer target for a bounded time over a fresh copy of the seed
# corpus (the golden scenes, the documented ones, and fuzz/corpus: mesh files
# and scenes that carry them), and fails on any
# finding. Exits 77 (ctest: skipped) when the target could not be built.
#   fuzz/run_fuzzer.sh [--mesh | --texture] FUZZER SECONDS SEED_DIR...
# --mesh: the mesh-file target, at request sizes: inputs up to 4 MiB, each
# allowed 30 s of wall time (the costliest input the limits admit takes a few
# seconds with the sanitizers on a loaded machine; work quadratic in a file's
# counts, such as one face of 400,000 corners, takes most of an hour).
# --texture: the texture-decoding target, where no single allocation may pass
# 64 MB: the target decodes at most 2^20 pixels (at most 8 MB a buffer), so a
# larger one is memory the pixel limit did not bound, found at once instead of
# only when it happens to pass the 2048 MB of the whole process.
set -euo pipefail
max_len=65536 timeout=10 malloc_limit=2048
if [ "${1:-}" = "--mesh" ]; then
  max_len=4194304 timeout=30
  shift
elif [ "${1:-}" = "--texture" ]; then
  malloc_limit=64
  shift
fi
fuzzer=$1 seconds=$2
shift 2
here=$(cd "$(dirname "$0")" && pwd)
if [ -x "$fuzzer" ]; then fuzzer=$(realpath "$fuzzer"); fi  # it runs from a scratch folder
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
if [ "$max_len" -gt 65536 ]; then
  # A seed at the sizes the target is for (about 0.5 MB): one face of 2,000
  # corners and 30,000 triangles over its vertices.
  awk 'BEGIN { n = 2000; for (i = 0; i < n; i++) printf "v %f %f 0\n", cos(6.2831853 * i / n), sin(6.2831853 * i / n);
               printf "f"; for (i = 1; i <= n; i++) printf " %d", i; print "";
               for (i = 0; i < 30000; i++) printf "f %d %d %d\n", i % n + 1, (i + 1) % n + 1, (i + 2) % n + 1 }' \
    > "$work/corpus/large.obj"
fi
started_in=$PWD
cd "$work"
# Two jobs would halve each one's time on a two-core machine; one, bounded.
# A unit is reported slow (an artifact, a finding) only at the per-input
# limit: on a loaded machine wall time runs far ahead of the work.
# Not under -e: a finding makes the fuzzer exit non-zero, and the findings
# must still be shown and kept (the scratch folder goes at exit).
set +e
"$fuzzer" -max_total_time="$seconds" -timeout="$timeout" -report_slow_units="$timeout" -rss_limit_mb=2048 -malloc_limit_mb="$malloc_limit" -max_len="$max_len" \
  -dict="$here/scene.dict" -artifact_prefix="$work/artifacts/" -print_final_stats=1 \
  "$work/corpus" 2>&1 | grep -E "^#|INFO: seed|stat::|ERROR|SUMMARY|Done|^    #[0-9]+ .* in " | tail -n 60
status=${PIPESTATUS[0]}
set -e
if ls "$work/artifacts/"* > /dev/null 2>&1; then
  mkdir -p "$started_in/fuzz-findings"
  cp "$work/artifacts/"* "$started_in/fuzz-findings/"
  echo "findings (kept in $started_in/fuzz-findings):"; ls -l "$work/artifacts/"
  for f in "$work/artifacts/"*; do head -c 2000 "$f" | od -c | head -20; done
  exit 1
fi
exit "$status"
