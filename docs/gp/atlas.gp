# atlas.gp: the stability atlas: the growth rate of every kernel against h/dx on every lattice, in tension and in compression (sphstab-map --map kernel --show growth --format matrix).
# Variables: out, dir (holding atlas_<lattice>_{t,c}.dat for chain, square, hexagonal,
# cubic, bcc, fcc), ttl, strain (its magnitude), h3 (the largest h/dx of the 3D maps);
# the caller sets the kernel ytics.
load 'docs/gp/common.gp'
set terminal pngcairo size 1200,1560 enhanced font 'DejaVu Sans,10'
set output out
unset key
set grid noytics
# The fastest growth ln|lambda_max|/dt in c/dx at the chosen dt (0: no mode
# grows), one colour scale for every panel so that they compare: white
# where nothing grows, pale for the slowest growth, dark red from 0.5 on.
set palette defined (0 'white', 1e-6 '#fff5b0', 0.05 '#fed976', 0.15 '#fd8d3c', 0.3 '#e31a1c', 0.5 '#800026')
set cbrange [0:0.5]
set cbtics 0.1 font ',8'
set colorbox user origin screen 0.93, 0.3 size screen 0.012, 0.4
set cblabel 'growth rate [c/dx]' font ',9'
set yrange [7.5:-0.5]
set xrange [0.75:3.05]
set xtics 0.2 font ',9'
set ytics font ',9'
array names[6] = ['chain', 'square', 'hexagonal', 'cubic', 'bcc', 'fcc']
array words[6] = ['1D chain', '2D square', '2D hexagonal', '3D simple cubic', '3D BCC', '3D FCC']
set multiplot layout 6,2 title ttl.sprintf("\nthe fastest growth rate ln|{/Symbol l}_{max}|/dt over the zone at c dt/h = 0.1 (white: no mode grows; above 0.5 as 0.5); grey: not computed (3D beyond h/dx %g)", h3) margins 0.09, 0.91, 0.04, 0.95 spacing 0.08, 0.045
do for [i=1:6] {
  l = names[i]
  # In 3D the maps stop at h3 (their cost grows as (h/dx)^3): grey beyond.
  if (i > 3) {
    set object 1 rect from h3 + 0.025, -0.5 to 3.05, 7.5 fc rgb '#d9d9d9' fs solid 1.0 noborder back
  } else {
    unset object 1
  }
  if (i == 6) { set xlabel 'h/dx' } else { unset xlabel }
  set title sprintf('%s, tension (strain -%g)', words[i], strain) offset 0,-0.4
  plot dir.'/atlas_'.l.'_t.dat' nonuniform matrix using 1:2:($3 > 0.5 ? 0.5 : $3) with image pixels notitle
  set title sprintf('%s, compression (strain +%g)', words[i], strain) offset 0,-0.4
  plot dir.'/atlas_'.l.'_c.dat' nonuniform matrix using 1:2:($3 > 0.5 ? 0.5 : $3) with image pixels notitle
}
unset multiplot
