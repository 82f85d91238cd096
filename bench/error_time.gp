# error_time.gp: docs/figures/bench_error_time.png from the tables of bench_error_time (run by bench/report.sh).
#   gnuplot -e "data='error_time.tsv'; simdata='error_time_sim.tsv'; out='bench_error_time.png'" bench/error_time.gp
# data (analysis rows, all scenes): family, scan points, time per answer (s),
# median rel. error, median rel. error over scenes with an interior fastest
# mode, max rel. error.
# simdata (simulation rows, the cubic scenes; one block per line): line id,
# n, growth, time per answer (s), median rel. error, median rel. error over
# interior modes, max rel. error, and the median and max against the lattice
# mode's own rate.
set terminal pngcairo size 1100,1000 font "sans,10"
set output out
set logscale xy
set format x "10^{%L}"
set format y "10^{%L}"
set xlabel "time per answer (s)"
set ylabel "relative error of the fastest growth rate"
set title "Fastest-growing mode: run time against error (lower left is better)\nanalysis: 46 scenes; simulation (sim.): the 6 cubic scenes of the same set"
set key outside bottom center horizontal maxrows 9 Left reverse width -12 samplen 3
set grid
set yrange [1e-17:2]
set xrange [3e-7:20]
fam(f, col) = (strcol(1) eq f ? column(col) : NaN)
plot data using 3:(fam("scan-closed", 6)) with linespoints lw 2 pt 7 lc rgb "#1f77b4" title "scan, closed form: max", \
     data using 3:(fam("scan-closed", 5)) with linespoints lw 2 dt 2 pt 6 lc rgb "#1f77b4" title "scan, closed form: median, interior modes", \
     data using 3:(fam("scan-LAPACKE", 6)) with linespoints lw 2 pt 5 lc rgb "#d62728" title "scan, LAPACKE: max", \
     data using 3:(fam("scan-LAPACKE", 5)) with linespoints lw 2 dt 2 pt 4 lc rgb "#d62728" title "scan, LAPACKE: median, interior modes", \
     data using 3:(fam("max_growth", 6)) with points pt 9 ps 2.5 lc rgb "#2ca02c" title "sphstab\\_max\\_growth: max", \
     data using 3:(fam("max_growth", 5)) with points pt 8 ps 2.5 lc rgb "#2ca02c" title "sphstab\\_max\\_growth: median, interior", \
     simdata using 4:(fam("eigen-n", 7)) with linespoints lw 2 pt 13 lc rgb "#9467bd" title "sim., eigenmode, n = 64..2048 (growth 10^2): max", \
     simdata using 4:(fam("eigen-n", 6)) with linespoints lw 2 dt 2 pt 12 lc rgb "#9467bd" title "sim., eigenmode, n = 64..2048: median, interior", \
     simdata using 4:(fam("eigen-growth", 7)) with linespoints lw 2 dt 4 pt 11 lc rgb "#9467bd" title "sim., eigenmode, growth 10^2..10^6 (n = 256): max", \
     simdata using 4:(fam("eigen-growth", 8)) with linespoints lw 1 dt 3 pt 11 lc rgb "#9467bd" title "sim., eigenmode, growth 10^2..10^6: median against the lattice mode", \
     simdata using 4:(fam("pos-growth-growth", 7)) with linespoints lw 2 pt 15 lc rgb "#8c564b" title "sim., position mode + fit\\_growth, growth 10^2..10^6: max", \
     simdata using 4:(fam("pos-recur-growth", 7)) with linespoints lw 2 dt 2 pt 14 lc rgb "#8c564b" title "sim., position mode + fit\\_recurrence, growth 10^2..10^6: max", \
     simdata using 4:(fam("pos-recur-growth", 8)) with linespoints lw 1 dt 3 pt 14 lc rgb "#8c564b" title "sim., position mode + fit\\_recurrence: median against the lattice mode", \
     simdata using 4:(fam("kick-growth", 7)) with linespoints lw 2 pt 3 lc rgb "#ff7f0e" title "sim., kick, growth 10^2..10^6 (n = 257): max", \
     simdata using 4:(fam("kick-laplace-growth", 7)) with linespoints lw 2 dt 2 pt 3 lc rgb "#ff7f0e" title "sim., kick + Laplace, growth 10^2..10^6: max", \
     simdata using 4:(fam("kick-n", 7)) with linespoints lw 2 pt 2 lc rgb "#7f7f7f" title "sim., kick, n = 65..257 (growth 10^4): max", \
     simdata using 4:(fam("kick-laplace-n", 7)) with linespoints lw 2 dt 2 pt 2 lc rgb "#7f7f7f" title "sim., kick + Laplace, n = 65..257: max"
