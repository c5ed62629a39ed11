cmake_minimum_required(VERSION 3.20)
project(phongd VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(PHONGD_BUILD_TESTS "Build phongd's tests" ON)
option(PHONGD_BUILD_BENCH "Build phongd's benchmarks" ON)
# The libFuzzer targets (fuzz/), a build of their own with clang: off for a
# build that needs no fuzzing, such as CI's sanitizer build of the unit tests.
option(PHONGD_BUILD_FUZZ "Build phongd's libFuzzer targets and their tests (needs clang++)" ON)
# AddressSanitizer and UndefinedBehaviorSanitizer over every target, for a
# Debug build of the tests: cmake -B build-asan -DCMAKE_BUILD_TYPE=Debug -DPHONGD_SANITIZE=ON
option(PHONGD_SANITIZE "Build with ASan and UBSan (use with CMAKE_BUILD_TYPE=Debug)" OFF)
if(PHONGD_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
set(PHONGD_HTTPLIB_DIR "${PROJECT_SOURCE_DIR}/.deps/cpp-httplib" CACHE PATH
    "Folder holding a current cpp-httplib's httplib.h (scripts/setup.sh fetches it)")

# Warnings every phongd target builds with.
add_library(phongd_warnings INTERFACE)
target_compile_options(phongd_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                       -Wno-sign-conversion)

find_package(glm REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
# OpenImageIO through pkg-config: bookworm's CMake package of it names an
# OpenCV include folder and Python modules that its -dev package does not bring.
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO>=2.4)
find_package(CLI11 REQUIRED)
find_package(spdlog REQUIRED)

# cpp-httplib, header-only. Versions before 0.41 fail request-smuggling, range
# and header-flood attacks, so an older header is refused outright.
set(PHONGD_HTTPLIB_MIN_VERSION 0.41.0)
if(NOT EXISTS "${PHONGD_HTTPLIB_DIR}/httplib.h")
  message(FATAL_ERROR "cpp-httplib not found in ${PHONGD_HTTPLIB_DIR}: run scripts/setup.sh")
endif()
file(STRINGS "${PHONGD_HTTPLIB_DIR}/httplib.h" _httplib_version_line
     REGEX "^#define CPPHTTPLIB_VERSION \"[0-9.]+\"")
string(REGEX MATCH "[0-9]+\\.[0-9]+\\.[0-9]+" PHONGD_HTTPLIB_VERSION "${_httplib_version_line}")
if(PHONGD_HTTPLIB_VERSION VERSION_LESS PHONGD_HTTPLIB_MIN_VERSION)
  message(FATAL_ERROR "cpp-httplib ${PHONGD_HTTPLIB_VERSION} is too old: phongd needs "
                      "${PHONGD_HTTPLIB_MIN_VERSION} or newer (run scripts/setup.sh)")
endif()
message(STATUS "cpp-httplib ${PHONGD_HTTPLIB_VERSION} from ${PHONGD_HTTPLIB_DIR}")
# Its declarations in a header, its implementation compiled once
# (cmake/HttplibSplit.cmake says why and how).
include(cmake/HttplibSplit.cmake)
set(_httplib_split "${CMAKE_BINARY_DIR}/httplib-split")
phongd_split_httplib("${PHONGD_HTTPLIB_DIR}/httplib.h" "${_httplib_split}")
add_library(phongd_httplib STATIC "${_httplib_split}/httplib.cc")
target_include_directories(phongd_httplib SYSTEM PUBLIC "${_httplib_split}")
target_link_libraries(phongd_httplib PUBLIC Threads::Threads)
# httplib listens with a backlog of 5: a burst of connections past it waits
# for SYN retries (1 s, 3 s, ...) before phongd even sees it. The kernel caps
# it at net.core.somaxconn. Public, so that every user of the header sees the
# same configuration as its compiled implementation.
target_compile_definitions(phongd_httplib PUBLIC CPPHTTPLIB_LISTEN_BACKLOG=1024)
# A body is read in pieces of this size (a buffer on the connection thread's
# stack, 8 MiB): 16 KiB made an inline mesh's 1.5 MB some hundred reads.
target_compile_definitions(phongd_httplib PUBLIC "CPPHTTPLIB_RECV_BUFSIZ=size_t(262144u)")

# A frame's stages, one library each (README.md, "Layout").
add_subdirectory(api)
add_subdirectory(frame)
add_subdirectory(geometry)
add_subdirectory(plan)
add_subdirectory(image)
add_subdirectory(reference)
add_subdirectory(shaders)
add_subdirectory(gl)
add_subdirectory(compare)
add_subdirectory(http)
add_subdirectory(cli)
# Every stage of a frame, and the service with the command line, each as one
# target: for the tests and benchmarks that use them all.
add_library(phongd_renderer INTERFACE)
target_link_libraries(phongd_renderer INTERFACE phongd::compare phongd::gl phongd::reference phongd::image
                      phongd::plan phongd::geometry phongd::frame phongd::api)
add_library(phongd::renderer ALIAS phongd_renderer)
add_library(phongd_server INTERFACE)
target_link_libraries(phongd_server INTERFACE phongd::http phongd::cli phongd::bench_command)
add_library(phongd::server ALIAS phongd_server)

if(PHONGD_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(PHONGD_BUILD_FUZZ)
  add_subdirectory(fuzz)
endif()
if(PHONGD_BUILD_BENCH)
  add_subdirectory(bench)
endif()

# Which libraries a stage may link: the reference no planner nor GL, the
# planner no GL (cmake/LinkRules.cmake).
include(cmake/LinkRules.cmake)
