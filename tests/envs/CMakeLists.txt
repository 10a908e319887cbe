sacher_add_test(test_envs SOURCES test_uav_env.cpp test_uav_features.cpp test_point_env.cpp
  test_uav_forced_collision.cpp test_parking_env.cpp
  test_classic_control.cpp test_bit_flipping.cpp test_uav_layouts.cpp test_uav_planner.cpp
  test_uav_search.cpp
  LIBS sacher::envs)
