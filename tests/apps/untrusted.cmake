# Inputs from other people (issue 28): presets that alias themselves, data folders that are not
# ones, configurations that train another learner than they name, rows no trial can give, the
# folder of a killed sweep, and the messages that must name the real source. Rows as in
# robustness.cmake (name ~ exit code ~ stderr regex ~ arguments), run by robustness_case.sh;
# "ENV=VALUE" before the command sets an environment variable for it.
if(NOT DEFINED CAC_EXPECT)
  set(CAC_EXPECT ${CMAKE_CURRENT_SOURCE_DIR}/apps/expect_exit.sh)
endif()
set(UNT_IN ${CMAKE_BINARY_DIR}/test_out/untrusted/inputs)
set(UNT_OUT ${CMAKE_BINARY_DIR}/test_out/untrusted/out)
add_test(NAME cli.untrusted.inputs
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/apps/untrusted_inputs.sh ${UNT_IN} ${CAC_BIN}
                 ${PROJECT_SOURCE_DIR}/presets)
set_tests_properties(cli.untrusted.inputs PROPERTIES FIXTURES_SETUP untrusted_inputs)

set(UNT_TRAIN "train --quiet --max-epochs 1 --out @O@")
string(REPEAT "0" 308 zeros)  # -1 and 308 zeros: -1e308, a number of 309 digits
set(rows
  # Bounded resolution: a cycle is one line naming the files; a relative alias is the preset's.
  "alias_self ~ 2 ~ self.json: alias.preset: a cycle of presets \\(.*self.json -> .*self.json\\)$ ~ ${UNT_TRAIN} --algo @D@/self.json"
  "alias_pair ~ 2 ~ b.json: alias.preset: a cycle of presets \\(.*a.json -> .*b.json -> .*a.json\\)$ ~ ${UNT_TRAIN} --algo @D@/a.json"
  "alias_relative ~ 0 ~  ~ ${UNT_TRAIN} --algo @D@/sub/rel.json"
  "data_dir_cycle_presets ~ 2 ~ x3.json: alias.preset: a cycle of presets \\(x1.json -> x3.json -> x1.json\\)$ ~ CAC_DATA_DIR=@D@/dd_cycle presets"
  "data_dir_cycle_train ~ 2 ~ x3.json: alias.preset: a cycle of presets ~ CAC_DATA_DIR=@D@/dd_cycle ${UNT_TRAIN}"
  "data_dir_missing ~ 2 ~ ^cac: error: CAC_DATA_DIR=.*/nowhere: no such folder$ ~ CAC_DATA_DIR=@D@/nowhere presets"
  "data_dir_file ~ 2 ~ CAC_DATA_DIR=.*/a_file: not a folder$ ~ CAC_DATA_DIR=@D@/a_file presets"
  "data_dir_no_presets ~ 2 ~ CAC_DATA_DIR=.*: no presets/ folder there$ ~ CAC_DATA_DIR=@D@/dd_no_presets presets"
  "data_dir_no_tasks ~ 2 ~ CAC_DATA_DIR=.*: no presets/tasks/ folder there$ ~ CAC_DATA_DIR=@D@/dd_no_tasks ${UNT_TRAIN}"
  # Every message names the real source, numbers in their shortest form.
  "task_default_dt ~ 2 ~ tasks/paper2014.json: key default_dt: must be in \\[1e-05, 1\\] s, got 1e-300$ ~ CAC_DATA_DIR=@D@/dd_dt ${UNT_TRAIN}"
  "preset_unknown_task ~ 2 ~ unknown_task.json: tasks.moon: unknown task 'moon' ~ ${UNT_TRAIN} --algo @D@/unknown_task.json"
  "config_unknown_task ~ 2 ~ --config .*config_task_moon.json: key task_preset: unknown task 'moon' ~ ${UNT_TRAIN} --config @D@/config_task_moon.json"
  "set_tiny_negative ~ 2 ~ noise_std: must be finite and >= 0, got -1e-07$ ~ ${UNT_TRAIN} --set agent.actor.noise_std=-1e-7"
  "set_309_digits ~ 2 ~ noise_std: must be finite and >= 0, got -1e\\+308$ ~ ${UNT_TRAIN} --set agent.actor.noise_std=-1${zeros}"
  # What ran is what is recorded.
  "learner_set ~ 2 ~ --set agent.algo asace conflicts with the default learner ${CAC_DEFAULT_ALGO} of task paper2014 \\(a cac learner\\) ~ ${UNT_TRAIN} --set agent.algo=asace"
  "learner_set_algo ~ 2 ~ --set agent.algo cac conflicts with --algo pg \\(a pg learner\\) ~ ${UNT_TRAIN} --algo pg --set agent.algo=cac"
  "learner_config_tree ~ 2 ~ config_agent_asace.json: key agent.algo asace conflicts with --config .*: key algo cac ~ ${UNT_TRAIN} --config @D@/config_agent_asace.json"
  "learner_config_algo ~ 2 ~ config_pg_over_cac.json: key agent.algo cac conflicts with --config .*: key algo pg ~ ${UNT_TRAIN} --config @D@/config_pg_over_cac.json"
  # Data checked on the way in, by every reader.
  "resume_ets_beyond_epochs ~ 2 ~ ets_big/trials.csv line 2: epochs_to_success 999999 is not in 1..epochs \\(1\\)$ ~ sweep --quiet --threads 1 --resume --out @D@/sweeps/ets_big"
  "resume_steps_zero ~ 2 ~ steps_zero/trials.csv line 2: steps 0 for 3 finished epochs ~ sweep --quiet --threads 1 --resume --out @D@/sweeps/steps_zero"
  "resume_epochs_beyond_cap ~ 2 ~ epochs 2147483647 exceeds the sweep's max_epochs 3$ ~ sweep --quiet --threads 1 --resume --out @D@/sweeps/epochs_beyond_cap"
  "compare_ets_beyond_epochs ~ 2 ~ ets_big/trials.csv line 2: epochs_to_success 999999 ~ compare @D@/sweeps/ets_big"
  "compare_epochs_beyond_cap ~ 2 ~ epochs 2147483647 exceeds the sweep's max_epochs 3$ ~ compare @D@/sweeps/epochs_beyond_cap"
  "summarize_ets_beyond_epochs ~ 2 ~ ets_big/trials.csv line 2: epochs_to_success 999999 ~ summarize @D@/sweeps/ets_big/trials.csv --max-epochs 3"
  "summarize_steps_zero ~ 2 ~ steps_zero/trials.csv line 2: steps 0 ~ summarize @D@/sweeps/steps_zero/trials.csv --max-epochs 3"
  "compare_journal ~ 0 ~ ^cac: warning: .*killed/trials.journal.csv holds 2 finished trials that trials.csv lacks ~ compare @D@/sweeps/killed"
  "summarize_journal ~ 0 ~ ^cac: warning: .*killed/trials.journal.csv holds 2 finished trials that trials.csv lacks ~ summarize @D@/sweeps/killed/trials.csv --max-epochs 3"
  "compare_journal_bad_row ~ 2 ~ journal_bad/trials.journal.csv line 2: epochs_to_success 999999 ~ compare @D@/sweeps/journal_bad"
  "summarize_journal_bad_row ~ 2 ~ journal_bad/trials.journal.csv line 2: epochs_to_success 999999 ~ summarize @D@/sweeps/journal_bad/trials.csv --max-epochs 3"
  "compare_twice ~ 2 ~ compare: .*good is given twice$ ~ compare @D@/sweeps/good @D@/sweeps/good/"
  "compare_same_folder ~ 2 ~ compare: .*good/../good is the same folder as ~ compare @D@/sweeps/good @D@/sweeps/good/../good"
  "summarize_twice ~ 2 ~ summarize: .*good/trials.csv is given twice$ ~ summarize a=@D@/sweeps/good/trials.csv b=@D@/sweeps/good/trials.csv --max-epochs 3"
)
if(CAC_WITH_RENDER)
  list(APPEND rows
    "learner_policy_config ~ 2 ~ policy_dir/config.json: key agent.algo pg conflicts with --policy .*policy.json \\(a cac learner\\) ~ render --quiet --out @O@ --seconds 0.1 --policy @D@/policy_dir/policy.json"
  )
