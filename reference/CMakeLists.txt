# The oracle: a CPU ray caster in double precision (ReferenceRenderer.h).
add_library(phongd_reference STATIC
  AreaLightIntegral.cpp
  Illumination.cpp
  RayGeometry.cpp
  ReferenceRenderer.cpp)
target_include_directories(phongd_reference PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# The oracle links no planner and no GL: cmake/LinkRules.cmake stops the
# configuration when it does.
target_link_libraries(phongd_reference PUBLIC phongd::frame phongd::api PRIVATE phongd_warnings)
add_library(phongd::reference ALIAS phongd_reference)
