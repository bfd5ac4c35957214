# Camera benchmarks (not registered with ctest): build/tests/cameras_bench
add_executable(cameras_bench ${CMAKE_CURRENT_LIST_DIR}/cameras_bench.cpp)
target_include_directories(cameras_bench PRIVATE ${CMAKE_CURRENT_LIST_DIR}/../cameras)
target_link_libraries(cameras_bench PRIVATE cameras benchmark::benchmark)
