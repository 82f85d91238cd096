# dehnen_aly.gp: FCC omega^2/(c^2 k^2), longitudinal and transverse, against |k| d_nn and h_DA/d_nn (Dehnen & Aly 2012), from tools/dehnen_aly.
# Usage: gnuplot -e "out='docs/figures/dehnen_aly.png'; dir='build/figures'" docs/gp/dehnen_aly.gp
# with dir/dehnen_aly.dat = the output of build/tools/dehnen_aly (index 3 kernel + direction;
# kernels cubic, wendland-c2, wendland-c4; directions (111), (110), (100)).  Optional:
# kdir = 0, 1, 2 for the direction (default 1, (110), where the pairing onsets sit).
load 'docs/gp/common.gp'
set terminal pngcairo size 1260,760 enhanced font 'DejaVu Sans,10'
set output out
if (!exists("kdir")) kdir = 1
dirname = kdir == 0 ? "(111)" : kdir == 1 ? "(110)" : "(100)"
file = dir.'/dehnen_aly.dat'
set view map
unset key
unset grid
set logscale x
# Each line ends at the zone boundary (tests/dehnen_aly.h): L, X through K, X.
kend = kdir == 0 ? pi * sqrt(1.5) : kdir == 1 ? 2 * pi : pi * sqrt(2)
set xrange [0.1:kend]
set yrange [0.9:3]
set xtics (0.1, 0.2, 0.5, 1, 2, 5)
set xlabel '|k| d_{nn}'
set ylabel 'h_{DA} / d_{nn}'
set pm3d map corners2color c1
set multiplot layout 2,3 title sprintf("FCC lattice, symmetric form, summation density, P/({/Symbol r}c^2) = 3/5 (Dehnen \\& Aly's gas), k along %s\nred: {/Symbol w}^2 < 0, the mode grows (pale red already for the smallest negative values); blue: {/Symbol w}^2 > 0; labels: neighbour number N_H", dirname)
names = "cubic wendland-c2 wendland-c4"
# h_DA / h of each kernel (sphstab_h_from_dehnen_aly: twice the kernel's standard
# deviation), all three of support 2h: N_H = (4 pi / 3) sqrt(2) (2 h / d_nn)^3.
ratio(i) = i == 1 ? 1.0954451 : i == 2 ? 1.0327956 : 0.9058216
hda(i, n) = ratio(i) * (n / (4.0 * pi / 3.0 * sqrt(2.0))) ** (1.0 / 3.0) / 2.0
# N_H inside the right edge of each panel, as boxed labels (splot has no y2 axis).
array NH[6] = [30, 50, 100, 200, 400, 800]
set style textbox opaque noborder margins 1, 0.5
nh_labels(i) = sprintf("unset label; do for [j=1:6] { if (hda(%d, NH[j]) > 0.92) { set label j sprintf('N_H %%d -', NH[j]) at graph 0.995, first hda(%d, NH[j]), first 0 right font ',8' boxed front } }", i, i)
# Longitudinal: 1 is the sound speed; anything below 0 is the pairing instability.
set cbrange [-0.05:1.2]
set palette defined (-0.05 '#67001f', -1e-6 '#f4a582', 0 '#f7f7f7', 0.6 '#92c5de', 1.2 '#053061')
do for [i=1:3] {
  eval nh_labels(i)
  set title word(names, i).': {/Symbol w}_L^2 / (c^2 k^2), longitudinal'
  splot file index (3*(i-1) + kdir) using 3:1:4 with pm3d
}
# Transverse (the smaller of the two): no continuum value, a pure lattice effect.
set cbrange [-0.05:0.05]
set palette defined (-0.05 '#67001f', -1e-6 '#f4a582', 0 '#f7f7f7', 0.05 '#2166ac')
do for [i=1:3] {
  eval nh_labels(i)
  set title word(names, i).': {/Symbol w}_T^2 / (c^2 k^2), lower transverse'
  splot file index (3*(i-1) + kdir) using 3:1:5 with pm3d
}
unset multiplot
