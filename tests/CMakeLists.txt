# Test names say what they need: anything with "GL" in its name needs an
# OpenGL context (ctest -R GL runs those, ctest -E GL the rest).
find_package(GTest REQUIRED)
include(GoogleTest)
include(GTestShards.cmake)

# The test code itself at -O1 in a Release build (what they test, phongd's
# libraries, stays at the build type's -O3). A test file is mostly GoogleTest's
# macros and nlohmann-json's templates, which -O3 takes twice as long to compile
# as -O1 (SceneParserTest.cpp: 8.4 s of a core against 4.5 s) for no time the
# tests would notice: their time is phongd's and llvmpipe's.
if(CMAKE_BUILD_TYPE STREQUAL "Release")
  add_compile_options(-O1)
endif()

# The tests that drive tools besides the compiler and the libraries: each is
# added where its tool is found (scripts/setup.sh installs them all), and the
# two that take longest may be turned off by hand.
find_program(CURL_PROGRAM curl)
find_program(NODE_PROGRAM node)
find_program(PODMAN_PROGRAM podman)
find_program(IDIFF_PROGRAM idiff)
find_package(Python3 COMPONENTS Interpreter)
set(_phongd_containers_default OFF)
if(PODMAN_PROGRAM AND IDIFF_PROGRAM)
  set(_phongd_containers_default ON)
endif()
set(_phongd_browser_default OFF)
if(NODE_PROGRAM)
  set(_phongd_browser_default ON)
endif()
option(PHONGD_TEST_CONTAINERS "Test the container image with podman (needs podman and idiff)" ${_phongd_containers_default})
option(PHONGD_TEST_BROWSER "Test the playground page in headless Chromium (needs node)" ${_phongd_browser_default})
foreach(tool CURL_PROGRAM NODE_PROGRAM Python3_EXECUTABLE)
  if(NOT ${tool})
    message(STATUS "phongd tests: ${tool} not found; the tests that need it are left out")
  endif()
endforeach()
if(PHONGD_TEST_CONTAINERS AND NOT (PODMAN_PROGRAM AND IDIFF_PROGRAM))
  message(FATAL_ERROR "PHONGD_TEST_CONTAINERS needs podman and idiff")
endif()
if(PHONGD_TEST_BROWSER AND NOT NODE_PROGRAM)
  message(FATAL_ERROR "PHONGD_TEST_BROWSER needs node")
endif()

# The stages below the drawing, tested with what they link and nothing more:
# the scene model, its parsers and mesh loaders, the geometry, the planner and
# the reference (no GL, no image plugin, no service). The sanitizer build in
# .ci/run builds these alone, so that it compiles a third of phongd.
add_executable(phongd_core_tests
  SceneParserTest.cpp
  FastArraysTest.cpp
  TessellationTest.cpp
  ShapeTraitsTest.cpp
  TransformTest.cpp
  AreaLightTest.cpp
  AreaLightIntegralTest.cpp
  SceneParserFuzzTest.cpp
  CostControlTest.cpp
  FrameMemoryTest.cpp
  MeshFileTest.cpp
  MeshFileHardeningTest.cpp
  MeshPartsTest.cpp
  CameraFitTest.cpp
  WorkBudgetTest.cpp
  GltfDataUrisTest.cpp
  JsonStringScanTest.cpp
  HighlightResolutionTest.cpp
  MeshFactsTest.cpp
  RandomScenesTest.cpp
  LightAddedTest.cpp
  RandomScenes.cpp
  LimitTableTest.cpp
  SceneNamesTest.cpp
  SceneDigestTest.cpp
  CreasedNormalsTest.cpp)
