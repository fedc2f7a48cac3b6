# `cac presets --task T`: the learners that run on T, the default and the task's best marked.
add_test(NAME cli.presets.task_marks COMMAND ${CAC_BIN} presets --task long)
set_tests_properties(cli.presets.task_marks PROPERTIES PASS_REGULAR_EXPRESSION
  "best CAC: cac-coded-ct-2s \\(.*\\[1\\.29, 4\\.08\\].*  cac-coded-ct-2s\\*.*\\[best CAC\\] \\[best found\\]")
add_test(NAME cli.presets.task_unknown
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/apps/expect_exit.sh 2 "--task: unknown task 'moon'"
                 -- ${CAC_BIN} presets --task moon)
add_test(NAME cli.presets.task_json_needs_name
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/apps/expect_exit.sh 2 "--json need a preset NAME"
                 -- ${CAC_BIN} presets --task long --json)
