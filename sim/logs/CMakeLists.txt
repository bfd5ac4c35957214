# sim_logs: the real-log players (CARMEN text logs, ROS 1 and ROS 2 bags), a library of
# their own beside the simulator: they implement the same MeasurementSource
# (sim_source) and link world and the decompressors only, no Box2D, no
# OSMesa, no cameras/ (check: the link line of sim_logs_tests); the bags'
# compressed camera images decode through world's image codecs module.
# Headers: sim/logs/include/sim/logs/*.h, used as "sim/logs/carmen_log.h".
find_package(BZip2 REQUIRED)
pkg_check_modules(LZ4 REQUIRED IMPORTED_TARGET liblz4)
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)
pkg_check_modules(SQLITE3 REQUIRED IMPORTED_TARGET sqlite3)
add_library(sim_logs
  text_fields.cpp
  camera_detections.cpp
  carmen_records.cpp
  carmen_log.cpp
  carmen_writer.cpp
  log_map.cpp
  crc32.cpp
  decompress.cpp
  ros_bag.cpp
  ros_messages.cpp
  image_messages.cpp
  bag_stream.cpp
  ros_bag_player.cpp
  mcap_reader.cpp
  mcap_summary.cpp
  mcap_writer.cpp
  ros2_bag.cpp
  ros2_bag_player.cpp
  bag_info.cpp
)
target_include_directories(sim_logs PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sim_logs PUBLIC sim_source world Eigen3::Eigen PRIVATE BZip2::BZip2 PkgConfig::LZ4 PkgConfig::ZSTD PkgConfig::SQLITE3)
