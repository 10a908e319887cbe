# Third-party packages, all from Debian 12 (scripts/setup.sh installs them).
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(spdlog REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
# Debian's libtorch-dev installs its CMake package under the multiarch directory.
find_package(Torch REQUIRED PATHS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/Torch /usr/share/cmake/Torch)
if(SACHER_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()
