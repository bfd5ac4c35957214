# The real-log players, part of the sim library (included by sim/CMakeLists.txt).
# Headers: sim/logs/include/sim/logs/*.h, used as "sim/logs/carmen_log.h".
find_package(BZip2 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(LZ4 REQUIRED IMPORTED_TARGET liblz4)
target_sources(sim PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/text_fields.cpp
  ${CMAKE_CURRENT_LIST_DIR}/camera_detections.cpp
  ${CMAKE_CURRENT_LIST_DIR}/carmen_records.cpp
  ${CMAKE_CURRENT_LIST_DIR}/carmen_log.cpp
  ${CMAKE_CURRENT_LIST_DIR}/carmen_writer.cpp
  ${CMAKE_CURRENT_LIST_DIR}/ros_bag.cpp
  ${CMAKE_CURRENT_LIST_DIR}/ros_messages.cpp
  ${CMAKE_CURRENT_LIST_DIR}/ros_bag_player.cpp
)
target_include_directories(sim PUBLIC ${CMAKE_CURRENT_LIST_DIR}/include)
target_link_libraries(sim PRIVATE BZip2::BZip2 PkgConfig::LZ4)
