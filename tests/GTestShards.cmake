# phongd_add_gtest_shards(NAME TARGET SHARDS [FILTER expr] [TIMEOUT seconds])
#
# A GoogleTest binary as SHARDS ctest tests, NAME.1of<SHARDS> …, each one
# process running its share of the tests FILTER selects (GoogleTest's own
# sharding: GTEST_TOTAL_SHARDS and GTEST_SHARD_INDEX deal the tests out in
# turn, so a long suite's tests spread over the shards). A test per process
# (gtest_discover_tests) pays the binary's start-up once per test, about half
# a second each on two cores, more than most of the tests take; a few shards
# per binary still keep both cores busy under `ctest -j2`. A failing shard's
# output ends with GoogleTest's list of the tests that failed; to run one
# test alone: build/tests/<binary> --gtest_filter=Suite.Test.
function(phongd_add_gtest_shards)
  cmake_parse_arguments(PARSE_ARGV 0 arg "" "NAME;TARGET;SHARDS;FILTER;TIMEOUT" "")
  if(NOT arg_FILTER)
    set(arg_FILTER "*")
  endif()
  if(NOT arg_TIMEOUT)
    set(arg_TIMEOUT 900)
  endif()
  math(EXPR last "${arg_SHARDS} - 1")
  foreach(index RANGE ${last})
    math(EXPR number "${index} + 1")
    set(name "${arg_NAME}.${number}of${arg_SHARDS}")
    add_test(NAME ${name} COMMAND ${arg_TARGET} "--gtest_filter=${arg_FILTER}")
    set_tests_properties(${name} PROPERTIES TIMEOUT ${arg_TIMEOUT}
                         ENVIRONMENT "GTEST_TOTAL_SHARDS=${arg_SHARDS};GTEST_SHARD_INDEX=${index}")
  endforeach()
endfunction()
