sacher_add_test(test_core SOURCES test_config.cpp test_core_util.cpp LIBS sacher::core)
