# Scene model, JSON parsing and validation. No GL, no HTTP.
add_library(phongd_api STATIC CompactJson.cpp FieldReader.cpp Problems.cpp SceneDigest.cpp SceneParser.cpp)
target_include_directories(phongd_api PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# OpenSSL's libcrypto for SHA-256 (SceneDigest.cpp).
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
target_link_libraries(phongd_api PUBLIC glm::glm nlohmann_json::nlohmann_json PRIVATE OpenSSL::Crypto phongd_warnings)
add_library(phongd::api ALIAS phongd_api)
