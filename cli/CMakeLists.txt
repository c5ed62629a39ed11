# The command line (phongd_cli): render, compare, plan and serve, their
# options and messages; and the phongd executable, which adds the bench
# command (bench/).
add_library(phongd_cli STATIC
  CliSupport.cpp
  CompareCommand.cpp
  LimitOptions.cpp
  PlanCommand.cpp
  PlanText.cpp
  RenderCommand.cpp
  ServeCommand.cpp
  Shutdown.cpp)
target_include_directories(phongd_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(phongd_cli PUBLIC phongd::http CLI11::CLI11 PRIVATE phongd_warnings)
add_library(phongd::cli ALIAS phongd_cli)

add_subdirectory(bench)

add_executable(phongd main.cpp)
target_link_libraries(phongd PRIVATE phongd::cli phongd::bench_command phongd_warnings)
set_target_properties(phongd PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
