#!/usr/bin/env bash
# Issue 31, item 5: `cac train`'s new default learner on paper2014, cac-rbf-boot-ct, measured as
# docs/results.md §2 measured the old one (cac-rbf-ct, docs/data/slow-mode/confirm/): 100
# untuned trials at dt 0.01 on each of root seeds 41 and 43, the full 40,000-epoch cap, then
# `cac train --seed 1` ... `--seed 8` of the default and of the old default, and the two side by
# side (`cac summarize`, the old trials from docs/data/slow-mode/confirm/).
# Usage: CAC=build/apps/cac OUT=/tmp/default31 docs/data/default31/run.sh  (about a minute)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
CAC=${CAC:-build/apps/cac}
OUT=${OUT:-/tmp/default31}
old=$here/../slow-mode/confirm
mkdir -p "$OUT"
for s in 41 43; do
  if [ -f "$OUT/s$s/sweep.json" ]; then
    nice -n 10 "$CAC" sweep --resume --out "$OUT/s$s" --threads 2 --quiet >/dev/null
  else
    nice -n 10 "$CAC" sweep --algos cac-rbf-boot-ct --dts 0.01 --trials 100 --seed "$s" \
      --threads 2 --quiet --out "$OUT/s$s" >/dev/null
  fi
  cp "$OUT/s$s/trials.csv" "$here/s$s-trials.csv"
  cp "$OUT/s$s/sweep.json" "$here/s$s-sweep.json"
  cp "$OUT/s$s/summary.md" "$here/s$s-summary.md"
done

# One user run each: the default (no --algo) and the old default by name.
{
  echo "algo,seed,success,epochs_to_success"
  for algo in default cac-rbf-ct; do
    for n in 1 2 3 4 5 6 7 8; do
      args=(train --seed "$n" --quiet --overwrite --out "$OUT/train-$algo-$n")
      [ "$algo" = default ] || args+=(--algo "$algo")
      nice -n 10 "$CAC" "${args[@]}"
      r=$OUT/train-$algo-$n/result.json
      name=$(sed -n 's/.*"preset": "\([^"]*\)".*/\1/p' "$r")
      ok=$(sed -n 's/.*"success": \([a-z]*\).*/\1/p' "$r")
      ets=$(sed -n 's/.*"epochs_to_success": \([0-9a-z]*\).*/\1/p' "$r")
      echo "$name,$n,$ok,$ets"
    done
  done
} >"$here/train-seeds.csv"

# New against old (the old default's rows of docs/data/slow-mode/confirm/), per root seed with
# that seed's bootstrap (each row then gives its own sweep's summary.md numbers) and pooled over
# both seeds (rows of one label from two files are pooled).
for s in 41 43; do
  { head -1 "$old/conf$s-trials.csv"; grep '^cac-rbf-ct,' "$old/conf$s-trials.csv"; } >"$OUT/old$s.csv"
done
{
  for s in 41 43; do
    echo "## root seed $s"
    echo
    nice -n 10 "$CAC" summarize --seed "$s" --max-epochs 40000 --baseline cac-rbf-ct \
      cac-rbf-ct="$OUT/old$s.csv" cac-rbf-boot-ct="$here/s$s-trials.csv"
    echo
  done
  echo "## root seeds 41 and 43 pooled (200 trials each)"
  echo
  nice -n 10 "$CAC" summarize --max-epochs 40000 --baseline cac-rbf-ct \
    cac-rbf-ct="$OUT/old41.csv" cac-rbf-ct="$OUT/old43.csv" \
    cac-rbf-boot-ct="$here/s41-trials.csv" cac-rbf-boot-ct="$here/s43-trials.csv"
} | sed "s|$OUT/|OUT/|g; s|$here/|docs/data/default31/|g" >"$here/compare.md"
