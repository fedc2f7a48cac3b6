#!/usr/bin/env bash
# The presets stay put: a small sweep of the paper presets and the ct families with the
# reference binary (main at ee5f150) and this branch's, compared bar wall_s (column 9).
# Usage: REF=/work/ref/build/apps/cac NEW=build/apps/cac OUT=/tmp/credit ident.sh
set -euo pipefail
REF=${REF:-/work/ref/build/apps/cac}
NEW=${NEW:-build/apps/cac}
OUT=${OUT:-/tmp/credit}
for b in ref new; do
  bin=$NEW; [ $b = ref ] && bin=$REF
  nice -n 10 "$bin" sweep --algos cac,pg,cac-ct,cac-rbf-ct,cac-ct-long --dts 0.02,0.005 \
    --trials 6 --seed 907 --max-epochs 3000 --threads 1 --quiet --out "$OUT/ident-$b" >/dev/null &
done
wait
cmp <(cut -d, -f1-8,10- "$OUT/ident-ref/trials.csv") <(cut -d, -f1-8,10- "$OUT/ident-new/trials.csv") &&
  echo "trials.csv identical bar wall_s"
