# growth_theta.gp: growth rate against theta for several h/dx (sphstab-map --map theta --format csv).
# Variables: out, dir, hs (space-separated h/dx values).
load 'docs/gp/common.gp'
set terminal pngcairo size 860,680 enhanced font 'DejaVu Sans,11'
set output out
set datafile separator ','
set xlabel '{/Symbol q}/{/Symbol p} = k dx/{/Symbol p}'
set xrange [0:1]
set key top left
set multiplot layout 2,1 title 'growth rate ln|{/Symbol l}_{max}|/dt of each mode (cubic, paper form, neighbour density, c dt/h = 0.1)'
set title 'tension, strain -0.05'
set ylabel 'growth [c/dx]'
plot for [e in hs] sprintf('%s/theta_t_%s.csv', dir, e) every ::1 using ($11/pi):15 with lines lw 2 title 'h/dx = '.e
set title 'compression, strain +0.05'
plot for [e in hs] sprintf('%s/theta_c_%s.csv', dir, e) every ::1 using ($11/pi):15 with lines lw 2 title 'h/dx = '.e
unset multiplot
