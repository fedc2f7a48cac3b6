#!/usr/bin/env bash
# Usage: old_files.sh CAC_BIN DATA_DIR OUT_DIR WITH_RENDER
# Files written by 0.2.0 (tests/data/v0.2.0, made by that version's binary) keep working: each
# config.json reproduces its epochs.csv under `cac train --config`; each policy.json rolls out to
# its episode.csv under `cac render --policy`; and `cac sweep --resume` grows the stored sweep
# folder to what a fresh sweep of the same flags writes (trials.csv bar wall_s).
set -u
bin=$1; data=$2; out=$3; render=$4
rm -rf "$out"; mkdir -p "$out"
status=0
for dir in "$data"/train-*; do
  name=$(basename "$dir")
  "$bin" train --config "$dir/config.json" --out "$out/$name" --quiet ||
    { echo "$name: train --config failed"; status=1; continue; }
  cmp -s "$dir/epochs.csv" "$out/$name/epochs.csv" ||
    { echo "$name: epochs.csv differs from 0.2.0's"; status=1; }
  if [ "$render" = ON ] && [ -f "$dir/policy.json" ]; then
    "$bin" render --policy "$dir/policy.json" --out "$out/$name-render" --seconds 2 --fps 10 \
      --width 32 --height 24 --msaa 0 --quiet || { echo "$name: render failed"; status=1; continue; }
    cmp -s "$dir/episode.csv" "$out/$name-render/episode.csv" ||
      { echo "$name: episode.csv differs from 0.2.0's"; status=1; }
  fi
done
cp -r "$data/sweep" "$out/resumed"
"$bin" sweep --resume --out "$out/resumed" --quiet --threads 2 >/dev/null ||
  { echo "sweep --resume of the 0.2.0 folder failed"; status=1; }
"$bin" sweep --resume --out "$out/resumed" --trials 3 --quiet --threads 2 >/dev/null ||
  { echo "sweep --resume --trials 3 of the 0.2.0 folder failed"; status=1; }
algos=$(/usr/bin/python3 -c 'import json,sys; print(",".join(json.load(open(sys.argv[1]))["algos"]))' "$data/sweep/sweep.json")
"$bin" sweep --algos "$algos" --dts 0.02 --trials 3 --seed 7 --max-epochs 60 --out "$out/fresh" \
  --quiet --threads 2 >/dev/null || { echo "fresh sweep failed"; status=1; }
diff <(cut -d, -f1-8 "$out/resumed/trials.csv" | sort) <(cut -d, -f1-8 "$out/fresh/trials.csv" | sort) >/dev/null ||
  { echo "the resumed 0.2.0 sweep differs from a fresh one"; status=1; }
[ $status -eq 0 ] && echo "0.2.0 files: ok"
exit $status
