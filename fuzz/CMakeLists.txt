# The libFuzzer targets (the scene parser with the planner, the mesh-file
# loaders, the texture decoders), built with clang, ASan and UBSan from the
# sources of the libraries they fuzz, whatever compiler builds the rest.
# Without clang++ and its libFuzzer, the targets are not built and their
# ctest tests report themselves skipped.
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
  # The libraries' sources as their own targets list them (add_library and
  # target_sources in api/, frame/, geometry/, plan/, image/), for the clang
  # build to compile again with its sanitizers: one list per library, kept in
  # one place. Written to a file the clang build includes, rewritten only when
  # a list changes. This file is read after those folders, so the lists are whole.
  function(phongd_library_sources target out)
    get_target_property(sources ${target} SOURCES)
    get_target_property(folder ${target} SOURCE_DIR)
    set(paths "")
    foreach(source IN LISTS sources)
      if(source MATCHES "^\\$<TARGET_OBJECTS:([A-Za-z0-9_]+)>$")
        set(objects_of "${CMAKE_MATCH_1}")
        phongd_library_sources(${objects_of} objects)
        list(APPEND paths ${objects})
      elseif(source MATCHES "^\\$<")
        message(FATAL_ERROR "fuzz/CMakeLists.txt: ${target} lists ${source}, which the clang build cannot follow")
      elseif(source MATCHES "\\.cpp$")
        cmake_path(ABSOLUTE_PATH source BASE_DIRECTORY "${folder}" NORMALIZE)
        list(APPEND paths "${source}")
      endif()
    endforeach()
    set(${out} "${paths}" PARENT_SCOPE)
  endfunction()
  set(_sources "# Written by fuzz/CMakeLists.txt from the libraries' targets.\n")
  foreach(_library phongd_api phongd_frame phongd_geometry phongd_plan phongd_oiio)
    phongd_library_sources(${_library} _paths)
    string(TOUPPER "${_library}" _variable)
    string(APPEND _sources "set(${_variable}_SOURCES \"${_paths}\")\n")
  endforeach()
  set(PHONGD_LIBRARY_SOURCES "${CMAKE_CURRENT_BINARY_DIR}/library_sources.cmake")
  file(CONFIGURE OUTPUT "${PHONGD_LIBRARY_SOURCES}" CONTENT "${_sources}" @ONLY)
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
               -DPHONGD_LIBRARY_SOURCES=${PHONGD_LIBRARY_SOURCES}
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
