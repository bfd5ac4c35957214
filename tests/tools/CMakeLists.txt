# End-to-end checks of the dsmcl command: exit codes, one-line errors, outputs.
add_test(NAME dsmcl_cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh $<TARGET_FILE:dsmcl>
         ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/cli_work)
set_tests_properties(dsmcl_cli PROPERTIES TIMEOUT 300)
