# Fuzz targets for every parser (README "Fuzzing"): scenario + world loader,
# map_server reader, CARMEN log player, ROS bag player, ROS 2 MCAP player,
# CDR decoders, the bags' camera messages and pixels, the run folder's readers, the calibration pairs CSV
# (tools/pairs_csv.cpp, compiled in). Each target is one fuzz_<name> function (fuzz_input.h).
#  - Normal build: fuzz_corpus_tests runs every target on its committed
#    corpus and regressions, so a crash once found stays fixed.
#  - -DDSMCL_FUZZ=ON with clang (tests/fuzz/run.sh configures build-fuzz/):
#    one libFuzzer executable per target, fuzz_<name>.
set(fuzz_targets scenario map carmen bag mcap cdr image run_folder pairs)
set(fuzz_libs_scenario scenarios)
set(fuzz_libs_map world)
set(fuzz_libs_carmen sim_logs)
set(fuzz_libs_bag sim_logs)
set(fuzz_libs_mcap sim_logs)
set(fuzz_libs_cdr sim_logs)
set(fuzz_libs_image sim_logs)
set(fuzz_libs_run_folder run_folder)
set(fuzz_libs_pairs cameras)

if(DSMCL_FUZZ)
  foreach(t IN LISTS fuzz_targets)
    add_executable(fuzz_${t} ${t}_fuzz.cpp $<$<STREQUAL:${t},pairs>:${PROJECT_SOURCE_DIR}/tools/pairs_csv.cpp>)
    target_include_directories(fuzz_${t} PRIVATE ${PROJECT_SOURCE_DIR}/tools)
    target_compile_definitions(fuzz_${t} PRIVATE DSMCL_LIBFUZZER)
    target_link_libraries(fuzz_${t} PRIVATE ${fuzz_libs_${t}})
    target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
  endforeach()
else()
  set(sources corpus_test.cpp)
  foreach(t IN LISTS fuzz_targets)
    list(APPEND sources ${t}_fuzz.cpp)
  endforeach()
  add_executable(fuzz_corpus_tests ${sources} ${PROJECT_SOURCE_DIR}/tools/pairs_csv.cpp)
  target_include_directories(fuzz_corpus_tests PRIVATE ${PROJECT_SOURCE_DIR}/tools)
  target_link_libraries(fuzz_corpus_tests PRIVATE scenarios sim_logs run_folder cameras world test_common GTest::gtest_main)
  gtest_discover_tests(fuzz_corpus_tests DISCOVERY_TIMEOUT 60)
endif()
