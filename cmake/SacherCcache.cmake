# Use ccache when present: torch translation units take ~30 s each to parse.
find_program(SACHER_CCACHE ccache)
if(SACHER_CCACHE)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${SACHER_CCACHE})
endif()
