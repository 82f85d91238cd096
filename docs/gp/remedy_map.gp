# remedy_map.gp: the cubic's verdict map without and with artificial stress (examples/remedy_figdata map).
# Variables: out, off, as (matrix files: verdict codes over h/dx and strain).
load 'docs/gp/common.gp'
unset key
set terminal pngcairo size 1100,540 enhanced font 'DejaVu Sans,11'
set output out
# Codes 0-4 of sphstab-map's matrix output; 4 (blue) is unstable at this time step only.
set palette defined (0 '#4daf4a', 1 '#ffd92f', 2 '#c77cc4', 3 '#e41a1c', 4 '#377eb8')
set palette maxcolors 5
set cbrange [-0.5:4.5]
unset colorbox
set autoscale fix
set xtics 0.4
set mxtics 2
set xlabel 'h/dx'
set multiplot layout 1,2 title "Cubic kernel, symmetric form, continuity density, c dt/h = 0.1 (maximum over {/Symbol q})\ngreen: stable, yellow: marginal, violet: unstable at {/Symbol q} < {/Symbol p} only, red: 2 dx mode unstable, blue: unstable at this dt only"
set title 'without artificial stress'
set ylabel 'strain 1 - {/Symbol r}_0/{/Symbol r}   (< 0: tension)'
plot off nonuniform matrix using 1:2:3 with image notitle
set title 'artificial stress {/Symbol e} = 0.3, n = 4, dp = dx, R per particle'
unset ylabel
plot as nonuniform matrix using 1:2:3 with image notitle
unset multiplot
