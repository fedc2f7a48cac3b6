# Plots of E1/E2 ("Where the critic pays", docs/results.md) from stats.py's CSVs.
# gnuplot -e "ratios='r.csv'; summary='s.csv'; out='prefix'; ttl='E1, OU noise'" plot.gp
# writes prefix-ratios.png (median ratios PG/CAC and no-critic/CAC against dt, bootstrap 95%
# intervals; > 1 means CAC needs fewer epochs) and prefix-success.png (success rate, Wilson 95%).
# Optional: base, o1, o2 (the ratios' algorithms), algos (the success plot's), cap (epochs), e.g.
# E2: -e "base='cac-ct-long'; o1='pg-ct-long'; o2='cac-nocritic-ct-long'; algos='...'; cap='5,000'"
if (!exists("base")) base = "cac-ct"
if (!exists("o1")) o1 = "pg-ct"
if (!exists("o2")) o2 = "cac-nocritic-ct"
if (!exists("algos")) algos = "cac-ct pg-ct cac-nocritic-ct cac-linear-ct"
if (!exists("cap")) cap = "40,000"
set datafile separator ","
set terminal pngcairo size 800,500 font ",11"
set logscale x 2
set xtics ("0.00125" 0.00125, "0.0025" 0.0025, "0.005" 0.005, "0.01" 0.01, "0.02" 0.02, "0.04" 0.04)
set xlabel "dt [s]"
set grid
set key top left
set output out."-ratios.png"
set title ttl.": median epochs of the other algorithm / median of CAC"
set ylabel "ratio (> 1: CAC faster)"
set logscale y 2
f(s, want, v) = (s eq want) ? v : NaN
plot 1 lw 1 dt 2 lc rgb "gray" notitle, \
     ratios u 3:(f(strcol(1), o1, $4)):(f(strcol(1), o1, $5)):(f(strcol(1), o1, $6)) \
       every ::1 w yerrorlines lw 2 pt 7 t o1." / ".base, \
     ratios u ($3*1.06):(f(strcol(1), o2, $4)):(f(strcol(1), o2, $5)):(f(strcol(1), o2, $6)) \
       every ::1 w yerrorlines lw 2 pt 5 t o2." / ".base
unset logscale y
set output out."-success.png"
set title ttl.": trials solved within ".cap." epochs"
set ylabel "success rate"
set yrange [0:1.05]
set key bottom left
g(s, want, v) = (s eq want) ? v : NaN
plot for [a in algos] \
     summary u 2:(g(strcol(1), a, $4/$3)):(g(strcol(1), a, $5)):(g(strcol(1), a, $6)) \
       every ::1 w yerrorlines lw 2 t a
