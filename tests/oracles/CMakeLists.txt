# Issue 29's oracle tests: the reference libraries from npm (package.json,
# the committed package-lock.json; oracle_replay_test.sh runs npm ci) convert
# the shared UoB bag to ROS 2, our replay must match. Label node: they need
# node and npm (tools/setup.sh), never the demo command.
foreach(kind mcap mcap-lz4 mcap-plain db3)
  add_test(NAME oracle_replay_${kind} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/oracle_replay_test.sh
           $<TARGET_FILE:dsmcl> ${kind} ${CMAKE_CURRENT_BINARY_DIR}/work_${kind})
  set_tests_properties(oracle_replay_${kind} PROPERTIES LABELS "node" SKIP_RETURN_CODE 77 TIMEOUT 120)
endforeach()
# Camera images through the whole camera path: a simulated run's frames as a
# ROS 2 MCAP (run_to_ros2.mjs), calibrated and replayed (about 55 s).
add_test(NAME oracle_image_bag COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/image_bag_test.sh
         $<TARGET_FILE:dsmcl> ${CMAKE_CURRENT_BINARY_DIR}/work_images)
set_tests_properties(oracle_image_bag PROPERTIES LABELS "node" SKIP_RETURN_CODE 77 TIMEOUT 240)
# Our MCAP writer's files read by the reference reader (a few seconds).
add_test(NAME oracle_mcap_writer COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/mcap_writer_test.sh
         $<TARGET_FILE:write_test_bag> ${CMAKE_CURRENT_BINARY_DIR}/work_writer)
set_tests_properties(oracle_mcap_writer PROPERTIES LABELS "node" SKIP_RETURN_CODE 77 TIMEOUT 120)
