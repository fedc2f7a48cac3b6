# `cac train`: a short smoke run writes every output and reproduces itself from its
# config.json; each kind of bad input exits 2 with one stderr line naming it.
if(NOT DEFINED CAC_EXPECT)
  set(CAC_EXPECT ${CMAKE_CURRENT_SOURCE_DIR}/apps/expect_exit.sh)
endif()
set(TRAIN_DIR ${CMAKE_BINARY_DIR}/test_out/train)
file(MAKE_DIRECTORY ${TRAIN_DIR})
file(WRITE ${TRAIN_DIR}/malformed.json "{ \"task\": { \"a_max\": 10, }")
file(WRITE ${TRAIN_DIR}/unknown_key.json "{ \"task\": { \"a_maximum\": 10 } }")
file(WRITE ${TRAIN_DIR}/wrong_type.json "{ \"agent\": { \"tau_c\": \"long\" } }")
file(WRITE ${TRAIN_DIR}/bad_dt.json "{ \"dt\": -1 }")
# Runs a short trial, checks the outputs, then reruns from the written config.json (and with
# the same flags) and requires identical epochs.csv: the folder alone reproduces the run.
file(WRITE ${TRAIN_DIR}/check_smoke.sh [=[
set -u
bin=$1; dir=$2
rm -rf "$dir/a" "$dir/b" "$dir/b2" "$dir/b3" "$dir/c"
"$bin" train --algo cac --seed 3 --max-epochs 8 --out "$dir/a" --quiet || { echo "train failed"; exit 1; }
for f in result.json epochs.csv policy.json config.json; do
  [ -s "$dir/a/$f" ] || { echo "missing $f"; exit 1; }
done
if command -v gnuplot >/dev/null; then [ -s "$dir/a/learning_curve.png" ] || { echo "missing plot"; exit 1; }; fi
[ "$(head -1 "$dir/a/epochs.csv")" = "epoch,steps,balanced_s,outcome,return,failure" ] || { echo "bad csv header"; exit 1; }
for k in '"algo"' '"dt"' '"seed"' '"success"' '"epochs_to_success"' '"epochs"' '"steps"' '"wall_s"' '"version"'; do
  grep -q "$k" "$dir/a/result.json" || { echo "result.json lacks $k"; exit 1; }
done
grep -Eq 'nan|NaN|inf' "$dir/a/result.json" "$dir/a/epochs.csv" && { echo "non-finite output"; exit 1; }
# The last column names the limit a failed epoch crossed; a success crossed none.
awk -F, 'NR > 1 && !(($4 == "success" && $6 == "none") || ($4 == "fail" && ($6 == "angle" || $6 == "track"))) { bad = 1 } END { exit bad }' "$dir/a/epochs.csv" || { echo "bad failure column"; exit 1; }
"$bin" train --config "$dir/a/config.json" --out "$dir/b" --quiet || { echo "rerun from config failed"; exit 1; }
cmp -s "$dir/a/epochs.csv" "$dir/b/epochs.csv" || { echo "config.json does not reproduce the run"; exit 1; }
"$bin" train --config "$dir/a/config.json" --algo cac --seed 4 --max-epochs 2 --out "$dir/b2" --quiet || { echo "same --algo as the config must be accepted"; exit 1; }
"$bin" train --config "$dir/a/config.json" --algo pg --out "$dir/b3" --quiet 2>/dev/null
[ $? -eq 2 ] || { echo "--algo conflicting with the config must exit 2"; exit 1; }
"$bin" train --algo pg --seed 3 --max-epochs 4 --set agent.actor.noise_std=0.04 --out "$dir/c" --quiet || exit 1
grep -q '"noise_std": 0.04' "$dir/c/config.json" || { echo "--set not in config.json"; exit 1; }
# A folder holding a run is refused (exit 2, one line naming --overwrite) and left as it was;
# --overwrite replaces it whole.
before=$(cat "$dir/c/epochs.csv")
err=$("$bin" train --algo pg --seed 5 --max-epochs 2 --out "$dir/c" --quiet 2>&1)
[ $? -eq 2 ] || { echo "a second run into one folder must exit 2"; exit 1; }
case "$err" in *"--overwrite"*) ;; *) echo "the refusal does not name --overwrite: $err"; exit 1;; esac
[ "$(cat "$dir/c/epochs.csv")" = "$before" ] || { echo "a refused run changed the folder"; exit 1; }
"$bin" train --algo pg --seed 5 --max-epochs 2 --out "$dir/c" --quiet --overwrite || { echo "--overwrite failed"; exit 1; }
grep -q '"seed": 5' "$dir/c/config.json" || { echo "--overwrite kept the old run"; exit 1; }
# config.json names the learner and the task that ran, whatever chose them (an alias here).
"$bin" train --algo cac-swingup-gated --max-epochs 1 --out "$dir/d" --quiet --overwrite || exit 1
grep -q '"task_preset": "swingup"' "$dir/d/config.json" || { echo "config.json names another task"; exit 1; }
grep -q '"preset": "cac-swingup-gated"' "$dir/d/config.json" || { echo "config.json lacks the preset"; exit 1; }
exit 0
]=])

