# Scene model, JSON parsing and validation, and the mesh files a scene may
# carry (glTF, OBJ). No GL, no HTTP.
find_path(PHONGD_TINYGLTF_INCLUDE tiny_gltf.h)
find_path(PHONGD_TINYOBJLOADER_INCLUDE tiny_obj_loader.h)
if(NOT PHONGD_TINYGLTF_INCLUDE OR NOT PHONGD_TINYOBJLOADER_INCLUDE)
  message(FATAL_ERROR "tiny_gltf.h or tiny_obj_loader.h not found: install libtinygltf-dev and "
                      "libtinyobjloader-dev (scripts/setup.sh)")
endif()

# The two libraries' implementations, compiled once from Debian's headers
# (MeshFileLibraries.cpp says why), without phongd's warnings: not our code.
add_library(phongd_mesh_file_libraries OBJECT MeshFileLibraries.cpp)
target_include_directories(phongd_mesh_file_libraries SYSTEM PRIVATE ${PHONGD_TINYGLTF_INCLUDE}
                           ${PHONGD_TINYOBJLOADER_INCLUDE})
target_link_libraries(phongd_mesh_file_libraries PRIVATE nlohmann_json::nlohmann_json)

add_library(phongd_api STATIC Base64.cpp BudgetedObjReader.cpp CameraFit.cpp CompactJson.cpp FastArrays.cpp FieldReader.cpp
            FileSet.cpp FolderFileSet.cpp GltfBufferUse.cpp GltfLoader.cpp GltfTextures.cpp MaterialMapping.cpp MeshStore.cpp
            CellDigest.cpp ObjLoader.cpp ObjNumbers.cpp ObjTextures.cpp ObjectMaterials.cpp Problems.cpp SceneDigest.cpp SceneParser.cpp
            LimitTable.cpp SceneNames.cpp Texture.cpp TextureDecoding.cpp WorkBudget.cpp $<TARGET_OBJECTS:phongd_mesh_file_libraries>)
target_include_directories(phongd_api PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(phongd_api SYSTEM PUBLIC ${PHONGD_TINYGLTF_INCLUDE} ${PHONGD_TINYOBJLOADER_INCLUDE})
# OpenSSL's libcrypto for SHA-256 (CellDigest.cpp, SceneDigest.cpp).
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
target_link_libraries(phongd_api PUBLIC glm::glm nlohmann_json::nlohmann_json PRIVATE OpenSSL::Crypto phongd_warnings)
add_library(phongd::api ALIAS phongd_api)
# A glTF's data: URIs, decoded under the request's budget instead of by tinygltf.
target_sources(phongd_api PRIVATE GltfDataUris.cpp)
# Normals for the OBJ files that carry none, kept apart across hard edges.
target_sources(phongd_api PRIVATE CreasedNormals.cpp)
# An inline mesh's numbers, each read in one pass to nlohmann's value (FastArrays.cpp).
target_sources(phongd_api PRIVATE JsonNumber.cpp)
# Those arrays read and hashed on helper threads as well, where they are large.
target_sources(phongd_api PRIVATE HelperThreads.cpp)
# The content digests of meshes read from a scene's files, by what they were read from.
target_sources(phongd_api PRIVATE MeshDigestMemo.cpp)
