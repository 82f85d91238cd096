# kernel_map.gp: verdict of every kernel against h/dx, in tension and in compression.
# Variables: out, tens, comp (matrix files of sphstab-map --map kernel); ytics set by the caller.
load 'docs/gp/common.gp'
unset key
set terminal pngcairo size 860,700 enhanced font 'DejaVu Sans,11'
set output out
# Codes 0-4 of sphstab-map's matrix output; 4 (blue) is unstable at this time step only.
set palette defined (0 '#4daf4a', 1 '#ffd92f', 2 '#c77cc4', 3 '#e41a1c', 4 '#377eb8')
set palette maxcolors 5
set cbrange [-0.5:4.5]
unset colorbox
set yrange [7.5:-0.5]
set xrange [0.795:3.005]
set xtics 0.2
set grid noytics
set multiplot layout 2,1 title "Verdict of each kernel (maximum over {/Symbol q}; paper form, neighbour density)\ngreen: stable, yellow: marginal, violet: unstable at {/Symbol q} < {/Symbol p} only,\nred: 2 dx mode unstable, blue: unstable at this dt only"
set title 'tension, strain -0.01'
plot tens nonuniform matrix using 1:2:3 with image notitle
set title 'compression, strain +0.01'
set xlabel 'h/dx'
plot comp nonuniform matrix using 1:2:3 with image notitle
unset multiplot
