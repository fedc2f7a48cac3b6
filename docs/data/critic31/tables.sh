#!/usr/bin/env bash
# The tables of issue 31's critic study (docs/results.md §5, "A critic that pays?") from the
# gathered per-trial files here, with the sweep's statistics (`cac summarize`): the screen on
# the tuning seed 32 (cap 3,000; a setting grown to 60 trials counts all 60) and the
# confirmation on seed 3201 (cap 10,000). Usage: [CAC=build/apps/cac] docs/data/critic31/tables.sh
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
CAC=${CAC:-build/apps/cac}
CAC=$(cd "$(dirname "$CAC")" && pwd)/$(basename "$CAC")
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
split() {  # split GATHERED.csv: one trials.csv per setting in $tmp/NAME/, args LABEL=FILE
  local src=$1 name=$2
  mkdir -p "$tmp/$name"
  awk -F, -v dir="$tmp/$name" 'NR == 1 { sub(/^setting,/, ""); header = $0; next }
    { s = $1; sub(/^[^,]*,/, ""); f = dir "/" s ".csv"
      if (!(f in seen)) { print header > f; seen[f] = 1 } print >> f }' "$src"
  for f in "$tmp/$name"/*.csv; do printf '%s=%s\n' "$(basename "$f" .csv)" "$f"; done
}
echo "## Screen: --task long, dt 0.01, root seed 32, cap 3000 (baseline ref-pg)"
mapfile -t screen < <(split "$here/screen-trials.csv" screen)
"$CAC" summarize "${screen[@]}" --max-epochs 3000 --seed 32 --baseline ref-pg | sed '1d'
echo
echo "## Confirmation: --task long, dt 0.01, root seed 3201 (never tuned on), cap 10000"
mapfile -t conf < <(split "$here/confirm-trials.csv" confirm)
"$CAC" summarize "${conf[@]}" --max-epochs 10000 --seed 3201 --baseline coded-mix | sed '1d'
echo
echo "Against boot2s (cac-boot-ct-2s, the bootstrapped cascade before issue 31):"
"$CAC" summarize "${conf[@]}" --max-epochs 10000 --seed 3201 --baseline boot2s | sed '1d' |
  awk '/^\| dt/ { on = 1 } on'
if [ -f "$here/phase2-screen-trials.csv" ]; then
  echo
  echo "## Phase 2 screen: (ii) per-synapse NLMS and (v) a lambda per unit, --task long, dt 0.01,"
  echo "## root seed 32, cap 3000 (the references: the first 20 trials of phase 1's rows)"
  mapfile -t p2 < <(split "$here/phase2-screen-trials.csv" phase2)
  "$CAC" summarize "${p2[@]}" --max-epochs 3000 --seed 32 --baseline ref-pg | sed '1d'
fi
if [ -f "$here/dts-trials.csv" ]; then
  # the first 100 trials per learner and dt (the planned confirmation; trial < 100)
  for dt in 0.02 0.005 0.0025; do
    echo
    echo "## Item 2: --task long, dt $dt, root seed 3221 (never tuned on), cap 10000, trials 0-99"
    awk -F, -v dt="$dt" 'NR == 1 || ($3 == dt && $4 < 100)' "$here/dts-trials.csv" > "$tmp/dts-$dt.csv"
    mapfile -t dts < <(split "$tmp/dts-$dt.csv" "dts-$dt")
    "$CAC" summarize "${dts[@]}" --max-epochs 10000 --seed 3221 --baseline coded-mix | sed '1d'
    echo
    echo "Against boot2s (cac-boot-ct-2s):"
    "$CAC" summarize "${dts[@]}" --max-epochs 10000 --seed 3221 --baseline boot2s | sed '1d' |
      awk '/^\| dt/ { on = 1 } on'
  done
  echo
  echo "## Item 2, dt 0.005 grown to 200 trials (coded-mix, pg, coded-mix-off; trials 0-199)"
  awk -F, 'NR == 1 || ($3 == 0.005 && ($1 == "coded-mix" || $1 == "pg" || $1 == "coded-mix-off"))' \
    "$here/dts-trials.csv" > "$tmp/dts-200.csv"
  mapfile -t dts < <(split "$tmp/dts-200.csv" dts-200)
  "$CAC" summarize "${dts[@]}" --max-epochs 10000 --seed 3221 --baseline coded-mix | sed '1d'
fi
if [ -f "$here/dt0.005-seed3231-trials.csv" ]; then
  echo
  echo "## Item 2, dt 0.005 on a second fresh root seed, 3231 (pre-registered: docs/tuning.md), 200 trials"
  mapfile -t s31 < <(split "$here/dt0.005-seed3231-trials.csv" s3231)
  "$CAC" summarize "${s31[@]}" --max-epochs 10000 --seed 3231 --baseline coded-mix | sed '1d'
fi
if [ -f "$here/preset-seed3251-trials.csv" ]; then
  # the pick as the preset cac-coded-ct-2s (first run as cac-coded-long: other trial seeds;
  # dt 0.02 and 0.0025 added after, the preset, its twin and pg-ct only)
  for dt in 0.01 0.005 0.02 0.0025; do
    echo
    echo "## The pick as a preset, --task long, dt $dt, fresh root seed 3251 (pre-registered: docs/tuning.md), 200 trials"
    awk -F, -v dt="$dt" 'NR == 1 || $3 == dt' "$here/preset-seed3251-trials.csv" > "$tmp/p51-$dt.csv"
    mapfile -t p51 < <(split "$tmp/p51-$dt.csv" "p51-$dt")
    "$CAC" summarize "${p51[@]}" --max-epochs 10000 --seed 3251 --baseline preset | sed '1d'
  done
fi
