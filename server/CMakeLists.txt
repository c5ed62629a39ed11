# The HTTP service (phongd_server) and the phongd executable (CLI + service).
add_library(phongd_server STATIC
  CliSupport.cpp
  CompareCommand.cpp
  ComparisonJson.cpp
  ConnectionGuard.cpp
  ConnectionStream.cpp
  PlanCommand.cpp
  PlanJson.cpp
  HttpService.cpp
  Log.cpp
  Problem.cpp
  RenderCommand.cpp
  RenderQueue.cpp
  ServeCommand.cpp
  Shutdown.cpp)
target_include_directories(phongd_server PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# httplib listens with a backlog of 5: a burst of connections past it waits
# for SYN retries (1 s, 3 s, ...) before phongd even sees it. The kernel caps
# it at net.core.somaxconn.
target_compile_definitions(phongd_server PRIVATE PHONGD_VERSION="${PROJECT_VERSION}" CPPHTTPLIB_LISTEN_BACKLOG=1024)
target_link_libraries(phongd_server
  PUBLIC phongd::renderer spdlog::spdlog
  PRIVATE phongd_httplib phongd_warnings)
add_library(phongd::server ALIAS phongd_server)

add_executable(phongd main.cpp)
target_link_libraries(phongd PRIVATE phongd::server CLI11::CLI11 phongd_warnings)
set_target_properties(phongd PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
