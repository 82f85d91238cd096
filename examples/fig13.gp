# fig13.gp: plot the output of examples/fig13 like the paper's Fig. 1.3.
# usage: build/examples/fig13 > fig13.csv && gnuplot -e "in='fig13.csv'; out='fig13.png'" examples/fig13.gp
if (!exists("in")) in = 'fig13.csv'
if (!exists("out")) out = 'fig13.png'
set terminal pngcairo size 900,600 noenhanced font ",11"
set output out
set datafile separator ","
set logscale y
set format y "1e%T"
set xlabel "time (dx/c)"
set ylabel "|velocity| of the kicked particle (c)"
set title "Kicked particle, fixed ends, cubic h = dx, paper's scheme (sphstab examples/fig13)"
set key outside right title "strain"
stats in skip 1 nooutput
plot for [i=0:STATS_blocks-1] in index i skip (i == 0 ? 1 : 0) using 1:(abs($3) > 0 ? abs($3) : 1/0) \
     with lines lw 2 title columnhead(2) . "" 
