# growth_map.gp: a growth-rate map (sphstab-map --format matrix --show growth).
# Variables: out, data, ttl.
load 'docs/gp/common.gp'
unset key
set title ttl
set xlabel 'h/dx'
set ylabel 'strain {/Symbol h} = 1 - {/Symbol r}_0/{/Symbol r}   (< 0: tension)'
set cblabel 'growth rate ln|{/Symbol l}_{max}|/dt  [c/dx]'
set palette defined (0 'white', 0.02 '#fff5b0', 0.3 '#fd8d3c', 1 '#800026')
set cbrange [0:*]
set autoscale fix
set xtics 0.2
plot data nonuniform matrix using 1:2:3 with image notitle
