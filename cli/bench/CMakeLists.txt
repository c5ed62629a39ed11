# `phongd bench`: frames timed in a loop, their rows, and the chart drawn
# from them.
add_library(phongd_bench_command STATIC
  BenchChart.cpp
  BenchCommand.cpp
  BenchProgress.cpp
  BenchRows.cpp)
target_include_directories(phongd_bench_command PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(phongd_bench_command PUBLIC phongd::cli PRIVATE phongd_warnings)
add_library(phongd::bench_command ALIAS phongd_bench_command)
