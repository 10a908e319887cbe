sacher_add_test(test_core SOURCES core/test_config.cpp LIBS sacher::core)
