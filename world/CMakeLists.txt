add_library(world
  src/pose2.cpp
  src/input_error.cpp
  src/input_file.cpp
  src/grid_limits.cpp
  src/yaml_reader.cpp
  src/geometry.cpp
  src/occupancy_grid.cpp
  src/map_server.cpp
  src/distance_field.cpp
  src/ray_cast.cpp
  src/generators.cpp
  src/generator_config.cpp
  src/map_canvas.cpp
  src/atomic_file.cpp
  src/mapping.cpp
  src/random.cpp
)
target_include_directories(world PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(world PUBLIC Eigen3::Eigen opencv_core opencv_imgproc opencv_imgcodecs ${DSMCL_YAML})
