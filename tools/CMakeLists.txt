# The dsmcl command. CLI11 is slow to compile (DEPENDENCIES.md), so it lives
# in main.cpp alone; each command's work and its options (a tools::Command,
# command.h, no CLI11) are in its own file.
# Sweeps, run folders read back, statistics and figures (experiments/README.md).
add_subdirectory(experiments)

add_executable(dsmcl
  main.cpp
  world_command.cpp
  run_command.cpp
  map_command.cpp
  replay_command.cpp
  log_options.cpp
  calibrate_command.cpp
  pairs_csv.cpp
  interrupt.cpp
  sweep_command.cpp
  plot_command.cpp
)
target_include_directories(dsmcl PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(dsmcl PRIVATE DSMCL_VERSION="${PROJECT_VERSION}")
target_link_libraries(dsmcl PRIVATE world sim_logs scenarios experiments CLI11::CLI11)
