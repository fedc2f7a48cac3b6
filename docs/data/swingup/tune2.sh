#!/usr/bin/env bash
# The equal tuning grid of the -gated swing-up presets (docs/swingup.md, docs/tuning.md): every
# algorithm gets the same settings on seeds 1 and 2, EPISODES episodes each (default 1000), two
# runs at a time under nice. One line per run is appended to docs/data/swingup/tune2.log:
# episodes run, the first successful episode, successful episodes, mean cos(theta) over the
# last 50 episodes and of the best episode (the crash penalty removed), the best return.
# Usage: docs/data/swingup/tune2.sh [EPISODES]   (from the worktree root, after a build)
set -euo pipefail
cd "$(dirname "$0")/../../.."
episodes=${1:-1000}
bin=${CAC_BIN:-build/apps/cac}
root=${CAC_TUNE_DIR:-out/tune2}
log=docs/data/swingup/tune2.log
algos="cac-swingup-gated cac-linear-swingup-gated cac-nocritic-swingup-gated pg-swingup-gated"
# label|--set arguments
settings=(
  "a1|agent.actor.learning_rate=1"
  "a3|agent.actor.learning_rate=3"
  "a10|agent.actor.learning_rate=10"
  "a30|agent.actor.learning_rate=30"
  "a1k4|agent.actor.learning_rate=1 task.rbf.gate_power=4"
  "a3k4|agent.actor.learning_rate=3 task.rbf.gate_power=4"
  "a10k4|agent.actor.learning_rate=10 task.rbf.gate_power=4"
  "a30k4|agent.actor.learning_rate=30 task.rbf.gate_power=4"
)
jobs=()
for algo in $algos; do
  for s in "${settings[@]}"; do
    for seed in 1 2; do jobs+=("$algo|${s%%|*}|$seed|${s#*|}"); done
  done
done
run() {
  IFS='|' read -r algo label seed sets <<<"$1"
  dir=$root/$algo/$label/seed_$seed
  args=()
  for kv in $sets; do args+=(--set "$kv"); done
  nice -n 10 "$bin" train --algo "$algo" --seed "$seed" --max-epochs "$episodes" --out "$dir" \
    --quiet "${args[@]}" || true
  /usr/bin/python3 - "$dir" "$algo" "$label" "$seed" "$sets" <<'PY'
import csv, json, sys, pathlib
d, algo, label, seed, sets = sys.argv[1:]
rows = list(csv.DictReader(open(pathlib.Path(d) / "epochs.csv")))
penalty = -2.0
def mean_cos(r):  # the time-average of cos(theta): the return without the crash penalty
    t = float(r["balanced_s"]); ret = float(r["return"])
    return (ret - (penalty if r["outcome"] == "fail" and t < 20 else 0.0)) / max(t, 1e-9)
cos = [mean_cos(r) for r in rows]
succ = [int(r["epoch"]) for r in rows if r["outcome"] == "success"]
last = cos[-50:]
print(f"{algo:27s} {label:6s} seed {seed} epochs {len(rows):4d} "
      f"success_at {succ[0] if succ else None} succ_eps {len(succ):4d} "
      f"cos_last50 {sum(last)/len(last):+.3f} cos_max {max(cos):+.3f} "
      f"ret_max {max(float(r['return']) for r in rows):+.2f}  | {sets}")
PY
}
export -f run
export bin root episodes
printf '%s\n' "${jobs[@]}" | xargs -P 2 -I{} bash -c 'run "$@"' _ {} | tee -a "$log"
