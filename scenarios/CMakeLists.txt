add_library(scenarios
  src/overrides.cpp
  src/metrics.cpp
  src/recorder.cpp
  src/snapshot.cpp
  src/scenario.cpp
  src/log_source.cpp
  src/run_consumers.cpp
  src/runner.cpp
  src/run_outputs.cpp
  src/camera_input.cpp
  src/localizer_run.cpp
  src/team_input.cpp
  src/camera_wiring.cpp
  src/calibration_collector.cpp
  src/estimate_at.cpp
  src/confidence.cpp
  src/position_history.cpp
  src/self_calibration.cpp
)
target_include_directories(scenarios PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_definitions(scenarios PRIVATE DSMCL_VERSION_STRING="${PROJECT_VERSION}")
target_link_libraries(scenarios PUBLIC world run_folder localization sim sim_logs)
