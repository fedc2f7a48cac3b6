# Files of 0.2.0 (config.json, policy.json, a sweep folder; tests/data/v0.2.0) load and give
# what they gave then (tests/apps/old_files.sh).
set(cac_old_render OFF)
if(CAC_WITH_RENDER)
  set(cac_old_render ON)
endif()
add_test(NAME cli.old_files.reproduce
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/apps/old_files.sh ${CAC_BIN}
                 ${CAC_TEST_DATA_DIR}/v0.2.0 ${CMAKE_BINARY_DIR}/test_out/old_files ${cac_old_render})
