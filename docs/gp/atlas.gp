# atlas.gp: the stability atlas: the verdict of every kernel against h/dx on every lattice, in tension and in compression (sphstab-map --map kernel --format matrix).
# Variables: out, dir (holding atlas_<lattice>_{t,c}.dat for chain, square, hexagonal,
# cubic, bcc, fcc), ttl, strain (its magnitude), h3 (the largest h/dx of the 3D maps);
# the caller sets the kernel ytics.
load 'docs/gp/common.gp'
set terminal pngcairo size 1200,1560 enhanced font 'DejaVu Sans,10'
set output out
unset key
unset colorbox
set grid noytics
# The verdict codes of sphstab-map: 0 stable, 1 marginal, 2 unstable (not at the
# 2 dx or zone-boundary modes), 3 unstable (there), 4 unstable at this time step.
set palette defined (0 '#4daf4a', 1 '#ffd92f', 2 '#c77cc4', 3 '#e41a1c', 4 '#377eb8')
set palette maxcolors 5
set cbrange [-0.5:4.5]
set yrange [7.5:-0.5]
set xrange [0.75:3.05]
set xtics 0.2 font ',9'
set ytics font ',9'
array names[6] = ['chain', 'square', 'hexagonal', 'cubic', 'bcc', 'fcc']
array words[6] = ['1D chain', '2D square', '2D hexagonal', '3D simple cubic', '3D BCC', '3D FCC']
set multiplot layout 6,2 title ttl.sprintf("\ngreen: stable, yellow: marginal, violet: unstable (not at the criterion's modes), red: unstable (a criterion mode grows); grey: not computed (3D beyond h/dx %g)", h3)
set lmargin 11
do for [i=1:6] {
  l = names[i]
  # In 3D the maps stop at h3 (their cost grows as (h/dx)^3): grey beyond.
  if (i > 3) {
    set object 1 rect from h3 + 0.1, -0.5 to 3.05, 7.5 fc rgb '#d9d9d9' fs solid 1.0 noborder back
  } else {
    unset object 1
  }
  if (i == 6) { set xlabel 'h/dx' } else { unset xlabel }
  set title sprintf('%s, tension (strain -%g)', words[i], strain) offset 0,-0.4
  plot dir.'/atlas_'.l.'_t.dat' nonuniform matrix using 1:2:3 with image pixels notitle
  set title sprintf('%s, compression (strain +%g)', words[i], strain) offset 0,-0.4
  plot dir.'/atlas_'.l.'_c.dat' nonuniform matrix using 1:2:3 with image pixels notitle
}
unset multiplot
