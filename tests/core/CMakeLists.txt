sacher_add_test(test_core SOURCES test_config.cpp LIBS sacher::core)
