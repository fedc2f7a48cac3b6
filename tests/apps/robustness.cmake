# The bad-input table of docs/robustness.md: every input the suite reads, each bad form, the
# exit code and the message. Each row runs through robustness_case.sh, which also requires a
# one-line printable message and no file written for a refused input.
if(NOT DEFINED CAC_EXPECT)
  set(CAC_EXPECT ${CMAKE_CURRENT_SOURCE_DIR}/apps/expect_exit.sh)
endif()
set(ROB_IN ${CMAKE_BINARY_DIR}/test_out/robustness/inputs)
set(ROB_OUT ${CMAKE_BINARY_DIR}/test_out/robustness/out)
add_test(NAME cli.robustness.inputs
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/apps/robustness_inputs.sh ${ROB_IN}
                 ${CAC_TEST_DATA_DIR}/cartpole_policy.json ${CAC_BIN})
set_tests_properties(cli.robustness.inputs PROPERTIES FIXTURES_SETUP robustness_inputs)

# Rows: name ~ exit code ~ stderr regex ~ arguments (space-separated; @D@ = the inputs folder,
# @O@ = a fresh output folder, @EMPTY@ = an empty argument, @BINARY@ = raw bytes).
set(ROB_REPLAY "replay --state 0,0,0,0 --step 0.01 --forces")
set(ROB_TRAIN "train --quiet --max-epochs 2 --out @O@")
set(ROB_SWEEP "sweep --quiet --algos cac --trials 1 --max-epochs 1 --threads 1")
set(rows
  # Force files (replay --forces).
  "forces_empty ~ 2 ~ --forces .*empty.txt: empty file ~ ${ROB_REPLAY} @D@/empty.txt"
  "forces_truncated ~ 2 ~ forces_truncated.txt line 3: '3e' ~ ${ROB_REPLAY} @D@/forces_truncated.txt"
  "forces_binary ~ 2 ~ binary.bin line 1: .*x00 ~ ${ROB_REPLAY} @D@/binary.bin"
  "forces_huge_file ~ 2 ~ huge.bin: 314572800 bytes exceeds the limit of 67108864 ~ ${ROB_REPLAY} @D@/huge.bin"
  "forces_long_line ~ 2 ~ long_line.txt line 1: '7{60}\\.\\.\\.' ~ ${ROB_REPLAY} @D@/long_line.txt"
  "forces_nan ~ 2 ~ forces_nan.txt line 2: '-nan' is not a finite ~ ${ROB_REPLAY} @D@/forces_nan.txt"
  "forces_inf ~ 2 ~ forces_inf.txt line 2: 'inf' is not a finite ~ ${ROB_REPLAY} @D@/forces_inf.txt"
  "forces_out_of_range ~ 2 ~ line 2: '1e999' is not a finite ~ ${ROB_REPLAY} @D@/forces_huge_value.txt"
  "forces_wrong_type ~ 2 ~ forces_hex.txt line 1: '0x10' ~ ${ROB_REPLAY} @D@/forces_hex.txt"
  "forces_two_columns ~ 2 ~ line 1: '1,2' ~ ${ROB_REPLAY} @D@/forces_two_columns.txt"
  "forces_directory ~ 2 ~ --forces: .*not a regular file.*a_dir ~ ${ROB_REPLAY} @D@/a_dir"
  # Config files (train --config).
  "config_empty ~ 2 ~ --config: .*empty.txt: not valid JSON ~ ${ROB_TRAIN} --config @D@/empty.txt"
  "config_truncated ~ 2 ~ --config: .*json_truncated.json: not valid JSON ~ ${ROB_TRAIN} --config @D@/json_truncated.json"
  "config_binary ~ 2 ~ --config: .*binary.bin: not valid JSON ~ ${ROB_TRAIN} --config @D@/binary.bin"
  "config_binary_string ~ 2 ~ --config: .*json_binary_string.json: not valid JSON ~ ${ROB_TRAIN} --config @D@/json_binary_string.json"
  "config_huge_file ~ 2 ~ --config: .*huge.bin: .* exceeds the limit ~ ${ROB_TRAIN} --config @D@/huge.bin"
  "config_nested ~ 2 ~ --config: .*json_nested.json: not valid JSON: nested deeper than 64 levels ~ ${ROB_TRAIN} --config @D@/json_nested.json"
  "config_duplicate_key ~ 2 ~ --config: .*: not valid JSON: duplicate key 'dt' ~ ${ROB_TRAIN} --config @D@/json_duplicate_key.json"
  "config_duplicate_nested ~ 2 ~ duplicate key 'a_max' ~ ${ROB_TRAIN} --config @D@/config_duplicate_nested.json"
  "config_nan ~ 2 ~ --config: .*json_nan.json: not valid JSON ~ ${ROB_TRAIN} --config @D@/json_nan.json"
  "config_inf ~ 2 ~ --config: .*json_inf.json: not valid JSON ~ ${ROB_TRAIN} --config @D@/json_inf.json"
  "config_not_object ~ 2 ~ --config: .*json_array.json: expected a JSON object \\(a configuration\\), got an array ~ ${ROB_TRAIN} --config @D@/json_array.json"
  "config_dt_overflow ~ 2 ~ --config: .*: not valid JSON: .*number overflow parsing .1e999. ~ ${ROB_TRAIN} --config @D@/config_dt_overflow.json"
  "config_dt_huge ~ 2 ~ --config .* key dt: must be in \\[1e-05, 1\\] s, got 1e\\+308 ~ ${ROB_TRAIN} --config @D@/config_dt_huge.json"
  "config_dt_string ~ 2 ~ --config .* key dt: expected a number, got .fast. ~ ${ROB_TRAIN} --config @D@/config_dt_string.json"
  "config_seed_negative ~ 2 ~ --config .* key seed: -3 is out of range for an integer ~ ${ROB_TRAIN} --config @D@/config_seed_negative.json"
  "config_seed_fraction ~ 2 ~ --config .* key seed: 1.5 is not an integer ~ ${ROB_TRAIN} --config @D@/config_seed_fraction.json"
  "config_int_wrap ~ 2 ~ --config .*: config key task.substeps: 4294967297 is out of range for an integer \\(-2147483648 .. 2147483647\\) ~ ${ROB_TRAIN} --config @D@/config_substeps_wrap.json"
  "config_int_huge_float ~ 2 ~ config key agent.critic.hidden_units: 1e\\+30 is out of range for an integer ~ ${ROB_TRAIN} --config @D@/config_hidden_1e30.json"
  "config_unknown_key_suggests ~ 2 ~ config: unknown key 'agent.actor.noise' \\(did you mean agent.actor.noise_std ~ ${ROB_TRAIN} --config @D@/config_unknown_key.json"
  "config_substeps_huge ~ 2 ~ task.substeps: 1000000000 exceeds the limit of 1000 ~ ${ROB_TRAIN} --config @D@/config_substeps_huge.json"
  "config_hidden_huge ~ 2 ~ agent.critic.hidden_units: 100000000 exceeds the limit of 10000 ~ ${ROB_TRAIN} --config @D@/config_hidden_huge.json"
  "config_out_of_range ~ 2 ~ a_max.*-1 ~ ${ROB_TRAIN} --config @D@/config_a_max_negative.json"
  "config_wrong_type ~ 2 ~ --config .*a_max ~ ${ROB_TRAIN} --config @D@/config_a_max_string.json"
  "config_task_not_object ~ 2 ~ --config .*task ~ ${ROB_TRAIN} --config @D@/config_task_not_object.json"
  "config_directory ~ 2 ~ --config: .*not a regular file.*a_dir ~ ${ROB_TRAIN} --config @D@/a_dir"
  # train flags and --set values.
  "train_dt_huge ~ 2 ~ ^cac: error: --dt: must be in \\[1e-05, 1\\] s, got 1e\\+308$ ~ ${ROB_TRAIN} --dt 1e308"
  "train_dt_tiny ~ 2 ~ --dt: must be in \\[1e-05, 1\\] s, got 1e-09 ~ ${ROB_TRAIN} --dt 1e-9"
  "train_dt_inf ~ 2 ~ --dt: 'inf' is not a finite number ~ ${ROB_TRAIN} --dt inf"
  "train_dt_empty ~ 2 ~ --dt ~ ${ROB_TRAIN} --dt @EMPTY@"
  "train_seed_empty ~ 2 ~ --seed: '' is not an integer ~ ${ROB_TRAIN} --seed @EMPTY@"
  "train_seed_overflow ~ 2 ~ --seed: '99999999999999999999' is not an integer ~ ${ROB_TRAIN} --seed 99999999999999999999"
  "train_max_epochs_huge ~ 2 ~ --max-epochs: max epochs must be in \\[1, 1e9\\] ~ train --quiet --out @O@ --max-epochs 9999999999"
  "train_out_empty ~ 2 ~ --out: empty path ~ train --quiet --max-epochs 2 --out @EMPTY@"
  "train_out_is_file ~ 1 ~ cannot create directory .*a_file ~ train --quiet --max-epochs 2 --out @D@/a_file"
  "train_algo_binary ~ 2 ~ --algo ~ ${ROB_TRAIN} --algo @BINARY@"
  "set_substeps_huge ~ 2 ~ task.substeps: 1000000000 exceeds the limit of 1000 ~ ${ROB_TRAIN} --set task.substeps=1000000000"
  "set_substeps_exponent ~ 2 ~ --set task.substeps: '1e9' is not an integer ~ ${ROB_TRAIN} --set task.substeps=1e9"
  "set_int_overflow ~ 2 ~ --set task.substeps: '99999999999' is not an integer ~ ${ROB_TRAIN} --set task.substeps=99999999999"
  "set_nan ~ 2 ~ --set task.a_max: 'nan' is not a finite number ~ ${ROB_TRAIN} --set task.a_max=nan"
  "set_inf ~ 2 ~ --set task.a_max: 'inf' is not a finite number ~ ${ROB_TRAIN} --set task.a_max=inf"
  "set_long_value ~ 2 ~ --set task.a_max: '7{60}\\.\\.\\.' ~ ${ROB_TRAIN} --set task.a_max=777777777777777777777777777777777777777777777777777777777777777777777777777777777x"
  "set_bool_wrong ~ 2 ~ --set task.observe_cart: 'maybe' is not a boolean ~ ${ROB_TRAIN} --set task.observe_cart=maybe"
  "set_enum_wrong ~ 2 ~ task.engine ~ ${ROB_TRAIN} --set task.engine=ode"
  "set_empty_value ~ 2 ~ --set task.a_max: '' is not a finite number ~ ${ROB_TRAIN} --set task.a_max="
  "set_hidden_huge ~ 2 ~ agent.actor.hidden_units: 1000000 exceeds the limit of 10000 units ~ ${ROB_TRAIN} --set agent.actor.hidden_units=1000000"
  "set_success_huge ~ 2 ~ task.success_s: .* exceeds the limit of 10000000 steps ~ ${ROB_TRAIN} --set task.success_s=1e300"
  "set_tau_tiny ~ 2 ~ agent.tau_c: the discount exp\\(-dt/tau_c\\) = 0 is not in \\(0, 1\\) \\(derived from dt 0.01 s\\) ~ ${ROB_TRAIN} --set agent.tau_c=1e-9"
  # Sweep flags.
  "sweep_seed_negative ~ 2 ~ --seed: '-1' is not an integer in \\[0, 18446744073709551615\\] ~ ${ROB_SWEEP} --out @O@ --seed -1"
  "sweep_seed_overflow ~ 2 ~ --seed: '18446744073709551616' is not an integer ~ ${ROB_SWEEP} --out @O@ --seed 18446744073709551616"
  "sweep_seed_empty ~ 2 ~ --seed: '' is not an integer ~ ${ROB_SWEEP} --out @O@ --seed @EMPTY@"
  "sweep_out_empty ~ 2 ~ --out: empty path ~ ${ROB_SWEEP} --out @EMPTY@"
  "sweep_out_is_file ~ 1 ~ a_file ~ ${ROB_SWEEP} --out @D@/a_file"
  "sweep_dts_huge ~ 2 ~ ^cac: error: --dts: must be in \\[1e-05, 1\\] s, got 1e\\+308$ ~ ${ROB_SWEEP} --out @O@ --dts 0.02,1e308"
  "sweep_dts_tiny ~ 2 ~ --dts: must be in \\[1e-05, 1\\] s, got 1e-09 ~ ${ROB_SWEEP} --out @O@ --dts 1e-9"
  "sweep_trials_huge ~ 2 ~ --trials: 2147483647 trials x 1 algorithms x 1 time steps exceeds the limit of 100000 ~ sweep --quiet --algos cac --threads 1 --out @O@ --dts 0.02 --trials 2147483647"
  "sweep_trials_overflow ~ 2 ~ --trials ~ sweep --quiet --out @O@ --trials 99999999999"
  "sweep_set_substeps ~ 2 ~ task.substeps: 1000000000 exceeds the limit ~ ${ROB_SWEEP} --out @O@ --set task.substeps=1000000000"
  "sweep_algos_binary ~ 2 ~ --algos: unknown preset '\\\\x01\\\\xff ~ sweep --quiet --trials 1 --out @O@ --algos @BINARY@"
  "sweep_set_tau_tiny ~ 2 ~ agent.tau_c: the discount.*derived from dt ~ ${ROB_SWEEP} --out @O@ --set agent.tau_c=1e-9"
  # Sweep directories (sweep.json, trials.csv, the lock) under --resume.
  "sweep_json_binary ~ 2 ~ sweep.json: not valid JSON ~ ${ROB_SWEEP} --resume --out @D@/sweeps/json_binary"
  "sweep_json_truncated ~ 2 ~ sweep.json: not valid JSON ~ ${ROB_SWEEP} --resume --out @D@/sweeps/json_truncated"
  "sweep_json_nested ~ 2 ~ sweep.json: not valid JSON: nested deeper than 64 levels ~ ${ROB_SWEEP} --resume --out @D@/sweeps/json_nested"
  "sweep_json_duplicate ~ 2 ~ sweep.json: not valid JSON: duplicate key 'trials' ~ ${ROB_SWEEP} --resume --out @D@/sweeps/json_duplicate"
  "sweep_json_empty ~ 2 ~ sweep.json: not valid JSON ~ ${ROB_SWEEP} --resume --out @D@/sweeps/json_empty"
  "sweep_json_directory ~ 2 ~ sweep.json ~ ${ROB_SWEEP} --resume --out @D@/sweeps/json_dir"
  "sweep_json_trials_huge ~ 2 ~ ^cac: error: .*json_trials_huge/sweep.json: key trials: 4.4e\\+123 is out of range for an integer \\(1 .. 2147483647\\)$ ~ sweep --quiet --threads 1 --resume --out @D@/sweeps/json_trials_huge"
  "sweep_json_seed_negative ~ 2 ~ sweep.json: key seed: -1 is out of range for an integer \\(0 .. 18446744073709551615\\) ~ sweep --quiet --threads 1 --resume --out @D@/sweeps/json_seed_negative"
  "sweep_trials_binary ~ 2 ~ trials.csv: not a trials.csv ~ sweep --quiet --threads 1 --resume --out @D@/sweeps/trials_binary"
  "sweep_trials_truncated ~ 2 ~ trials.csv ~ sweep --quiet --threads 1 --resume --out @D@/sweeps/trials_truncated"
  "sweep_trials_empty ~ 2 ~ trials.csv ~ sweep --quiet --threads 1 --resume --out @D@/sweeps/trials_empty"
  "sweep_trials_directory ~ 2 ~ trials.csv ~ sweep --quiet --threads 1 --resume --out @D@/sweeps/trials_dir"
  "sweep_lock_directory ~ 2 ~ lock_dir: \\.sweep\\.lock is a folder, not the lock file cac makes ~ sweep --quiet --threads 1 --resume --out @D@/sweeps/lock_dir"
  # cues and validate flags.
  "cues_out_empty ~ 2 ~ --out: empty path ~ cues --nets 1 --early 1 --late 2 --quiet --out @EMPTY@"
  "cues_seed_negative ~ 2 ~ --seed ~ cues --nets 1 --early 1 --late 2 --quiet --out @O@ --seed -1"
  "cues_nets_huge ~ 2 ~ --nets: 1000000000 exceeds the limit of 100000 ~ cues --nets 1000000000 --quiet --out @O@"
  "cues_nets_overflow ~ 2 ~ --nets: '99999999999' is out of range ~ cues --nets 99999999999 --quiet --out @O@"
  "validate_out_empty ~ 2 ~ --out: empty path ~ validate --out @EMPTY@"
)
if(CAC_WITH_RENDER)
  set(ROB_RENDER "render --quiet --out @O@")
  list(APPEND rows
    # Trajectory CSVs (render --trajectory).
    "traj_empty ~ 2 ~ empty.txt: empty trajectory file ~ ${ROB_RENDER} --trajectory @D@/empty.txt"
    "traj_truncated ~ 2 ~ traj_truncated.csv: line 3 has 4 fields ~ ${ROB_RENDER} --trajectory @D@/traj_truncated.csv"
    "traj_binary ~ 2 ~ binary.bin: header has no 't' column ~ ${ROB_RENDER} --trajectory @D@/binary.bin"
    "traj_huge_file ~ 2 ~ huge.bin: .* exceeds the limit ~ ${ROB_RENDER} --trajectory @D@/huge.bin"
    "traj_nan ~ 2 ~ traj_nan.csv: line 3, column 'theta': 'nan' is not a finite number ~ ${ROB_RENDER} --trajectory @D@/traj_nan.csv"
    "traj_out_of_range ~ 2 ~ column 'theta': '1e999' is not a finite number ~ ${ROB_RENDER} --trajectory @D@/traj_out_of_range.csv"
    "traj_time_repeats ~ 2 ~ line 3: t = 0 does not increase ~ ${ROB_RENDER} --trajectory @D@/traj_time_repeats.csv"
    "traj_header_only ~ 2 ~ header but no rows ~ ${ROB_RENDER} --trajectory @D@/traj_header_only.csv"
    "traj_directory ~ 2 ~ not a regular file.*a_dir ~ ${ROB_RENDER} --trajectory @D@/a_dir"
    # Policy files (render --policy).
    "policy_empty ~ 2 ~ --policy: .*empty.txt: not valid JSON ~ ${ROB_RENDER} --policy @D@/empty.txt"
    "policy_truncated ~ 2 ~ --policy: .*policy_truncated.json: not valid JSON ~ ${ROB_RENDER} --policy @D@/policy_truncated.json"
    "policy_binary ~ 2 ~ --policy: .*binary.bin: not valid JSON ~ ${ROB_RENDER} --policy @D@/binary.bin"
    "policy_huge_file ~ 2 ~ --policy: .*huge.bin: .* exceeds the limit ~ ${ROB_RENDER} --policy @D@/huge.bin"
    "policy_nested ~ 2 ~ nested deeper than 64 levels ~ ${ROB_RENDER} --policy @D@/json_nested.json"
    "policy_duplicate_key ~ 2 ~ duplicate key 'format_version' ~ ${ROB_RENDER} --policy @D@/policy_duplicate_key.json"
    "policy_future_version ~ 2 ~ unsupported format_version 99 ~ ${ROB_RENDER} --policy @D@/policy_future_version.json"
    "policy_dt_string ~ 2 ~ missing or bad 'dt' ~ ${ROB_RENDER} --policy @D@/policy_dt_string.json"
    "policy_dt_tiny ~ 2 ~ policy_dt_tiny.json dt: must be in \\[1e-05, 1\\] s ~ ${ROB_RENDER} --policy @D@/policy_dt_tiny.json"
    "policy_unknown_algo ~ 2 ~ --policy: .*sarsa ~ ${ROB_RENDER} --policy @D@/policy_unknown_algo.json"
    "policy_negative_units ~ 2 ~ --policy: .*hidden_units ~ ${ROB_RENDER} --policy @D@/policy_negative_units.json"
    "policy_directory ~ 2 ~ --policy: .*not a regular file.*a_dir ~ ${ROB_RENDER} --policy @D@/a_dir"
    # Render flags.
    "render_seed_negative ~ 2 ~ --seed: '-1' is not an integer in ~ ${ROB_RENDER} --trajectory ${CAC_TEST_DATA_DIR}/render_traj.csv --seed -1"
    "render_out_empty ~ 2 ~ --out: empty path ~ render --quiet --trajectory ${CAC_TEST_DATA_DIR}/render_traj.csv --out @EMPTY@"
    "render_frames_huge ~ 2 ~ --seconds: 1e9 s at --fps 50 exceeds the limit of 1000000 frames ~ ${ROB_RENDER} --trajectory ${CAC_TEST_DATA_DIR}/render_traj.csv --seconds 1e9"
    "render_fps_inf ~ 2 ~ --fps: 'inf' is not a finite number ~ ${ROB_RENDER} --trajectory ${CAC_TEST_DATA_DIR}/render_traj.csv --fps inf"
    "render_width_huge ~ 2 ~ --width: 100000 must be in 1..16384 ~ ${ROB_RENDER} --trajectory ${CAC_TEST_DATA_DIR}/render_traj.csv --width 100000"
    "render_out_is_file ~ 1 ~ a_file ~ render --quiet --trajectory ${CAC_TEST_DATA_DIR}/render_traj.csv --out @D@/a_file"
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
  add_test(NAME cli.robustness.${name}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/apps/robustness_case.sh ${CAC_EXPECT} ${code}
                   "${pattern}" ${CAC_BIN} ${ROB_IN} ${ROB_OUT}/${name} ${args})
  set_tests_properties(cli.robustness.${name} PROPERTIES FIXTURES_REQUIRED robustness_inputs)
endforeach()

# A full disk (a small tmpfs; skipped where unshare -rm is not allowed) and /dev/full.
foreach(c results train_plot sweep_plot cues_plot replay_stdout)
  add_test(NAME cli.full_disk.${c}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/apps/full_disk.sh ${CAC_BIN}
                   ${CMAKE_BINARY_DIR}/test_out/full_disk/${c} ${c})
  set_tests_properties(cli.full_disk.${c} PROPERTIES SKIP_RETURN_CODE 77)
endforeach()

# SIGINT / SIGTERM during each long command.
set(interrupt_cases train sweep cues)
if(CAC_WITH_RENDER)
  list(APPEND interrupt_cases render)
endif()
foreach(c ${interrupt_cases})
  add_test(NAME cli.interrupts.${c}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/apps/interrupts.sh ${CAC_BIN}
                   ${CMAKE_BINARY_DIR}/test_out/interrupts/${c} ${c})
endforeach()

# Progress records in a batch job's log (stderr not a terminal), --quiet, bad intervals. Each
# case must run long enough for two records: an optimized binary gets the large cases (2-4 s
# each); an -O0 or sanitizer build, some 100x slower, the small ones (the large cues case took
# 13 min under ASan).
if(CAC_SANITIZE OR CMAKE_BUILD_TYPE STREQUAL "Debug")
  set(progress_work small)
else()
  set(progress_work large)
endif()
foreach(c ${interrupt_cases})
  add_test(NAME cli.progress_records.${c}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/apps/progress_records.sh ${CAC_BIN}
                   ${CMAKE_BINARY_DIR}/test_out/progress_records/${c} ${c} ${progress_work})
endforeach()
