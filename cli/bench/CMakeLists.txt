# `phongd bench`: frames timed in a loop, their rows, and the chart drawn
# from them.
# The rows and the chart: text in, text and gnuplot out, no GL and no HTTP; a
# library of their own, so that the unit tests (and their sanitizer build in
# .ci/run) link them without the command line.
add_library(phongd_bench_rows STATIC BenchChart.cpp BenchRows.cpp)
target_include_directories(phongd_bench_rows PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(phongd_bench_rows PRIVATE phongd_warnings)

add_library(phongd_bench_command STATIC
  BenchCommand.cpp
  BenchProgress.cpp)
target_include_directories(phongd_bench_command PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(phongd_bench_command PUBLIC phongd::cli phongd_bench_rows PRIVATE phongd_warnings)
add_library(phongd::bench_command ALIAS phongd_bench_command)
