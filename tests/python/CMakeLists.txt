# The Python package's tests (pytest), run by ctest against the package in <build>/python.
if(NOT TARGET _sacher)
  return()
endif()
add_executable(sacher_env_trace env_trace.cpp)
target_link_libraries(sacher_env_trace PRIVATE sacher::envs)
sacher_warnings(sacher_env_trace)

find_program(SACHER_DEBIAN_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT SACHER_DEBIAN_PYTHON)
  find_program(SACHER_DEBIAN_PYTHON python3 REQUIRED)
endif()
add_test(NAME python_package
         COMMAND ${SACHER_DEBIAN_PYTHON} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(python_package PROPERTIES TIMEOUT 600
  ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;SACHER_ENV_TRACE=$<TARGET_FILE:sacher_env_trace>;SACHER_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
