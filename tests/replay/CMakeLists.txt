sacher_add_test(test_replay
  SOURCES test_replay_storage.cpp test_samplers.cpp test_n_step.cpp test_replay_file.cpp
          test_replay_speed.cpp
  LIBS sacher::envs)
