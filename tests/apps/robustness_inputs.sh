#!/usr/bin/env bash
# Usage: robustness_inputs.sh DIR POLICY BIN
# Writes the bad inputs of tests/apps/robustness.cmake into DIR: every bad form of every file
# the suite reads (docs/robustness.md). POLICY is a good policy.json to truncate and corrupt;
# BIN (cac) runs the one-trial sweep whose files the sweep directories break.
set -eu
dir=$1; policy=$2; bin=$3
rm -rf "$dir"; mkdir -p "$dir/a_dir" "$dir/sweeps"
cd "$dir"
: > empty.txt
# 512 bytes of every byte value, NUL and 0xff included, twice.
for _ in 1 2; do for i in $(seq 0 255); do printf "\\$(printf '%03o' "$i")"; done; done > binary.bin
truncate -s 300M huge.bin  # sparse: instant, and refused by size before it is read
printf 'plain text, not a directory\n' > a_file
head -c 100000 /dev/zero | tr '\0' '7' > long_line.txt; printf 'x\n' >> long_line.txt
# Force files.
printf '1\n2\n3e\n' > forces_truncated.txt
printf '1\ninf\n' > forces_inf.txt
printf '1\n1e999\n' > forces_huge_value.txt
printf '1\n-nan\n' > forces_nan.txt
printf '0x10\n' > forces_hex.txt
printf '1,2\n' > forces_two_columns.txt
# Trajectory CSVs.
printf 't,x,x_dot,theta,theta_dot\n0,0,0,0,0\n0.02,0,0,0.1' > traj_truncated.csv
printf 't,x,x_dot,theta,theta_dot\n0,0,0,0,0\n0.02,0,0,nan,0\n' > traj_nan.csv
printf 't,x,x_dot,theta,theta_dot\n0,0,0,0,0\n0.02,0,0,1e999,0\n' > traj_out_of_range.csv
printf 't,x,x_dot,theta,theta_dot\n0,0,0,0,0\n0,0,0,0,0\n' > traj_time_repeats.csv
printf 't,x,x_dot,theta,theta_dot\n' > traj_header_only.csv
printf 't,t,x,x_dot,theta,theta_dot\n0,0,0,0,0,0\n' > traj_duplicate_column.csv
# JSON shapes shared by config files, policies and sweep.json.
printf '{"task": {"a_max": 10, ' > json_truncated.json
head -c 100000 /dev/zero | tr '\0' '[' > json_nested.json
printf '{"dt": 0.01, "dt": 0.02}' > json_duplicate_key.json
printf '{"dt": NaN}' > json_nan.json
printf '{"dt": Infinity}' > json_inf.json
printf '[1, 2, 3]' > json_array.json
printf '"\xff\xfe\x01 binary string' > json_binary_string.json
# Config files (train --config).
printf '{"dt": 1e999}' > config_dt_overflow.json
printf '{"dt": 1e308}' > config_dt_huge.json
printf '{"dt": "fast"}' > config_dt_string.json
printf '{"seed": -3}' > config_seed_negative.json
printf '{"seed": 1.5}' > config_seed_fraction.json
printf '{"task": {"substeps": 1000000000}}' > config_substeps_huge.json
printf '{"task": {"a_max": -1}}' > config_a_max_negative.json
printf '{"task": {"a_max": "ten"}}' > config_a_max_string.json
printf '{"task": 7}' > config_task_not_object.json
printf '{"agent": {"critic": {"hidden_units": 100000000}}}' > config_hidden_huge.json
printf '{"task": {"a_max": 10, "a_max": 20}}' > config_duplicate_nested.json
printf '{"task": {"substeps": 4294967297}}' > config_substeps_wrap.json
printf '{"agent": {"critic": {"hidden_units": 1e30}}}' > config_hidden_1e30.json
printf '{"agent": {"actor": {"noise": 0.1}}}' > config_unknown_key.json
# Policy files (render --policy): the good one cut in half, and with bad fields.
head -c "$(( $(wc -c < "$policy") / 2 ))" "$policy" > policy_truncated.json
sed 's/"format_version": 1/"format_version": 99/' "$policy" > policy_future_version.json
sed 's/"dt": [0-9.e-]*/"dt": "fast"/' "$policy" > policy_dt_string.json
sed 's/"dt": [0-9.e-]*/"dt": 1e-9/' "$policy" > policy_dt_tiny.json
sed 's/"format_version": 1/"format_version": 1, "format_version": 1/' "$policy" > policy_duplicate_key.json
sed 's/"algo": "cac"/"algo": "sarsa"/g' "$policy" > policy_unknown_algo.json
sed 's/"hidden_units": 7/"hidden_units": -7/' "$policy" > policy_negative_units.json
# Sweep directories for --resume: each holds one broken file beside good ones.
for name in json_binary json_truncated json_nested json_duplicate json_empty json_dir \
            json_trials_huge json_seed_negative trials_binary trials_truncated trials_empty \
            trials_dir lock_dir; do
  mkdir -p "sweeps/$name"
done
cp binary.bin sweeps/json_binary/sweep.json
cp json_truncated.json sweeps/json_truncated/sweep.json
cp json_nested.json sweeps/json_nested/sweep.json
printf '{"trials": 1, "trials": 2}' > sweeps/json_duplicate/sweep.json
: > sweeps/json_empty/sweep.json
mkdir -p sweeps/json_dir/sweep.json
"$bin" sweep --algos cac --dts 0.02 --trials 1 --max-epochs 1 --threads 1 --quiet \
  --out sweeps/good >/dev/null
for name in trials_binary trials_truncated trials_empty trials_dir lock_dir; do
  cp sweeps/good/sweep.json "sweeps/$name/"
done
cp binary.bin sweeps/trials_binary/trials.csv
head -c "$(( $(wc -c < sweeps/good/trials.csv) - 5 ))" sweeps/good/trials.csv \
  > sweeps/trials_truncated/trials.csv
: > sweeps/trials_empty/trials.csv
mkdir -p sweeps/trials_dir/trials.csv
cp sweeps/good/trials.csv sweeps/lock_dir/
# The fuzz finding: a count too large for an int (converted unchecked, it read as INT_MIN).
sed 's/"trials": 1,/"trials": 4.4e123,/' sweeps/good/sweep.json > sweeps/json_trials_huge/sweep.json
sed 's/"seed": [0-9]*,/"seed": -1,/' sweeps/good/sweep.json > sweeps/json_seed_negative/sweep.json
mkdir -p sweeps/lock_dir/.sweep.lock
