# fig51.gp: the paper's Fig. 5.1, which neighbours enter the criterion at various h/dx (figdata shells cubic HDX).
# Variables: out, dir.  Odd shells (filled) enter sum_odd W''; even ones (crossed) do not.
load 'docs/gp/common.gp'
set terminal pngcairo size 860,820 enhanced font 'DejaVu Sans,11'
set output out
k = dir.'/kernel_cubic.dat'
set xzeroaxis lt -1
set yrange [-2.3:1.6]
set key bottom right
set multiplot layout 4,1 title "Cubic spline: W'' (in h^{-3}) at the neighbours j dx; odd j (filled) enter the criterion, even j (crossed) do not"
do for [e in "1 1.5 2 2.6"] {
  s = sprintf('%s/shells_cubic_%s.dat', dir, e)
  stats s using ($5 == 1 ? $4 : 0) nooutput
  set title sprintf("h/dx = %s:   h^3 {/Symbol S}_{odd} W'' = %.4g", e, STATS_sum)
  set xrange [0:2*e+0.2]
  if (e eq "2.6") { set xlabel 'u/dx' }
  if (e ne "1") { unset key }
  plot k using ($1*e):4 with lines lw 2 lc rgb 'black' title "h^3 W''", \
       s using 1:($5 == 1 ? $4 : 1/0) with points pt 7 ps 1.6 lc rgb '#e41a1c' title 'odd j', \
       s using 1:($5 == 0 ? $4 : 1/0) with points pt 2 ps 1.8 lw 2 lc rgb '#377eb8' title 'even j'
}
unset multiplot
