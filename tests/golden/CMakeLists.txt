# Golden runs (issue 27): every shipped scenario and log through the dsmcl
# command, each output's sha256 against hashes.txt (golden_runs.sh). About
# 2 minutes; skipped (77) without the shared logs, a failure in CI.
add_test(NAME golden_runs COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/golden_runs.sh $<TARGET_FILE:dsmcl>)
set_tests_properties(golden_runs PROPERTIES LABELS "golden;scenario" TIMEOUT ${DSMCL_RUN_TEST_TIMEOUT}
                     SKIP_RETURN_CODE 77 ENVIRONMENT "DSMCL_SHARED_DIR=${PROJECT_SOURCE_DIR}/../shared")
