# dehnen_aly.gp: FCC omega^2/(c^2 k^2), longitudinal and transverse, against |k| d_nn and h_DA/d_nn (Dehnen & Aly 2012), from tools/dehnen_aly.
# Usage: gnuplot -e "out='docs/figures/dehnen_aly.png'; dir='build/figures'" docs/gp/dehnen_aly.gp
# with dir/dehnen_aly.dat = the output of build/tools/dehnen_aly (index 3 kernel + direction;
# kernels cubic, wendland-c2, wendland-c4; directions (111), (110), (100)).  Optional:
# kdir = 0, 1, 2 for the direction (default 1, (110), where the pairing onsets sit).
load 'docs/gp/common.gp'
set terminal pngcairo size 1200,720 enhanced font 'DejaVu Sans,10'
set output out
if (!exists("kdir")) kdir = 1
dirname = kdir == 0 ? "(111)" : kdir == 1 ? "(110)" : "(100)"
file = dir.'/dehnen_aly.dat'
set view map
unset key
unset grid
set logscale x
set xrange [0.1:6]
set yrange [0.9:3]
set xtics (0.1, 0.2, 0.5, 1, 2, 5)
set xlabel '|k| d_{nn}'
set ylabel 'h_{DA} / d_{nn}'
set pm3d map corners2color c1
set multiplot layout 2,3 title sprintf("FCC, symmetric form, summation density, P/(ρc^2) = 3/5, k along %s: red = ω^2 < 0 (unstable)", dirname)
names = "cubic wendland-c2 wendland-c4"
# Longitudinal: 1 is the sound speed; anything below 0 is the pairing instability.
set cbrange [-0.01:1.2]
set palette defined (-0.01 '#b2182b', -1e-9 '#f4a582', 0 '#ffffff', 0.5 '#92c5de', 1 '#4393c3', 1.2 '#053061')
unset cblabel
do for [i=1:3] {
  set title word(names, i).': ω_L^2 / (c^2 k^2)'
  splot file index (3*(i-1) + kdir) using 3:1:4 with pm3d
}
# Transverse (the smaller of the two): no continuum value, a pure lattice effect.
set cbrange [-0.06:0.06]
set palette defined (-0.06 '#b2182b', -1e-9 '#f4a582', 0 '#ffffff', 0.06 '#2166ac')
unset cblabel
do for [i=1:3] {
  set title word(names, i).': ω_T^2 / (c^2 k^2), lower transverse'
  splot file index (3*(i-1) + kdir) using 3:1:5 with pm3d
}
unset multiplot
