sacher_add_test(test_core SOURCES test_config.cpp test_core_util.cpp test_stats.cpp test_tensorboard.cpp
  LIBS sacher::core)
