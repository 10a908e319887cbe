# One folder of suites per module, each registered through sacher_add_test (cmake/SacherTest.cmake).
# Torch tests are grouped into few executables: each torch translation unit costs ~30 s to parse.
foreach(module core envs control replay agents slurm experiments plots python)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()

# The sources keep .clang-format's layout (clang-format from scripts/setup.sh).
add_test(NAME format_check COMMAND ${PROJECT_SOURCE_DIR}/scripts/check_format.sh)
# agents/ and experiments/ in layers whose includes run one way (scripts/check_layers.py).
add_test(NAME include_layers COMMAND python3 ${PROJECT_SOURCE_DIR}/scripts/check_layers.py)
