# Simulator speed (not a ctest test): build-*/tests/sim_bench
add_executable(sim_bench ${CMAKE_CURRENT_LIST_DIR}/sim_bench.cpp)
# physics.h (sim's private Box2D wrapper, no Box2D types in it) for the ray-cast figures.
target_include_directories(sim_bench PRIVATE ${PROJECT_SOURCE_DIR}/sim/src)
# test_common: DSMCL_SOURCE_DIR, for the paper office's world file.
target_link_libraries(sim_bench PRIVATE sim test_common benchmark::benchmark)