set(T ${CAC_BIN} train --overwrite --quiet --out ${TRAIN_DIR}/bad)
add_test(NAME cli.train.smoke COMMAND bash ${TRAIN_DIR}/check_smoke.sh ${CAC_BIN} ${TRAIN_DIR})
add_test(NAME cli.train.help COMMAND ${CAC_BIN} train --overwrite --help)

# A short epoch budget unless the case is about it, so an undetected bad input fails fast.
function(cac_train_bad name pattern)
  set(args ${ARGN})
  list(FIND args --max-epochs has_budget)
  if(has_budget EQUAL -1)
    list(APPEND args --max-epochs 2)
  endif()
  add_test(NAME cli.train.${name} COMMAND bash ${CAC_EXPECT} 2 "${pattern}" -- ${T} ${args})
endfunction()
cac_train_bad(unknown_algo "--algo.*'bogus'" --algo bogus)
cac_train_bad(dt_zero "--dt" --dt 0)
cac_train_bad(dt_negative "--dt" --dt -0.01)
cac_train_bad(dt_nan "--dt.*'nan'" --dt nan)
cac_train_bad(dt_text "--dt.*'fast'" --dt fast)
cac_train_bad(max_epochs_zero "--max-epochs" --max-epochs 0)
cac_train_bad(max_epochs_text "--max-epochs.*'many'" --max-epochs many)
cac_train_bad(seed_negative "--seed" --seed -1)
cac_train_bad(set_unknown_key "unknown key 'agent.nope'$" --set agent.nope=1)
cac_train_bad(set_unknown_key_suggests
  "^cac: error: --set: unknown key 'agent.actor.noise' \\(did you mean agent.actor.noise_std[,? ].*\\)$"
  --set agent.actor.noise=0.1)
cac_train_bad(set_unparsable "agent.tau_c.*'abc'" --set agent.tau_c=abc)
cac_train_bad(set_no_equals "KEY=VALUE" --set agent.tau_c)
cac_train_bad(set_out_of_range "a_max" --set task.a_max=-1)
cac_train_bad(config_missing "--config.*no_such.json" --config ${TRAIN_DIR}/no_such.json)
cac_train_bad(config_malformed "--config.*malformed" --config ${TRAIN_DIR}/malformed.json)
cac_train_bad(config_unknown_key "--config.*a_maximum" --config ${TRAIN_DIR}/unknown_key.json)
cac_train_bad(config_wrong_type "--config.*tau_c" --config ${TRAIN_DIR}/wrong_type.json)
cac_train_bad(config_bad_dt "--config.*dt" --config ${TRAIN_DIR}/bad_dt.json)
cac_train_bad(unknown_task "--task.*'moon'" --task moon)

# `cac train --algo asace --task bsa1983` runs with no other flag (dt 0.02 s from the task);
# its config.json names the task and reproduces the run, and --task against it is refused.
file(WRITE ${TRAIN_DIR}/check_bsa1983.sh [=[
set -u
bin=$1; dir=$2
rm -rf "$dir/bsa" "$dir/bsa2" "$dir/bsa3"
"$bin" train --algo asace --task bsa1983 --out "$dir/bsa" --quiet || { echo "train failed"; exit 1; }
grep -q '"task_preset": "bsa1983"' "$dir/bsa/config.json" || { echo "no task_preset"; exit 1; }
grep -q '"dt": 0.02' "$dir/bsa/config.json" || { echo "dt is not the task's"; exit 1; }
grep -q '"max_failures": 100' "$dir/bsa/config.json" || { echo "not the 1983 rules"; exit 1; }
"$bin" train --config "$dir/bsa/config.json" --out "$dir/bsa2" --quiet || { echo "rerun failed"; exit 1; }
cmp -s "$dir/bsa/epochs.csv" "$dir/bsa2/epochs.csv" || { echo "config.json does not reproduce"; exit 1; }
"$bin" train --config "$dir/bsa/config.json" --task paper2014 --out "$dir/bsa3" --quiet 2>/dev/null
[ $? -eq 2 ] || { echo "--task conflicting with the config must exit 2"; exit 1; }
exit 0
]=])
add_test(NAME cli.train.asace_bsa1983 COMMAND bash ${TRAIN_DIR}/check_bsa1983.sh ${CAC_BIN} ${TRAIN_DIR})

