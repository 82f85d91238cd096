# fig31.gp: the paper's Fig. 3.1, stability regimes of the cubic spline: W' and the sign of W'' (figdata kernel cubic).
# Variables: out, dir.
load 'docs/gp/common.gp'
f = dir.'/kernel_cubic.dat'
set title "Cubic B-spline: the slope of W' decides (paper Fig. 3.1)"
set xlabel 'u/h'
set ylabel "h^2 W'(u),  h^3 W''(u)/4"
set key bottom right
set xrange [0:2]
set yrange [-0.8:0.3]
set xzeroaxis lt -1
set style fill transparent solid 0.25 noborder
set label 1 "W'' < 0:\nstable in tension,\nunstable in compression" at 0.05, 0.2 left
set label 2 "W'' > 0:\nunstable in tension,\nstable in compression" at 0.72, 0.2 left
set arrow 1 from 1, -0.45 to 1, -0.52 lw 1.5
set label 3 "nearest neighbour at h = dx:\nunstable in tension" at 1.03, -0.38 left
plot f using 1:($4 < 0 ? 0.3 : 1/0) with filledcurves y1=-0.8 lc rgb '#4daf4a' title "W'' < 0", \
     f using 1:($4 > 0 ? 0.3 : 1/0) with filledcurves y1=-0.8 lc rgb '#e41a1c' title "W'' > 0", \
     f using 1:3 with lines lw 3 lc rgb 'black' title "h^2 W'", \
     f using 1:($4/4) with lines lw 1.5 dt 2 lc rgb '#377eb8' title "h^3 W''/4"
