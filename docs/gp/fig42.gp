# fig42.gp: the paper's Fig. 4.2, effective stress at the 2 dx wavelength: an image of W' scaled by -sigma (figdata kernel cubic).
# Variables: out, dir.
load 'docs/gp/common.gp'
f = dir.'/kernel_cubic.dat'
set terminal pngcairo size 860,640 enhanced font 'DejaVu Sans,11'
set output out
set xrange [0:2]
set xzeroaxis lt -1
set key bottom right
set multiplot layout 2,1 title "At the 2 dx wavelength the effective stress is -{/Symbol s} W' (paper Fig. 4.2); red: it falls as particles separate (unstable)"
set title "compression ({/Symbol s} < 0): effective stress W'"
set ylabel "h^2 W'"
plot f using 1:3 with lines lw 3 lc rgb 'black' notitle, \
     f using 1:($4 < 0 ? $3 : 1/0) with lines lw 6 lc rgb '#e41a1c' title 'unstable (slope < 0)', \
     '+' using (1):(-0.5) with points pt 7 ps 1.5 lc rgb '#377eb8' title 'neighbour at u = h'
set title "tension ({/Symbol s} > 0): effective stress -W'"
# Top right: the tension curve is near 0 there, so the key covers nothing.
set key top right
set xlabel 'u/h'
set ylabel "-h^2 W'"
plot f using 1:(-$3) with lines lw 3 lc rgb 'black' notitle, \
     f using 1:($4 > 0 ? -$3 : 1/0) with lines lw 6 lc rgb '#e41a1c' title 'unstable (slope < 0)', \
     '+' using (1):(0.5) with points pt 7 ps 1.5 lc rgb '#377eb8' title 'neighbour at u = h'
unset multiplot