# `cac train --task swingup` (no other flag) is the cac-swingup preset: config.json says so and
# reproduces the run, epochs.csv ends in the return, and the value map is written.
file(WRITE ${TRAIN_DIR}/check_swingup.sh [=[
set -u
bin=$1; dir=$2
rm -rf "$dir/su" "$dir/su2" "$dir/su3"
"$bin" train --task swingup --max-epochs 2 --out "$dir/su" --quiet || { echo "train failed"; exit 1; }
grep -q '"task_preset": "swingup"' "$dir/su/config.json" || { echo "no task_preset"; exit 1; }
grep -q '"free_joint": true' "$dir/su/config.json" || { echo "not the swing-up rules"; exit 1; }
[ "$(head -1 "$dir/su/epochs.csv")" = "epoch,steps,balanced_s,outcome,return,failure" ] || { echo "bad csv header"; exit 1; }
[ "$(head -1 "$dir/su/value_map.csv")" = "theta,theta_dot,value,action" ] || { echo "no value map"; exit 1; }
"$bin" train --config "$dir/su/config.json" --out "$dir/su2" --quiet || { echo "rerun failed"; exit 1; }
cmp -s "$dir/su/epochs.csv" "$dir/su2/epochs.csv" || { echo "config.json does not reproduce"; exit 1; }
"$bin" train --algo cac-swingup --max-epochs 2 --out "$dir/su3" --quiet || { echo "preset failed"; exit 1; }
cmp -s "$dir/su/epochs.csv" "$dir/su3/epochs.csv" || { echo "cac-swingup is not --task swingup"; exit 1; }
exit 0
]=])
add_test(NAME cli.train.swingup COMMAND bash ${TRAIN_DIR}/check_swingup.sh ${CAC_BIN} ${TRAIN_DIR})

# Without --algo, `cac train` runs the task's default algorithm: paper2014.json's default_algo
# (CAC_DEFAULT_ALGO, read from the file), cac on bsa1983; a config.json records it and
# reproduces the run.
file(WRITE ${TRAIN_DIR}/check_default.sh [=[
set -u
bin=$1; dir=$2; def=$3
rm -rf "$dir/d" "$dir/d2" "$dir/d3"
"$bin" train --max-epochs 2 --out "$dir/d" --quiet || { echo "train failed"; exit 1; }
grep -qF "\"algo\": \"$def\"" "$dir/d/config.json" || { echo "default is not $def"; exit 1; }
"$bin" train --config "$dir/d/config.json" --out "$dir/d2" --quiet || { echo "rerun failed"; exit 1; }
cmp -s "$dir/d/epochs.csv" "$dir/d2/epochs.csv" || { echo "config.json does not reproduce"; exit 1; }
"$bin" train --task bsa1983 --max-epochs 2 --out "$dir/d3" --quiet || { echo "bsa1983 failed"; exit 1; }
grep -q '"algo": "cac"' "$dir/d3/config.json" || { echo "bsa1983's default is not cac"; exit 1; }
exit 0
]=])
add_test(NAME cli.train.default_algo
         COMMAND bash ${TRAIN_DIR}/check_default.sh ${CAC_BIN} ${TRAIN_DIR} ${CAC_DEFAULT_ALGO})

# A learner that diverges is a runtime failure (exit 1) naming the epoch and step.
add_test(NAME cli.train.diverged
         COMMAND bash ${CAC_EXPECT} 1 "diverged at epoch [0-9]+, step [0-9]+"
                 -- ${T} --max-epochs 50 --set agent.critic_step_coef=1e6)

# --list-params prints every key with its effective value (after --set) and exits 0.
add_test(NAME cli.train.list_params
         COMMAND bash -c "$0 train --list-params --set task.a_max=7 | grep -q '^task.a_max = 7.0  # '"
                 ${CAC_BIN})
