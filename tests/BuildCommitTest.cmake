# cmake/BuildCommit.cmake outside a git checkout, as in the container build
# (its context has no .git): the commit named by PHONGD_COMMIT is the one the
# binary reports, "unknown" without one, and a value that is no commit (it
# would land in a C++ string literal) is refused. Run with cmake -P, with
# BUILD_COMMIT (the script) and WORK (an empty folder outside any checkout).
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")

function(generate commit out result)
  execute_process(COMMAND "${CMAKE_COMMAND}" -DSOURCE_DIR=${WORK} -DOUT=${out} -DVERSION=9.9.9
                          -DCOMMIT=${commit} -P "${BUILD_COMMIT}"
                  RESULT_VARIABLE status OUTPUT_QUIET ERROR_QUIET)
  set(${result} ${status} PARENT_SCOPE)
endfunction()

generate("0123456789ab" "${WORK}/named.cpp" status)
file(READ "${WORK}/named.cpp" named)
if(NOT status EQUAL 0 OR NOT named MATCHES "buildCommit\\(\\) { return \"0123456789ab\"; }")
  message(FATAL_ERROR "PHONGD_COMMIT=0123456789ab outside git gave (${status}):\n${named}")
endif()

generate("" "${WORK}/unnamed.cpp" status)
file(READ "${WORK}/unnamed.cpp" unnamed)
if(NOT status EQUAL 0 OR NOT unnamed MATCHES "buildCommit\\(\\) { return \"unknown\"; }")
  message(FATAL_ERROR "no PHONGD_COMMIT outside git gave (${status}):\n${unnamed}")
endif()

generate("abc\"def" "${WORK}/quoted.cpp" status)
if(status EQUAL 0 OR EXISTS "${WORK}/quoted.cpp")
  message(FATAL_ERROR "PHONGD_COMMIT with a quote was accepted")
endif()
message(STATUS "BuildCommit: PHONGD_COMMIT named outside git, unknown without, a quote refused")
