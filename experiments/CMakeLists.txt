# sacher::experiments: trainer loop, evaluation, multi-trial runner; the `sacher` command.
file(GLOB SACHER_EXPERIMENTS_SOURCES CONFIGURE_DEPENDS src/*.cpp)
if(NOT SACHER_EXPERIMENTS_SOURCES)
  return()
endif()
