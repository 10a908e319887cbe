# sacher_bench: the figures of design/performance.md in one single-threaded run (README.md).
add_executable(sacher_bench sacher_bench.cpp)
target_link_libraries(sacher_bench PRIVATE sacher::experiments sacher::agents sacher::envs
                                           sacher::control sacher::core CLI11::CLI11 ${CMAKE_DL_LIBS})
sacher_warnings(sacher_bench)
