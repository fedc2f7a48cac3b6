#!/usr/bin/env bash
# Instructions per control step of one training trial, counted by valgrind's callgrind (exact
# counts, unlike timings on a shared machine): the task step, Bullet's part of it, the learner
# and its actor code, critic and actor, from `callgrind_annotate --inclusive=yes`, each divided
# by the trial's control steps (its trials.csv).
# Usage: bench/callgrind_step.sh CAC_BIN [ALGO] [MAX_EPOCHS]   (default cac-rbf-ct, 150)
set -euo pipefail
bin=$1; algo=${2:-cac-rbf-ct}; epochs=${3:-150}
work=${WORK:-/tmp/cac_callgrind}
rm -rf "$work"; mkdir -p "$work"
valgrind --tool=callgrind --callgrind-out-file="$work/cg.out" "$bin" sweep --algos "$algo" \
  --dts 0.01 --trials 1 --max-epochs "$epochs" --threads 1 --quiet --out "$work/sweep" \
  >/dev/null 2>"$work/valgrind.err"
steps=$(awk -F, 'NR == 2 {print $8}' "$work/sweep/trials.csv")
callgrind_annotate --inclusive=yes "$work/cg.out" >"$work/inclusive.txt" 2>/dev/null
callgrind_annotate "$work/cg.out" >"$work/self.txt" 2>/dev/null
# ir FILE PATTERN: the instruction count of the first line matching PATTERN (0 if none);
# irsum: of all of them (a libm function and its wrapper)
ir() { { grep -m1 -E "$2" "$1" || echo 0; } | awk '{gsub(",", "", $1); print $1 + 0}'; }
irsum() { { grep -E "$2" "$1" || echo 0; } | awk '{gsub(",", "", $1); s += $1} END {print s + 0}'; }
trial=$(ir "$work/inclusive.txt" 'cac::tasks::run_epoch\(')
echo "callgrind, \`cac sweep --algos $algo --dts 0.01 --trials 1 --max-epochs $epochs --threads 1\`:" \
  "$steps control steps, $(echo "$trial / $steps" | bc) instructions per step in run_epoch"
echo
echo "| where | instructions per step | share of run_epoch |"
echo "|---|---:|---:|"
row() {  # row LABEL FILE PATTERN [sum]
  local n; n=$(if [ "${4:-}" = sum ]; then irsum "$2" "$3"; else ir "$2" "$3"; fi)
  printf '| %s | %s | %.0f %% |\n' "$1" "$(echo "$n / $steps" | bc)" "$(echo "100 * $n / $trial" | bc -l)"
}
row "task step (CartPoleTask::step)" "$work/inclusive.txt" 'CartPoleTask::step\('
row "— Bullet's step (BulletCartPole::step_acceleration)" "$work/inclusive.txt" 'BulletCartPole::step_(acceleration|force)\('
row "— its articulated-body pass" "$work/inclusive.txt" 'computeAccelerationsArticulatedBodyAlgorithmMultiDof'
row "learner (ActorCriticAgent::act)" "$work/inclusive.txt" 'ActorCriticAgent::act\('
row "— actor code (ActorCode::encode)" "$work/inclusive.txt" 'ActorCode::encode\('
row "— critic (CriticSignal::step)" "$work/inclusive.txt" 'CriticSignal::step\('
row "— actor forward pass (Actor::layer_forward)" "$work/inclusive.txt" 'Actor::layer_forward\('
row "libm exp, with its wrapper (self)" "$work/self.txt" 'e_exp\.c|w_exp_template\.c' sum
row "libm tanh and expm1 (self)" "$work/self.txt" 's_tanh\.c|s_expm1\.c' sum
