#!/usr/bin/env bash
# The slow-mode screen's 20 settings for one preset (docs/tuning.md, "The local-code
# presets"), the same moves for every preset, relative to its frozen -ct values: the preset
# itself, then the actor on the odd Gaussian code (rbf-odd) or the plain one (rbf) with n
# centres over +-range, and multiples of its actor step, noise std, tau_n and tau_a. Each
# setting is one screen.sh run (40 trials, seed 11, dt 0.01, cap 2000).
# Usage: CAC=build/apps/cac OUT=/tmp/slow screen-moves.sh ALGO LR SD TN TA
set -euo pipefail
here=$(dirname "$0")
algo=$1 lr=$2 sd=$3 tn=$4 ta=$5
x() { echo "$1*$2" | bc -l | sed 's/0*$//;s/\.$//'; }
run() {  # name kind centres range lr_mult sd_mult tn_mult ta_mult
  local args=(--set agent.actor.learning_rate="$(x "$lr" "$5")"
    --set agent.actor.noise_std="$(x "$sd" "$6")" --set agent.tau_n="$(x "$tn" "$7")"
    --set agent.tau_a="$(x "$ta" "$8")")
  [ "$2" != none ] && args+=(--set agent.actor_code.kind="$2"
    --set agent.actor_code.centres="$3" --set agent.actor_code.range="$4")
  "$here/screen.sh" "$algo:$1" "$algo" "${args[@]}"
}
run preset none 0 0 1 1 1 1
run odd7 rbf-odd 7 2 1 1 1 1
run rbf7 rbf 7 2 1 1 1 1
run odd7_lrx2 rbf-odd 7 2 2 1 1 1
run odd7_lrx4 rbf-odd 7 2 4 1 1 1
run odd7_lrx0.5 rbf-odd 7 2 0.5 1 1 1
run odd5 rbf-odd 5 2 1 1 1 1
run odd9 rbf-odd 9 2 1 1 1 1
run odd7_r1.5 rbf-odd 7 1.5 1 1 1 1
run odd7_r3 rbf-odd 7 3 1 1 1 1
run odd7_lrx8 rbf-odd 7 2 8 1 1 1
run odd9_lrx4 rbf-odd 9 2 4 1 1 1
run odd9_lrx8 rbf-odd 9 2 8 1 1 1
run odd9_lrx4_tnx3 rbf-odd 9 2 4 1 3 1
run odd9_lrx4_sdx2 rbf-odd 9 2 4 2 1 1
run odd9_lrx4_tax0.3 rbf-odd 9 2 4 1 1 0.3
run odd11_lrx4 rbf-odd 11 2 4 1 1 1
run odd9_lrx2_sdx2 rbf-odd 9 2 2 2 1 1
run odd9_lrx8_sdx2 rbf-odd 9 2 8 2 1 1
run odd9_lrx4_sdx2_tax3 rbf-odd 9 2 4 2 1 3
