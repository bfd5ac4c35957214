# The script tests run the dsmcl binary many times: a sanitizer build runs it
# 3-10x slower (dsmcl_cli: 61 s normally, past 300 s under ASan at load 8).
if(DSMCL_SANITIZE)
  set(DSMCL_SCRIPT_TIMEOUT 1500)
else()
  set(DSMCL_SCRIPT_TIMEOUT 300)
endif()
# End-to-end checks of the dsmcl command: exit codes, one-line errors, outputs.
add_test(NAME dsmcl_cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh $<TARGET_FILE:dsmcl>
         ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/cli_work)
set_tests_properties(dsmcl_cli PROPERTIES TIMEOUT ${DSMCL_SCRIPT_TIMEOUT})

# Every command's --help example, run as written (issue 31; about 35 s: a
# sweep, a calibration drive and the Intel log's replay among them).
add_test(NAME dsmcl_help_examples COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/help_examples_test.sh $<TARGET_FILE:dsmcl>
         ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/help_examples_work)
set_tests_properties(dsmcl_help_examples PROPERTIES TIMEOUT ${DSMCL_RUN_TEST_TIMEOUT} SKIP_RETURN_CODE 77 LABELS slow)

# Issue 6's figures on the shipped real logs, through the dsmcl binary (~50 s).
add_executable(real_logs_tests real_logs_test.cpp)
target_compile_definitions(real_logs_tests PRIVATE DSMCL_BINARY="$<TARGET_FILE:dsmcl>")
target_link_libraries(real_logs_tests PRIVATE run_folder test_common GTest::gtest_main)
add_dependencies(real_logs_tests dsmcl)
gtest_discover_tests(real_logs_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS slow TIMEOUT ${DSMCL_RUN_TEST_TIMEOUT})

# Every class of bad input (tests/README.md's table) through the dsmcl binary:
# exit 2, one line naming file, line or key, no output written (~15 s).
# Its bags come from write_test_bag (tests/sim_logs).
add_test(NAME dsmcl_bad_input COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/bad_input_test.sh $<TARGET_FILE:dsmcl>
         ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/bad_input_work $<TARGET_FILE:write_test_bag>)
# About 40 s on an idle machine, 0.2 s of CPU per case; each case is a process
# start, so a loaded machine (ctest -j2 beside a build) took 300 s for 78 of them.
set_tests_properties(dsmcl_bad_input PROPERTIES TIMEOUT 900)

# Run folders that survive (issue 16): bit-for-bit repeat runs, SIGTERM and
# SIGINT leave an incomplete folder with every row, a second SIGINT ends at once.
add_test(NAME dsmcl_run_folder COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_folder_test.sh $<TARGET_FILE:dsmcl>
         ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/run_folder_work)
set_tests_properties(dsmcl_run_folder PROPERTIES TIMEOUT ${DSMCL_RUN_TEST_TIMEOUT})

# The experiments library (tools/experiments): plan, statistics, run folders, workers, figure.
add_executable(experiments_tests sweep_plan_test.cpp experiments_test.cpp)
target_link_libraries(experiments_tests PRIVATE experiments test_common GTest::gtest_main)
gtest_discover_tests(experiments_tests DISCOVERY_TIMEOUT 60)

# dsmcl sweep, plot and render --at end to end on short laser-only runs (~40 s).
add_test(NAME dsmcl_sweep COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sweep_cli_test.sh $<TARGET_FILE:dsmcl>
         ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/sweep_work)
set_tests_properties(dsmcl_sweep PROPERTIES TIMEOUT ${DSMCL_SCRIPT_TIMEOUT})

# A real single-node Slurm cluster on localhost runs a small sweep (~15 s);
# skipped (77) without Slurm, failed without it when CI is set.
add_test(NAME dsmcl_slurm COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_test.sh $<TARGET_FILE:dsmcl> ${PROJECT_SOURCE_DIR})
set_tests_properties(dsmcl_slurm PROPERTIES TIMEOUT ${DSMCL_SCRIPT_TIMEOUT} SKIP_RETURN_CODE 77)
