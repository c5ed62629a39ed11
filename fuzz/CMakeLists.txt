# The libFuzzer target of the scene parser, built with clang, ASan and UBSan
# from its own few sources (the parser and the mesh-file loaders, with the
# glTF and OBJ libraries' own code, the planner, the cost estimate and what
# they use),
# whatever compiler builds the rest. Without clang++ and its libFuzzer, the
# target is not built and the ctest test reports itself skipped.
find_program(PHONGD_CLANGXX NAMES clang++ clang++-16 clang++-15 clang++-14)
set(_fuzz_ok FALSE)
if(PHONGD_CLANGXX)
  set(_probe "${CMAKE_CURRENT_BINARY_DIR}/probe.cpp")
  file(WRITE "${_probe}" "#include <cstddef>\n#include <cstdint>\nextern \"C\" int LLVMFuzzerTestOneInput(const std::uint8_t*, std::size_t) { return 0; }\n")
  execute_process(COMMAND "${PHONGD_CLANGXX}" -fsanitize=fuzzer,address,undefined "${_probe}" -o "${CMAKE_CURRENT_BINARY_DIR}/probe"
                  RESULT_VARIABLE _probe_result OUTPUT_QUIET ERROR_QUIET)
  if(_probe_result EQUAL 0)
    set(_fuzz_ok TRUE)
  endif()
endif()

set(PHONGD_FUZZER "${CMAKE_CURRENT_BINARY_DIR}/phongd_scene_fuzzer")
set(PHONGD_MESH_FUZZER "${CMAKE_CURRENT_BINARY_DIR}/phongd_mesh_file_fuzzer")
set(PHONGD_TEXTURE_FUZZER "${CMAKE_CURRENT_BINARY_DIR}/phongd_texture_fuzzer")
if(_fuzz_ok)
  message(STATUS "libFuzzer target: ${PHONGD_CLANGXX}")
  # The targets and their sources: fuzz/clang/CMakeLists.txt, configured
  # with clang at build time and built as a step of this build (BUILD_ALWAYS:
  # its own build decides what is out of date).
  include(ExternalProject)
  ExternalProject_Add(phongd_fuzzers
    SOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/clang"
    BINARY_DIR "${CMAKE_CURRENT_BINARY_DIR}/clang"
    CMAKE_ARGS -DCMAKE_CXX_COMPILER=${PHONGD_CLANGXX}
               -DCMAKE_CXX_COMPILER_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}
               -DPHONGD_SOURCE_DIR=${PROJECT_SOURCE_DIR}
               -DPHONGD_FUZZ_OUTPUT_DIR=${CMAKE_CURRENT_BINARY_DIR}
    INSTALL_COMMAND ""
    BUILD_ALWAYS TRUE
    BUILD_BYPRODUCTS "${PHONGD_FUZZER}" "${PHONGD_MESH_FUZZER}" "${PHONGD_TEXTURE_FUZZER}")
else()
  message(STATUS "libFuzzer target: not built (no clang++ with libFuzzer); its test will be skipped")
endif()

if(PHONGD_BUILD_TESTS)
  # A short run in the suite (it is two of the suite's longest tests, each
  # on a core of its own); the long runs: bench/fuzz.sh.
  set(PHONGD_FUZZ_SECONDS 10 CACHE STRING "Seconds the ctest run of each libFuzzer target lasts")
  add_test(NAME SceneParserLibFuzzer
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.sh "${PHONGD_FUZZER}" ${PHONGD_FUZZ_SECONDS}
                   ${PROJECT_SOURCE_DIR}/tests/golden ${PROJECT_SOURCE_DIR}/docs/scenes ${PROJECT_SOURCE_DIR}/docs
                   ${CMAKE_CURRENT_SOURCE_DIR}/corpus)
  set_tests_properties(SceneParserLibFuzzer PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
  add_test(NAME MeshFileLibFuzzer
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.sh --mesh "${PHONGD_MESH_FUZZER}" ${PHONGD_FUZZ_SECONDS}
                   ${CMAKE_CURRENT_SOURCE_DIR}/corpus)
  set_tests_properties(MeshFileLibFuzzer PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
  # Seeded with fuzz/corpus/textures: small PNG and JPEG files made by oiiotool
  # (--pattern checker 8x8, RGB; --pattern constant 3x2, grey; and
  # rows-per-strip.png, the grey 3x2 with --sattrib tiff:RowsPerStrip 1000000000:
  # a text chunk that once made OpenImageIO's read_image ask for 3 GB, see
  # TextureDecodingTest.ATextChunkDoesNotSizeTheDecodersBuffers). --texture
  # fails on any one allocation over 64 MB (run_fuzzer.sh says why).
  add_test(NAME TextureDecodingLibFuzzer
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.sh --texture "${PHONGD_TEXTURE_FUZZER}" ${PHONGD_FUZZ_SECONDS}
                   ${CMAKE_CURRENT_SOURCE_DIR}/corpus/textures)
  set_tests_properties(TextureDecodingLibFuzzer PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
endif()