endif()

foreach(row ${rows})
  string(REGEX MATCHALL "[^~]+" parts "${row}")
  list(GET parts 0 name)
  list(GET parts 1 code)
  list(GET parts 2 pattern)
  list(GET parts 3 argline)
  string(STRIP "${name}" name)
  string(STRIP "${code}" code)
  string(STRIP "${pattern}" pattern)
  separate_arguments(args UNIX_COMMAND "${argline}")
  set(env_args)
  list(GET args 0 first)
  if(first MATCHES "^[A-Z_]+=")
    list(REMOVE_AT args 0)
    set(env_args ${first})
  endif()
  add_test(NAME cli.untrusted.${name}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/apps/robustness_case.sh ${CAC_EXPECT} ${code}
                   "${pattern}" env ${UNT_IN} ${UNT_OUT}/${name} ${env_args} ${CAC_BIN} ${args})
  set_tests_properties(cli.untrusted.${name} PROPERTIES FIXTURES_REQUIRED untrusted_inputs)
endforeach()

# Threads that cannot all start: refused before any trial runs, naming the count.
add_test(NAME cli.untrusted.sweep_thread_limit
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/apps/sweep_thread_limit.sh ${CAC_BIN}
                 ${CMAKE_BINARY_DIR}/test_out/untrusted/thread_limit)
set_tests_properties(cli.untrusted.sweep_thread_limit PROPERTIES SKIP_RETURN_CODE 77)
