# `cac replay`: valid runs print the trajectory; every kind of bad input exits 2 with one
# stderr line naming it, and prints nothing on stdout (the whole input is checked first).
if(NOT DEFINED CAC_EXPECT)
  set(CAC_EXPECT ${CMAKE_CURRENT_SOURCE_DIR}/apps/expect_exit.sh)
endif()
set(REPLAY_DIR ${CMAKE_BINARY_DIR}/test_out/replay)
file(WRITE ${REPLAY_DIR}/forces.txt "10\n-10\n5.5\n0\n1e-3\n")
file(WRITE ${REPLAY_DIR}/empty_line.txt "1\n\n2\n")
file(WRITE ${REPLAY_DIR}/non_numeric.txt "1\nabc\n2\n")
file(WRITE ${REPLAY_DIR}/nan.txt "1\nnan\n")
file(WRITE ${REPLAY_DIR}/bad_last.txt "1\n2\n3\nx\n")
# Checks stdout: header, t=0 row with the initial state, one row per input line, and nothing at
# all when the input is bad.
file(WRITE ${REPLAY_DIR}/check_output.sh [=[
set -u
bin=$1; dir=$2
out=$("$bin" replay --state 0.5,0,0.1,0 --forces "$dir/forces.txt" --step 0.01) || exit 1
[ "$(printf '%s\n' "$out" | head -1)" = "t,x,x_dot,theta,theta_dot" ] || { echo "bad header"; exit 1; }
[ "$(printf '%s\n' "$out" | sed -n 2p)" = "0,0.5,0,0.10000000000000001,0" ] || { echo "bad t=0 row"; exit 1; }
[ "$(printf '%s\n' "$out" | wc -l)" -eq 7 ] || { echo "expected 7 lines"; exit 1; }
# Bullet and the analytic semi-implicit Euler agree to rounding.
a=$(printf '%s\n' "$out" | tail -1 | cut -d, -f4)
b=$("$bin" replay --state 0.5,0,0.1,0 --forces "$dir/forces.txt" --step 0.01 --engine analytic | tail -1 | cut -d, -f4)
awk -v a="$a" -v b="$b" 'BEGIN { d = a - b; if (d < 0) d = -d; exit !(d < 1e-12) }' || { echo "engines differ: $a $b"; exit 1; }
half=$("$bin" replay --state 0,0,0,0 --forces "$dir/bad_last.txt" --step 0.01 2>/dev/null)
[ $? -eq 2 ] || { echo "bad input did not exit 2"; exit 1; }
[ -z "$half" ] || { echo "bad input printed output"; exit 1; }
exit 0
]=])

set(R ${CAC_BIN} replay)
set(OK_ARGS --forces ${REPLAY_DIR}/forces.txt --step 0.01)
add_test(NAME cli.replay.output COMMAND bash ${REPLAY_DIR}/check_output.sh ${CAC_BIN} ${REPLAY_DIR})
add_test(NAME cli.replay.help COMMAND ${R} --help)
# The rows are streamed a buffer at a time: an output of several buffers is whole and in order;
# a divergence mid-file exits 1 after the rows before it, with one line naming the input line.
file(WRITE ${REPLAY_DIR}/diverges.txt "1\n1e300\n1e300\n1e300\n")
file(WRITE ${REPLAY_DIR}/check_stream.sh [=[
set -u
bin=$1; dir=$2
seq 1 30000 | awk '{ print ($1 % 7) - 3 }' > "$dir/long.txt"
"$bin" replay --state 0,0,0.1,0 --forces "$dir/long.txt" --step 0.001 --engine analytic > "$dir/long.csv" || exit 1
[ "$(wc -l < "$dir/long.csv")" -eq 30002 ] || { echo "expected 30002 lines"; exit 1; }
[ "$(wc -c < "$dir/long.csv")" -gt 2097152 ] || { echo "output smaller than two buffers"; exit 1; }
# Rows in order: each row's t is its index times the step.
awk -F, 'NR > 1 { d = $1 - (NR - 2) * 0.001; if (d < -1e-9 || d > 1e-9) { print "row " NR ": t = " $1; exit 1 } }' "$dir/long.csv" || exit 1
"$bin" replay --state 0,0,0,0 --forces "$dir/diverges.txt" --step 0.01 --engine analytic > "$dir/div.csv" 2> "$dir/div.err"
[ $? -eq 1 ] || { echo "a divergence did not exit 1"; exit 1; }
grep -qx 'cac: failure: replay: the physics diverged (non-finite state) at input line 3; the rows before it are written' "$dir/div.err" || { cat "$dir/div.err"; exit 1; }
[ "$(wc -l < "$dir/div.csv")" -eq 4 ] || { echo "expected the header and 3 rows before the divergence"; exit 1; }
exit 0
]=])
add_test(NAME cli.replay.stream_and_diverged COMMAND bash ${REPLAY_DIR}/check_stream.sh ${CAC_BIN} ${REPLAY_DIR})
add_test(NAME cli.replay.analytic_each_integrator
         COMMAND bash -c "for i in semi-implicit euler rk4; do $0 replay --state 0,0,0.1,0 --forces $1 --step 0.01 --engine analytic --integrator $i --actuation acceleration >/dev/null || exit 1; done"
                 ${CAC_BIN} ${REPLAY_DIR}/forces.txt)
