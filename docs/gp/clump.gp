# clump.gp: particles of examples/clump2d before, during and after the tensile clumping (three panels).
# Variables: out, dir (holding clump2d_{before,during,after}.dat: x y per particle).
load 'docs/gp/common.gp'
set terminal pngcairo size 1260,460 enhanced font 'DejaVu Sans,11'
set output out
unset grid
unset key
set size ratio -1
set xrange [0:24]
set yrange [0:24]
set xtics 6
set ytics 6
set multiplot layout 1,3 title 'square lattice in 5% tension, cubic h/dx = 1.3, symmetric form: the tensile instability clumps particles'
set title 'start (displacements 10^{-6} dx)'
plot dir.'/clump2d_before.dat' using 1:2 with points pt 7 ps 0.6 lc rgb '#1b9e77'
set title 'the fastest mode at 0.1 dx'
plot dir.'/clump2d_during.dat' using 1:2 with points pt 7 ps 0.6 lc rgb '#7570b3'
set title 'clumped: particles pair up'
plot dir.'/clump2d_after.dat' using 1:2 with points pt 7 ps 0.6 lc rgb '#d95f02'
unset multiplot
