# `cac summarize`: a folder's trials.csv alone gives its summary's tables; pooling, labels, refusals.
add_test(NAME cli.summarize.help COMMAND ${CAC_BIN} summarize --help)
add_test(NAME cli.summarize.files
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/apps/summarize.sh ${CAC_BIN}
                 ${CMAKE_BINARY_DIR}/test_out/summarize)
