#!/usr/bin/env bash
# The libFuzzer targets' long runs: what ctest's SceneParserLibFuzzer and
# MeshFileLibFuzzer and TextureDecodingLibFuzzer run for a few seconds each
# (to keep the suite short), here for SECONDS each (default 600), from the
# same seeds, one after the other, failing on the first finding.
#   bench/fuzz.sh [SECONDS]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=600
for argument in "$@"; do
  case "$argument" in
    *[!0-9]*|"") echo "fuzz.sh: unknown argument $argument (SECONDS)" >&2; exit 2 ;;
    *) seconds=$argument ;;
  esac
done
fuzz/run_fuzzer.sh build/fuzz/phongd_scene_fuzzer "$seconds" "$PWD/tests/golden" "$PWD/docs/scenes" "$PWD/docs" \
  "$PWD/fuzz/corpus"
fuzz/run_fuzzer.sh --mesh build/fuzz/phongd_mesh_file_fuzzer "$seconds" "$PWD/fuzz/corpus"
fuzz/run_fuzzer.sh --texture build/fuzz/phongd_texture_fuzzer "$seconds" "$PWD/fuzz/corpus/textures"
