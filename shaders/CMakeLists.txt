# The GLSL sources, embedded into phongd_shaders at build time.
set(PHONGD_SHADER_SOURCES
    ${CMAKE_CURRENT_SOURCE_DIR}/lighting.glsl
    ${CMAKE_CURRENT_SOURCE_DIR}/surface.vert
    ${CMAKE_CURRENT_SOURCE_DIR}/surface.frag)
set(_generated ${CMAKE_CURRENT_BINARY_DIR}/ShaderSources.cpp)
# A list cannot cross a command line whole: it travels joined with "|".
string(REPLACE ";" "|" _sources_arg "${PHONGD_SHADER_SOURCES}")
add_custom_command(
  OUTPUT ${_generated}
  COMMAND ${CMAKE_COMMAND} "-DSOURCES=${_sources_arg}" -DOUTPUT=${_generated}
          -P ${PROJECT_SOURCE_DIR}/cmake/EmbedShaders.cmake
  DEPENDS ${PHONGD_SHADER_SOURCES} ${PROJECT_SOURCE_DIR}/cmake/EmbedShaders.cmake
  COMMENT "Embedding GLSL shaders"
  VERBATIM)
add_library(phongd_shaders STATIC ${_generated})
target_include_directories(phongd_shaders PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
add_library(phongd::shaders ALIAS phongd_shaders)
