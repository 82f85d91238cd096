# fig13.gp: the paper's Fig. 1.3, velocity history of a kicked particle for several strains (examples/fig13, integrator).
# Variables: out, data (blocks "time strain velocity" separated by two blank lines, one per strain; mk/figures.sh makes it).
load 'docs/gp/common.gp'
set title 'velocity of the kicked particle (paper Fig. 1.3); {/Symbol h} < 0 tension'
set xlabel 'time'
set ylabel '|v|'
set logscale y
set format y '10^{%L}'
set key outside right
stats data using 2 nooutput
nb = STATS_blocks
strains = ''
do for [i=0:nb-1] {
  stats data index i using 2 nooutput
  strains = strains.sprintf(' %g', STATS_min)
}
plot for [i=0:nb-1] data index i using 1:(abs($3) > 0 ? abs($3) : 1/0) with lines lw 2 \
     title '{/Symbol h} = '.word(strains, i+1)