add_test(NAME cli.replay.bullet_rk4_force
         COMMAND bash ${CAC_EXPECT} 0 "" -- ${R} --state 0,0,0.1,0 ${OK_ARGS} --integrator rk4)
add_test(NAME cli.replay.empty_stdin
         COMMAND bash ${CAC_EXPECT} 0 "" -- ${R} --state 0,0,0.1,0 --forces - --step 0.01)

function(cac_replay_bad name pattern)
  add_test(NAME cli.replay.${name} COMMAND bash ${CAC_EXPECT} 2 "${pattern}" -- ${R} ${ARGN})
endfunction()
cac_replay_bad(state_three_values "--state.*expected 4" --state 1,2,3 ${OK_ARGS})
cac_replay_bad(state_not_numbers "--state.*'a'" --state a,b,c,d ${OK_ARGS})
cac_replay_bad(state_missing "--state" ${OK_ARGS})
cac_replay_bad(forces_empty_line "empty_line.txt line 2: empty"
               --state 0,0,0,0 --forces ${REPLAY_DIR}/empty_line.txt --step 0.01)
cac_replay_bad(forces_non_numeric "non_numeric.txt line 2: 'abc'"
               --state 0,0,0,0 --forces ${REPLAY_DIR}/non_numeric.txt --step 0.01)
cac_replay_bad(forces_nan "nan.txt line 2: 'nan'"
               --state 0,0,0,0 --forces ${REPLAY_DIR}/nan.txt --step 0.01)
cac_replay_bad(forces_missing_file "--forces.*no_such_file"
               --state 0,0,0,0 --forces ${REPLAY_DIR}/no_such_file.txt --step 0.01)
cac_replay_bad(step_zero "--step" --state 0,0,0,0 --forces ${REPLAY_DIR}/forces.txt --step 0)
cac_replay_bad(step_negative "--step" --state 0,0,0,0 --forces ${REPLAY_DIR}/forces.txt --step -0.01)
cac_replay_bad(step_nan "--step" --state 0,0,0,0 --forces ${REPLAY_DIR}/forces.txt --step nan)
cac_replay_bad(unknown_engine "--engine.*'ode'" --state 0,0,0,0 ${OK_ARGS} --engine ode)
cac_replay_bad(unknown_integrator "--integrator.*'verlet'" --state 0,0,0,0 ${OK_ARGS} --integrator verlet)
cac_replay_bad(unknown_actuation "--actuation.*'torque'" --state 0,0,0,0 ${OK_ARGS} --actuation torque)
cac_replay_bad(bullet_euler "--integrator: euler.*bullet" --state 0,0,0,0 ${OK_ARGS} --integrator euler)
cac_replay_bad(bullet_rk4_acceleration "--integrator: rk4.*force only"
               --state 0,0,0,0 ${OK_ARGS} --integrator rk4 --actuation acceleration)
