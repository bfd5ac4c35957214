# The office driver shared by the filter tests and the benchmarks.
add_library(localization_test_driver STATIC office_driver.cpp filter_runs.cpp)
target_include_directories(localization_test_driver PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(localization_test_driver PUBLIC localization world)

add_executable(localization_tests
  # The tree of localization/, file for file
  mcl_test.cpp
  belief_test.cpp
  particles_test.cpp
  estimate_test.cpp
  free_space_test.cpp
  config_test.cpp
  thread_pool_test.cpp
  motion/odometry_model_test.cpp
  motion/odometry_history_test.cpp
  motion/odometry_track_test.cpp
  sensor/laser_model_test.cpp
  sensor/likelihood_field_test.cpp
  sensor/beam_model_test.cpp
  sensor/ray_table_exact_test.cpp
  sensor/occluded_beams_test.cpp
  sensor/detection_model_test.cpp
  sensor/negative_update_test.cpp
  sensor/camera_detection_test.cpp
  sensor/camera_non_detection_test.cpp
  sensor/pose_likelihood_test.cpp
  sensor/measurement_models_test.cpp
  sensor/team_density_test.cpp
  sensor/robot_detection_test.cpp
  policies/team_exchange_test.cpp
  policies/tracking_field_test.cpp
  policies/occlusion_test.cpp
  policies/odometry_check_test.cpp
  policies/tempering_test.cpp
  policies/augmented_mcl_test.cpp
  policies/sample_size_test.cpp
  policies/resampling_test.cpp
  policies/resampler_test.cpp
  policies/sensor_resetting_test.cpp
  # The whole filter on the office driver, and its golden hashes
  filter_test.cpp
  detection_filter_test.cpp
  filter_golden_test.cpp
)
target_link_libraries(localization_tests PRIVATE localization_test_driver test_common GTest::gtest_main GTest::gmock)
gtest_discover_tests(localization_tests DISCOVERY_TIMEOUT 60)

# The 20-seed global-localization and kidnap tests, the beam model, the
# Intel lab log: a few seconds each.
add_executable(localization_slow_tests filter_slow_test.cpp intel_lab_test.cpp)
target_link_libraries(localization_slow_tests PRIVATE localization_test_driver test_common GTest::gtest_main)
gtest_discover_tests(localization_slow_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS slow TIMEOUT ${DSMCL_RUN_TEST_TIMEOUT})
