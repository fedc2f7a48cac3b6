#!/usr/bin/env bash
# Runs `cac train` over a seed range (at most $CAC_PAR processes at once, default 2) and prints
# one summary line: successes/trials and median, p10, p90 epochs to success over the
# successful trials (linear interpolation), plus mean wall time per trial.
# Usage: scripts/tune.sh LABEL ALGO DT FIRST_SEED LAST_SEED [--set K=V ...] [--max-epochs N]
# Results land in $CAC_TUNE_DIR/LABEL/seed_N (default out/tune); a summary line is appended to
# $CAC_TUNE_DIR/summary.tsv.
set -euo pipefail
cd "$(dirname "$0")/.."
label=$1; algo=$2; dt=$3; first=$4; last=$5; shift 5
bin=${CAC_BIN:-build/apps/cac}
root=${CAC_TUNE_DIR:-out/tune}
par=${CAC_PAR:-2}
dir=$root/$label
rm -rf "$dir"; mkdir -p "$dir"
seq "$first" "$last" | xargs -P "$par" -I{} "$bin" train --algo "$algo" --dt "$dt" --seed {} \
  --out "$dir/seed_{}" --quiet "$@" || true  # a diverged trial (exit 1) counts as a failure
python3 - "$dir" "$label" "$algo" "$dt" "$first" "$last" "$*" <<'PY' | tee -a "$root/summary.tsv"
import json, sys, pathlib
d, label, algo, dt, first, last, extra = sys.argv[1:]
eps, wall, n, diverged = [], [], 0, 0
for s in range(int(first), int(last) + 1):
    n += 1
    f = pathlib.Path(d) / f"seed_{s}" / "result.json"
    if not f.exists():
        diverged += 1
        continue
    r = json.loads(f.read_text())
    wall.append(r["wall_s"])
    if r["success"]:
        eps.append(r["epochs_to_success"])
def pct(v, q):
    v = sorted(v)
    if not v: return float("nan")
    k = (len(v) - 1) * q
    i = int(k)
    return v[i] if i + 1 >= len(v) else v[i] + (v[i + 1] - v[i]) * (k - i)
print(f"{label}\t{algo}\tdt={dt}\tseeds={first}-{last}\t{len(eps)}/{n}\tmedian={pct(eps,.5):g}"
      f"\tp10={pct(eps,.1):g}\tp90={pct(eps,.9):g}\tmean={sum(eps)/max(len(eps),1):.0f}"
      f"\twall={sum(wall)/max(len(wall),1):.2f}s\tdiverged={diverged}\t{extra}")
PY
