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
  src/ray_cast_avx512.cpp
  src/ray_cast_avx2.cpp
  src/generators.cpp
  src/generator_config.cpp
  src/map_canvas.cpp
  src/atomic_file.cpp
  src/mapping.cpp
  src/random.cpp
  src/portable_math.cpp
  src/cpu_features.cpp
  src/image_codecs.cpp
  src/png_encoder.cpp
  src/decimal_text.cpp
  src/visibility_raster.cpp
)
target_include_directories(world PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(world PUBLIC Eigen3::Eigen opencv_core opencv_imgproc ${DSMCL_YAML} PRIVATE PNG::PNG ${CMAKE_DL_LIBS})

# OpenCV's image codecs live in a module loaded on first use (src/image_codecs.h
# says why); world finds it at its build path.
add_library(dsmcl_image_codecs MODULE src/image_codecs_module.cpp)
target_link_libraries(dsmcl_image_codecs PRIVATE opencv_core opencv_imgcodecs)
add_dependencies(world dsmcl_image_codecs)
target_compile_definitions(world PRIVATE DSMCL_IMAGE_CODECS_MODULE="$<TARGET_FILE:dsmcl_image_codecs>")
