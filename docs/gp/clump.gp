# clump.gp: particles of examples/clump2d before, during and after the tensile clumping (three panels).
# Variables: out, dir (holding clump2d_{before,during,after}.dat: x y per particle, wrapped
# into the 24 x 24 box, in the order of the sites (i + 0.5, j + 0.5), i fastest).
load 'docs/gp/common.gp'
set terminal pngcairo size 1500,560 enhanced font 'DejaVu Sans,11'
set output out
unset grid
unset key
set size ratio -1
set xrange [0:24]
set yrange [0:24]
set xtics 6
set ytics 6
N = 24
# The site of particle n, and a displacement wrapped to the nearest image.
sx(n) = (int(n) % N) + 0.5
sy(n) = int(int(n) / N) + 0.5
wrap(d) = d - N * floor(d / N + 0.5)
set multiplot layout 1,3 margins 0.04, 0.91, 0.08, 0.82 spacing 0.045 title "A square lattice in 5% tension (cubic kernel, h/dx = 1.3, symmetric form, summation density, no viscosity):\nthe tensile instability grows from 10^{-6} dx and clumps the particles into pairs and groups of four"
set title 'start: the lattice, displacements 10^{-6} dx'
unset colorbox
plot dir.'/clump2d_before.dat' using 1:2 with points pt 7 ps 0.55 lc rgb '#1b9e77'
# The unstable modes grow out of the noise: their pattern, drawn 8 times larger.
set title 'the unstable modes have grown to 0.1 dx: displacements x 8'
plot dir.'/clump2d_during.dat' using (sx($0)):(sy($0)):(8 * wrap($1 - sx($0))):(8 * wrap($2 - sy($0))) \
       with vectors head size 0.3,20 filled lw 1.5 lc rgb '#7570b3', \
     '' using 1:2 with points pt 7 ps 0.35 lc rgb '#444444'
# Clumped: each particle coloured by the distance to its nearest neighbour (tools/nearest.awk).
set title 'clumped: colour = nearest-neighbour distance'
set colorbox vertical user origin 0.925, 0.15 size 0.012, 0.62
set cblabel 'nearest neighbour / dx' offset -0.5, 0
set cbrange [0.15:1]
set palette defined (0.15 '#b2182b', 0.45 '#f4a582', 0.7 '#d1e5f0', 1 '#2166ac')
plot '< awk -v L=24 -f tools/nearest.awk '.dir.'/clump2d_after.dat' using 1:2:3 \
       with points pt 7 ps 0.75 lc palette
unset multiplot
