# From a scene to what will be drawn, and at what cost: the frame's analysis,
# the planner and its error model, the cost estimate, the depth buffer's risk.
# Links no GL stack (tests/LinkRules.cmake).
add_library(phongd_plan STATIC
  CostEstimate.cpp
  DepthRisk.cpp
  ChordCells.cpp
  ChordError.cpp
  ErrorModel.cpp
  FlatFaces.cpp
  FrameAnalysis.cpp
  HighlightPeak.cpp
  MeshFacts.cpp
  PlanarLobe.cpp
  Planner.cpp
  SurfaceCrossings.cpp)
target_include_directories(phongd_plan PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(phongd_plan PUBLIC phongd::geometry phongd::frame phongd::api PRIVATE phongd_warnings)
add_library(phongd::plan ALIAS phongd_plan)
