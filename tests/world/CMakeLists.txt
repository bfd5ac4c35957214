add_executable(world_tests
  pose2_test.cpp
  yaml_reader_test.cpp
  visibility_raster_test.cpp
  geometry_test.cpp
  occupancy_grid_test.cpp
  map_server_test.cpp
  distance_field_test.cpp
  ray_cast_test.cpp
  generators_test.cpp
  map_canvas_test.cpp
  atomic_file_test.cpp
  mapping_test.cpp
  random_test.cpp
  robot_description_test.cpp
  portable_math_test.cpp
  png_encoder_test.cpp
  decimal_text_test.cpp
)
target_link_libraries(world_tests PRIVATE world test_common opencv_imgcodecs GTest::gtest_main GTest::gmock)
gtest_discover_tests(world_tests DISCOVERY_TIMEOUT 60)
