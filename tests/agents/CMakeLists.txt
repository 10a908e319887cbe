# Agent suites on fake batches (no environment). Three torch translation units: each costs ~30 s.
sacher_add_test(test_agents SOURCES test_agents_update.cpp test_agents_export.cpp
                test_agents_fast.cpp
                LIBS sacher::agents sacher::envs)
