# zone_growth.gp: growth rate of every mode over the Brillouin zone of the square and hexagonal lattices, in tension and compression (sphstab-map --map zone --show growth).
# Variables: out, dir (holding zone_{square,hexagonal}_{t,c}.dat, matrix output in radians),
# ttl (the scene), strain (the magnitude of the strain, for the panel titles).
load 'docs/gp/common.gp'
set terminal pngcairo size 1100,1000 enhanced font 'DejaVu Sans,11'
set output out
unset key
unset grid
set size ratio -1
set xrange [-1.5:1.5]
set yrange [-1.5:1.5]
set xtics 0.5
set ytics 0.5
set xlabel '{/Symbol q}_x / {/Symbol p} = k_x dx / {/Symbol p}'
set ylabel '{/Symbol q}_y / {/Symbol p}'
# White where nothing grows (stable or neutral at this dt), then yellow to dark red.
set palette defined (0 'white', 0.001 '#fff5b0', 0.3 '#fd8d3c', 1 '#800026')
set cbrange [0:*]
set cblabel 'growth rate ln|{/Symbol l}_{max}|/dt  [c/dx]'
# The first Brillouin zone, in units of pi/dx: the square's |theta_a| <= 1; the
# hexagon's corners (the K points) at radius 4/3, one on the theta_x axis.
s3 = 2.0 / sqrt(3.0)
$square << EOD
-1 -1
1 -1
1 1
-1 1
-1 -1
EOD
$hexagon << EOD
1.3333333 0
0.6666667 1.1547005
-0.6666667 1.1547005
-1.3333333 0
-0.6666667 -1.1547005
0.6666667 -1.1547005
1.3333333 0
EOD
set multiplot layout 2,2 title ttl."\nwhite: no mode grows at this dt; dashed: the first Brillouin zone (the pattern repeats beyond it)"
set title sprintf('square lattice, tension (strain -%g)', strain)
plot dir.'/zone_square_t.dat' nonuniform matrix using ($1/pi):($2/pi):3 with image, \
     $square using 1:2 with lines lw 1.5 lc rgb '#333333' dt 2
set title sprintf('square lattice, compression (strain +%g)', strain)
plot dir.'/zone_square_c.dat' nonuniform matrix using ($1/pi):($2/pi):3 with image, \
     $square using 1:2 with lines lw 1.5 lc rgb '#333333' dt 2
set title sprintf('hexagonal lattice, tension (strain -%g)', strain)
plot dir.'/zone_hexagonal_t.dat' nonuniform matrix using ($1/pi):($2/pi):3 with image, \
     $hexagon using 1:2 with lines lw 1.5 lc rgb '#333333' dt 2
set title sprintf('hexagonal lattice, compression (strain +%g)', strain)
plot dir.'/zone_hexagonal_c.dat' nonuniform matrix using ($1/pi):($2/pi):3 with image, \
     $hexagon using 1:2 with lines lw 1.5 lc rgb '#333333' dt 2
unset multiplot
