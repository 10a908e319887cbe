# sacher::agents: LibTorch networks, SAC / DDPG / TD3, checkpoints, TorchScript export.
file(GLOB SACHER_AGENTS_SOURCES CONFIGURE_DEPENDS src/*.cpp)
if(NOT SACHER_AGENTS_SOURCES)
  return()
endif()
add_library(sacher_agents STATIC ${SACHER_AGENTS_SOURCES})
add_library(sacher::agents ALIAS sacher_agents)
target_include_directories(sacher_agents PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(sacher_agents PUBLIC sacher::core ${TORCH_LIBRARIES})
sacher_warnings(sacher_agents)
# The update kernels: sqrt without errno vectorises (results are the same); no contraction into
# fused multiply-adds, so that the AVX-512, AVX2 and baseline builds give the same bits; no note
# that 32-byte vectors pass differently without AVX (they only cross inlined helpers).
set_source_files_properties(src/flat_kernels.cpp PROPERTIES COMPILE_OPTIONS
                            "-fno-math-errno;-ffp-contract=off;-Wno-psabi")
# The updates find LibTorch's BLAS product with dlsym.
target_link_libraries(sacher_agents PRIVATE ${CMAKE_DL_LIBS})
