# Shapes' pure math: tessellation, bounds, the view transform and depth
# mapping, face culling, area lights' sample points. No GL, no planning.
add_library(phongd_geometry STATIC
  AreaLightSampling.cpp
  DepthMapping.cpp
  FaceCulling.cpp
  ShapeTraits.cpp
  Tessellation.cpp
  ViewTransform.cpp)
target_include_directories(phongd_geometry PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(phongd_geometry PUBLIC phongd::api PRIVATE phongd_warnings)
add_library(phongd::geometry ALIAS phongd_geometry)
