#!/usr/bin/env bash
# Reruns every trial of the untuned swing-up sweeps alone (`cac train --seed` of its trials.csv
# row, docs/sweep.md) to get its epochs.csv, from which first_hold.py reads the first held
# episode; checks that each rerun ends at the sweep's epoch and step counts.
# Usage: docs/data/swingup/first_hold.sh SWEEP_DIR...   (from the worktree root, after a build;
# reruns go to out/first_hold/ALGO/TRIAL)
set -euo pipefail
cd "$(dirname "$0")/../../.."
bin=${CAC_BIN:-build/apps/cac}
root=${CAC_HOLD_DIR:-out/first_hold}
rows=()
for dir in "$@"; do
  while IFS=, read -r algo dt trial seed _ _ epochs steps _; do
    [ "$algo" = algo ] && continue
    rows+=("$algo|$dt|$trial|$seed|$epochs|$steps")
  done <"$dir/trials.csv"
done
one() {
  IFS='|' read -r algo dt trial seed epochs steps <<<"$1"
  out=$root/$algo/$trial
  nice -n 10 "$bin" train --algo "$algo" --task swingup --dt "$dt" --seed "$seed" \
    --max-epochs 2000 --out "$out" --overwrite --quiet || true
  got=$(awk -F, 'NR > 1 { n++; s += $2 } END { print n "," s }' "$out/epochs.csv")
  [ "$got" = "$epochs,$steps" ] ||
    echo "first_hold.sh: $algo trial $trial ends at $got (episodes,steps), the sweep at $epochs,$steps" >&2
}
export -f one
export bin root
printf '%s\n' "${rows[@]}" | xargs -P 2 -I{} bash -c 'one "$@"' _ {}
