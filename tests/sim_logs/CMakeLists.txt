# The real-log players (sim_logs) and the map from a log's reference poses.
add_executable(sim_logs_tests
  carmen_log_test.cpp
  intel_log_test.cpp
  camera_detections_test.cpp
  ros_bag_test.cpp
  mcap_reader_test.cpp
  cdr_messages_test.cpp
  ros2_bag_test.cpp
  lgfloor_bag_test.cpp
  log_map_test.cpp
  robustness_test.cpp
  odometry_faults_test.cpp
  image_messages_test.cpp
  mcap_writer_test.cpp
)
find_package(BZip2 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(LZ4 REQUIRED IMPORTED_TARGET liblz4)
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)
pkg_check_modules(SQLITE3 REQUIRED IMPORTED_TARGET sqlite3)
# bz2, lz4, zstd here too: the tests compress handmade chunks (and write a .db3).
# sim_logs, not sim: these tests link no Box2D and no OSMesa.
target_link_libraries(sim_logs_tests PRIVATE sim_logs world test_common BZip2::BZip2 PkgConfig::LZ4 PkgConfig::ZSTD
  PkgConfig::SQLITE3 GTest::gtest_main GTest::gmock)
gtest_discover_tests(sim_logs_tests DISCOVERY_TIMEOUT 60)

# Handmade bags (bag_writer.h, mcap_writer.h) for the dsmcl command's checks, which cannot
# write a binary bag from bash (tests/tools/bad_input_test.sh).
add_executable(write_test_bag write_test_bag.cpp)
target_link_libraries(write_test_bag PRIVATE sim_logs BZip2::BZip2 PkgConfig::LZ4 PkgConfig::ZSTD)

# The layering (sim/logs/README.md): nothing the log-player tests link may
# bring in the simulator, Box2D, the cameras or OSMesa. Checked when CMake
# configures, over every target they link, directly or through others.
set(closure "")
set(todo sim_logs_tests)
while(todo)
  list(POP_FRONT todo t)
  string(REGEX REPLACE "^\\$<LINK_ONLY:(.*)>$" "\\1" t "${t}")
  if(t IN_LIST closure OR NOT TARGET ${t})
    continue()
  endif()
  list(APPEND closure ${t})
  get_target_property(type ${t} TYPE)
  set(deps "")
  if(NOT type STREQUAL "INTERFACE_LIBRARY")
    get_target_property(deps ${t} LINK_LIBRARIES)
  endif()
  get_target_property(interface_deps ${t} INTERFACE_LINK_LIBRARIES)
  foreach(d IN LISTS deps interface_deps)
    if(d)
      list(APPEND todo ${d})
    endif()
  endforeach()
endwhile()
foreach(forbidden sim cameras box2d::box2d PkgConfig::OSMESA)
  if(forbidden IN_LIST closure)
    message(FATAL_ERROR "sim_logs_tests links ${forbidden} (through: ${closure}); the log players must not need the simulator")
  endif()
endforeach()
