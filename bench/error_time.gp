# error_time.gp: docs/figures/bench_error_time.png from the table of bench_error_time (run by bench/report.sh).
#   gnuplot -e "data='error_time.tsv'; out='bench_error_time.png'" bench/error_time.gp
# Columns: family, scan points, time per answer (s), median rel. error,
# median rel. error over scenes with an interior fastest mode, max rel. error.
set terminal pngcairo size 900,760 font "sans,11"
set output out
set logscale xy
set format x "10^{%L}"
set format y "10^{%L}"
set xlabel "time per answer (s)"
set ylabel "relative error of the fastest growth rate"
set title "Fastest-growing mode: run time against error (lower left is better)"
set key outside bottom center horizontal maxcols 2 width -6
set grid
set yrange [1e-17:2]
fam(f, col) = (strcol(1) eq f ? column(col) : NaN)
plot data using 3:(fam("scan-closed", 6)) with linespoints lw 2 pt 7 lc rgb "#1f77b4" title "scan, closed form: max", \
     data using 3:(fam("scan-closed", 5)) with linespoints lw 2 dt 2 pt 6 lc rgb "#1f77b4" title "scan, closed form: median, interior modes", \
     data using 3:(fam("scan-LAPACKE", 6)) with linespoints lw 2 pt 5 lc rgb "#d62728" title "scan, LAPACKE: max", \
     data using 3:(fam("scan-LAPACKE", 5)) with linespoints lw 2 dt 2 pt 4 lc rgb "#d62728" title "scan, LAPACKE: median, interior modes", \
     data using 3:(fam("max_growth", 6)) with points pt 9 ps 2.5 lc rgb "#2ca02c" title "sphstab\\_max\\_growth: max", \
     data using 3:(fam("max_growth", 5)) with points pt 8 ps 2.5 lc rgb "#2ca02c" title "sphstab\\_max\\_growth: median, interior"
