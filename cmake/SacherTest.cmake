# sacher_add_test(name SOURCES a.cpp b.cpp LIBS sacher::core ... [SHARDS n] [TIMEOUT s]): one
# gtest executable. Without SHARDS every test case is a ctest test of its own
# (gtest_discover_tests). With SHARDS, ctest runs the executable n times, as tests
# name/shard_i_of_n, each running every n-th case (GoogleTest's GTEST_TOTAL_SHARDS and
# GTEST_SHARD_INDEX): for executables that link LibTorch, whose start-up (~0.5 s a process)
# would otherwise be paid once per case. A failing shard's output names the failing cases; one
# case alone runs as `name --gtest_filter=Suite.Case`.
include(GoogleTest)
function(sacher_add_test name)
  cmake_parse_arguments(ARG "" "TIMEOUT;SHARDS" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE SACHER_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             SACHER_BINARY_DIR="${PROJECT_BINARY_DIR}")
  sacher_warnings(${name})
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 300)
  endif()
  if(NOT ARG_SHARDS)
    gtest_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                         PROPERTIES TIMEOUT ${ARG_TIMEOUT} DISCOVERY_TIMEOUT 60)
    return()
  endif()
  math(EXPR last "${ARG_SHARDS} - 1")
  foreach(index RANGE ${last})
    set(test_name ${name}/shard_${index}_of_${ARG_SHARDS})
    add_test(NAME ${test_name} COMMAND ${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(
      ${test_name} PROPERTIES TIMEOUT ${ARG_TIMEOUT}
      ENVIRONMENT "GTEST_TOTAL_SHARDS=${ARG_SHARDS};GTEST_SHARD_INDEX=${index}")
  endforeach()
endfunction()
