sacher_add_test(test_control
  SOURCES test_multirotor.cpp test_backstepping.cpp test_reference.cpp test_tracking.cpp
          test_tracking_config.cpp
  LIBS sacher::control sacher::envs)
