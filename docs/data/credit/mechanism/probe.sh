#!/bin/sh
# Diagnostic outside the tuning budget (issue 24): does a larger actor step close CAC's gap to
# PG on `long` at dt 0.01? cac-boot-ct-2s at actor.learning_rate 1 (its preset), 2, 4, 8; its
# critic-off twin at 1, 2, 4 (same preset name, so the same trial seeds: paired); pg-ct-long for
# reference. 100 trials each on a root seed never tuned on, cap 3000 epochs.
# Usage: CAC=build/apps/cac OUT=/tmp/mech/probe docs/data/credit/mechanism/probe.sh
set -eu
CAC=${CAC:-build/apps/cac}
OUT=${OUT:-/tmp/mech/probe}
SEED=${SEED:-97}
TRIALS=${TRIALS:-100}
run() {  # label, algo, sets...
  label=$1; algo=$2; shift 2
  sets=""
  for s in "$@"; do sets="$sets --set $s"; done
  # shellcheck disable=SC2086
  nice -n 10 "$CAC" sweep --task long --algos "$algo" --dts 0.01 --trials "$TRIALS" \
    --seed "$SEED" --max-epochs 3000 --threads 1 --quiet $sets --out "$OUT/$label"
}
for LR in 1 2 4 8; do
  run "cac-lr$LR" cac-boot-ct-2s agent.actor.learning_rate=$LR
done
for LR in 1 2 4; do
  run "off-lr$LR" cac-boot-ct-2s agent.critic_kind=none agent.actor.learning_rate=$LR
done
run pg pg-ct-long
# the actor's trace: PG's tau_a 3 s, then PG's whole actor (eps 0.5, s 0.2, tau_n 0.3 s,
# tau_a 3 s) driven by CAC's TD error, and the critic-off twin with PG's actor
run cac-taua3 cac-boot-ct-2s agent.tau_a=3
run cac-pgactor cac-boot-ct-2s agent.tau_a=3 agent.actor.learning_rate=0.5 \
  agent.actor.noise_std=0.2 agent.tau_n=0.3
run off-pgactor cac-boot-ct-2s agent.critic_kind=none agent.tau_a=3 \
  agent.actor.learning_rate=0.5 agent.actor.noise_std=0.2 agent.tau_n=0.3
# gather: one CSV of every trial with its label, and the all-trials summary row of each
{
  printf 'label,'; head -1 "$OUT/pg/trials.csv"
  for d in "$OUT"/*/; do
    l=$(basename "$d"); awk -v l="$l" 'NR > 1 { print l "," $0 }' "$d/trials.csv"
  done
} > "$OUT/probe-trials.csv"
for d in "$OUT"/*/; do
  printf '%s ' "$(basename "$d")"; grep -m1 '^| \(cac\|pg\)' "$d/summary.md"
done > "$OUT/probe-summary.txt"
