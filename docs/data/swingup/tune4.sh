#!/usr/bin/env bash
# The tuning grid of the critic-only value code (issue 24 item 4, docs/swingup.md, "A value code
# for the critic only"): the cascade of cac-swingup-gated with the gated quadratic upright
# features appended to the observation and the actor reading only the grid and the linear
# features before them (agent.actor_code.kind=prefix, inputs 760 = 756 grid units + 4), so the
# critic alone sees the 11 quadratic inputs. 12 settings: tau_c 1, 2, 4 s (track-end penalty -2,
# -4, -8: -2 tau_c beyond 1 s, below the value of hanging forever) x lambda 1, 0.5 (per 0.02 s)
# x actor step 3, 10; seeds 1 and 2, EPISODES episodes each (default 1000), two runs at a time
# under nice. PG and the actor without a critic have no critic, so this code does not apply to
# them: their 20 settings of tune2.sh and tune3.sh stand.
# One line per run is appended to docs/data/swingup/tune4.log (the columns of tune3.sh).
# Usage: docs/data/swingup/tune4.sh [EPISODES]   (from the worktree root, after a build)
set -euo pipefail
cd "$(dirname "$0")/../../.."
episodes=${1:-1000}
bin=${CAC_BIN:-build/apps/cac}
root=${CAC_TUNE_DIR:-out/tune4}
log=docs/data/swingup/tune4.log
code="task.rbf.upright_quadratic=true agent.actor_code.kind=prefix agent.actor_code.inputs=760"
jobs=()
for a in 3 10; do
  for tc in 1 2 4; do
    for l in 1 0.5; do
      for seed in 1 2; do
        jobs+=("cac-swingup-gated|tc${tc}l${l}a${a}|$seed|agent.tau_c=$tc agent.critic.bootstrap_lambda=$l task.reward_fail=-$((tc > 1 ? 2 * tc : 2)) agent.actor.learning_rate=$a $code")
      done
    done
  done
done
run() {
  IFS='|' read -r algo label seed sets <<<"$1"
  dir=$root/$algo/$label/seed_$seed
  args=()
  for kv in $sets; do args+=(--set "$kv"); done
  nice -n 10 "$bin" train --algo "$algo" --seed "$seed" --max-epochs "$episodes" --out "$dir" \
    --overwrite --quiet "${args[@]}" || true
  /usr/bin/python3 - "$dir" "$algo" "$label" "$seed" "$sets" <<'PY'
import csv, sys, pathlib
d, algo, label, seed, sets = sys.argv[1:]
rows = list(csv.DictReader(open(pathlib.Path(d) / "epochs.csv")))
penalty = next((float(kv.split("=")[1]) for kv in sets.split() if kv.startswith("task.reward_fail=")), -2.0)
def mean_cos(r):  # the time-average of cos(theta): the return without the crash penalty
    t = float(r["balanced_s"]); ret = float(r["return"])
    return (ret - (penalty if r["outcome"] == "fail" and t < 20 else 0.0)) / max(t, 1e-9)
cos = [mean_cos(r) for r in rows]
succ = [int(r["epoch"]) for r in rows if r["outcome"] == "success"]
last = cos[-50:]
print(f"{algo:27s} {label:16s} seed {seed} epochs {len(rows):4d} "
      f"success_at {succ[0] if succ else None} succ_eps {len(succ):4d} "
      f"cos_last50 {sum(last)/len(last):+.3f} cos_max {max(cos):+.3f} "
      f"ret_max {max(float(r['return']) for r in rows):+.2f}  | {sets}")
PY
}
export -f run
export bin root episodes
printf '%s\n' "${jobs[@]}" | xargs -P 2 -I{} bash -c 'run "$@"' _ {} | tee -a "$log"
