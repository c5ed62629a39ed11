# Frames to files and back: PNG (libdeflate), OpenImageIO's formats through
# its plugin, and the comparison of two frames with its heat map.
add_library(phongd_image STATIC
  ImageCompare.cpp
  ImageEncoder.cpp
  OpenImageIOPlugin.cpp
  PngWriter.cpp)
target_include_directories(phongd_image PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# libdeflate compresses PNG's zlib stream (PngWriter); Debian ships its
# pkg-config file, not a CMake package.
pkg_check_modules(LIBDEFLATE REQUIRED IMPORTED_TARGET libdeflate)
# OpenImageIO is not linked: it comes with some 250 shared libraries that cost
# every process 0.3 s to load, so the jobs that need it go through a plugin,
# loaded at their first use (oiio/OiioPlugin.h). It is built beside the
# phongd executable, where OpenImageIOPlugin.cpp looks first.
add_library(phongd_oiio MODULE oiio/OiioPlugin.cpp)
target_link_libraries(phongd_oiio PRIVATE PkgConfig::OIIO phongd_warnings)
set_target_properties(phongd_oiio PROPERTIES PREFIX "lib" OUTPUT_NAME phongd_oiio
                      LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR} CXX_VISIBILITY_PRESET hidden)
add_dependencies(phongd_image phongd_oiio)
target_compile_definitions(phongd_image PRIVATE
  PHONGD_BUILD_OIIO_PLUGIN="${PROJECT_BINARY_DIR}/libphongd_oiio.so")
target_link_libraries(phongd_image
  PUBLIC phongd::frame phongd::api
  PRIVATE PkgConfig::LIBDEFLATE ${CMAKE_DL_LIBS} phongd_warnings)
add_library(phongd::image ALIAS phongd_image)
