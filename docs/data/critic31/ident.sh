#!/usr/bin/env bash
# Presets stay put: every preset name of the reference binary, grouped by task, a small sweep
# with the reference binary and this branch's, trials.csv compared bar wall_s (issue 31, phase 2).
# Usage: REF=/work/ref/build/apps/cac NEW=build/apps/cac OUT=/tmp/c31id docs/data/critic31/ident.sh
set -euo pipefail
REF=${REF:-/work/ref/build/apps/cac}
NEW=${NEW:-build/apps/cac}
OUT=${OUT:-/tmp/c31id}
declare -A A=(
[paper2014]=asace,cac,cac-bias,cac-ct,cac-linear,cac-linear-ct,cac-nocritic,cac-nocritic-ct,cac-nocritic-rbf-ct,cac-rbf-ct,pg,pg-bias,pg-ct,pg-rbf-ct
[bsa1983]=asace,cac,cac-bias,cac-ct,cac-linear,cac-linear-ct,cac-nocritic,cac-nocritic-ct,cac-nocritic-rbf-ct,cac-rbf-ct,pg,pg-bias,pg-ct,pg-rbf-ct
[long]=asace,cac,cac-bias,cac-boot-ct,cac-boot-ct-2s,cac-ct,cac-ct-long,cac-linear,cac-linear-boot-ct,cac-linear-ct,cac-linear-ct-long,cac-nocritic,cac-nocritic-ct,cac-nocritic-ct-long,cac-nocritic-rbf-ct,cac-nocritic-wide-ct,cac-rbf-ct,pg,pg-bias,pg-ct,pg-ct-long,pg-rbf-ct
[swingup]=cac,cac-bias,cac-boot-swingup-gated,cac-boot-swingup-peak,cac-ct,cac-linear,cac-linear-ct,cac-linear-swingup,cac-linear-swingup-gated,cac-nocritic,cac-nocritic-ct,cac-nocritic-swingup,cac-nocritic-swingup-gated,cac-swingup,cac-swingup-gated,pg,pg-bias,pg-ct,pg-swingup,pg-swingup-gated)
for t in paper2014 bsa1983 long swingup; do
  for b in ref new; do
    bin=$NEW; [ $b = ref ] && bin=$REF
    [ -f "$OUT/$t-$b/summary.md" ] && continue
    rm -rf "$OUT/$t-$b"
    nice -n 10 "$bin" sweep --task $t --algos "${A[$t]}" --dts 0.02 --trials 2 --seed 7 \
      --max-epochs 100 --threads 2 --quiet --out "$OUT/$t-$b" >/dev/null
  done
  if cmp <(cut -d, -f1-8 "$OUT/$t-ref/trials.csv") <(cut -d, -f1-8 "$OUT/$t-new/trials.csv"); then
    echo "$t: identical bar wall_s ($(($(wc -l < "$OUT/$t-new/trials.csv") - 1)) trials)"
  else echo "$t: DIFFER"; fi
done
