#!/usr/bin/env bash
# Regenerates the numbers of every sweep table in docs/results.md (and the README's results
# table) from the per-trial data in docs/data, with the sweep's own statistics code
# (`cac summarize`, docs/sweep.md): successes with Wilson 95% intervals, median and p90 epochs
# over all trials (a failure beyond the cap, ">CAP") with bootstrap 95% intervals, and per dt
# the median ratio against a baseline with its interval and Fisher's p.
# Usage: [CAC=build/apps/cac] docs/data/tables.sh [> docs/data/tables.md]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
CAC=${CAC:-build/apps/cac}
CAC=$(cd "$(dirname "$CAC")" && pwd)/$(basename "$CAC")
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cd "$here"

# Rows of some algorithms of a trials.csv (the header kept), as a file of its own.
only() {  # only OUT FILE ALGO...
  local out=$1 file=$2; shift 2
  local re; re=$(printf '%s|' "$@"); re=${re%|}
  awk -F, -v re="^(${re})\$" 'NR == 1 || $1 ~ re' "$file" >"$tmp/$out"
  echo "$tmp/$out"
}
section() { printf '\n## %s\n\n' "$1"; }
run() { "$CAC" summarize "$@" | sed '1d'; }  # drop the "Trials:" line (temporary paths)
# One learner against each of several others as the baseline: the tool's comparison rows
# "median(other) / median(LEARNER)" (> 1: LEARNER needs fewer epochs), one block per other.
ratios() {  # ratios LEARNER OTHER[,OTHER...] SUMMARIZE-ARGS...
  local learner=$1 others=$2; shift 2
  echo
  echo "Median ratios other / $learner over all trials (> 1: $learner needs fewer epochs), 95% bootstrap"
  echo "intervals (independent resamples); Fisher's p of the success counts."
  echo
  echo "| dt [s] | ratio | median ratio [95% CI] | $learner successes | other's successes | Fisher p |"
  echo "|---:|---|---|---:|---:|---:|"
  local IFS=,
  for other in $others; do
    IFS=' ' "$CAC" summarize "$@" --baseline "$other" |
      awk -F' [|] ' -v l="$learner" -v o="$other" \
        '/^[|] [0-9]/ && $2 == l { printf "| %s | %s / %s | %s | %s | %s | %s\n", substr($1, 3), o, l, $3, $4, $5, $6 }'
  done
}

section "§1 Figure 2, the paper's protocol (20 trials per point; seed 1, cap 40,000)"
echo 'Data: fig2-ablations-trials.csv (the cac and pg rows).'
run "$(only f2.csv fig2-ablations-trials.csv cac pg)" --seed 1 --max-epochs 40000
ratios cac pg "$tmp/f2.csv" --seed 1 --max-epochs 40000

section "§1 100 trials per point, with the critic ablations (seed 1, cap 40,000)"
echo 'Data: fig2-n100-trials.csv.'
run fig2-n100-trials.csv --seed 1 --max-epochs 40000
ratios cac pg,cac-nocritic,cac-linear fig2-n100-trials.csv --seed 1 --max-epochs 40000

section "§1 The actor's bias input (20 trials per point; seed 1, cap 40,000)"
echo 'Data: fig2-ablations-trials.csv (cac-bias, pg-bias).'
run "$(only bias.csv fig2-ablations-trials.csv cac-bias pg-bias)" --seed 1 --max-epochs 40000
ratios cac-bias pg-bias "$tmp/bias.csv" --seed 1 --max-epochs 40000

section "§4 bsa1983 (50 / 20 trials; cap 100 failures): the tuning seed 1"
echo 'Data: asace/bsa1983-asace-trials.csv, asace/bsa1983-cac-pg-trials.csv.'
run asace/bsa1983-asace-trials.csv asace/bsa1983-cac-pg-trials.csv --seed 1 --max-epochs 100 \
  --baseline asace

if [ -f asace/bsa1983-cac-pg-seed3-trials.csv ]; then
  section "§4 bsa1983, CAC and PG on a fresh seed (seed 3, 20 trials, cap 100 failures)"
  echo 'Data: asace/bsa1983-cac-pg-seed3-trials.csv (asace: seed 1, as above).'
  run asace/bsa1983-asace-trials.csv asace/bsa1983-cac-pg-seed3-trials.csv --seed 3 \
    --max-epochs 100 --baseline asace
fi

section "§4 paper2014 at one 5,000-epoch budget (100 trials per point; seed 1)"
echo 'Data: asace/paper2014-asace-trials.csv; fig2-n100-trials.csv (run to 40,000, judged at 5,000).'
run asace/paper2014-asace-trials.csv \
  "$(only n100.csv fig2-n100-trials.csv cac pg cac-nocritic)" --seed 1 --max-epochs 5000 \
  --baseline asace

section "§4 Side by side in one run (20 trials per point; seed 11, cap 5,000)"
echo 'Data: asace/paper2014-side-by-side-trials.csv.'
run asace/paper2014-side-by-side-trials.csv --seed 11 --max-epochs 5000 --baseline cac

section "§5 The slow mode removed: dt 0.01 (100 trials; seeds 41 and 43, cap 40,000)"
echo 'Data: slow-mode/confirm/conf41, conf43 (seed 43), conf41nc (the cac-rbf-ct actor, no critic).'
rbf=(slow-mode/confirm/conf41-trials.csv cac-rbf-ct-s43=slow-mode/confirm/conf43-trials.csv
     cac-rbf-ct-nocritic=slow-mode/confirm/conf41nc-trials.csv --seed 41 --max-epochs 40000)
