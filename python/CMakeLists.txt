# sacher's Python package, built into <build>/python/sacher: the compiled envs (_sacher, through
# pybind11, torch-free) beside the package's Python files, so that
#   PYTHONPATH=build/python python3 -c "import sacher"
# works after the build. Built for Debian's /usr/bin/python3, whose numpy the set-up installs.
if(NOT DEFINED PYTHON_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(PYTHON_EXECUTABLE /usr/bin/python3)
endif()
find_package(pybind11 CONFIG QUIET)
if(NOT pybind11_FOUND)
  message(WARNING "pybind11 not found (Debian: pybind11-dev python3-pybind11): no Python package")
  return()
endif()

set(SACHER_PYTHON_DIR ${CMAKE_BINARY_DIR}/python/sacher)
pybind11_add_module(_sacher src/sacher_module.cpp)
target_link_libraries(_sacher PRIVATE sacher::envs)
set_target_properties(_sacher PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${SACHER_PYTHON_DIR})
sacher_warnings(_sacher)

# The package's Python files, copied when they change; _build.py tells the package where the
# `sacher` program and the source tree are (sacher.run, report and eval call the program).
file(GLOB SACHER_PYTHON_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/sacher/*.py)
set(copied)
foreach(file ${SACHER_PYTHON_FILES})
  get_filename_component(name ${file} NAME)
  add_custom_command(OUTPUT ${SACHER_PYTHON_DIR}/${name}
                     COMMAND ${CMAKE_COMMAND} -E copy_if_different ${file} ${SACHER_PYTHON_DIR}/${name}
                     DEPENDS ${file} COMMENT "python/sacher/${name}")
  list(APPEND copied ${SACHER_PYTHON_DIR}/${name})
endforeach()
file(GENERATE OUTPUT ${SACHER_PYTHON_DIR}/_build.py CONTENT
"\"\"\"Where this build of sacher lives (written by CMake).\"\"\"
SACHER_EXE = \"$<TARGET_FILE:sacher>\"
SOURCE_DIR = \"${PROJECT_SOURCE_DIR}\"
")
add_custom_target(sacher_python ALL DEPENDS ${copied} _sacher sacher)
