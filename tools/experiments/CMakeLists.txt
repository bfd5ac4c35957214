# The experiment machinery behind `dsmcl sweep` and `dsmcl plot`: the sweep
# plan and its files, worker processes, run folders read back, statistics,
# tables and PLplot figures. PLplot's CMake config is broken on Debian 12
# (DEPENDENCIES.md): pkg-config finds it.
pkg_check_modules(PLPLOT REQUIRED IMPORTED_TARGET plplot-c++ plplot)
add_library(experiments
  src/sweep_plan.cpp
  src/workers.cpp
  src/run_folder.cpp
  src/statistics.cpp
  src/aggregate.cpp
  src/figure.cpp
)
target_include_directories(experiments PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(experiments PUBLIC world run_folder ${DSMCL_YAML} PRIVATE PkgConfig::PLPLOT)
