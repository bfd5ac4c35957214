add_executable(scenarios_tests
  overrides_test.cpp
  metrics_test.cpp
  fit_figures_test.cpp
  recorder_test.cpp
  snapshot_test.cpp
  scenario_loader_test.cpp
  camera_config_test.cpp
  out_dir_test.cpp
  position_history_test.cpp
  estimate_at_test.cpp
  confidence_test.cpp
)
target_link_libraries(scenarios_tests PRIVATE scenarios test_common GTest::gtest_main GTest::gmock)
gtest_discover_tests(scenarios_tests DISCOVERY_TIMEOUT 60)

# The run folder's schema (scenarios/run_folder), linked alone: it needs no simulator.
add_executable(run_folder_tests run_folder_test.cpp)
target_link_libraries(run_folder_tests PRIVATE run_folder test_common GTest::gtest_main)
gtest_discover_tests(run_folder_tests DISCOVERY_TIMEOUT 60)

# Whole runs of the shipped scenarios (tens of seconds): a separate executable.
add_executable(scenario_runs_tests scenario_runs_test.cpp camera_runs_test.cpp self_calibration_test.cpp camera_fusion_test.cpp
               paper_office_test.cpp record_replay_test.cpp study_cameras_test.cpp
               shipped_smoke_test.cpp team_runs_test.cpp)
target_link_libraries(scenario_runs_tests PRIVATE scenarios test_common GTest::gtest_main)
gtest_discover_tests(scenario_runs_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS scenario TIMEOUT ${DSMCL_RUN_TEST_TIMEOUT})
