#!/usr/bin/env bash
# The equal tuning grid of the long-horizon swing-up study (issue 24 item 4, docs/swingup.md):
# every learner gets 12 settings (8 in GROUP cac or base, 4 in GROUP penalty) on seeds 1 and 2,
# EPISODES episodes each (default 1000), two runs at a time under nice, on top of the 8 of its
# tune2.sh grid. The critic learner's axes are its
# horizon tau_c, the bootstrap lambda and the quadratic upright features; the learners without a critic get
# the same number of settings on their exploration (tau_n x noise std x actor step).
# One line per run is appended to docs/data/swingup/tune3.log (the columns of tune2.sh; the
# mean cos theta removes the run's own track-end penalty). GROUP relog rewrites the log from
# the runs in out/tune3.
# Usage: docs/data/swingup/tune3.sh GROUP [EPISODES]   (GROUP: cac | base | penalty | relog; from the worktree
# root, after a build)
set -euo pipefail
cd "$(dirname "$0")/../../.."
group=${1:?usage: tune3.sh cac|base|penalty|relog [EPISODES]}
episodes=${2:-1000}
bin=${CAC_BIN:-build/apps/cac}
root=${CAC_TUNE_DIR:-out/tune3}
log=docs/data/swingup/tune3.log
jobs=()
add() {  # algo label sets...
  local algo=$1 label=$2
  shift 2
  for seed in 1 2; do jobs+=("$algo|$label|$seed|$*"); done
}
case $group in
  cac)  # the cascade on the gated code (actor step 3): tau_c [s] x lambda (per 0.02 s) x the
        # upright quadratic features (a value code that can peak) off / on
    for q in false true; do
      for tc in 2 4; do
        for l in 0.9 0.5; do
          add cac-swingup-gated "tc${tc}l${l}q${q:0:1}" agent.tau_c=$tc \
            agent.critic.bootstrap_lambda=$l task.rbf.upright_quadratic=$q
        done
      done
    done ;;
  base)  # the actors without a critic, tau_n [s] x noise std x actor step
    for algo in pg-swingup-gated cac-nocritic-swingup-gated; do
      for a in 3 10; do
        for tn in 0.1 0.3; do
          for s in 0.3 0.6; do
            add $algo "tn${tn}s${s}a${a}" agent.tau_n=$tn agent.actor.noise_std=$s \
              agent.actor.learning_rate=$a
          done
        done
      done
    done ;;
  penalty)  # second stage, 4 settings each: the track-end penalty below the value of hanging
    # forever (-tau_c in reward units; -2 at tau_c 1 s, docs/swingup.md), i.e. -2 tau_c, for
    # the cascade at tau_c 2, 4 s x lambda; the same two penalties x actor step 3, 10 for the
    # learners without a critic (their tuned exploration)
    for tc in 2 4; do
      for l in 0.9 0.5; do
        add cac-swingup-gated "tc${tc}l${l}p$((2 * tc))" agent.tau_c=$tc \
          agent.critic.bootstrap_lambda=$l task.reward_fail=-$((2 * tc))
      done
    done
    for algo in pg-swingup-gated cac-nocritic-swingup-gated; do
      for a in 3 10; do
        for p in 4 8; do
          add $algo "p${p}a${a}" task.reward_fail=-$p agent.actor.learning_rate=$a
        done
      done
    done ;;
  relog) ;;
  *) echo "tune3.sh: unknown group '$group' (cac | base | penalty | relog)" >&2; exit 2 ;;
esac
run() {
  IFS='|' read -r algo label seed sets <<<"$1"
  dir=$root/$algo/$label/seed_$seed
  args=()
  for kv in $sets; do args+=(--set "$kv"); done
  if [ "$group" != relog ]; then
    nice -n 10 "$bin" train --algo "$algo" --seed "$seed" --max-epochs "$episodes" --out "$dir" \
      --overwrite --quiet "${args[@]}" || true
  fi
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
export bin root episodes group
if [ "$group" = relog ]; then
  # the log of every run in out/tune3, in the order of its groups, rewritten in place
  jobs=()
  for g in cac base penalty; do
    while IFS= read -r j; do jobs+=("$j"); done < <(GROUP_ONLY=1 "$0" "$g")
  done
  printf '%s\n' "${jobs[@]}" | xargs -P 1 -I{} bash -c 'run "$@"' _ {} >"$log"
  exit 0
fi
if [ -n "${GROUP_ONLY:-}" ]; then printf '%s\n' "${jobs[@]}"; exit 0; fi
printf '%s\n' "${jobs[@]}" | xargs -P 2 -I{} bash -c 'run "$@"' _ {} | tee -a "$log"
