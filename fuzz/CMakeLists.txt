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
  # The mesh-file loaders and what they use: both targets below fuzz them.
  set(_loader_sources
    ${PROJECT_SOURCE_DIR}/api/BudgetedObjReader.cpp
    ${PROJECT_SOURCE_DIR}/api/FileSet.cpp
    ${PROJECT_SOURCE_DIR}/api/GltfBufferUse.cpp
    ${PROJECT_SOURCE_DIR}/api/GltfLoader.cpp
    ${PROJECT_SOURCE_DIR}/api/GltfTextures.cpp
    ${PROJECT_SOURCE_DIR}/api/MaterialMapping.cpp
    ${PROJECT_SOURCE_DIR}/api/MeshFileLibraries.cpp
    ${PROJECT_SOURCE_DIR}/api/ObjLoader.cpp
    ${PROJECT_SOURCE_DIR}/api/ObjNumbers.cpp
    ${PROJECT_SOURCE_DIR}/api/ObjTextures.cpp
    ${PROJECT_SOURCE_DIR}/api/ObjectMaterials.cpp
    ${PROJECT_SOURCE_DIR}/api/Texture.cpp
    ${PROJECT_SOURCE_DIR}/api/TextureDecoding.cpp
    ${PROJECT_SOURCE_DIR}/api/WorkBudget.cpp)
  set(_sources
    ${CMAKE_CURRENT_SOURCE_DIR}/SceneFuzzer.cpp
    ${PROJECT_SOURCE_DIR}/api/Base64.cpp
    ${PROJECT_SOURCE_DIR}/api/CameraFit.cpp
    ${PROJECT_SOURCE_DIR}/api/CompactJson.cpp
    ${PROJECT_SOURCE_DIR}/api/FastArrays.cpp
    ${PROJECT_SOURCE_DIR}/api/FieldReader.cpp
    ${PROJECT_SOURCE_DIR}/api/MeshStore.cpp
    ${PROJECT_SOURCE_DIR}/api/Problems.cpp
    ${PROJECT_SOURCE_DIR}/api/SceneDigest.cpp
    ${PROJECT_SOURCE_DIR}/api/SceneParser.cpp
    ${PROJECT_SOURCE_DIR}/renderer/AreaLightSampling.cpp
    ${PROJECT_SOURCE_DIR}/renderer/CostEstimate.cpp
    ${PROJECT_SOURCE_DIR}/renderer/DepthMapping.cpp
    ${PROJECT_SOURCE_DIR}/renderer/ErrorModel.cpp
    ${PROJECT_SOURCE_DIR}/renderer/FrameAnalysis.cpp
    ${PROJECT_SOURCE_DIR}/renderer/Planner.cpp
    ${PROJECT_SOURCE_DIR}/renderer/Tessellation.cpp
    ${PROJECT_SOURCE_DIR}/renderer/ViewTransform.cpp
    ${_loader_sources})
  add_custom_command(OUTPUT "${PHONGD_FUZZER}"
    COMMAND "${PHONGD_CLANGXX}" -std=c++17 -O1 -g -fno-omit-frame-pointer
            -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
            -I${PROJECT_SOURCE_DIR}/api -I${PROJECT_SOURCE_DIR}/renderer ${_sources} -lcrypto -o "${PHONGD_FUZZER}"
    DEPENDS ${_sources}
    COMMENT "Building the libFuzzer target with clang, ASan and UBSan"
    VERBATIM)
  add_custom_target(phongd_scene_fuzzer ALL DEPENDS "${PHONGD_FUZZER}")

  # The mesh-file loaders alone, fuzzed at request sizes (MeshFileFuzzer.cpp).
  set(_mesh_sources ${CMAKE_CURRENT_SOURCE_DIR}/MeshFileFuzzer.cpp ${_loader_sources})
  add_custom_command(OUTPUT "${PHONGD_MESH_FUZZER}"
    COMMAND "${PHONGD_CLANGXX}" -std=c++17 -O1 -g -fno-omit-frame-pointer
            -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
            -I${PROJECT_SOURCE_DIR}/api ${_mesh_sources} -o "${PHONGD_MESH_FUZZER}"
    DEPENDS ${_mesh_sources}
    COMMENT "Building the mesh-file libFuzzer target with clang, ASan and UBSan"
    VERBATIM)
  add_custom_target(phongd_mesh_file_fuzzer ALL DEPENDS "${PHONGD_MESH_FUZZER}")

  # Texture files: the decoding interface and OpenImageIO's readers behind it.
  set(_texture_sources
    ${CMAKE_CURRENT_SOURCE_DIR}/TextureFuzzer.cpp
    ${PROJECT_SOURCE_DIR}/api/Texture.cpp
    ${PROJECT_SOURCE_DIR}/api/TextureDecoding.cpp
    ${PROJECT_SOURCE_DIR}/renderer/oiio/OiioPlugin.cpp)
  add_custom_command(OUTPUT "${PHONGD_TEXTURE_FUZZER}"
    COMMAND "${PHONGD_CLANGXX}" -std=c++17 -O1 -g -fno-omit-frame-pointer
            -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
            -I${PROJECT_SOURCE_DIR}/api -I${PROJECT_SOURCE_DIR}/renderer ${_texture_sources}
            -lOpenImageIO -lOpenImageIO_Util -o "${PHONGD_TEXTURE_FUZZER}"
    DEPENDS ${_texture_sources}
    COMMENT "Building the texture-decoding libFuzzer target with clang, ASan and UBSan"
    VERBATIM)
  add_custom_target(phongd_texture_fuzzer ALL DEPENDS "${PHONGD_TEXTURE_FUZZER}")
else()
  message(STATUS "libFuzzer target: not built (no clang++ with libFuzzer); its test will be skipped")
endif()

if(PHONGD_BUILD_TESTS)
  set(PHONGD_FUZZ_SECONDS 30 CACHE STRING "Seconds the ctest run of the libFuzzer target lasts")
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
