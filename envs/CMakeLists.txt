# sacher::envs: torch-free goal environments (interface, UAV landing, toy point mass, checker).
file(GLOB SACHER_ENVS_SOURCES CONFIGURE_DEPENDS src/*.cpp)
if(NOT SACHER_ENVS_SOURCES)
  return()
endif()
add_library(sacher_envs STATIC ${SACHER_ENVS_SOURCES})
add_library(sacher::envs ALIAS sacher_envs)
target_include_directories(sacher_envs PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(sacher_envs PUBLIC sacher::core)
sacher_warnings(sacher_envs)
# Position-independent: the Python package's module links it.
set_target_properties(sacher_envs PROPERTIES POSITION_INDEPENDENT_CODE ON)