target_link_libraries(phongd_core_tests PRIVATE phongd::plan phongd::reference GTest::gtest_main phongd_warnings)
# One number read to nlohmann's value (JsonNumber.h).
target_sources(phongd_core_tests PRIVATE JsonNumberTest.cpp)
# The caches' one eviction rule (LruMap.h).
target_sources(phongd_core_tests PRIVATE LruMapTest.cpp)
target_include_directories(phongd_core_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(phongd_core_tests PRIVATE PHONGD_AREA_LIGHT_SWEEP="${CMAKE_CURRENT_SOURCE_DIR}/area_light/sweep.txt")
target_compile_definitions(phongd_core_tests PRIVATE PHONGD_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden"
                                                     PHONGD_BUDGET_DIR="${CMAKE_CURRENT_SOURCE_DIR}/budget"
                                                     PHONGD_STABILITY_DIR="${CMAKE_CURRENT_SOURCE_DIR}/stability"
                                                     PHONGD_OPENAPI_DOCUMENT="${PROJECT_SOURCE_DIR}/api/openapi.json"
                                                     PHONGD_README="${PROJECT_SOURCE_DIR}/README.md")
# A glTF primitive its node leaves in place, read to the same floats.
target_sources(phongd_core_tests PRIVATE GltfEmitTest.cpp)
# Work shared with helper threads: the long arrays' reads and hashes.
target_sources(phongd_core_tests PRIVATE HelperThreadsTest.cpp)
# The GL cost estimate's order of a frame's choices, as measured (CostEstimate.h).
target_sources(phongd_core_tests PRIVATE CostRankingTest.cpp)
phongd_add_gtest_shards(NAME CoreTests TARGET phongd_core_tests SHARDS 3)

# The unit tests of the stages above: image encoding and comparison, the
# textures through OpenImageIO's plugin, the bench rows, the service's route
# table and its connection seam.
add_executable(phongd_unit_tests
  ImageEncoderTest.cpp
  ReferenceRendererTest.cpp
  BenchRowsTest.cpp
  FileSetTest.cpp
  TextureTest.cpp
  ObjTextureTest.cpp
  RouteTableTest.cpp
  ServerCoreTest.cpp
  MultipartBodyTest.cpp)
# No phongd::cli: the bench rows are a library apart. ServerCoreTest and
# RouteTableTest drive the service's own pieces and httplib's Server.
target_link_libraries(phongd_unit_tests PRIVATE phongd::renderer phongd::http phongd_bench_rows phongd_httplib
                      GTest::gtest_main PkgConfig::OIIO phongd_warnings)
target_include_directories(phongd_unit_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(phongd_unit_tests PRIVATE PHONGD_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden"
                                                     PHONGD_BUDGET_DIR="${CMAKE_CURRENT_SOURCE_DIR}/budget"
                                                     PHONGD_STABILITY_DIR="${CMAKE_CURRENT_SOURCE_DIR}/stability"
                                                     PHONGD_OPENAPI_DOCUMENT="${PROJECT_SOURCE_DIR}/api/openapi.json"
                                                     PHONGD_README="${PROJECT_SOURCE_DIR}/README.md")
# A connection's stream over a socket pair: its reads of a body.
target_sources(phongd_unit_tests PRIVATE ConnectionStreamTest.cpp)
phongd_add_gtest_shards(NAME UnitTests TARGET phongd_unit_tests SHARDS 2)

# Stages linked alone, with what cmake/LinkRules.cmake lets them link and
# nothing above: the planner without a GL stack, the reference without the
# planner or GL. A call that reaches past its stage fails to link here.
add_executable(phongd_plan_tests PlannerTest.cpp DepthRiskTest.cpp ChordErrorTest.cpp ChordCellsTest.cpp HighlightPeakTest.cpp)
target_sources(phongd_plan_tests PRIVATE PlanarLobeTest.cpp SurfaceCrossingsTest.cpp)
target_link_libraries(phongd_plan_tests PRIVATE phongd::plan GTest::gtest_main phongd_warnings)
target_include_directories(phongd_plan_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(phongd_plan_tests PRIVATE PHONGD_BUDGET_DIR="${CMAKE_CURRENT_SOURCE_DIR}/budget")
# Three shards, as the core tests: under ASan one process of them all
# was the sanitizer stage's last minutes, on one core.
phongd_add_gtest_shards(NAME PlanAloneTests TARGET phongd_plan_tests SHARDS 3)
# The sampled tests' smaller counts under ASan and UBSan (SampleCount.h).
if(PHONGD_SANITIZE)
  target_compile_definitions(phongd_core_tests PRIVATE PHONGD_SANITIZE)
  target_compile_definitions(phongd_plan_tests PRIVATE PHONGD_SANITIZE)
endif()
add_executable(phongd_reference_tests ReferenceAloneTest.cpp)
target_link_libraries(phongd_reference_tests PRIVATE phongd::reference GTest::gtest_main phongd_warnings)
target_include_directories(phongd_reference_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
add_test(NAME ReferenceAloneTests COMMAND phongd_reference_tests)

add_executable(phongd_gl_tests
  ClosedFormGLTest.cpp
  GeometryGLTest.cpp
  BackendAgreementGLTest.cpp
  BackendSwitchGLTest.cpp
  BudgetGLTest.cpp
  GoldenGLTest.cpp
  SpecialisedProgramGLTest.cpp
  MeshCacheGLTest.cpp
  CostControlGLTest.cpp
  OverdrawGLTest.cpp
  MeshFileGLTest.cpp
  MeshPartsGLTest.cpp
  TextureGLTest.cpp
  ObjTextureGLTest.cpp
  NumericalStabilityGLTest.cpp
  FramePlanGLTest.cpp
  MeshTermsGLTest.cpp
  PlanarTermsGLTest.cpp
  AutoPromiseGLTest.cpp
  AreaLightLobeGLTest.cpp
  AreaLightDiffuseGLTest.cpp
  AreaLightBoundGLTest.cpp
  AutoPromiseCase.cpp
  VerifiedRenderGLTest.cpp
  RandomScenes.cpp)
target_link_libraries(phongd_gl_tests PRIVATE phongd::renderer GTest::gtest_main PkgConfig::OIIO phongd_warnings)
target_include_directories(phongd_gl_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(phongd_gl_tests PRIVATE PHONGD_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden"
                                                   PHONGD_BUDGET_DIR="${CMAKE_CURRENT_SOURCE_DIR}/budget")
target_compile_definitions(phongd_gl_tests PRIVATE PHONGD_STABILITY_DIR="${CMAKE_CURRENT_SOURCE_DIR}/stability")
# A set of shards per backend, and the backend agreement one test per
# process, so that a failure names its backend. A process may hold both
# backends' contexts (BackendSwitchGLTest, in the EGL shards, makes both).
phongd_add_gtest_shards(NAME GLTests.egl TARGET phongd_gl_tests SHARDS 6
                        FILTER "-*osmesa*:Scenes/BackendAgreementGLTest.*")
phongd_add_gtest_shards(NAME GLTests.osmesa TARGET phongd_gl_tests SHARDS 6 FILTER "*osmesa*")
gtest_discover_tests(phongd_gl_tests TEST_FILTER "Scenes/BackendAgreementGLTest.*" DISCOVERY_TIMEOUT 60
                     NO_PRETTY_VALUES PROPERTIES TIMEOUT 120)

# The stability catalogue (tests/stability/catalogue.json): listed when ctest
# runs (PRE_TEST), so that a case added to the catalogue is a test without a rebuild.
add_executable(phongd_stability_tests StabilityGLTest.cpp)
target_link_libraries(phongd_stability_tests PRIVATE phongd::renderer phongd::server GTest::gtest_main PkgConfig::OIIO
                      phongd_warnings)
target_include_directories(phongd_stability_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(phongd_stability_tests PRIVATE PHONGD_STABILITY_DIR="${CMAKE_CURRENT_SOURCE_DIR}/stability")
gtest_discover_tests(phongd_stability_tests DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60 NO_PRETTY_VALUES
                     PROPERTIES TIMEOUT 300)

# The real phongd binary run as a user runs it: exit statuses, `phongd bench`.
add_executable(phongd_cli_tests BenchCommandGLTest.cpp CliGLTest.cpp CliMessagesGLTest.cpp CliProcess.cpp)
target_link_libraries(phongd_cli_tests PRIVATE GTest::gtest_main nlohmann_json::nlohmann_json phongd_warnings)
target_include_directories(phongd_cli_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(phongd_cli_tests PRIVATE PHONGD_BINARY="$<TARGET_FILE:phongd>"
                          PHONGD_TEXTBOOK_SCENE="${PROJECT_SOURCE_DIR}/docs/textbook-sphere.json"
                          PHONGD_ACCURACY_DOC="${PROJECT_SOURCE_DIR}/docs/accuracy.md")
add_dependencies(phongd_cli_tests phongd)
phongd_add_gtest_shards(NAME CliGLTests TARGET phongd_cli_tests SHARDS 3)

# The real server, started per suite and driven with curl and raw sockets.
if(CURL_PROGRAM)
add_executable(phongd_http_tests HttpGLTest.cpp HttpContractGLTest.cpp LoadGLTest.cpp QueueGLTest.cpp HttpLimitsGLTest.cpp MetricsGLTest.cpp UnreadyGLTest.cpp
               ServerProcess.cpp CliProcess.cpp HighlightWarningGLTest.cpp ServeStartGLTest.cpp FileSetGLTest.cpp
               AssetCorpusGLTest.cpp VerifyHttpGLTest.cpp RandomScenes.cpp)
target_link_libraries(phongd_http_tests PRIVATE GTest::gtest_main nlohmann_json::nlohmann_json PkgConfig::OIIO
                      phongd::api phongd::plan phongd_warnings)
# api: the mesh files the tests write; plan: the predictions the deadline
# tests size their scenes by (AdmissionPrediction.h).
target_include_directories(phongd_http_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(phongd_http_tests PRIVATE PHONGD_BINARY="$<TARGET_FILE:phongd>"
                          PHONGD_TEXTBOOK_SCENE="${PROJECT_SOURCE_DIR}/docs/textbook-sphere.json"
                          PHONGD_OPENAPI_DOCUMENT="${PROJECT_SOURCE_DIR}/api/openapi.json"
                          PHONGD_STABILITY_DIR="${CMAKE_CURRENT_SOURCE_DIR}/stability"
                          PHONGD_ASSET_CORPUS="/usr/share/assimp/models")
add_dependencies(phongd_http_tests phongd)
# A hostile client's requests: labels, conditional POSTs, the protocol's corners.
target_sources(phongd_http_tests PRIVATE HardeningGLTest.cpp)
add_test(NAME HardeningGLTest COMMAND phongd_http_tests --gtest_filter=HardeningGLTest.*:HardeningPerClientGLTest.*)
set_tests_properties(HardeningGLTest PROPERTIES TIMEOUT 300)
# Meshes uploaded once (PUT /v1/meshes) and named by id.
target_sources(phongd_http_tests PRIVATE MeshUploadGLTest.cpp)
add_test(NAME MeshUploadGLTest COMMAND phongd_http_tests --gtest_filter=MeshUploadGLTest.*)
set_tests_properties(MeshUploadGLTest PROPERTIES TIMEOUT 120)
# A body read under the render deadline, refused by its length, read away once refused.
target_sources(phongd_http_tests PRIVATE BodyDeadlineGLTest.cpp)
add_test(NAME BodyDeadlineGLTest COMMAND phongd_http_tests --gtest_filter=BodyDeadlineGLTest.*)
set_tests_properties(BodyDeadlineGLTest PROPERTIES TIMEOUT 120)
# The parse under the request's deadline.
target_sources(phongd_http_tests PRIVATE ParseBudgetGLTest.cpp)
add_test(NAME ParseBudgetGLTest COMMAND phongd_http_tests --gtest_filter=ParseBudgetGLTest.*)
set_tests_properties(ParseBudgetGLTest PROPERTIES TIMEOUT 120)
foreach(suite HttpApiGLTest HttpContractGLTest HttpConcurrencyGLTest HttpDeadlineGLTest LoadSlowClientsGLTest
              LoadCancelGLTest LoadProtocolGLTest LoadShutdownGLTest HttpQueueGLTest HttpLimitsGLTest
              MetricsGLTest LoadUnreadyGLTest HighlightWarningGLTest ServeStartGLTest FileSetHttpGLTest
              FileSetCliGLTest AssetCorpusGLTest VerifyHttpGLTest VerifyDeadlineHttpGLTest)
  add_test(NAME ${suite} COMMAND phongd_http_tests --gtest_filter=${suite}.*)
  set_tests_properties(${suite} PROPERTIES TIMEOUT 300)
endforeach()
set_tests_properties(AssetCorpusGLTest PROPERTIES COST 1000)  # two minutes: started early, as DocPicturesGLTest
endif()  # CURL_PROGRAM

# The API contract: api/openapi.json (valid OpenAPI 3.1) and its scene schema
# against the parser (without --serve, through `phongd plan`). node and
# tests/contract/node_modules come from scripts/setup.sh.
# Through a real `phongd serve` (its 422s, and the documents it serves), so
# "GL" in the name: the server makes GL contexts.
if(NODE_PROGRAM)
  add_test(NAME SceneContractGLTest
           COMMAND ${NODE_PROGRAM} ${CMAKE_CURRENT_SOURCE_DIR}/contract/contract.js --phongd $<TARGET_FILE:phongd> --serve)
  set_tests_properties(SceneContractGLTest PROPERTIES TIMEOUT 300)
endif()

# The playground page in headless Chromium (Debian's, driven by playwright-core
# from web/node_modules; both from scripts/setup.sh), against a real phongd
# serve. Screenshots of each step land in the build folder.
if(PHONGD_TEST_BROWSER)
  add_test(NAME PlaygroundBrowserGLTest
           COMMAND ${NODE_PROGRAM} ${CMAKE_CURRENT_SOURCE_DIR}/browser/playground.js --phongd $<TARGET_FILE:phongd>
                   --screenshots ${CMAKE_CURRENT_BINARY_DIR}/playground-screenshots)
  set_tests_properties(PlaygroundBrowserGLTest PROPERTIES TIMEOUT 300)
endif()

# The oracle shares no code with what it judges (tests/ReferenceIncludes.cmake).
add_test(NAME ReferenceSharesNoCodeWithTheGLPath
         COMMAND ${CMAKE_COMMAND} -DREFERENCE_DIR=${PROJECT_SOURCE_DIR}/reference
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/ReferenceIncludes.cmake)

# The docs' pictures as the code renders them on llvmpipe, with their PNG
# colour tags: those of docs/images/pictures.json and the model pictures of
# docs/assets.md, every one, and a sample of the stability catalogue's drawn
# afresh each run from a seed the output prints (bench/doc_pictures.py --check
# --all compares them all); and a generator for every file of docs/images/
# (bench/doc_pictures.py says how exact, and why). Skipped (77) where the
# renderer is not llvmpipe.
if(Python3_EXECUTABLE)
  add_test(NAME DocPicturesGLTest
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/bench/doc_pictures.py --check --phongd $<TARGET_FILE:phongd>)
  # A minute or more on two cores: a high COST starts it early in a fresh build
  # folder (ctest has no times of its own yet), not last and alone.
  set_tests_properties(DocPicturesGLTest PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900 COST 1000)
endif()

# The figures program's render step (bench/figures/render.py) on a stored
# results file: the same results give the same docs, byte for byte, and only
# the marked blocks change (python3 -m unittest, standard library only).
if(Python3_EXECUTABLE)
  add_test(NAME FiguresRenderTest COMMAND ${Python3_EXECUTABLE} -m unittest tests/FiguresRenderTest.py
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  # The docs' figures at two git revisions side by side (bench/figures/compare.py),
  # read from a small git repository the test makes.
  add_test(NAME FiguresCompareTest COMMAND ${Python3_EXECUTABLE} -m unittest tests/FiguresCompareTest.py
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  # The Server every bench program starts phongd with (bench/figures/server.py).
  add_test(NAME FiguresServerGLTest COMMAND ${Python3_EXECUTABLE} -m unittest tests/FiguresServerGLTest.py
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(FiguresServerGLTest PROPERTIES ENVIRONMENT PHONGD=$<TARGET_FILE:phongd>)
endif()

# The commit a build outside git reports (the container's PHONGD_COMMIT): in
# a folder outside this checkout (/tmp), one per build folder.
string(MD5 _build_commit_work "${CMAKE_CURRENT_BINARY_DIR}")
add_test(NAME BuildCommitOutsideGit
         COMMAND ${CMAKE_COMMAND} -DBUILD_COMMIT=${PROJECT_SOURCE_DIR}/cmake/BuildCommit.cmake
                 -DWORK=/tmp/phongd-build-commit-${_build_commit_work} -P ${CMAKE_CURRENT_SOURCE_DIR}/BuildCommitTest.cmake)

# The container image (docker/Dockerfile) built with podman and run: the host
# binary's pixels through the published port, not root, SIGTERM to exit 0
# (docker/test/container_image.sh). Its time is mostly building phongd again
# inside the image (downloads, then the compiler): a high COST starts it first,
# so that the rest of the suite runs beside it rather than after it.
if(PHONGD_TEST_CONTAINERS)
  add_test(NAME ContainerImageGLTest COMMAND ${PROJECT_SOURCE_DIR}/docker/test/container_image.sh $<TARGET_FILE:phongd>)
  set_tests_properties(ContainerImageGLTest PROPERTIES TIMEOUT 1500 COST 100000)
endif()

# Every test program compiled in batches of test files, one translation unit
# each (CMake's unity build). A test file is mostly GoogleTest's and
# nlohmann-json's templates: compiled one file at a time, each file parses the
# same headers and emits the same instantiations again. Six core test files
# take 20.7 s of a core one by one and 7.9 s as one unit (GCC 12, -O1). The
# price: a batch is one namespace, so two test files may not both define the
# same name at file scope, anonymous namespace included (the compiler says so
# when they do: give one of them a name of its own, or share it through a
# header); and a file that forgets an include may compile only in its batch
# (-DPHONGD_TEST_UNITY_BUILD=OFF compiles the files one by one, and finds it).
option(PHONGD_TEST_UNITY_BUILD "Compile the test programs in batches of files (faster builds)" ON)
if(PHONGD_TEST_UNITY_BUILD)
  get_property(_phongd_test_targets DIRECTORY PROPERTY BUILDSYSTEM_TARGETS)
  foreach(target IN LISTS _phongd_test_targets)
    get_target_property(_type ${target} TYPE)
    if(_type STREQUAL "EXECUTABLE")
      set_target_properties(${target} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
    endif()
  endforeach()
endif()
