# The particle filter; depends on world only (never on sim/ or cameras/).
add_library(localization
  # The filter and its state
  src/mcl.cpp
  src/belief.cpp
  src/particles.cpp
  src/particle_summary.cpp
  src/estimate.cpp
  src/free_space.cpp
  src/config.cpp
  src/thread_pool.cpp
  # Motion
  src/motion/odometry_model.cpp
  src/motion/odometry_history.cpp
  src/motion/odometry_track.cpp
  # Measurement models and their kernels
  src/sensor/laser_model.cpp
  src/sensor/laser_beams.cpp
  src/sensor/likelihood_field.cpp
  src/sensor/beam_model.cpp
  src/sensor/ray_table.cpp
  src/sensor/occluded_beams.cpp
  src/sensor/detection_model.cpp
  src/sensor/camera_detection.cpp
  src/sensor/camera_non_detection.cpp
  src/sensor/pose_likelihood.cpp
  src/sensor/team_density.cpp
  src/sensor/robot_detection.cpp
  # Policies
  src/policies/tracking_field.cpp
  src/policies/occlusion.cpp
  src/policies/odometry_check.cpp
  src/policies/tempering.cpp
  src/policies/augmented_mcl.cpp
  src/policies/kld.cpp
  src/policies/sample_size.cpp
  src/policies/resampling.cpp
  src/policies/resampler.cpp
  src/policies/sensor_resetting.cpp
  src/policies/team_exchange.cpp
)
# The likelihood field's index loop is written to vectorize (SSE2, no
# -march): exact integer and float work, no reassociation, same results.
# GCC's flags (clang, for the fuzz build, vectorizes at -O2 on its own).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set_source_files_properties(src/sensor/likelihood_field.cpp PROPERTIES COMPILE_OPTIONS "-ftree-loop-vectorize;-fvect-cost-model=dynamic")
endif()
target_include_directories(localization PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(localization PUBLIC world Threads::Threads)
