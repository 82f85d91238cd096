# seed2d.gp: the seed paper's Figs. 1.1-1.2 from examples/seed2d: the body at the start, in tension after the growth (clumped), and in compression after as many steps (three panels).
# Variables: out, dir (holding seed2d_{initial,tension,compression}.dat: x y held per particle, in dx).
load 'docs/gp/common.gp'
set terminal pngcairo size 1500,560 enhanced font 'DejaVu Sans,11'
set output out
unset grid
unset key
set size ratio -1
set xrange [-1:40]
set yrange [-1:40]
set xtics 10
set ytics 10
set multiplot layout 1,3 margins 0.04, 0.98, 0.08, 0.82 spacing 0.045 title "An elastic body (G = 0.3 K) of 40 x 40 particles, cubic kernel h = 1.2 dx, symmetric form, no viscosity, its boundary layer held (grey);\nthe central particle kicked by 10^{-10} c (as in Swegle, Hicks and Attaway's Figs. 1.1-1.2)"
set title 'start (Fig. 1.1): the square lattice'
plot dir.'/seed2d_initial.dat' using 1:($3 == 0 ? $2 : 1/0) with points pt 7 ps 0.45 lc rgb '#1b9e77', \
     '' using 1:($3 == 1 ? $2 : 1/0) with points pt 7 ps 0.45 lc rgb '#aaaaaa'
set title '5% tension, after the growth (Fig. 1.2): clumped'
plot dir.'/seed2d_tension.dat' using 1:($3 == 0 ? $2 : 1/0) with points pt 7 ps 0.45 lc rgb '#d95f02', \
     '' using 1:($3 == 1 ? $2 : 1/0) with points pt 7 ps 0.45 lc rgb '#aaaaaa'
set title '5% compression, as many steps: unchanged'
plot dir.'/seed2d_compression.dat' using 1:($3 == 0 ? $2 : 1/0) with points pt 7 ps 0.45 lc rgb '#7570b3', \
     '' using 1:($3 == 1 ? $2 : 1/0) with points pt 7 ps 0.45 lc rgb '#aaaaaa'
unset multiplot
