# clump_growth.gp: measured amplitude of the fastest wave of examples/clump2d against the analysis' prediction, log scale.
# Variables: out, dir (holding clump2d_growth.dat: time, amplitude/dx, predicted/dx or NaN).
load 'docs/gp/common.gp'
set title 'fastest lattice mode of the 2D box in tension: measured and predicted growth'
set xlabel 'time'
set ylabel 'wave amplitude / dx'
set logscale y
set format y '10^{%L}'
set key top left
plot dir.'/clump2d_growth.dat' using 1:2 with lines lw 2 title 'simulation (sphstab\_sim\_wave\_amplitude)', \
     '' using 1:3 with lines lw 2 dt 2 title 'analysis: start x exp(rate t), sphstab\_growth\_rate\_k'
