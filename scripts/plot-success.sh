#!/usr/bin/env bash
# Plots success rate against dt, one line per algorithm, from a sweep's summary.csv(s), with
# 95% Wilson intervals: the picture of *reliability* that median epochs alone hide.
# Usage: scripts/plot-success.sh OUT.png SUMMARY.csv [SUMMARY2.csv ...]
set -euo pipefail
out=$1; shift
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
# algo,dt,trials,successes,... -> one data block per algo: dt rate lo hi
awk -F, 'FNR>1 {n=$3; s=$4; p=s/n; z=1.96; d=1+z*z/n; c=(p+z*z/(2*n))/d;
  h=z*sqrt(p*(1-p)/n+z*z/(4*n*n))/d; printf "%s %s %.4f %.4f %.4f %d/%d\n", $1, $2, p, c-h, c+h, s, n}' "$@" \
  | sort -k1,1 -k2,2g >"$tmp/all.dat"
# Algorithm names come from the CSV files (input): the script names its data files by number,
# shows a name only with characters outside [A-Za-z0-9._:+-] as '?', and never puts $out into
# gnuplot (the plot goes to gnuplot's stdout), so no input reaches gnuplot as code.
plot=""
i=0
while IFS= read -r a; do
  i=$((i+1))
  awk -v a="$a" '$1 == a { $1 = ""; sub(/^ /, ""); print }' "$tmp/all.dat" >"$tmp/$i.dat"
  label=$(printf '%s' "$a" | LC_ALL=C tr -c 'A-Za-z0-9._:+-' '?')
  plot+="'$tmp/$i.dat' using 1:2:3:4 with yerrorlines lw 2 pt 7 lc $i title '$label', "
done < <(cut -d' ' -f1 "$tmp/all.dat" | awk '!seen[$0]++')
[ -n "$plot" ] || { echo "plot-success.sh: no rows in $*" >&2; exit 2; }
gnuplot >"$tmp/plot.png" <<EOT
set terminal pngcairo size 900,560 font 'DejaVu Sans,11'
set output
set title "Success rate against time step (95% Wilson intervals)"
set logscale x
set xlabel 'time step dt [s]'
set ylabel 'trials that reached 3 consecutive 10 s balances'
set yrange [0:1.05]
set key outside right
set grid
set xtics (0.0025, 0.005, 0.01, 0.02, 0.04)
set xrange [0.002:0.05]
plot ${plot%, }
EOT
mv "$tmp/plot.png" "$out"
echo "wrote $out"
