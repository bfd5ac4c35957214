# Sources of measurements, two libraries behind one interface (DESIGN.md):
#   sim_source  the MeasurementSource interface (sim/source.h), the one loop
#               that pulls a source (sim/stream_loop.h) and the odometry
#               faults every source can inject (sim/odometry_faults.h)
#   sim_logs    the real-log players (sim/logs/): world + bz2 + lz4, no Box2D
#   sim         the Box2D simulator, with virtual cameras through cameras/
add_library(sim_source source/src/odometry_faults.cpp source/src/stream_loop.cpp)
target_include_directories(sim_source PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/source/include)
target_link_libraries(sim_source PUBLIC world)

add_subdirectory(logs)

# The simulator. Box2D stays private to this library (src/physics.*).
add_library(sim
  src/config.cpp
  src/laser_noise.cpp
  src/odometry_noise.cpp
  src/controllers.cpp
  src/path_planner.cpp
  src/coverage_route.cpp
  src/obstacle_path.cpp
  src/convex_pieces.cpp
  src/static_ray_index.cpp
  src/physics.cpp
  src/simulator.cpp
  src/simulated_robot.cpp
  src/example_scenes.cpp
  src/camera_sensors.cpp
  src/calibration_drive.cpp
)
target_include_directories(sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(sim PUBLIC sim_source world Eigen3::Eigen PRIVATE box2d::box2d)
# Virtual cameras (camera_config, camera_sensors) render through cameras/.
target_link_libraries(sim PUBLIC cameras)
