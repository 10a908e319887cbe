# sacher_add_test(name SOURCES a.cpp b.cpp LIBS sacher::core ...): one gtest executable,
# every test case registered with ctest through gtest_discover_tests.
include(GoogleTest)
function(sacher_add_test name)
  cmake_parse_arguments(ARG "" "TIMEOUT" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE SACHER_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             SACHER_BINARY_DIR="${PROJECT_BINARY_DIR}")
  sacher_warnings(${name})
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 300)
  endif()
  gtest_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                       PROPERTIES TIMEOUT ${ARG_TIMEOUT} DISCOVERY_TIMEOUT 60)
endfunction()
