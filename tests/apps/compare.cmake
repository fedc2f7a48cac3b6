# `cac compare`: folders of one plan against one sweep of both, DIR:algo labels, refusals.
add_test(NAME cli.compare.help COMMAND ${CAC_BIN} compare --help)
add_test(NAME cli.compare.folders
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/apps/compare.sh ${CAC_BIN}
                 ${CMAKE_BINARY_DIR}/test_out/compare)
