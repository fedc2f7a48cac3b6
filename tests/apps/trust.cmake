# Untrusted inputs (tests/apps/trust.sh, docs/robustness.md "Trust"): the gnuplot injections of
# a preset's name, a preset's path and --out; control bytes on the terminal; the output rule of
# --csv, --video and the output folders; the folder lock.
set(trust_cases preset_name_in_title preset_path_in_fig2 out_newline presets_control_bytes
    compare_own_input summarize_own_input csv_exists csv_devices validate_out lock_file
    lock_holder folder_links stale_temps)
if(CAC_WITH_RENDER)
  list(APPEND trust_cases render_own_input video_exists video_killed)
endif()
foreach(c ${trust_cases})
  add_test(NAME cli.trust.${c}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/apps/trust.sh ${CAC_BIN}
                   ${CMAKE_BINARY_DIR}/test_out/trust/${c} ${c} ${CAC_TEST_DATA_DIR})
  set_tests_properties(cli.trust.${c} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120)
endforeach()
