#!/usr/bin/env bash
# `cac evaluate`: one JSON line with exactly the keys of `python3 -m cac evaluate`; the same seed
# gives the same line; on paper2014 (reward -1 at the failing step, 0 else) each return is 0 or
# -1, so the mean is minus a failure fraction k/N and the population std is the Bernoulli
# sqrt(p (1 - p)); the interval holds the mean inside [-1, 0]; one episode has std 0 and the
# interval [mean, mean]; bad input exits 2 with one line.
# Usage: evaluate.sh CAC_BIN WORK_DIR
set -euo pipefail
bin=$1; work=$2
py=/usr/bin/python3
rm -rf "$work"; mkdir -p "$work"
expect=$(dirname "$0")/expect_exit.sh
# A policy after a few epochs on a 100 s task: its episodes may fail or succeed.
"$bin" train --out "$work/t" --max-epochs 6 --seed 3 --set task.success_s=100 --quiet >/dev/null
p="$work/t/policy.json"
"$bin" evaluate --policy "$p" --episodes 40 --seed 9 >"$work/a.json"
"$bin" evaluate --policy "$p" --episodes 40 --seed 9 >"$work/b.json"
cmp "$work/a.json" "$work/b.json" || { echo "the same seed gave another line"; exit 1; }
"$bin" evaluate --policy "$p" --episodes 1 --seed 9 >"$work/one.json"
[ "$(wc -l <"$work/a.json")" -eq 1 ] || { echo "not one line"; exit 1; }
"$py" - "$work/a.json" "$work/one.json" <<'PY'
import json, math, sys
a = json.load(open(sys.argv[1])); one = json.load(open(sys.argv[2]))
keys = ["env", "episodes", "seed", "mean_return", "std_return", "ci95_return", "mean_length"]
assert list(a) == keys, list(a)
assert a["env"] == "paper2014" and a["episodes"] == 40 and a["seed"] == 9, a
n, m, s = a["episodes"], a["mean_return"], a["std_return"]
k = -m * n
assert abs(k - round(k)) < 1e-9 and 0 <= round(k) <= n, a          # returns are 0 or -1
q = round(k) / n
assert abs(s - math.sqrt(q * (1 - q))) < 1e-12, a                     # Bernoulli std
lo, hi = a["ci95_return"]
assert -1 <= lo <= m <= hi <= 0, a
# success_s 100 at dt 0.01: a successful episode 10001 steps, a failed one fewer.
assert a["mean_length"] <= 10001 - round(k) / n + 1e-9, a
assert one["std_return"] == 0 and one["ci95_return"] == [one["mean_return"]] * 2, one
PY
bash "$expect" 2 "--episodes: must be in 1..100000, got 0" -- "$bin" evaluate --policy "$p" --episodes 0
bash "$expect" 2 "--episodes: .* is not an integer" -- "$bin" evaluate --policy "$p" --episodes 1e9
bash "$expect" 2 "--episodes: must be in 1..100000, got 100001" -- "$bin" evaluate --policy "$p" --episodes 100001
bash "$expect" 2 "--seed" -- "$bin" evaluate --policy "$p" --seed -1
bash "$expect" 2 "--policy: .*nowhere.json" -- "$bin" evaluate --policy "$work/nowhere.json"
bash "$expect" 2 "--policy" -- "$bin" evaluate --policy "$work"
bash "$expect" 2 "--task moon conflicts with --config" -- "$bin" evaluate --policy "$p" --task moon
echo ok
