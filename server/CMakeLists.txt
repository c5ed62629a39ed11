# The HTTP service (phongd_server) and the phongd executable (CLI + service).
# The commit the binary is built from, refreshed at every build.
set(PHONGD_BUILD_COMMIT_SOURCE "${CMAKE_CURRENT_BINARY_DIR}/BuildCommit.cpp")
add_custom_target(phongd_build_commit
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT=${PHONGD_BUILD_COMMIT_SOURCE}
          -DVERSION=${PROJECT_VERSION}
          -P ${PROJECT_SOURCE_DIR}/cmake/BuildCommit.cmake
  BYPRODUCTS ${PHONGD_BUILD_COMMIT_SOURCE}
  COMMENT "Reading the commit phongd is built from")

# The OpenAPI document (api/openapi.json), served by the service.
set(PHONGD_OPENAPI_SOURCE "${CMAKE_CURRENT_BINARY_DIR}/OpenApiDocument.cpp")
add_custom_command(
  OUTPUT ${PHONGD_OPENAPI_SOURCE}
  COMMAND ${CMAKE_COMMAND} -DINPUT=${PROJECT_SOURCE_DIR}/api/openapi.json -DOUTPUT=${PHONGD_OPENAPI_SOURCE}
          -DNAME=openApiDocumentText -P ${PROJECT_SOURCE_DIR}/cmake/EmbedText.cmake
  DEPENDS ${PROJECT_SOURCE_DIR}/api/openapi.json ${PROJECT_SOURCE_DIR}/cmake/EmbedText.cmake
  COMMENT "Embedding api/openapi.json"
  VERBATIM)

# GET /metrics: prometheus-cpp's core library (its registry and text format);
# the service answers the scrape on its own port, so the pull library's
# civetweb server is not used.
find_package(prometheus-cpp CONFIG REQUIRED)

add_library(phongd_server STATIC
  ${PHONGD_BUILD_COMMIT_SOURCE}
  ${PHONGD_OPENAPI_SOURCE}
  ApiDocuments.cpp
  BenchChart.cpp
  BenchCommand.cpp
  BenchProgress.cpp
  BenchRows.cpp
  CliSupport.cpp
  CompareCommand.cpp
  ComparisonJson.cpp
  ConnectionGuard.cpp
  ConnectionStream.cpp
  Cors.cpp
  ImageCache.cpp
  PlanCommand.cpp
  PlanJson.cpp
  HttpService.cpp
  Log.cpp
  Metrics.cpp
  Problem.cpp
  RenderCommand.cpp
  RenderQueue.cpp
  ServeCommand.cpp
  Shutdown.cpp)
add_dependencies(phongd_server phongd_build_commit)
target_include_directories(phongd_server PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# httplib listens with a backlog of 5: a burst of connections past it waits
# for SYN retries (1 s, 3 s, ...) before phongd even sees it. The kernel caps
# it at net.core.somaxconn.
target_compile_definitions(phongd_server PRIVATE PHONGD_VERSION="${PROJECT_VERSION}" CPPHTTPLIB_LISTEN_BACKLOG=1024)
target_link_libraries(phongd_server
  PUBLIC phongd::renderer spdlog::spdlog
  PRIVATE phongd_httplib phongd_warnings prometheus-cpp::core)
add_library(phongd::server ALIAS phongd_server)

add_executable(phongd main.cpp)
target_link_libraries(phongd PRIVATE phongd::server CLI11::CLI11 phongd_warnings)
set_target_properties(phongd PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
