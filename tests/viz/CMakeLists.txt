# frames mcap and frames view against independent readers from npm (tests/package.json, its
# lock file; installed into the build tree by npm-install.sh when a test runs): @mcap/core reads
# the MCAP file, playwright-core drives Debian's chromium over the page. They share one record:
# the 14 cm step, whole perceptive pipeline, 6 s (fixture stride_viz_record). The tests skip
# (exit 77) only where node is absent.
if(NOT (TARGET frames AND TARGET simulate AND TARGET map-fuse AND TARGET map-score
        AND TARGET footholds AND TARGET com-plan AND TARGET wbc-step))
  return()
endif()
set(record ${CMAKE_CURRENT_BINARY_DIR}/step-6s.strd)
set(node_dir ${CMAKE_CURRENT_BINARY_DIR}/node)
add_test(NAME stride_viz_record
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/make-record.sh $<TARGET_FILE_DIR:simulate> ${CMAKE_SOURCE_DIR}
          ${record})
set_tests_properties(stride_viz_record PROPERTIES FIXTURES_SETUP viz_record LABELS "viz" TIMEOUT 300)
add_test(NAME stride_viz_mcap
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/mcap_test.sh $<TARGET_FILE:frames> ${record}
          ${CMAKE_SOURCE_DIR}/tests ${node_dir} ${CMAKE_CURRENT_BINARY_DIR}/mcap)
add_test(NAME stride_viz_view
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/view_test.sh $<TARGET_FILE:frames> ${record}
          ${CMAKE_SOURCE_DIR}/tests ${node_dir} ${CMAKE_CURRENT_BINARY_DIR}/view)
set_tests_properties(stride_viz_mcap stride_viz_view PROPERTIES FIXTURES_REQUIRED viz_record
  SKIP_RETURN_CODE 77 LABELS "viz" TIMEOUT 300)
