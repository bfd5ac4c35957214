# The simulator (Box2D) and, from sim/logs/, the real-log players: every
# MeasurementSource. Box2D stays private to this folder (src/physics.*).
add_library(sim
  src/seeding.cpp
  src/config.cpp
  src/laser_noise.cpp
  src/odometry_noise.cpp
  src/controllers.cpp
  src/path_planner.cpp
  src/coverage_route.cpp
  src/obstacle_path.cpp
  src/convex_pieces.cpp
  src/physics.cpp
  src/simulator.cpp
  src/example_scenes.cpp
  src/camera_config.cpp
  src/camera_sensors.cpp
  src/calibration_drive.cpp
)
target_include_directories(sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(sim PUBLIC world Eigen3::Eigen PRIVATE box2d::box2d)
# Virtual cameras (camera_config, camera_sensors) render through cameras/.
target_link_libraries(sim PUBLIC cameras)

# Real-log players (sim/logs/), added to this same library.
include(${CMAKE_CURRENT_SOURCE_DIR}/logs/sources.cmake OPTIONAL)
