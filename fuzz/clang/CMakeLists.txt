# The libFuzzer targets, a project of their own so that clang builds them
# whatever compiler builds the rest of phongd: fuzz/CMakeLists.txt adds it as
# an external project (its build folder is build/fuzz/clang) and gives it
# PHONGD_SOURCE_DIR, PHONGD_FUZZ_OUTPUT_DIR and PHONGD_LIBRARY_SOURCES. Each
# source is its own compile step, so the sources build in parallel with the
# rest of phongd (make's jobs), a compiler launcher such as ccache applies,
# and the sources the targets share compile once.
cmake_minimum_required(VERSION 3.20)
project(phongd_fuzzers LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${PHONGD_FUZZ_OUTPUT_DIR}")

# Every object: coverage for libFuzzer (its main comes at the link),
# ASan, UBSan that stops at the first report; optimised a little, with the
# frames a report names: line tables alone (file and line of each frame, what
# a report prints), not full debug information, which made these objects take
# 40 % longer to compile.
add_compile_options(-O1 -gline-tables-only -fno-omit-frame-pointer -fsanitize=fuzzer-no-link,address,undefined
                    -fno-sanitize-recover=undefined)
add_link_options(-fsanitize=fuzzer,address,undefined)

# The libraries' sources, each list as its target in the main build has it
# (fuzz/CMakeLists.txt writes them from there): a source added to a library
# is fuzzed with it. Each library is a static archive here, so that a target
# links the objects it uses and no more.
if(NOT EXISTS "${PHONGD_LIBRARY_SOURCES}")
  message(FATAL_ERROR "PHONGD_LIBRARY_SOURCES names no file: build the fuzzers through phongd's own build "
                      "(-DPHONGD_BUILD_FUZZ=ON), which writes it")
endif()
include("${PHONGD_LIBRARY_SOURCES}")
foreach(folder api frame geometry plan image)
  include_directories("${PHONGD_SOURCE_DIR}/${folder}")
endforeach()
add_library(fuzz_api STATIC ${PHONGD_API_SOURCES})
target_link_libraries(fuzz_api PUBLIC crypto)  # SHA-256 (SceneDigest.cpp)
add_library(fuzz_frame STATIC ${PHONGD_FRAME_SOURCES})
add_library(fuzz_geometry STATIC ${PHONGD_GEOMETRY_SOURCES})
target_link_libraries(fuzz_geometry PUBLIC fuzz_api)
add_library(fuzz_plan STATIC ${PHONGD_PLAN_SOURCES})
target_link_libraries(fuzz_plan PUBLIC fuzz_geometry fuzz_frame fuzz_api)

# The scene parser, with the planner, the cost estimate and what they use.
add_executable(phongd_scene_fuzzer "${PHONGD_SOURCE_DIR}/fuzz/SceneFuzzer.cpp")
target_link_libraries(phongd_scene_fuzzer PRIVATE fuzz_plan)

# The mesh-file loaders alone, fuzzed at request sizes (MeshFileFuzzer.cpp).
add_executable(phongd_mesh_file_fuzzer "${PHONGD_SOURCE_DIR}/fuzz/MeshFileFuzzer.cpp")
target_link_libraries(phongd_mesh_file_fuzzer PRIVATE fuzz_api)

# Texture files: the decoding interface and OpenImageIO's readers behind it
# (the plugin's sources, linked in rather than loaded).
add_executable(phongd_texture_fuzzer "${PHONGD_SOURCE_DIR}/fuzz/TextureFuzzer.cpp" ${PHONGD_OIIO_SOURCES})
target_link_libraries(phongd_texture_fuzzer PRIVATE fuzz_api OpenImageIO OpenImageIO_Util)
