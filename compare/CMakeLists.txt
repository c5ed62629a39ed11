# A scene drawn by the GL path and by the reference, and the two compared:
# the comparison, render.verify, and the one entry point that renders a scene
# with whichever method it names (SceneRenderer.h).
add_library(phongd_compare STATIC
  SceneComparison.cpp
  VerifiedRender.cpp)
target_include_directories(phongd_compare PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(phongd_compare
  PUBLIC phongd::gl phongd::reference phongd::image phongd::plan
  PRIVATE phongd_warnings)
add_library(phongd::compare ALIAS phongd_compare)
