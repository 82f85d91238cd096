# fig13.gp: the paper's Fig. 1.3, velocity history of a kicked particle for several strains (examples/fig13, integrator).
# Variables: out, data (blocks "time strain velocity" separated by two blank lines, one per strain; mk/figures.sh makes it),
# cross (optional: the time at which two particles first pass through each other at the first strain, from tools/kick).
load 'docs/gp/common.gp'
set title "velocity of the kicked particle (paper Fig. 1.3; cubic, h = dx, paper form, neighbour density)"
set xlabel 't  [dx/c]'
set ylabel '|v|  [c]'
set logscale y
set format y '10^{%L}'
set key outside right title 'strain {/Symbol h}'
stats data using 2 nooutput
nb = STATS_blocks
strains = ''
do for [i=0:nb-1] {
  stats data index i using 2 nooutput
  strains = strains.sprintf(' %g', STATS_min)
}
# One hue per strain, far apart: tension (< 0) in warm colours and solid,
# compression in cool colours and thinner (it stays at the kick's level).
warm = "#e41a1c #ff7f00 #984ea3 #a6761d"
cool = "#377eb8 #4daf4a #000000 #999999"
nt = 0
do for [i=1:nb] { if (real(word(strains, i)) < 0) { nt = nt + 1 } }
set yrange [1e-14:1e3] # after the stats, which would apply it to the strains
colour(i) = real(word(strains, i+1)) < 0 ? word(warm, (i % 4) + 1) : word(cool, ((i - nt) % 4) + 1)
if (exists("cross")) {
  set arrow 1 from cross, graph 0 to cross, graph 1 nohead dt 3 lw 1.5 lc rgb '#e41a1c'
  set label 1 sprintf("first crossing of two\nparticles ({/Symbol h} = %s)", word(strains, 1)) at cross, 1e2 left offset 0.5, 0
}
plot for [i=0:nb-1] data index i using 1:(abs($3) > 0 ? abs($3) : 1/0) with lines \
     lw (real(word(strains, i+1)) < 0 ? 2 : 1.25) lc rgb colour(i) title word(strains, i+1)
