# clump_growth.gp: measured amplitude of the dominant wave of examples/clump2d against the analysis' prediction, log scale.
# Variables: out, dir (holding clump2d_growth.dat: time in dx/c, amplitude/dx, predicted/dx or NaN).
load 'docs/gp/common.gp'
set title "The dominant wave of the 2D box in 5% tension: measured and predicted growth\n(the wave of largest measured amplitude; 24 x 24 square lattice, cubic, h/dx = 1.3, symmetric, summation)"
set xlabel 'time  (dx/c)'
set ylabel 'wave amplitude / dx'
set logscale y
set format y '10^{%L}'
set key bottom right
plot dir.'/clump2d_growth.dat' using 1:2 with lines lw 2 title 'simulation (sphstab\_sim\_wave\_amplitude)', \
     '' using 1:3 with lines lw 2 dt 2 title 'analysis: start x exp(rate t), sphstab\_growth\_rate\_k'
