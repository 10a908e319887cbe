# Agent suites on fake batches (no environment). Four torch translation units: each costs ~30 s.
# autograd_learners.cpp holds the autograd learners the library's are checked against;
# it uses the library's private checkpoint and plumbing headers (agents/src/checkpoint.h, agent_io.h).
sacher_add_test(test_agents SHARDS 3 SOURCES test_agents_update.cpp test_agents_export.cpp
                test_agents_reference.cpp autograd_learners.cpp
                LIBS sacher::agents sacher::envs)
target_include_directories(test_agents PRIVATE ${PROJECT_SOURCE_DIR}/agents/src)
# The update kernels and the loss operations alone (torch-free: builds in seconds).
sacher_add_test(test_kernels SHARDS 1 SOURCES test_kernels.cpp test_losses.cpp LIBS sacher::agents)
target_include_directories(test_kernels PRIVATE ${PROJECT_SOURCE_DIR}/agents/src)
