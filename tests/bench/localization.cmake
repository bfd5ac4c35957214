# localization_bench: Google Benchmark, not registered with ctest.
#   build-loc/tests/localization_bench --benchmark_min_time=0.5
add_executable(localization_bench ${CMAKE_CURRENT_LIST_DIR}/localization_bench.cpp)
target_link_libraries(localization_bench PRIVATE localization_test_driver benchmark::benchmark)
