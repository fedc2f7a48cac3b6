# `cac sweep`: thread-count determinism, resume after interruption (truncated file and kill -9)
# and refusals, diverged trials run as scripts; bad flag values exit 2 with one stderr line
# naming the flag.
if(NOT DEFINED CAC_EXPECT)
  set(CAC_EXPECT ${CMAKE_CURRENT_SOURCE_DIR}/apps/expect_exit.sh)
endif()
set(SWEEP_DIR ${CMAKE_BINARY_DIR}/test_out/sweep)
set(SWEEP_TESTS ${CMAKE_CURRENT_SOURCE_DIR}/apps)

add_test(NAME cli.sweep.help COMMAND ${CAC_BIN} sweep --help)
add_test(NAME cli.sweep.threads_agree
         COMMAND bash ${SWEEP_TESTS}/sweep_threads.sh ${CAC_BIN} ${SWEEP_DIR}/threads)
add_test(NAME cli.sweep.resume
         COMMAND bash ${SWEEP_TESTS}/sweep_resume.sh ${CAC_BIN} ${SWEEP_DIR}/resume)
add_test(NAME cli.sweep.kill9_threads
         COMMAND bash ${SWEEP_TESTS}/sweep_kill9.sh ${CAC_BIN} ${SWEEP_DIR}/kill9_threads threads)

# Bad input is rejected before any trial runs or any file is written.
set(SWEEP_BAD_OUT ${SWEEP_DIR}/bad)
# Each case: test name | stderr regex | flag | bad value.
foreach(case
    "unknown_algo|--algos.*'sarsa'|--algos|cac,sarsa"
    "duplicate_algo|--algos.*twice|--algos|cac,cac"
    "empty_algo|--algos|--algos|cac,"
    "negative_dt|--dts.*-0.01|--dts|0.01,-0.01"
    "zero_dt|--dts.*'0'|--dts|0"
    "nan_dt|--dts.*nan|--dts|0.01,nan"
    "text_dt|--dts.*abc|--dts|abc"
    "duplicate_dt|--dts.*twice|--dts|0.01,0.010"
    "zero_trials|--trials.*0|--trials|0"
    "text_trials|trials|--trials|many"
    "zero_max_epochs|--max-epochs.*0|--max-epochs|0"
    "zero_threads|--threads.*0|--threads|0"
    "negative_threads|--threads|--threads|-2"
    "unknown_set_key|--set.*no.such.key|--set|no.such.key=1"
    "malformed_set|--set.*KEY=VALUE|--set|novalue"
    "bad_set_value|task.a_max|--set|task.a_max=fast"
    "set_changes_algo|agent.algo|--set|agent.algo=pg"
    "unknown_task|--task.*'moon'|--task|moon")
  string(REPLACE "|" ";" parts "${case}")
  list(GET parts 0 name)
  list(GET parts 1 pattern)
  list(GET parts 2 flag)
  list(GET parts 3 value)
  add_test(NAME cli.sweep.bad_${name}
           COMMAND bash ${CAC_EXPECT} 2 "${pattern}" --
                   ${CAC_BIN} sweep ${flag} ${value} --out ${SWEEP_BAD_OUT}/${name} --quiet)
endforeach()
# ... and leaves no output directory behind.
add_test(NAME cli.sweep.bad_input_writes_nothing
         COMMAND bash -c "! ls $0/*/sweep.json 2>/dev/null" ${SWEEP_BAD_OUT})
set_tests_properties(cli.sweep.bad_input_writes_nothing PROPERTIES DEPENDS "cli.sweep.bad_zero_trials")

add_test(NAME cli.sweep.diverged
         COMMAND bash ${SWEEP_TESTS}/sweep_diverged.sh ${CAC_BIN} ${SWEEP_DIR}/diverged)

# MPI sweeps (built with CAC_WITH_MPI): 2 ranks on localhost.
if(CAC_WITH_MPI)
  add_test(NAME cli.sweep.mpi_agrees
           COMMAND bash ${SWEEP_TESTS}/sweep_mpi.sh ${CAC_BIN} ${MPIEXEC_EXECUTABLE} ${SWEEP_DIR}/mpi)
  add_test(NAME cli.sweep.kill9_mpi
           COMMAND bash ${SWEEP_TESTS}/sweep_kill9.sh ${CAC_BIN} ${SWEEP_DIR}/kill9_mpi mpi
                   ${MPIEXEC_EXECUTABLE})
  add_test(NAME cli.sweep.mpi_sigterm
           COMMAND bash ${SWEEP_TESTS}/sweep_mpi_term.sh ${CAC_BIN} ${MPIEXEC_EXECUTABLE}
                   ${SWEEP_DIR}/mpi_term)
  add_test(NAME cli.sweep.mpi_rank_dies
           COMMAND bash ${SWEEP_TESTS}/sweep_mpi_die.sh ${CAC_BIN} ${MPIEXEC_EXECUTABLE}
                   ${SWEEP_DIR}/mpi_die)
endif()

# --task bsa1983: the 1983 rules reach the trials (one asace trial, two failures at most), and
# sweep.json records the task.
add_test(NAME cli.sweep.task_bsa1983
         COMMAND bash -c "rm -rf $1 && $0 sweep --task bsa1983 --algos asace --trials 1 --threads 1 --set task.max_failures=2 --out $1 --quiet >/dev/null && grep -q '\"task\": \"bsa1983\"' $1/sweep.json"
                 ${CAC_BIN} ${CMAKE_BINARY_DIR}/test_out/sweep_bsa1983)
