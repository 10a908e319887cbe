sacher_add_test(test_envs SOURCES test_uav_env.cpp test_uav_features.cpp test_point_env.cpp
  test_uav_forced_collision.cpp
  LIBS sacher::envs)
