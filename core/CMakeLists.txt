# sacher::core: torch-free foundations (checks, config, rng, files, csv, logging, replay).
file(GLOB SACHER_CORE_SOURCES CONFIGURE_DEPENDS src/*.cpp)
add_library(sacher_core STATIC ${SACHER_CORE_SOURCES})
add_library(sacher::core ALIAS sacher_core)
target_include_directories(sacher_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(sacher_core PUBLIC yaml-cpp spdlog::spdlog Threads::Threads)
sacher_warnings(sacher_core)
# Position-independent: the Python package's module links it.
set_target_properties(sacher_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