run "${rbf[@]}" --baseline cac-rbf-ct
ratios cac-rbf-ct pg-rbf-ct,cac-nocritic-rbf-ct,cac-rbf-ct-nocritic,cac-ct "${rbf[@]}"

section "§5 The slow mode removed: dt 0.02 and 0.005 (40 trials; seed 42, cap 40,000)"
echo 'Data: slow-mode/confirm/conf42-trials.csv.'
run slow-mode/confirm/conf42-trials.csv --seed 42 --max-epochs 40000 --baseline cac-rbf-ct
ratios cac-rbf-ct pg-rbf-ct,cac-nocritic-rbf-ct slow-mode/confirm/conf42-trials.csv --seed 42 \
  --max-epochs 40000

section "§5 E1, OU noise (100 trials per point: seeds 21, 22 with 20, 24 with 60; cap 40,000)"
echo 'Data: ct/e1/ou-s2{1,2,4}-trials.csv pooled; ct/e1/cacct-nocritic-trials.csv (cac-ct with its critic off).'
ou=(ct/e1/ou-s21-trials.csv ct/e1/ou-s22-trials.csv ct/e1/ou-s24-trials.csv
    ct/e1/cacct-nocritic-trials.csv --seed 21 --max-epochs 40000)
run "${ou[@]}" --baseline cac-ct
ratios cac-ct pg-ct,cac-nocritic-ct,cac-ct-nocritic "${ou[@]}"

section "§5 E1, white noise (100 trials per point, as above)"
echo 'Data: ct/e1/white-s2{1,2,4}-trials.csv pooled.'
white=(ct/e1/white-s21-trials.csv ct/e1/white-s22-trials.csv ct/e1/white-s24-trials.csv
       --seed 21 --max-epochs 40000)
run "${white[@]}" --baseline cac-ct
ratios cac-ct pg-ct,cac-nocritic-ct "${white[@]}"

section "§5 Confirmation at dt 0.01 (100 trials; seed 23, cap 40,000)"
echo 'Data: ct/e1/conf-dt0.01-s23-trials.csv; conf-cacct-without-critic-dt0.01-s23-trials.csv.'
conf=(ct/e1/conf-dt0.01-s23-trials.csv
      cac-ct-nocritic=ct/e1/conf-cacct-without-critic-dt0.01-s23-trials.csv --seed 23
      --max-epochs 40000)
run "${conf[@]}" --baseline cac-ct
ratios cac-ct pg-ct,cac-nocritic-ct,cac-ct-nocritic "${conf[@]}"

section "§5 E2, the long horizon, tuned (100 trials per point; seed 41, cap 10,000)"
echo 'Data: ct/e2/e2-dt*-s41-trials.csv, asace-dt*-s41-trials.csv, critic-off-dt0.01-s41-trials.csv.'
e2old=(ct/e2/e2-dt0.02-s41-trials.csv ct/e2/e2-dt0.01-s41-trials.csv
       ct/e2/e2-dt0.005-s41-trials.csv ct/e2/e2-dt0.0025-s41-trials.csv
       ct/e2/critic-off-dt0.01-s41-trials.csv ct/e2/asace-dt0.02-s41-trials.csv
       ct/e2/asace-dt0.01-s41-trials.csv --seed 41 --max-epochs 10000)
run "${e2old[@]}" --baseline cac-ct-long
ratios cac-ct-long pg-ct-long,cac-nocritic-ct-long,cac-linear-ct-long,cac-ct-long-critic-off,asace \
  "${e2old[@]}"

section "§5 E2 again, the bootstrapped critic (100 / 40 trials per point; seed 73, cap 10,000)"
echo 'Data: credit/e2-LABEL-dtDT[-n100]-trials.csv (LABEL names the learner: the algo column is the preset).'
e2=()
for label in cac-tc2-l0.9 cac-tc0.5-l0.5 cac-tc1-l0.9 twin-off pg nocritic-tuned; do
  for dt in 0.02 0.01 0.005 0.0025; do
    f=credit/e2-$label-dt$dt-trials.csv
    # dt 0.005 grown to 100 trials (credit/e2-grow.sh): its first 40 rows are the 40-trial file's.
    [ -f "credit/e2-$label-dt$dt-n100-trials.csv" ] && f=credit/e2-$label-dt$dt-n100-trials.csv
    [ -f "$f" ] && e2+=("$label=$f")
  done
done
run "${e2[@]}" --seed 73 --max-epochs 10000 --baseline cac-tc2-l0.9
ratios cac-tc2-l0.9 pg,twin-off,nocritic-tuned,cac-tc0.5-l0.5,cac-tc1-l0.9 "${e2[@]}" --seed 73 \
  --max-epochs 10000
ratios cac-tc0.5-l0.5 pg,twin-off,nocritic-tuned "${e2[@]}" --seed 73 --max-epochs 10000

section "§6 Swing-up from hanging (20 or 3 trials; seed 1001, cap 2,000 episodes)"
echo 'Data: swingup/trials_*.csv.'
run swingup/trials_cac.csv swingup/trials_baselines.csv swingup/trials_gated_cac.csv \
  swingup/trials_gated_linear.csv swingup/trials_gated_nocritic.csv swingup/trials_gated_pg.csv \
  --seed 1001 --max-epochs 2000 --baseline cac-swingup-gated
