# `cac evaluate`: a saved policy over N episodes, exploration off; the JSON line's invariants.
add_test(NAME cli.evaluate.help COMMAND ${CAC_BIN} evaluate --help)
add_test(NAME cli.evaluate.line
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/apps/evaluate.sh ${CAC_BIN}
                 ${CMAKE_BINARY_DIR}/test_out/evaluate)
