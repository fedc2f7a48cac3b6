#!/usr/bin/env bash
# Usage: untrusted_inputs.sh DIR BIN PRESETS
# Writes the hostile inputs of tests/apps/untrusted.cmake into DIR: presets that alias
# themselves or each other, data folders (CAC_DATA_DIR) with a cycle, a bad default or a missing
# part, configurations that choose another learner than they are labelled with, and sweep folders
# whose rows no trial can give or whose sweep was killed before trials.csv held every trial.
# BIN (cac) runs the small sweeps the folders are made from; PRESETS is the shipped presets/.
set -eu
dir=$1; bin=$2; shipped=$3
rm -rf "$dir"; mkdir -p "$dir/sub" "$dir/sweeps"
cd "$dir"
printf 'not a folder\n' > a_file
# Presets: an alias of itself, two aliasing each other, a relative alias beside its target, a
# task that does not exist.
printf '{"summary": "s", "alias": {"preset": "self.json", "task": "paper2014"}}' > self.json
printf '{"summary": "s", "alias": {"preset": "b.json", "task": "paper2014"}}' > a.json
printf '{"summary": "s", "alias": {"preset": "a.json", "task": "paper2014"}}' > b.json
printf '{"summary": "s", "alias": {"preset": "target.json", "task": "paper2014"}}' > sub/rel.json
printf '{"summary": "t", "extends": "cac", "provenance": {}}' > sub/target.json
printf '{"summary": "s", "extends": "cac", "provenance": {}, "tasks": {"moon": {}}}' \
  > unknown_task.json
# Data folders: the shipped presets with one bad file each, and folders missing a part.
for d in dd_cycle dd_dt; do mkdir -p "$d"; cp -r "$shipped" "$d/presets"; done
printf '{"name": "x1", "summary": "s", "extends": "x3", "provenance": {}, "tasks": {"paper2014": {}}}' \
  > dd_cycle/presets/x1.json
printf '{"name": "x3", "summary": "s", "alias": {"preset": "x1", "task": "paper2014"}}' \
  > dd_cycle/presets/x3.json
sed 's/"default_dt": [0-9.e-]*/"default_dt": 1e-300/' "$shipped/tasks/paper2014.json" \
  > dd_dt/presets/tasks/paper2014.json
mkdir -p dd_no_tasks/presets dd_no_presets
# Configurations whose learner differs from their label.
"$bin" train --algo cac --max-epochs 1 --quiet --out cfg_run >/dev/null
# config.json is indented by 2: the agent tree's algo at 4 spaces, the run's label at 2.
sed 's/^    "algo": "cac"/    "algo": "asace"/' cfg_run/config.json > config_agent_asace.json
sed -e 's/^  "algo": "cac"/  "algo": "pg"/' -e 's/^  "preset": "cac"/  "preset": "pg"/' \
  cfg_run/config.json > config_pg_over_cac.json
grep -q '^    "algo": "asace"' config_agent_asace.json
grep -q '^  "algo": "pg"' config_pg_over_cac.json
printf '{"algo": "cac", "task_preset": "moon"}' > config_task_moon.json
mkdir -p policy_dir
cp cfg_run/policy.json policy_dir/
sed 's/^    "algo": "cac"/    "algo": "pg"/' cfg_run/config.json > policy_dir/config.json
# Sweep folders: a good one, copies with one impossible row, a killed one.
"$bin" sweep --algos cac --dts 0.02 --trials 4 --max-epochs 3 --threads 1 --quiet \
  --out sweeps/good >/dev/null
header=$(head -1 sweeps/good/trials.csv)
row1=$(sed -n 2p sweeps/good/trials.csv)
# Fields: algo,dt,trial,seed,success,epochs_to_success,epochs,steps,wall_s,outcome
bad_row() { echo "$row1" | awk -F, -v OFS=, -v s="$1" -v e="$2" -v n="$3" -v st="$4" -v o="$5" \
  '{ $5 = s; $6 = e; $7 = n; $8 = st; $10 = o; print }'; }
for name in ets_big steps_zero epochs_beyond_cap; do
  mkdir -p "sweeps/$name"; cp sweeps/good/sweep.json "sweeps/$name/"
done
{ echo "$header"; bad_row 1 999999 1 500 success; } > sweeps/ets_big/trials.csv
{ echo "$header"; bad_row 0 "" 3 0 stuck; } > sweeps/steps_zero/trials.csv
{ echo "$header"; bad_row 0 "" 2147483647 2147483647 stuck; } > sweeps/epochs_beyond_cap/trials.csv
# Killed after 4 trials finished, trials.csv last rewritten after 2: the journal holds all 4.
mkdir -p sweeps/killed
cp sweeps/good/sweep.json sweeps/killed/
head -3 sweeps/good/trials.csv > sweeps/killed/trials.csv
cp sweeps/good/trials.csv sweeps/killed/trials.journal.csv
# A journal row no trial gives.
mkdir -p sweeps/journal_bad
cp sweeps/good/sweep.json sweeps/journal_bad/
head -3 sweeps/good/trials.csv > sweeps/journal_bad/trials.csv
{ echo "$header"; bad_row 1 999999 1 500 success; } > sweeps/journal_bad/trials.journal.csv
