# The libFuzzer targets, a project of their own so that clang builds them
# whatever compiler builds the rest of phongd: fuzz/CMakeLists.txt adds it as
# an external project (its build folder is build/fuzz/clang) and gives it
# PHONGD_SOURCE_DIR and PHONGD_FUZZ_OUTPUT_DIR. Each source is its own
# compile step, so the sources build in parallel with the rest of phongd
# (make's jobs), a compiler launcher such as ccache applies, and the sources
# the targets share compile once.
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
set(api "${PHONGD_SOURCE_DIR}/api")
set(frame "${PHONGD_SOURCE_DIR}/frame")
set(geometry "${PHONGD_SOURCE_DIR}/geometry")
set(plan "${PHONGD_SOURCE_DIR}/plan")
set(image "${PHONGD_SOURCE_DIR}/image")
include_directories("${api}" "${frame}" "${geometry}" "${plan}" "${image}")

# Texture files: the decoding interface (all three targets).
add_library(fuzz_texture_decoding OBJECT "${api}/Texture.cpp" "${api}/TextureDecoding.cpp")

# The mesh-file loaders and what they use (the scene and mesh-file targets).
add_library(fuzz_loaders OBJECT
  "${api}/Base64.cpp"
  "${api}/BudgetedObjReader.cpp"
  "${api}/CreasedNormals.cpp"
  "${api}/FileSet.cpp"
  "${api}/GltfBufferUse.cpp"
  "${api}/GltfDataUris.cpp"
  "${api}/GltfLoader.cpp"
  "${api}/GltfTextures.cpp"
  "${api}/MaterialMapping.cpp"
  "${api}/MeshFileLibraries.cpp"
  "${api}/ObjLoader.cpp"
  "${api}/ObjNumbers.cpp"
  "${api}/ObjTextures.cpp"
  "${api}/ObjectMaterials.cpp"
  "${api}/WorkBudget.cpp")

# The scene parser, with the planner, the cost estimate and what they use.
add_executable(phongd_scene_fuzzer
  "${PHONGD_SOURCE_DIR}/fuzz/SceneFuzzer.cpp"
  "${api}/CameraFit.cpp"
  "${api}/CompactJson.cpp"
  "${api}/FastArrays.cpp"
  "${api}/FieldReader.cpp"
  "${api}/JsonNumber.cpp"
  "${api}/MeshStore.cpp"
  "${api}/Problems.cpp"
  "${api}/SceneDigest.cpp"
  "${api}/SceneParser.cpp"
  "${geometry}/AreaLightSampling.cpp"
  "${plan}/CostEstimate.cpp"
  "${geometry}/DepthMapping.cpp"
  "${plan}/ErrorModel.cpp"
  "${plan}/FrameAnalysis.cpp"
  "${plan}/MeshFacts.cpp"
  "${plan}/Planner.cpp"
  "${geometry}/ShapeTraits.cpp"
  "${geometry}/Tessellation.cpp"
  "${geometry}/ViewTransform.cpp")
target_link_libraries(phongd_scene_fuzzer PRIVATE fuzz_loaders fuzz_texture_decoding crypto)

# The mesh-file loaders alone, fuzzed at request sizes (MeshFileFuzzer.cpp).
add_executable(phongd_mesh_file_fuzzer "${PHONGD_SOURCE_DIR}/fuzz/MeshFileFuzzer.cpp")
target_link_libraries(phongd_mesh_file_fuzzer PRIVATE fuzz_loaders fuzz_texture_decoding)

# Texture files: the decoding interface and OpenImageIO's readers behind it.
add_executable(phongd_texture_fuzzer "${PHONGD_SOURCE_DIR}/fuzz/TextureFuzzer.cpp"
               "${image}/oiio/OiioPlugin.cpp")
target_link_libraries(phongd_texture_fuzzer PRIVATE fuzz_texture_decoding OpenImageIO OpenImageIO_Util)
