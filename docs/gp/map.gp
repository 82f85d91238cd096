# map.gp: a verdict map (sphstab-map --format matrix --show verdict): h/dx against strain.
# Variables: out, data, ttl.
load 'docs/gp/common.gp'
unset key
set title ttl
set xlabel 'h/dx'
set ylabel 'strain {/Symbol h} = 1 - {/Symbol r}_0/{/Symbol r}   (< 0: tension)'
# Codes 0-4 of sphstab-map's matrix output; 4 (blue) is unstable at this time step only.
set palette defined (0 '#4daf4a', 1 '#ffd92f', 2 '#c77cc4', 3 '#e41a1c', 4 '#377eb8')
set palette maxcolors 5
set cbrange [-0.5:4.5]
set cbtics ('stable for dt {/Symbol \243} dt_{max}' 0, 'marginal (neutral mode)' 1, \
            'unstable at {/Symbol q} < {/Symbol p} only' 2, 'unstable, 2 dx mode' 3, \
            'unstable at this dt only' 4) scale 0
set colorbox user origin 0.74, 0.15 size 0.025, 0.7
set rmargin at screen 0.72
set autoscale fix
set xtics 0.2
set mxtics 2
plot data nonuniform matrix using 1:2:3 with image notitle
