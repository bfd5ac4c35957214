add_executable(cameras_tests
  camera_model_test.cpp
  visibility_test.cpp
  scene_renderer_test.cpp
  marker_detector_test.cpp
  detector_evaluation_test.cpp
  analytic_detector_test.cpp
  floor_detection_test.cpp
  training_test.cpp
  scene_mesh_test.cpp
  calibration_test.cpp
  calibration_accuracy_test.cpp
  detection_model_test.cpp
  calibration_file_test.cpp
  calibration_collector_test.cpp
  online_calibration_test.cpp
  camera_pipeline_test.cpp
)
# scene_mesh_test reaches the renderer's internal mesh header.
target_include_directories(cameras_tests PRIVATE ${PROJECT_SOURCE_DIR}/cameras/src)
target_link_libraries(cameras_tests PRIVATE cameras test_common GTest::gtest_main GTest::gmock)
gtest_discover_tests(cameras_tests DISCOVERY_TIMEOUT 60
  PROPERTIES ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp")
