#!/usr/bin/env bash
# CPU per one-epoch trial in a one-thread sweep: `cac sweep --algos pg --dts 0.04 --max-epochs 1
# --threads 1` of N1 and N2 trials, user + system CPU of each (GNU time), and the slope
# (cpu(N2) - cpu(N1)) / (N2 - N1): what one more trial costs, the start-up and the summary
# aside. With REF_BIN=... a second binary runs alternately in each round, for a ratio.
# Usage: bench/trial_cost.sh CAC_BIN [ROUNDS] [N1 N2]   (default: 3 rounds of 2000 and 16000)
set -uo pipefail
bin=$1; rounds=${2:-3}; n1=${3:-2000}; n2=${4:-16000}
work=${WORK:-/tmp/cac_trial_cost}
args=(--algos pg --dts 0.04 --max-epochs 1 --threads 1 --quiet)
cpu() {  # cpu BIN N: user + system seconds of one sweep
  rm -rf "$work"; mkdir -p "$work"
  /usr/bin/time -f "%U %S" -o "$work.time" "$1" sweep "${args[@]}" --trials "$2" --out "$work/s" >/dev/null
  awk '{print $1 + $2}' "$work.time"
}
for r in $(seq 1 "$rounds"); do
  for b in "$bin" ${REF_BIN:-}; do
    tag=$([ "$b" = "$bin" ] && echo new || echo ref)
    c1=$(cpu "$b" "$n1"); c2=$(cpu "$b" "$n2")
    printf '%s round %s: %s trials %.2f s CPU, %s trials %.2f s CPU: %.1f us per trial, load %s\n' \
      "$tag" "$r" "$n1" "$c1" "$n2" "$c2" "$(echo "($c2 - $c1) / ($n2 - $n1) * 1000000" | bc -l)" \
      "$(cut -d' ' -f1 /proc/loadavg)"
  done
done
