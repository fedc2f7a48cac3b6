# `cac cues`: a small smoke run writes every output file; bad inputs exit 2 with one stderr line.
set(CAC_EXPECT ${CMAKE_CURRENT_SOURCE_DIR}/apps/expect_exit.sh)  # also set by help.cmake, which may be included later
set(CUES_OUT ${CMAKE_CURRENT_BINARY_DIR}/cues_smoke)
add_test(NAME cli.cues.smoke
         COMMAND bash -c "rm -rf '${CUES_OUT}' && '$<TARGET_FILE:cac>' cues --nets 3 --early 5 --late 10 --seed 4 --quiet --out '${CUES_OUT}' && test -s '${CUES_OUT}/td.csv' && test -s '${CUES_OUT}/summary.csv' && test -s '${CUES_OUT}/timeline.json' && test -s '${CUES_OUT}/config.json' && test -s '${CUES_OUT}/result.json' && head -1 '${CUES_OUT}/td.csv' | grep -qx 'critic,phase,probe,step,td_mean,td_sem,value_mean' && test $(grep -c '^cascade,' '${CUES_OUT}/td.csv') -eq 240 && test $(grep -c '^tdlambda,' '${CUES_OUT}/td.csv') -eq 240 && grep -q '\"reward_step\": 29' '${CUES_OUT}/timeline.json' && grep -q '\"seed\": 4' '${CUES_OUT}/config.json' && { ! command -v gnuplot >/dev/null || test -s '${CUES_OUT}/fig3.png'; }")
add_test(NAME cli.cues.one_critic
         COMMAND bash -c "'$<TARGET_FILE:cac>' cues --overwrite --critic tdlambda --nets 2 --early 2 --late 4 --quiet --out '${CUES_OUT}_td' --set tdlambda.alpha=0.01 && ! grep -q '^cascade,' '${CUES_OUT}_td/td.csv' && grep -q '\"alpha\": 0.01' '${CUES_OUT}_td/config.json'")
add_test(NAME cli.cues.bad_critic COMMAND bash ${CAC_EXPECT} 2 "--critic.*frob" -- ${CAC_BIN} cues --overwrite --critic frob --out ${CUES_OUT}_bad)
add_test(NAME cli.cues.bad_nets COMMAND bash ${CAC_EXPECT} 2 "--nets" -- ${CAC_BIN} cues --overwrite --nets 0 --out ${CUES_OUT}_bad)
add_test(NAME cli.cues.nets_not_a_number COMMAND bash ${CAC_EXPECT} 2 "--nets.*x1" -- ${CAC_BIN} cues --overwrite --nets x1 --out ${CUES_OUT}_bad)
add_test(NAME cli.cues.late_not_after_early COMMAND bash ${CAC_EXPECT} 2 "--late" -- ${CAC_BIN} cues --overwrite --early 100 --late 100 --out ${CUES_OUT}_bad)
add_test(NAME cli.cues.unknown_set_key COMMAND bash ${CAC_EXPECT} 2 "bogus" -- ${CAC_BIN} cues --overwrite --set cascade.bogus=1 --out ${CUES_OUT}_bad)
add_test(NAME cli.cues.bad_param_value COMMAND bash ${CAC_EXPECT} 2 "task.decay" -- ${CAC_BIN} cues --overwrite --set task.decay=1.5 --out ${CUES_OUT}_bad)
add_test(NAME cli.cues.unknown_flag COMMAND bash ${CAC_EXPECT} 2 "--frob" -- ${CAC_BIN} cues --overwrite --frob)
add_test(NAME cli.cues.bad_input_code COMMAND bash ${CAC_EXPECT} 2 "input_code.*frob" -- ${CAC_BIN} cues --overwrite --set task.input_code=frob --out ${CUES_OUT}_bad)
add_test(NAME cli.cues.input_code_column
         COMMAND bash -c "'$<TARGET_FILE:cac>' cues --overwrite --nets 2 --early 2 --late 4 --quiet --out '${CUES_OUT}_ms' --set task.input_code=microstimulus --set task.microstimulus.count=5 && head -1 '${CUES_OUT}_ms/summary.csv' | grep -qx 'critic,phase,probe,event,step,td_mean,td_sem,input_code' && test $(grep -c ',microstimulus$' '${CUES_OUT}_ms/summary.csv') -eq 36")
