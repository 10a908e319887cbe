# The figure script (Fig. 2 and Fig. 3) on a fake run folder; Debian's python3 has matplotlib.
find_program(SACHER_DEBIAN_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT SACHER_DEBIAN_PYTHON)
  find_program(SACHER_DEBIAN_PYTHON python3 REQUIRED)
endif()
add_test(NAME plot_report COMMAND ${SACHER_DEBIAN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_plot_report.py)
set_tests_properties(plot_report PROPERTIES TIMEOUT 300)
add_test(NAME plot_study COMMAND ${SACHER_DEBIAN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_study.py)
set_tests_properties(plot_study PROPERTIES TIMEOUT 300)
