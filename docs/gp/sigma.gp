# sigma.gp: the summed-W'' criterion h^3 sum_odd W''(j dx) = C_1 Sigma(h/dx) of every kernel (figdata sigma), full range and near zero.
# Variables: out, dir, kernels (space-separated names); dir/sigma_gaussian8.dat is the Gaussian truncated at 8h
# (figdata gaussian 8, "gaussian 8h"), whose sum stays positive where the table Gaussian's (cut at 3h) turns negative.
load 'docs/gp/common.gp'
set terminal pngcairo size 860,760 enhanced font 'DejaVu Sans,11'
set output out
set xrange [0.5:3.5]
set xzeroaxis lt -1
# Fixed margins so that both panels share the x axis; one key for both.
set lmargin at screen 0.12
set rmargin at screen 0.72
set key at screen 0.99, screen 0.9 right top
set multiplot layout 2,1 title "h^3 {/Symbol S}_{odd j} W''(j dx): > 0 unstable in tension, < 0 unstable in compression (2 dx mode)"
set title 'every kernel, full range'
set ylabel "C_1 {/Symbol S}(h/dx)"
# Wendland C6 peaks at 1.77 (h/dx = 1.18) and the quadratic reaches 1.31 at 3.5: the range shows both.
set yrange [-0.1:1.9]
plot for [k in kernels] sprintf('%s/sigma_%s.dat', dir, k) using 1:3 with lines lw 2 title k, \
     dir.'/sigma_gaussian8.dat' using 1:3 with lines lw 2 dt 2 lc rgb '#377eb8' title 'gaussian 8h'
unset key
set title 'near zero (curves leave the range): the sign is what decides'
set xlabel 'h/dx'
set yrange [-0.012:0.012]
set format y '%.3f'
plot for [k in kernels] sprintf('%s/sigma_%s.dat', dir, k) using 1:3 with lines lw 2 title k, \
     dir.'/sigma_gaussian8.dat' using 1:3 with lines lw 2 dt 2 lc rgb '#377eb8' title 'gaussian 8h'
unset multiplot
