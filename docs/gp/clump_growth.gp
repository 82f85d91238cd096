# clump_growth.gp: measured amplitude of the fastest wave of examples/clump2d against the analysis' prediction, log scale.
# Variables: out, dir (holding clump2d_growth.dat: time, amplitude/dx, predicted/dx or NaN).
load 'docs/gp/common.gp'
set title "The fastest lattice mode of the 2D box in 5% tension: measured and predicted growth\n(square lattice 24 x 24, cubic kernel, h/dx = 1.3, symmetric form, summation density)"
set xlabel 'time  (dx = m = K = 1; c = 1.025, so the unit is 1.025 dx/c)'
set ylabel 'wave amplitude / dx'
set logscale y
set format y '10^{%L}'
set key bottom right
plot dir.'/clump2d_growth.dat' using 1:2 with lines lw 2 title 'simulation (sphstab\_sim\_wave\_amplitude)', \
     '' using 1:3 with lines lw 2 dt 2 title 'analysis: start x exp(rate t), sphstab\_growth\_rate\_k'
