# sacher_bench: the figures of design/performance.md in one single-threaded run (README.md).
# It times the autograd oracle of the tests beside the production updates.
add_executable(sacher_bench sacher_bench.cpp ${PROJECT_SOURCE_DIR}/tests/agents/autograd_learners.cpp)
target_include_directories(sacher_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/agents
                                                ${PROJECT_SOURCE_DIR}/agents/src)
target_link_libraries(sacher_bench PRIVATE sacher::experiments sacher::agents sacher::envs
                                           sacher::control sacher::core CLI11::CLI11 ${CMAKE_DL_LIBS})
sacher_warnings(sacher_bench)
