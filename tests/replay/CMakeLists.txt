# Sampling rates are the benchmark's (bench/sacher_bench: replay section), not a test's.
sacher_add_test(test_replay
  SOURCES test_replay_storage.cpp test_samplers.cpp test_n_step.cpp test_replay_file.cpp
  LIBS sacher::envs)
