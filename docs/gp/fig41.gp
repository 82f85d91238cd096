# fig41.gp: the paper's Fig. 4.1, stress and SPH effective stress -sigma W' of a pair pushed together and pulled apart (figdata effstress cubic).
# Variables: out, dir.  Both branches of negative modulus are shown: u < 0.377 h (compression) and u > 4h/3 (tension).
load 'docs/gp/common.gp'
f = dir.'/effstress_cubic.dat'
set title "Effective stress -{/Symbol s} W' of the cubic spline (paper Fig. 4.1); zero stress at u = h"
set xlabel 'separation u/h   (u < h: compression, u > h: tension)'
set ylabel 'stress (arbitrary units)'
set xrange [0:2]
set yrange [-0.7:0.5]
set xtics 0.2
set xzeroaxis lt -1
set key bottom right
set style fill transparent solid 0.25 noborder
set label 1 "u < 0.377 h\n(strain > 0.62)" at 0.02, 0.42 left
set label 2 "u > 4h/3\n(strain < -1/3)" at 1.35, 0.42 left
plot f using 1:($5 < 0 ? 0.5 : 1/0) with filledcurves y1=-0.7 lc rgb '#e41a1c' title 'negative effective modulus', \
     f using 1:($3/2) with lines lw 2 lc rgb '#377eb8' title '{/Symbol s}/(2K) (linear, stable)', \
     f using 1:4 with lines lw 3 lc rgb 'black' title "-{/Symbol s} W'/max|W'|"
