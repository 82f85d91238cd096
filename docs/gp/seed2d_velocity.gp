# seed2d_velocity.gp: the kicked particle's speed in examples/seed2d, tension and compression, against the analysis' fastest growth (log scale).
# Variables: out, dir (holding seed2d_velocity.dat: t in dx/c, |v| tension, |v| compression, predicted, in c).
load 'docs/gp/common.gp'
set title "The kicked particle's speed in the 40 x 40 elastic body (5% volume strain, G = 0.3 K, cubic, h = 1.2 dx)\nagainst the analysis' fastest growth {/Symbol g} (the kick excites every mode: v {/Symbol \265} exp({/Symbol g} t) / t)"
set xlabel 'time  (dx/c)'
set ylabel '|v| of the kicked particle / c'
set logscale y
set format y '10^{%L}'
set key top left
plot dir.'/seed2d_velocity.dat' using 1:2 with lines lw 2 title 'tension (simulation)', \
     '' using 1:3 with lines lw 2 title 'compression (simulation)', \
     '' using 1:4 with lines lw 2 dt 2 lc rgb '#444444' title 'analysis: exp({/Symbol g} t) / t, sphstab\_max\_growth\_k'
