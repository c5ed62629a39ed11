# The HTTP service (phongd_http): routes, request checks, the render queue,
# metrics, logging and the documents it serves.
# The commit the binary is built from, refreshed at every build; PHONGD_COMMIT
# names it where the sources are not a git checkout (docker/Dockerfile).
set(PHONGD_COMMIT "" CACHE STRING "The commit phongd is built from, where the sources are no git checkout")
set(PHONGD_BUILD_COMMIT_SOURCE "${CMAKE_CURRENT_BINARY_DIR}/BuildCommit.cpp")
add_custom_target(phongd_build_commit
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT=${PHONGD_BUILD_COMMIT_SOURCE}
          -DVERSION=${PROJECT_VERSION} -DCOMMIT=${PHONGD_COMMIT}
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

# The playground page (docs/playground.md): web/build.mjs bundles web/src with
# its npm packages (web/node_modules, from scripts/setup.sh) and the gallery's
# scenes; each of its four files is then embedded as openapi.json is. The
# globs are re-read at every build, so a scene file added to the gallery's
# folders rebuilds the bundle.
find_program(NODE_PROGRAM node REQUIRED)
file(GLOB_RECURSE PHONGD_PLAYGROUND_INPUTS CONFIGURE_DEPENDS
  ${PROJECT_SOURCE_DIR}/web/src/*
  ${PROJECT_SOURCE_DIR}/docs/*.json
  ${PROJECT_SOURCE_DIR}/tests/stability/*.json)
set(PHONGD_PLAYGROUND_DIST "${CMAKE_CURRENT_BINARY_DIR}/playground")
set(PHONGD_PLAYGROUND_FILES index.html playground.js playground.css favicon.svg)
list(TRANSFORM PHONGD_PLAYGROUND_FILES PREPEND "${PHONGD_PLAYGROUND_DIST}/" OUTPUT_VARIABLE PHONGD_PLAYGROUND_BUILT)
add_custom_command(
  OUTPUT ${PHONGD_PLAYGROUND_BUILT}
  COMMAND ${NODE_PROGRAM} ${PROJECT_SOURCE_DIR}/web/build.mjs --out ${PHONGD_PLAYGROUND_DIST}
  DEPENDS ${PROJECT_SOURCE_DIR}/web/build.mjs ${PROJECT_SOURCE_DIR}/web/package-lock.json ${PHONGD_PLAYGROUND_INPUTS}
  COMMENT "Bundling the playground (web/)"
  VERBATIM)
set(PHONGD_PLAYGROUND_SOURCES)
foreach(file_and_name IN ITEMS "index.html|playgroundIndexHtml" "playground.js|playgroundScript"
                               "playground.css|playgroundStyle" "favicon.svg|playgroundIcon")
  string(REPLACE "|" ";" file_and_name "${file_and_name}")
  list(GET file_and_name 0 file)
  list(GET file_and_name 1 name)
  set(source "${CMAKE_CURRENT_BINARY_DIR}/Playground_${name}.cpp")
  add_custom_command(
    OUTPUT ${source}
    COMMAND ${CMAKE_COMMAND} -DINPUT=${PHONGD_PLAYGROUND_DIST}/${file} -DOUTPUT=${source}
            -DNAME=${name} -P ${PROJECT_SOURCE_DIR}/cmake/EmbedText.cmake
    DEPENDS ${PHONGD_PLAYGROUND_DIST}/${file} ${PROJECT_SOURCE_DIR}/cmake/EmbedText.cmake
    COMMENT "Embedding the playground's ${file}"
    VERBATIM)
  list(APPEND PHONGD_PLAYGROUND_SOURCES ${source})
endforeach()

add_library(phongd_http STATIC
  ${PHONGD_BUILD_COMMIT_SOURCE}
  ${PHONGD_OPENAPI_SOURCE}
  ${PHONGD_PLAYGROUND_SOURCES}
  ApiDocuments.cpp
  MeshUpload.cpp
  MultipartBody.cpp
  MultipartScene.cpp
  ComparisonJson.cpp
  ConnectionGuard.cpp
  ConnectionStream.cpp
  Cors.cpp
  ImageCache.cpp
  PlanJson.cpp
  Playground.cpp
  Routes.cpp
  HttpService.cpp
  HttpConnections.cpp
  RequestChecks.cpp
  RequestLog.cpp
  RenderHandlers.cpp
  ServiceHandlers.cpp
  ServerCore.cpp
  SocketAddress.cpp
  Log.cpp
  MetricLabels.cpp
  Metrics.cpp
  Problem.cpp
  ProcessMetrics.cpp
  RenderQueue.cpp
  TraceContext.cpp)
add_dependencies(phongd_http phongd_build_commit)
target_include_directories(phongd_http PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(phongd_http PRIVATE PHONGD_VERSION="${PROJECT_VERSION}")
target_link_libraries(phongd_http
  PUBLIC phongd::compare spdlog::spdlog
  PRIVATE phongd_httplib phongd_warnings prometheus-cpp::core)
add_library(phongd::http ALIAS phongd_http)
