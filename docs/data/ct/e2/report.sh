#!/usr/bin/env bash
# E2's tables and plots (docs/results.md §5) from the kept per-trial data in this folder:
# tables.md (stats.py: success with Wilson intervals, median with bootstrap CI, p90, sim. s;
# median ratios against cac-ct-long), summary.csv, ratios.csv, and docs/img/ct-e2-*.png
# (plot.gp). Usage: docs/data/ct/e2/report.sh   (from the repository root)
set -euo pipefail
here=docs/data/ct/e2
/usr/bin/python3 docs/data/ct/stats.py \
  --ratios cac-ct-long,pg-ct-long,cac-nocritic-ct-long,cac-linear-ct-long \
  --csv "$here/summary.csv" --ratios-csv "$here/ratios.csv" "$here"/e2-dt*-trials.csv \
  "$here"/asace-dt*-trials.csv \
  > "$here/tables.md"
# One algorithm's rows together, in dt order, so that gnuplot joins them into a line.
for f in summary ratios; do
  { head -1 "$here/$f.csv"; tail -n +2 "$here/$f.csv" | sort -t, -k1,1 -k3,3g -k2,2g; } \
    > "$here/$f.tmp" && mv "$here/$f.tmp" "$here/$f.csv"
done
gnuplot -e "ratios='$here/ratios.csv'; summary='$here/summary.csv'; out='docs/img/ct-e2'; \
  ttl='E2, --task long'; base='cac-ct-long'; o1='pg-ct-long'; o2='cac-nocritic-ct-long'; \
  algos='cac-ct-long pg-ct-long cac-nocritic-ct-long cac-linear-ct-long asace'; cap='10,000'" \
  docs/data/ct/plot.gp
