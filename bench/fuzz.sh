#!/usr/bin/env bash
# The libFuzzer targets' long runs: what ctest's SceneParserLibFuzzer and
# MeshFileLibFuzzer run for a few seconds each (to keep the suite short), here
# for SECONDS each (default 600), from the same seeds, one after the other,
# failing on the first finding. The texture-decoding target is left out while
# its known finding stands (fuzz/CMakeLists.txt); add --texture to run it too.
#   bench/fuzz.sh [SECONDS] [--texture]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=600 texture=0
for argument in "$@"; do
  case "$argument" in
    --texture) texture=1 ;;
    *[!0-9]*|"") echo "fuzz.sh: unknown argument $argument (SECONDS, --texture)" >&2; exit 2 ;;
    *) seconds=$argument ;;
  esac
done
fuzz/run_fuzzer.sh build/fuzz/phongd_scene_fuzzer "$seconds" "$PWD/tests/golden" "$PWD/docs/scenes" "$PWD/docs" \
  "$PWD/fuzz/corpus"
fuzz/run_fuzzer.sh --mesh build/fuzz/phongd_mesh_file_fuzzer "$seconds" "$PWD/fuzz/corpus"
if [ "$texture" -eq 1 ]; then
  fuzz/run_fuzzer.sh build/fuzz/phongd_texture_fuzzer "$seconds" "$PWD/fuzz/corpus/textures"
fi
