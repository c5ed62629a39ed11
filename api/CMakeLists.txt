# Scene model, JSON parsing and validation. No GL, no HTTP.
add_library(phongd_api STATIC CompactJson.cpp FieldReader.cpp Problems.cpp SceneParser.cpp)
target_include_directories(phongd_api PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(phongd_api PUBLIC glm::glm nlohmann_json::nlohmann_json PRIVATE phongd_warnings)
add_library(phongd::api ALIAS phongd_api)
