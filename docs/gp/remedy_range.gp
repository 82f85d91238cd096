# remedy_range.gp: the working range in tension of artificial stress over h/dx and eps (examples/remedy_figdata range).
# Variables: out, pp, pf (the rings setting, per-particle and frozen R), fp, ff (fixed h/dx and dp = dx).
load 'docs/gp/common.gp'
unset key
set terminal pngcairo size 1000,820 enhanced font 'DejaVu Sans,11'
set output out
# 0: unstable already at strain -0.001 (dark red); 0.6: stable over the whole range scanned.
set palette defined (0 '#67001f', 0.004 '#d6604d', 0.05 '#fdae61', 0.15 '#fee08b', 0.3 '#a6d96a', 0.6 '#1a9850')
set cbrange [0:0.6]
set cblabel 'working range: stable down to this tension (strain or stretch)'
set autoscale fix
set xtics 0.25
set ytics 0.2
set multiplot layout 2,2 title "Artificial stress (cubic, symmetric form, continuity density, n = 4): how far into tension it works\ndark red: unstable already at 0.1% tension; green: stable down to 60% (the end of the scan)"
set title "PySPH's rings setting (h, dp = dx_0 fixed), R per particle"
set xlabel 'h/dx_0'
set ylabel '{/Symbol e} (as\_epsilon)'
unset colorbox
plot pp nonuniform matrix using 1:2:3 with image notitle
set title "the same, R frozen at the uniform state"
unset ylabel
set colorbox user origin 0.91, 0.2 size 0.02, 0.6
set rmargin at screen 0.88
plot pf nonuniform matrix using 1:2:3 with image notitle
unset colorbox
set rmargin
set title 'strain at fixed h/dx, dp = dx, R per particle'
set xlabel 'h/dx'
set ylabel '{/Symbol e} (as\_epsilon)'
plot fp nonuniform matrix using 1:2:3 with image notitle
set title 'the same, R frozen at the uniform state'
unset ylabel
set rmargin at screen 0.88
plot ff nonuniform matrix using 1:2:3 with image notitle
unset multiplot
