# sigma.gp: the summed-W'' criterion h^3 sum_odd W''(j dx) = C_1 Sigma(h/dx) of every kernel (figdata sigma).
# Variables: out, dir, kernels (space-separated names).
load 'docs/gp/common.gp'
set title "h^3 {/Symbol S}_{odd j} W''(j dx): > 0 unstable in tension, < 0 unstable in compression (2 dx mode)"
set xlabel 'h/dx'
set ylabel "C_1 {/Symbol S}(h/dx)"
set yrange [-0.2:1.2]
set xrange [0.5:3.5]
set key outside right
set xzeroaxis lt -1
plot for [k in kernels] sprintf('%s/sigma_%s.dat', dir, k) using 1:3 with lines lw 2 title k
