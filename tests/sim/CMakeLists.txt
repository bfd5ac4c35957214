add_executable(sim_tests
  seeding_test.cpp
  laser_noise_test.cpp
  odometry_noise_test.cpp
  controllers_test.cpp
  convex_pieces_test.cpp
  obstacle_path_test.cpp
  config_test.cpp
  simulator_motion_test.cpp
  simulator_sensors_test.cpp
  simulator_stream_test.cpp
  determinism_test.cpp
  camera_sensors_test.cpp
  path_planner_test.cpp
  coverage_route_test.cpp
  calibration_drive_test.cpp
  physics_ray_cast_test.cpp
  simulator_team_test.cpp
)
# physics.h (sim's private Box2D wrapper, no Box2D types in it) for the ray-cast oracle test.
target_include_directories(sim_tests PRIVATE ${PROJECT_SOURCE_DIR}/sim/src)
target_link_libraries(sim_tests PRIVATE sim test_common GTest::gtest_main GTest::gmock)
gtest_discover_tests(sim_tests DISCOVERY_TIMEOUT 60)
